#include "tools/output/csv.h"

#include <numbers>

namespace shipsim::tools {

std::array<double, kStateColumns> StateColumnValues(const Kinematics& k, const std::array<double, 6>& m) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  return {k.t_s,           k.x_m,           k.y_m,           k.psi_rad / kDeg,    k.u_mps,     k.v_mps,
          k.r_radps / kDeg, k.p_radps / kDeg, k.phi_rad / kDeg, k.rudder_rad / kDeg, k.rps,      m[0],
          m[1],            m[2],            m[3] / kDeg,     m[4] / kDeg,         m[5] / kDeg};
}

std::string StateCsvHeader() {
  std::string h;
  for (const char* n : kStateColumnNames) {
    if (!h.empty()) h.push_back(',');
    h.append(n);
  }
  return h;
}

std::expected<std::ofstream, std::string> OpenCsv(const std::string& path, const std::string& header) {
  std::ofstream f(path);
  if (!f) return std::unexpected(path + ": cannot open for writing");
  f << header << "\n";
  return f;
}

}  // namespace shipsim::tools

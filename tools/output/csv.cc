#include "tools/output/csv.h"

namespace shipsim::tools {

std::expected<std::ofstream, std::string> OpenCsv(const std::string& path, const std::string& header) {
  std::ofstream f(path);
  if (!f) return std::unexpected(path + ": cannot open for writing");
  f << header << "\n";
  return f;
}

}  // namespace shipsim::tools

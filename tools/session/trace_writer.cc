#include "tools/session/trace_writer.h"

#include <numbers>

#include <fmt/format.h>

#include "tools/output/csv.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

std::string TraceHeader() { return std::string("tick,") + kStateCsvColumns; }

std::string TraceLine(const TickRecord& r) {
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", r.tick, r.t_s, r.x_m, r.y_m, r.psi_rad / kDeg, r.u_mps,
                     r.v_mps, r.r_radps / kDeg, r.p_radps / kDeg, r.phi_rad / kDeg, r.rudder_rad / kDeg, r.rps);
}

std::expected<std::unique_ptr<TraceWriter>, std::string> TraceWriter::Attach(const std::string& path, Loop& loop) {
  auto f = OpenCsv(path, TraceHeader());
  if (!f) return std::unexpected("--trace " + path + ": cannot open for writing");
  std::unique_ptr<TraceWriter> w(new TraceWriter(std::move(*f)));
  loop.AttachTrace(&w->queue_);
  return w;
}

void TraceWriter::Drain() {
  TickRecord rec;
  while (queue_.Pop(&rec)) file_ << TraceLine(rec);
}

}  // namespace shipsim::tools

#include "tools/session/status_line.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <fmt/format.h>

#include "rt_core/kinematics.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

std::string StatusText(const TickRecord& r, const LoopTelemetry& t) {
  const double hdg = WrapTwoPi(r.psi_rad) / kDeg;
  std::string program;
  if (r.flags & kFlagRudderProgram) {
    program = fmt::format("  PROGRAM, {} orders overridden", t.rudder_orders_overridden);
  } else if (t.rudder_orders_overridden > 0) {
    program = fmt::format("  {} orders overridden", t.rudder_orders_overridden);
  }
  // padded, so that a shorter line overwrites a longer one
  return fmt::format("\r t {:8.1f} s  hdg {:5.1f}°  speed {:5.2f} m/s  rudder {:+5.1f}°  n {:5.3f} rps  tick p99 "
                     "{:6.1f} µs  overruns {}{:<36}",
                     r.t_s, hdg, std::hypot(r.u_mps, r.v_mps), r.rudder_rad / kDeg, r.rps,
                     t.tick_compute_ns_p99 / 1e3, t.overruns, program);
}

StatusLine::StatusLine(bool wanted) : shown_(wanted && isatty(STDERR_FILENO)), last_(std::chrono::steady_clock::now()) {}

void StatusLine::End() {
  Break();
  shown_ = false;
}

void StatusLine::Break() {
  if (shown_ && drawn_) std::fputs("\n", stderr);
  drawn_ = false;
}

void StatusLine::Update(Loop& loop, std::chrono::steady_clock::time_point now) {
  if (!shown_ || now - last_ <= std::chrono::milliseconds(250)) return;
  loop.outbox().Update();
  loop.telemetry_out().Update();
  std::fputs(StatusText(loop.outbox().front(), loop.telemetry_out().front()).c_str(), stderr);
  drawn_ = true;
  last_ = now;
}

}  // namespace shipsim::tools

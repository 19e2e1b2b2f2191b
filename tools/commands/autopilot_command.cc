#include "tools/commands/autopilot_command.h"

#include <poll.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "config/config.h"
#include "io/can_transport.h"
#include "tools/common/autopilot.h"
#include "tools/common/stop_signal.h"
#include "tools/output/json_file.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

std::string DefaultAutopilotGainsFile() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  // build/bin/shipsim in the repository (<repo>/config), bin/shipsim in an installed tree such as the VM image's
  // /shipsim (/shipsim/config)
  for (const fs::path& root : {exe.parent_path().parent_path().parent_path(), exe.parent_path().parent_path()}) {
    const fs::path p = root / "config/autopilot/s175.yaml";
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

std::string CheckAutopilotOptions(const AutopilotOptions& o) {
  if (!(o.course_deg >= 0 && o.course_deg < 360))
    return fmt::format("--course: {} is outside [0, 360) deg", o.course_deg);
  if (o.change_deg.size() != o.at_s.size())
    return fmt::format("--course-change given {} time(s) but --at {} time(s): each change needs its time",
                       o.change_deg.size(), o.at_s.size());
  for (size_t i = 0; i < o.change_deg.size(); ++i) {
    if (!(std::abs(o.change_deg[i]) > 0 && std::abs(o.change_deg[i]) <= 180))
      return fmt::format("--course-change: {} deg must be non-zero and within +-180 deg", o.change_deg[i]);
    if (!(o.at_s[i] >= 0) || !std::isfinite(o.at_s[i])) return fmt::format("--at: {} s must be >= 0", o.at_s[i]);
    if (o.duration_s > 0 && o.at_s[i] >= o.duration_s)
      return fmt::format("--at: {} s is not before the end of the run (--duration {} s)", o.at_s[i], o.duration_s);
    if (i > 0 && o.at_s[i] <= o.at_s[i - 1])
      return fmt::format("--at: the times must increase ({} s after {} s)", o.at_s[i], o.at_s[i - 1]);
  }
  return "";
}

int AutopilotMain(const AutopilotOptions& opt) {
  if (const auto err = CheckAutopilotOptions(opt); !err.empty()) {
    std::fprintf(stderr, "shipsim autopilot: %s\n", err.c_str());
    return 2;
  }
  const std::string gains_file = opt.gains_file.empty() ? DefaultAutopilotGainsFile() : opt.gains_file;
  if (gains_file.empty()) {
    std::fprintf(stderr, "shipsim autopilot: no --gains FILE given and config/autopilot/s175.yaml not found beside "
                         "the executable\n");
    return 2;
  }
  const auto gains = config::LoadAutopilotGainsFile(gains_file);
  if (!gains) {
    for (const auto& d : gains.error()) std::fprintf(stderr, "%s\n", config::Format(d).c_str());
    return 2;
  }
  io::CanConfig cfg;
  if (!opt.scenario_file.empty()) {
    auto sc = config::LoadScenarioFile(opt.scenario_file);
    if (!sc) {
      for (const auto& d : sc.error()) std::fprintf(stderr, "%s\n", config::Format(d).c_str());
      return 2;
    }
    if (sc->can) cfg = *sc->can;
  }
  if (opt.source == cfg.source_address) {
    std::fprintf(stderr, "shipsim autopilot: --source 0x%02X is the simulator's own address\n", opt.source);
    return 2;
  }
  std::vector<CourseChange> changes;
  for (size_t i = 0; i < opt.change_deg.size(); ++i) changes.push_back({opt.at_s[i], opt.change_deg[i] * kDeg});
  const HeadingPidGains pid = gains->pid();
  auto t = io::SocketCanTransport::Open(opt.interface, {});
  if (!t) {
    std::fprintf(stderr, "shipsim autopilot: --can %s: %s\n", opt.interface.c_str(), t.error().c_str());
    return 1;
  }
  InstallStopHandlers({}, /*restart=*/true);
  AutopilotNode node(**t, cfg, static_cast<uint8_t>(opt.source), pid, CourseSchedule(opt.course_deg * kDeg, changes));
  std::fprintf(stderr, "autopilot: course %.1f deg, gains %s (kp %g, ki %g 1/s, kd %g s, rudder +-%g deg, %g deg/s)\n",
               opt.course_deg, gains_file.c_str(), gains->kp, gains->ki_per_s, gains->kd_s,
               gains->max_rudder_rad / kDeg, gains->max_rate_radps / kDeg);
  const auto start = std::chrono::steady_clock::now();
  auto clock = [&] {  // our clock, in the simulator's time scale
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() * opt.speed;
  };
  int rc = 0;
  double last_print = -1;
  while (!StopFlag().load()) {
    pollfd p{(*t)->fd(), POLLIN, 0};
    poll(&p, 1, 10);
    const double now = clock();
    node.Poll(now);
    const double wall_since = (node.started() ? node.Elapsed(now) - *node.last_heading_s() : now) / opt.speed;
    if (wall_since > opt.wait_s) {
      std::fprintf(stderr, "\nshipsim autopilot: no heading (PGN 127250) from source 0x%02X on %s for %g s%s\n",
                   cfg.source_address, opt.interface.c_str(), opt.wait_s, node.started() ? " (lost)" : "");
      rc = 1;
      break;
    }
    if (node.started() && opt.duration_s > 0 && node.Elapsed(now) >= opt.duration_s) break;
    if (node.started() && !node.samples().empty() && node.Elapsed(now) - last_print >= 1.0) {
      last_print = node.Elapsed(now);
      const auto& s = node.samples().back();
      std::fprintf(stderr, "\rt %7.1f s  set %6.1f°  heading %6.1f°  error %+6.2f°  ROT %+6.3f°/s  rudder order %+5.1f°   ",
                   s.t_s, s.set_rad / kDeg, s.psi_rad / kDeg, HeadingDifference(s.psi_rad, s.set_rad) / kDeg,
                   std::isfinite(s.r_radps) ? s.r_radps / kDeg : 0.0, s.order_rad / kDeg);
    }
  }
  const AutopilotMetrics m = ComputeAutopilotMetrics(node.samples(), node.schedule(), opt.settle_s);
  const nlohmann::json report =
      AutopilotReportJson(m, pid, node.schedule(), opt.settle_s, node.orders_sent(), node.orders_failed());
  std::fprintf(stderr,
               "\nautopilot: %zu headings, %llu orders sent (%llu not sent); heading error RMS %.2f° max %.2f° "
               "(steady windows, %.0f s), overshoot %.2f°, rudder RMS %.2f°, mean |rate| %.3f°/s\n",
               m.samples, static_cast<unsigned long long>(node.orders_sent()),
               static_cast<unsigned long long>(node.orders_failed()), m.heading_error_rms_deg,
               m.heading_error_max_deg, m.steady_time_s, m.overshoot_deg, m.rudder_rms_deg,
               m.rudder_rate_mean_abs_degps);
  if (!opt.report_file.empty()) {
    if (!WriteJsonFile(opt.report_file, report)) {
      std::fprintf(stderr, "shipsim autopilot: --report %s: cannot write the file\n", opt.report_file.c_str());
      return 1;
    }
  }
  return rc;
}

CommandHandler AddAutopilotCommand(CLI::App* parent) {
  auto [c, o] = NewCommand<AutopilotOptions>(
      parent, "autopilot",
      "A reference autopilot on the CAN bus: holds a course by a PID on the heading (PGN 127250) and rate of turn "
      "(127251) it reads, with rudder angle orders (127245); course changes on a schedule; a report of heading "
      "error, overshoot and rudder activity");
  c->add_option("--can", o->interface, "SocketCAN interface")->required();
  c->add_option("--course", o->course_deg, "set course [deg], 0 north, clockwise")->required();
  c->add_option("--gains", o->gains_file, "gains file (YAML, config/autopilot/; default config/autopilot/s175.yaml)")
      ->check(CLI::ExistingFile);
  c->add_option("--course-change", o->change_deg, "change the set course by DEG (+ starboard); repeatable, with --at")
      ->allow_extra_args(false);
  c->add_option("--at", o->at_s, "time of each --course-change [s], from the first heading received")
      ->allow_extra_args(false);
  c->add_option("--duration", o->duration_s, "stop after S seconds from the first heading (default: at a signal)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--settle", o->settle_s, "the report's steady windows begin S s after a course is set")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--speed", o->speed, "the simulator's time scale (as its run --speed N): our clock runs N x wall time")
      ->check(CLI::Range(0.01, 100.0));
  c->add_option("--wait", o->wait_s, "exit 1 when no heading arrives for S s (wall time)")->check(CLI::PositiveNumber);
  c->add_option("--report", o->report_file, "write the run's report (JSON) to FILE");
  c->add_option("--scenario", o->scenario_file, "take the CAN settings from this scenario's can: section")
      ->check(CLI::ExistingFile);
  c->add_option("--source", o->source, "our NMEA 2000 source address")->check(CLI::Range(0, 251));
  return {c, [o] { return AutopilotMain(*o); }};
}

}  // namespace shipsim::tools

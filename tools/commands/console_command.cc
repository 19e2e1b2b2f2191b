// `shipsim console`: a conning display on the DDS topics, with keyboard instructor commands. Plain ANSI escapes
// (cursor home, clear to end of line), raw keyboard through termios; both restored on every exit path that is not
// SIGKILL. Without a terminal (stdin or stdout not a tty) it prints one text snapshot per second instead.
#include "tools/commands/console_command.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "rt_core/traffic.h"
#include "tools/common/dds_common.h"
#include "tools/common/raw_terminal.h"
#include "tools/common/stop_signal.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kKnot = 1852.0 / 3600.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Clock = std::chrono::steady_clock;

// S-175 validation waves (../shared/reference/s175_reference.md, regular-wave table: L = 175 m, H/L = 1/50,
// deep water, g = 9.81): lambda/L 0.7 -> T 8.86 s, lambda/L 1.0 -> T 10.59 s; H = 3.5 m.
struct WavePreset {
  const char* label;
  double height_m, period_s, relative_dir_deg;  // direction the waves come from, relative to the heading
};
constexpr WavePreset kPresets[] = {
    {"calm", 0.0, 10.0, 0.0},  // H 0; a valid period all the same (the bridge checks T in [1, 30] s)
    {"head sea, lambda/L 0.7 (H 3.5 m, T 8.86 s)", 3.5, 8.86, 0.0},
    {"head sea, lambda/L 1.0 (H 3.5 m, T 10.59 s)", 3.5, 10.59, 0.0},
    {"beam sea from starboard, lambda/L 1.0 (H 3.5 m, T 10.59 s)", 3.5, 10.59, 90.0},
};

double Num(const std::optional<nlohmann::json>& j, const char* key) {
  if (!j || !j->contains(key) || !(*j)[key].is_number()) return kNaN;
  return (*j)[key].get<double>();
}
uint64_t Count(const std::optional<nlohmann::json>& j, const char* key) {
  if (!j || !j->contains(key) || !(*j)[key].is_number()) return 0;
  return (*j)[key].get<uint64_t>();
}
std::string Str(const std::optional<nlohmann::json>& j, const char* key) {
  if (!j || !j->contains(key) || !(*j)[key].is_string()) return "";
  return (*j)[key].get<std::string>();
}

double Wrap360(double deg) {
  double d = std::fmod(deg, 360.0);
  return d < 0 ? d + 360 : d;
}

std::string LatLon(double deg, char pos, char neg, int deg_width) {
  if (!std::isfinite(deg)) return "?";
  const char h = deg >= 0 ? pos : neg;
  const double a = std::fabs(deg);
  const double d = std::floor(a);
  return fmt::format("{:0{}.0f}°{:06.3f}'{}", d, deg_width, (a - d) * 60, h);
}

// Another ship of the exercise, as heard on the same topics.
struct Other {
  std::optional<nlohmann::json> state, info;
  Clock::time_point state_at{};
};

struct View {
  std::optional<nlohmann::json> state, info, status;
  std::map<std::string, Other> others;  // by ship id
  Clock::time_point state_at{}, status_at{};
  std::string message;
  bool matched = false;
  // our last orders: the base of the next a/d/w/s press until ShipState has caught up with them
  double sent_rudder_rad = 0, sent_rps = 0;
  Clock::time_point sent_rudder_at{}, sent_rps_at{};
};

TrackPoint TrackOf(const nlohmann::json& s) {
  const std::optional<nlohmann::json> j = s;
  return {{Num(j, "lat_deg"), Num(j, "lon_deg")}, Num(j, "cog_rad"), Num(j, "sog_mps")};
}

std::string Tcpa(double t_s) {
  if (!std::isfinite(t_s)) return "?";
  const double a = std::fabs(t_s);
  const long m = static_cast<long>(a / 60);
  return fmt::format("{}{:02d}:{:04.1f}", t_s < 0 ? "-" : "", m, a - 60.0 * static_cast<double>(m));
}

// The traffic list: every other ship heard, nearest first, with range, true bearing and CPA/TCPA from the two
// ships' latest ShipState (rt_core/traffic.h); `max_lines` of them at most.
void TrafficLines(const View& v, size_t max_lines, std::vector<std::string>* out) {
  std::vector<std::pair<double, std::string>> rows;
  const auto now = Clock::now();
  size_t heard = 0;
  for (const auto& [id, o] : v.others) {
    if (!o.state) continue;
    ++heard;
    const std::string full = Str(o.info, "name");  // e.g. "S-175 container ship, condition A (...)": to the comma
    const std::string name = o.info ? fmt::format("{} ({:.0f} m)", full.substr(0, full.find(',')), Num(o.info, "lpp_m"))
                                    : std::string("(no ShipInfo yet)");
    const std::string where = fmt::format("(t {:.2f} s, {:.6f} {:.6f})", Num(o.state, "sim_time_s"),
                                          Num(o.state, "lat_deg"), Num(o.state, "lon_deg"));
    const double age = std::chrono::duration<double>(now - o.state_at).count();
    const std::string stale = age > 2 ? fmt::format("   (no ShipState for {:.1f} s)", age) : std::string();
    if (!v.state) {
      rows.push_back({kNaN, fmt::format("           {:<10} {}  {}{}", id, name, where, stale)});
      continue;
    }
    const RelativeMotion m = RelativeMotionOf(TrackOf(*v.state), TrackOf(*o.state));
    const bool steady = m.tcpa_s == 0 && m.cpa_m == m.range_m;
    rows.push_back({m.range_m,
                    fmt::format("           {:<10} {}  range {:.0f} m {:.2f} nm  brg {:05.1f}°  CPA {:.0f} m {:.2f} nm"
                                "  TCPA {}{}  {}{}",
                                id, name, m.range_m, m.range_m / 1852, Wrap360(m.bearing_rad / kDeg), m.cpa_m,
                                m.cpa_m / 1852, steady ? "- (steady range)" : Tcpa(m.tcpa_s),
                                m.tcpa_s < 0 ? " (opening)" : "", where, stale)});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return std::isfinite(a.first) && (!std::isfinite(b.first) || a.first < b.first);
  });
  out->push_back(heard == 0 ? std::string("traffic    none heard")
                            : fmt::format("traffic    {} other ship{}{}", heard, heard == 1 ? "" : "s",
                                          v.state ? "" : " (own ShipState not yet heard: no ranges)"));
  for (size_t i = 0; i < rows.size() && i < max_lines; ++i) out->push_back(rows[i].second);
  if (rows.size() > max_lines) out->push_back(fmt::format("           ... {} more", rows.size() - max_lines));
}

std::vector<std::string> Lines(const View& v, const std::string& ship_id, bool keys) {
  std::vector<std::string> out;
  const auto& s = v.state;
  const auto now = Clock::now();
  const bool paused =
      (v.status && v.status->value("paused", false)) || (s && (Count(s, "status_flags") & (1u << 2)) != 0);
  std::string title = fmt::format("shipsim console: {}", ship_id);
  if (v.info) {
    title += fmt::format("  {} ({})  scenario {}", Str(v.info, "name"), Str(v.info, "hull_model"),
                         Str(v.info, "scenario"));
  }
  if (paused) title += "   [PAUSED]";
  if (s && (Count(s, "status_flags") & (1u << 0)) != 0) title += "   [RUDDER WATCHDOG]";
  if (s && (Count(s, "status_flags") & (1u << 5)) != 0) title += "   [SEAKEEPING RESULT REJECTED]";
  if (s && (Count(s, "status_flags") & (1u << 6)) != 0) title += "   [SEAKEEPING WORKER STALLED]";
  if (const uint64_t n = v.status ? Count(v.status, "ship_id_clashes") : 0; n > 0) {
    // two simulators publish this id: what this console shows mixes both ships (docs/dds.md)
    title += fmt::format("   [SHIP ID CLASH: {} other simulator{} publish{} '{}']", n, n == 1 ? "" : "s",
                         n == 1 ? "es" : "", ship_id);
  }
  if (s && (Count(s, "status_flags") & (1u << 4)) != 0) {  // a zig-zag program owns the rudder
    const uint64_t n = v.status ? Count(v.status, "rudder_orders_overridden") : 0;
    title += fmt::format("   [PROGRAM owns the rudder: {} order{} overridden]", n, n == 1 ? "" : "s");
  }
  out.push_back(title);
  if (!s) {
    out.push_back(v.matched ? "waiting for ShipState..." : "no simulator on this domain yet (waiting)");
  } else {
    const double age = std::chrono::duration<double>(now - v.state_at).count();
    out.push_back(fmt::format("sim time   {:9.1f} s   tick {}   {}{}", Num(s, "sim_time_s"), Count(s, "tick"),
                              v.status ? Str(v.status, "mode") + fmt::format(" {:g} Hz", Num(v.status, "rate_hz"))
                                       : std::string(),
                              age > 2 ? fmt::format("   (no ShipState for {:.1f} s)", age) : std::string()));
    out.push_back(fmt::format("heading    {:05.1f}°   ROT {:+6.1f}°/min   COG {:05.1f}°",
                              Wrap360(Num(s, "heading_rad") / kDeg), Num(s, "r_radps") / kDeg * 60,
                              Wrap360(Num(s, "cog_rad") / kDeg)));
    const double stw = std::hypot(Num(s, "u_mps"), Num(s, "v_mps"));
    out.push_back(fmt::format("speed      SOG {:5.2f} kn ({:5.3f} m/s)   STW {:5.2f} kn ({:5.3f} m/s)",
                              Num(s, "sog_mps") / kKnot, Num(s, "sog_mps"), stw / kKnot, stw));
    out.push_back(fmt::format("rudder     ordered {:+5.1f}°   actual {:+5.1f}°", Num(s, "rudder_ordered_rad") / kDeg,
                              Num(s, "rudder_actual_rad") / kDeg));
    out.push_back(fmt::format("engine     ordered {:6.3f} rps ({:+6.1f} rpm)   actual {:6.3f} rps ({:+6.1f} rpm)",
                              Num(s, "rps_ordered"), Num(s, "rps_ordered") * 60, Num(s, "rps_actual"),
                              Num(s, "rps_actual") * 60));
    out.push_back(fmt::format("position   {}  {}   (x {:.1f} m N, y {:.1f} m E)", LatLon(Num(s, "lat_deg"), 'N', 'S', 2),
                              LatLon(Num(s, "lon_deg"), 'E', 'W', 3), Num(s, "x_m"), Num(s, "y_m")));
    out.push_back(fmt::format("drift      wave X {:+8.1f} kN   Y {:+8.1f} kN   N {:+9.1f} kNm", Num(s, "wave_x_n") / 1e3,
                              Num(s, "wave_y_n") / 1e3, Num(s, "wave_n_nm") / 1e3));
    out.push_back(fmt::format("motion     roll {:+5.1f}°   pitch {:+5.1f}°   heave {:+5.2f} m", Num(s, "roll_rad") / kDeg,
                              Num(s, "pitch_rad") / kDeg, Num(s, "heave_m")));
  }
  if (!v.status) {
    out.push_back("timing     (no SimStatus yet)");
  } else {
    const auto& st = v.status;
    out.push_back(fmt::format("timing     tick p50 {:.1f} µs  p99 {:.1f} µs   wake p99 {:.1f} µs   overruns {}   "
                              "worker late {} / {}  lag p99 {:.1f} µs",
                              Num(st, "tick_compute_us_p50"), Num(st, "tick_compute_us_p99"),
                              Num(st, "wake_latency_us_p99"), Count(st, "overruns"), Count(st, "worker_late"),
                              Count(st, "worker_results"), Num(st, "worker_latency_us_p99")));
    out.push_back(fmt::format("worker     rejected: non-finite {}  implausible {}  threw {}   stalls {}   "
                              "diverged {}  restarts {}",
                              Count(st, "worker_rejected_nonfinite"), Count(st, "worker_rejected_implausible"),
                              Count(st, "worker_exceptions"), Count(st, "worker_stalls"),
                              Count(st, "worker_diverged"), Count(st, "worker_restarts")));
    // the blended coupling with the panel solver (a run without it has neither weight nor degraded ticks)
    if (Count(st, "worker_degraded_ticks") > 0 || Num(st, "worker_weight") > 0)
      out.push_back(fmt::format("panel      weight {:.2f} (1: the panel solver's drift, 0: the table's)   "
                                "fallbacks to the table {}   ticks on or fading to the table {}",
                                Num(st, "worker_weight"), Count(st, "worker_degradations"),
                                Count(st, "worker_degraded_ticks")));
    out.push_back(fmt::format("commands   DDS accepted {} rejected {} ignored {} (for other ships)   "
                              "CAN rx {} tx {} accepted {} rejected {}",
                              Count(st, "dds_commands_accepted"), Count(st, "dds_commands_rejected"),
                              Count(st, "dds_commands_ignored"),
                              Count(st, "can_rx_frames"), Count(st, "can_tx_frames"),
                              Count(st, "can_commands_accepted"), Count(st, "can_rejected")));
    // the CAN faults (docs/can.md "Faults"): spoofed sources over all command PGNs, error frames, losses, floods
    uint64_t spoofed = 0;
    if (const auto& src = (*st)["can_source_rejected"]; src.is_object()) {
      for (const auto& [pgn, n] : src.items()) spoofed += n.is_number() ? n.get<uint64_t>() : 0;
    }
    out.push_back(fmt::format("CAN bus    bus-off {}  restarted {}  error frames {}   down {} reopened {}   "
                              "flood {} dropped {}   spoofed {}",
                              Count(st, "can_bus_off"), Count(st, "can_restarted"), Count(st, "can_error_frames"),
                              Count(st, "can_interface_down"), Count(st, "can_reopened"),
                              Count(st, "can_rx_backlogged"), Count(st, "can_rx_kernel_dropped") +
                              Count(st, "can_inbox_full"), spoofed));
    const auto& rej = (*st)["recent_rejections"];
    if (!rej.is_array() || rej.empty()) {
      out.push_back("rejected   none");
    } else {
      const size_t n = rej.size(), first = n > 3 ? n - 3 : 0;
      for (size_t i = first; i < n; ++i) {
        out.push_back(fmt::format("{}t {:.1f} s  {}: {}", i == first ? "rejected   " : "           ",
                                  rej[i].value("sim_time_s", kNaN), rej[i].value("source", std::string("?")),
                                  rej[i].value("reason", std::string("?"))));
      }
    }
  }
  TrafficLines(v, keys ? 8 : v.others.size(), &out);
  if (keys) {
    out.push_back("");
    out.push_back("keys       p pause/resume  r reset  a/d rudder -/+5°  w/s telegraph +/-10 rpm  q quit");
    out.push_back("waves      1 calm  2 head λ/L 0.7  3 head λ/L 1.0  4 beam λ/L 1.0  (S-175 validation waves)");
    out.push_back("> " + v.message);
  }
  return out;
}

// One keystroke -> at most one instructor command. Returns what to show.
std::string OnKey(char k, View& v, const std::string& ship_id, bridge::DdsClient& c) {
  using A = bridge::InstructorRequest::Action;
  bridge::InstructorRequest r;
  r.ship_id = ship_id;
  const double heading = v.state ? Num(v.state, "heading_rad") : 0.0;
  const double max_rudder = Num(v.info, "max_rudder_rad"), max_rps = Num(v.info, "max_rps");
  auto clamp = [](double x, double lim) { return std::isfinite(lim) && lim > 0 ? std::clamp(x, -lim, lim) : x; };
  std::string what;
  switch (k) {
    case 'p': {
      const bool paused =
          (v.status && v.status->value("paused", false)) || (v.state && (Count(v.state, "status_flags") & 4u) != 0);
      r.action = paused ? A::kResume : A::kPause;
      what = paused ? "resume" : "pause";
      break;
    }
    case 'r': r.action = A::kReset, what = "reset"; break;
    case 'a':
    case 'd': {
      const bool recent = Clock::now() - v.sent_rudder_at < std::chrono::seconds(1);
      const double base = recent ? v.sent_rudder_rad : v.state ? Num(v.state, "rudder_ordered_rad") : 0.0;
      r.action = A::kSetRudder;
      r.rudder_rad = clamp((std::isfinite(base) ? base : 0.0) + (k == 'a' ? -5 : 5) * kDeg, max_rudder);
      what = fmt::format("rudder {:+.1f}°", r.rudder_rad / kDeg);
      break;
    }
    case 'w':
    case 's': {
      const bool recent = Clock::now() - v.sent_rps_at < std::chrono::seconds(1);
      const double base = recent ? v.sent_rps : v.state ? Num(v.state, "rps_ordered") : 0.0;
      r.action = A::kSetTelegraph;
      r.rps = clamp((std::isfinite(base) ? base : 0.0) + (k == 'w' ? 10 : -10) / 60.0, max_rps);
      what = fmt::format("telegraph {:+.1f} rpm", r.rps * 60);
      break;
    }
    case '1':
    case '2':
    case '3':
    case '4': {
      const WavePreset& p = kPresets[k - '1'];
      r.action = A::kSetWaves;
      r.wave_height_m = p.height_m;
      r.wave_period_s = p.period_s;
      r.wave_direction_rad = p.height_m > 0 ? Wrap360((std::isfinite(heading) ? heading / kDeg : 0) +
                                                      p.relative_dir_deg) * kDeg
                                            : 0.0;
      what = fmt::format("waves: {}", p.label);
      break;
    }
    default: return v.message;
  }
  if (!c.WaitForSimulator(0)) return "no simulator matched: " + what + " not sent";
  if (auto s = c.Send(r); !s) return what + ": send failed: " + s.error();
  if (r.action == A::kSetRudder) v.sent_rudder_rad = r.rudder_rad, v.sent_rudder_at = Clock::now();
  if (r.action == A::kSetTelegraph) v.sent_rps = r.rps, v.sent_rps_at = Clock::now();
  if (r.action == A::kReset) v.sent_rudder_at = v.sent_rps_at = {};
  return "sent " + what;
}

}  // namespace

int ConsoleMain(const ConsoleOptions& opt) {
  auto client = bridge::DdsClient::Create(MakeDdsConfig(opt.domain_id, opt.config_file, opt.ship_id),
                                          {bridge::Topic::kShipState, bridge::Topic::kShipInfo,
                                           bridge::Topic::kSimStatus});
  if (!client) {
    std::fprintf(stderr, "shipsim console: %s\n", client.error().c_str());
    return 1;
  }
  bridge::DdsClient& c = **client;
  InstallStopHandlers({SIGHUP});

  const bool tty = isatty(STDIN_FILENO) && isatty(STDOUT_FILENO);
  if (!tty) std::setvbuf(stdout, nullptr, _IOLBF, 0);
  RawTerminal term(tty, /*alternate_screen=*/true);
  View v;
  v.message = "ready";
  const auto start = Clock::now();
  auto last_draw = start - std::chrono::hours(1);
  while (!StopFlag().load()) {
    const auto now = Clock::now();
    if (opt.duration_s > 0 && std::chrono::duration<double>(now - start).count() >= opt.duration_s) break;
    for (auto& s : c.Poll(50)) {
      const std::string id = s.data.value("ship_id", std::string());
      if (id != opt.ship_id) {  // another ship of the exercise: the traffic list
        Other& o = v.others[id];
        if (s.topic == bridge::Topic::kShipState) o.state = std::move(s.data), o.state_at = Clock::now();
        if (s.topic == bridge::Topic::kShipInfo) o.info = std::move(s.data);
        continue;
      }
      switch (s.topic) {
        case bridge::Topic::kShipState: v.state = std::move(s.data), v.state_at = Clock::now(); break;
        case bridge::Topic::kShipInfo: v.info = std::move(s.data); break;
        case bridge::Topic::kSimStatus: v.status = std::move(s.data), v.status_at = Clock::now(); break;
        case bridge::Topic::kWaveField: break;
      }
    }
    v.matched = c.WaitForSimulator(0);
    if (term.active()) {
      char k;
      bool redraw = false;
      while (read(STDIN_FILENO, &k, 1) == 1) {
        if (k == 'q') StopFlag() = true;
        v.message = OnKey(k, v, opt.ship_id, c);
        redraw = true;
      }
      if (redraw || Clock::now() - last_draw > std::chrono::milliseconds(100)) {
        std::string frame = "\x1b[H";
        for (const auto& l : Lines(v, opt.ship_id, true)) frame += l + "\x1b[K\n";
        frame += "\x1b[J";
        std::fputs(frame.c_str(), stdout);
        std::fflush(stdout);
        last_draw = Clock::now();
      }
    } else if (Clock::now() - last_draw >= std::chrono::seconds(1)) {
      std::string block;
      for (const auto& l : Lines(v, opt.ship_id, false)) block += l + "\n";
      std::fputs((block + "\n").c_str(), stdout);
      last_draw = Clock::now();
    }
  }
  return 0;
}

CommandHandler AddConsoleCommand(CLI::App* parent) {
  auto [c, opt] = NewCommand<ConsoleOptions>(parent,
      "console", "A live conning display on DDS (heading, ROT, speed, rudder, engine, position, wave drift, roll, "
                 "loop timing, rejections, and the traffic: every other ship heard, with range, bearing and "
                 "CPA/TCPA) with keyboard instructor commands; without a terminal, one text snapshot per second");
  c->add_option("--ship-id", opt->ship_id, "the ship to show")->capture_default_str();
  c->add_option("--duration", opt->duration_s, "exit after S seconds (default: until q)")
      ->check(CLI::PositiveNumber);
  AddDdsClientOptions(c, &opt->domain_id, &opt->config_file);
  return {c, [opt] { return ConsoleMain(*opt); }};
}

}  // namespace shipsim::tools

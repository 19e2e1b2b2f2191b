#include "tools/run_command.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <limits>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <thread>

#include <fmt/format.h>

#include "rt_core/kinematics.h"
#include "rt_core/step.h"
#include "tools/dds_tools.h"
#include "tools/load_scenario.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::atomic<bool> g_signal_stop{false};
extern "C" void OnSignal(int) { g_signal_stop.store(true); }

void Warn(const std::string& msg) { std::fprintf(stderr, "shipsim run: warning: %s\n", msg.c_str()); }

// Scheduling, memory locking and affinity for the loop thread; refusals are warnings.
void ApplyRealtimeOptions(std::thread& t, const RunOptions& opt) {
  if (opt.rt_priority > 0) {
    sched_param sp{};
    sp.sched_priority = opt.rt_priority;
    if (const int e = pthread_setschedparam(t.native_handle(), SCHED_FIFO, &sp); e != 0) {
      Warn(fmt::format("SCHED_FIFO priority {} refused ({}); running with normal scheduling", opt.rt_priority,
                       std::strerror(e)));
    }
  }
  if (opt.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(opt.cpu, &set);
    if (const int e = pthread_setaffinity_np(t.native_handle(), sizeof set, &set); e != 0) {
      Warn(fmt::format("pinning the loop to CPU {} refused ({})", opt.cpu, std::strerror(e)));
    }
  }
}

std::string TraceHeader() { return "tick,t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,p_degps,phi_deg,rudder_deg,n_rps\n"; }

// Shortest round-trip decimal for every value, so that a trace is as exact as the state it records.
std::string TraceLine(const TickRecord& r) {
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", r.tick, r.t_s, r.x_m, r.y_m, r.psi_rad / kDeg, r.u_mps,
                     r.v_mps, r.r_radps / kDeg, r.p_radps / kDeg, r.phi_rad / kDeg, r.rudder_rad / kDeg, r.rps);
}

void WriteJsonAtomically(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << j.dump(2) << "\n";
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
}

std::string StatusLine(const TickRecord& r, const LoopTelemetry& t) {
  const double hdg = WrapTwoPi(r.psi_rad) / kDeg;
  return fmt::format("\r t {:8.1f} s  hdg {:5.1f}°  speed {:5.2f} m/s  rudder {:+5.1f}°  n {:5.3f} rps  tick p99 "
                     "{:6.1f} µs  overruns {}   ",
                     r.t_s, hdg, std::hypot(r.u_mps, r.v_mps), r.rudder_rad / kDeg, r.rps,
                     t.tick_compute_ns_p99 / 1e3, t.overruns);
}

}  // namespace

nlohmann::json TelemetryJson(const LoopTelemetry& t, const LoopConfig& c) {
  auto us = [](int64_t ns) { return static_cast<double>(ns) / 1e3; };
  return {
      {"mode", c.mode == LoopMode::kDeterministic ? "deterministic" : "real_time"},
      {"rate_hz", c.rate_hz},
      {"speed", c.speed},
      {"ticks", t.ticks},
      {"overruns", t.overruns},
      {"tick_compute_us_p50", us(t.tick_compute_ns_p50)},
      {"tick_compute_us_p99", us(t.tick_compute_ns_p99)},
      {"tick_compute_us_p999", us(t.tick_compute_ns_p999)},
      {"tick_compute_us_max", us(t.tick_compute_ns_max)},
      {"wake_latency_us_p50", us(t.wake_latency_ns_p50)},
      {"wake_latency_us_p99", us(t.wake_latency_ns_p99)},
      {"wake_latency_us_p999", us(t.wake_latency_ns_p999)},
      {"wake_latency_us_max", us(t.wake_latency_ns_max)},
      {"worker_period_ticks", c.worker_period_ticks},
      {"worker_latency_ticks", c.worker_latency_ticks},
      {"worker_requests", t.worker_requests},
      {"worker_results", t.worker_results},
      {"worker_late", t.worker_late},
      {"worker_busy_skips", t.worker_busy_skips},
      {"worker_latency_us_p50", us(t.worker_latency_ns_p50)},
      {"worker_latency_us_p99", us(t.worker_latency_ns_p99)},
      {"worker_latency_us_max", us(t.worker_latency_ns_max)},
      {"worker_lateness_ticks_max", t.worker_lateness_ticks_max},
      {"commands_applied", t.commands_applied},
      {"script_events_applied", t.script_events_applied},
      {"commands_dropped", t.commands_dropped},
      {"commands_late", t.commands_late},
      {"rudder_watchdog_trips", t.watchdog_trips},
      {"trace_dropped", t.trace_dropped},
      {"step_non_finite", t.step.non_finite},
      {"step_low_speed", t.step.low_speed},
      {"step_astern", t.step.astern},
      {"rudder_orders_clipped", t.step.rudder_order_clipped},
      {"rps_orders_clipped", t.step.rps_order_clipped},
  };
}

nlohmann::json FinalStateJson(const TickRecord& r) {
  return {{"tick", r.tick},         {"t_s", r.t_s},
          {"x_m", r.x_m},           {"y_m", r.y_m},
          {"psi_deg", r.psi_rad / kDeg}, {"u_mps", r.u_mps},
          {"v_mps", r.v_mps},       {"r_degps", r.r_radps / kDeg},
          {"p_degps", r.p_radps / kDeg}, {"phi_deg", r.phi_rad / kDeg},
          {"rudder_deg", r.rudder_rad / kDeg}, {"n_rps", r.rps},
          {"rudder_order_deg", r.rudder_order_rad / kDeg}, {"rps_order", r.rps_order}};
}

nlohmann::json CanCountersJson(const io::CanCounters& c) {
  nlohmann::json rejected = nlohmann::json::object();
  for (size_t i = 1; i < c.rejected.size(); ++i) {
    rejected[io::RejectReasonName(static_cast<io::RejectReason>(i))] = c.rejected[i];
  }
  return {{"rx_frames", c.rx_frames},         {"tx_frames", c.tx_frames},
          {"tx_queue_full", c.tx_queue_full}, {"rx_kernel_dropped", c.rx_kernel_dropped},
          {"error_frames", c.error_frames},   {"bus_off", c.bus_off},
          {"error_passive", c.error_passive}, {"error_warning", c.error_warning},
          {"restarted", c.restarted},         {"tx_timeout", c.tx_timeout},
          {"interface_down", c.interface_down}, {"reopened", c.reopened},
          {"commands_accepted", c.commands_accepted}, {"inbox_full", c.inbox_full},
          {"rejected_total", c.rejected_total()}, {"rejected", rejected}};
}

namespace {

// Feeds timed commands into an inbox ahead of the loop, raising the watermark as it goes (deterministic).
class Feeder {
 public:
  Feeder(CommandInbox* inbox, std::vector<TimedCommand> cmds) : inbox_(inbox), cmds_(std::move(cmds)) {
    std::stable_sort(cmds_.begin(), cmds_.end(), [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
  }
  void Feed() {
    while (next_ < cmds_.size() && inbox_->Push(cmds_[next_])) ++next_;
    if (next_ == cmds_.size()) {
      inbox_->Close();
    } else {
      inbox_->SetWatermark(std::nextafter(cmds_[next_].t_s, -std::numeric_limits<double>::infinity()));
    }
  }

 private:
  CommandInbox* inbox_;
  std::vector<TimedCommand> cmds_;
  size_t next_ = 0;
};

}  // namespace

std::expected<RunResult, std::string> RunSession(const config::Scenario& sc, const ShipModel& model,
                                                 const RunOptions& opt, SeakeepingWorker* worker,
                                                 const std::atomic<bool>& stop) {
  LoopConfig lc = sc.loop;  // the scenario's, with the command line's overrides
  lc.mode = opt.deterministic ? LoopMode::kDeterministic : LoopMode::kRealTime;
  lc.speed = opt.speed;
  if (opt.rate_hz || opt.duration_s) {
    lc.rate_hz = opt.rate_hz.value_or(sc.loop.rate_hz);
    lc.max_ticks = static_cast<uint64_t>(std::llround(opt.duration_s.value_or(sc.duration_s) * lc.rate_hz));
  }

  if (!opt.can_replay_file.empty() && !opt.deterministic) {
    return std::unexpected("--can-replay needs --deterministic (a replay reproduces a run tick for tick)");
  }
  io::CanConfig can_cfg = sc.can.value_or(io::CanConfig{});
  can_cfg.interface = opt.can_interface.empty() ? "can0" : opt.can_interface;

  ShipState initial;
  initial.u_mps = sc.approach_speed_mps;
  const double rps = sc.rps_order ? *sc.rps_order : SelfPropulsionRps(model, sc.approach_speed_mps);
  initial.rps = std::max(0.0, rps);
  StepInput input;
  input.rps_order = initial.rps;

  Loop loop(model, lc, initial, input, sc.initial_waves);
  std::vector<TimedCommand> script = sc.script;
  if (sc.maneuver) {
    if (sc.maneuver->type == ManeuverType::kTurning) {
      // a turning circle's rudder program is one timed order
      TimedCommand tc;
      tc.t_s = sc.maneuver->execute_time_s;
      tc.command = {CommandKind::kRudderOrder, CommandSource::kManeuver,
                    sc.maneuver->direction * sc.maneuver->rudder_angle_rad, {}};
      script.push_back(tc);
    } else {
      loop.SetManeuverProgram(*sc.maneuver);  // a zig-zag's orders follow the heading
    }
  }
  // the script enters through the loop's inbox, as CAN and DDS commands do, fed ahead of time
  Feeder script_feed(&loop.inbox(), std::move(script));
  script_feed.Feed();

  // CAN: a live node on an interface and/or a recorded log replayed through its own inbox
  const io::CommandLimits limits{model.params.steering.max_angle_rad, model.params.engine.max_rps};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> can_log(nullptr, &std::fclose);
  if (!opt.can_log_file.empty()) {
    can_log.reset(std::fopen(opt.can_log_file.c_str(), "w"));
    if (!can_log) return std::unexpected("--can-log " + opt.can_log_file + ": " + std::strerror(errno));
  }
  CommandInbox can_inbox, replay_inbox;
  TripleBuffer<TickRecord> can_state;
  std::unique_ptr<io::CanNode> can_node;
  if (!opt.can_interface.empty()) {
    auto t = io::SocketCanTransport::Open(opt.can_interface, io::CommandFilters());
    if (!t) return std::unexpected("--can " + opt.can_interface + ": " + t.error());
    loop.AttachInbox(&can_inbox, /*watchdog=*/true);
    loop.AttachOutbox(&can_state);
    can_node = std::make_unique<io::CanNode>(can_cfg, limits, std::move(*t), &can_inbox, &can_state, loop.dt_s(),
                                             can_log.get());
  }
  std::optional<Feeder> replay_feed;
  std::optional<io::CanCounters> replay_counters;
  if (!opt.can_replay_file.empty()) {
    auto rp = io::LoadReplay(opt.can_replay_file, can_cfg, limits);
    if (!rp) return std::unexpected(rp.error());
    replay_counters = rp->counters;
    loop.AttachInbox(&replay_inbox, /*watchdog=*/true);
    replay_feed.emplace(&replay_inbox, std::move(rp->commands));
    replay_feed->Feed();
  }

  // DDS: the bridge gets its own inbox, state outbox and telemetry outbox. A bridge that cannot be created (no
  // usable interface, a bad XML file) is a warning: the simulator runs on without DDS.
  CommandInbox dds_inbox;
  TripleBuffer<TickRecord> dds_state;
  TripleBuffer<LoopTelemetry> dds_telemetry;
  std::unique_ptr<bridge::DdsBridge> dds;
  std::string dds_error;
  bridge::DdsConfig dds_cfg = opt.dds;
  if (dds_cfg.enabled) {
    if (dds_cfg.config_file.empty()) dds_cfg.config_file = DefaultDdsConfigFile();
    auto b = bridge::DdsBridge::Create(dds_cfg, StaticInfoFor(sc, model), lc.mode, lc.rate_hz, &dds_inbox,
                                       &dds_state, &dds_telemetry);
    if (!b) {
      dds_error = b.error();
    } else if (!loop.AttachInbox(&dds_inbox) || !loop.AttachOutbox(&dds_state) ||
               !loop.AttachTelemetryOut(&dds_telemetry)) {
      dds_error = "the loop has no free inbox/outbox left for it";
    } else {
      dds = std::move(*b);
      loop.AttachTickNotifier(dds->TickNotifier());  // the publisher sleeps until each tick instead of polling
    }
    if (!dds) {
      Warn(fmt::format("DDS bridge not started ({}); running without DDS (domain {}, config {})", dds_error,
                       dds_cfg.domain_id, dds_cfg.config_file.empty() ? "Cyclone default" : dds_cfg.config_file));
    }
  }
  auto can_summary = [](const io::CanCounters& c) {
    return bridge::CanSummary{c.rx_frames, c.tx_frames, c.commands_accepted, c.rejected_total()};
  };
  if (dds && replay_counters) dds->SetCanSummary(can_summary(*replay_counters));

  auto trace = std::make_unique<TraceQueue>();
  std::ofstream trace_file;
  if (!opt.trace_file.empty()) {
    trace_file.open(opt.trace_file);
    if (!trace_file) return std::unexpected("--trace " + opt.trace_file + ": cannot open for writing");
    trace_file << TraceHeader();
    loop.AttachTrace(trace.get());
  }
  std::unique_ptr<WorkerThread> worker_thread;
  if (worker) {
    worker_thread = std::make_unique<WorkerThread>(worker, opt.worker_jitter_ms);
    loop.AttachWorker(worker_thread.get());
  }
  if (opt.mlock && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    Warn(fmt::format("mlockall refused ({}); memory may be paged", std::strerror(errno)));
  }

  if (can_node) can_node->Start();
  if (dds) dds->Start();
  std::atomic<bool> done{false};
  MonotonicClock clock;
  std::thread loop_thread([&] {
    loop.Run(clock, stop);
    done.store(true, std::memory_order_release);
  });
  ApplyRealtimeOptions(loop_thread, opt);

  // this thread: feeders, trace writer, live status, telemetry file (readable while running)
  const bool tty = opt.status && isatty(STDERR_FILENO);
  auto last_status = std::chrono::steady_clock::now(), last_tel = last_status, last_can_summary = last_status;
  TickRecord rec;
  auto drain = [&] {
    while (trace->Pop(&rec)) trace_file << TraceLine(rec);
  };
  auto telemetry_json = [&](const LoopTelemetry& t) {
    nlohmann::json j = TelemetryJson(t, lc);
    if (can_node) j["can"] = CanCountersJson(can_node->counters());
    if (replay_counters) j["can_replay"] = CanCountersJson(*replay_counters);
    if (dds) {
      nlohmann::json d = DdsCountersJson(dds->counters());
      d["enabled"] = true;
      d["domain_id"] = dds_cfg.domain_id;
      d["ship_id"] = dds_cfg.ship_id;
      j["dds"] = d;
    } else if (dds_cfg.enabled) {
      j["dds"] = {{"enabled", false}, {"error", dds_error}};
    }
    return j;
  };
  while (!done.load(std::memory_order_acquire)) {
    script_feed.Feed();
    if (replay_feed) replay_feed->Feed();
    drain();
    const auto now = std::chrono::steady_clock::now();
    if (dds && can_node && now - last_can_summary > std::chrono::milliseconds(200)) {
      dds->SetCanSummary(can_summary(can_node->counters()));
      last_can_summary = now;
    }
    if (tty && now - last_status > std::chrono::milliseconds(250)) {
      loop.outbox().Update();
      loop.telemetry_out().Update();
      std::fputs(StatusLine(loop.outbox().front(), loop.telemetry_out().front()).c_str(), stderr);
      last_status = now;
    }
    if (!opt.telemetry_file.empty() && now - last_tel > std::chrono::seconds(1)) {
      loop.telemetry_out().Update();
      WriteJsonAtomically(opt.telemetry_file, telemetry_json(loop.telemetry_out().front()));
      last_tel = now;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  loop_thread.join();
  if (can_node) can_node->Stop();
  if (dds && can_node) dds->SetCanSummary(can_summary(can_node->counters()));
  if (dds) dds->Stop();
  drain();
  if (tty) std::fputs("\n", stderr);

  RunResult result;
  result.telemetry = loop.Telemetry();
  loop.outbox().Update();
  result.final_record = loop.outbox().front();
  result.stopped_by_signal = stop.load();
  if (can_node) result.can = can_node->counters();
  if (replay_counters) result.can = replay_counters;
  if (dds) result.dds = dds->counters();
  result.dds_error = dds_error;
  if (!opt.telemetry_file.empty()) {
    nlohmann::json j = telemetry_json(result.telemetry);
    j["final_state"] = FinalStateJson(result.final_record);
    j["stopped_by_signal"] = result.stopped_by_signal;
    WriteJsonAtomically(opt.telemetry_file, j);
  }
  if (result.telemetry.commands_late > 0) {
    Warn(fmt::format("{} command(s) arrived after the tick they were stamped for; a replay of this run's CAN log "
                     "may differ there",
                     result.telemetry.commands_late));
  }
  return result;
}

int RunMain(const RunOptions& opt) {
  const auto loaded = LoadScenarioAndShip(opt.scenario_file);
  if (!loaded) return 2;
  const config::Scenario* sc = &loaded->scenario;
  const ShipModel* model = &loaded->model;
  if (opt.worker_jitter_ms > 0) {
    Warn("this scenario needs no seakeeping worker (calm water, no seakeeping model yet): --worker-jitter-ms has "
         "no effect");
  }
  if (!sc->rps_order && SelfPropulsionRps(*model, sc->approach_speed_mps) <= 0) {
    std::fprintf(stderr, "%s: no self-propulsion point at %.3f m/s\n", sc->file.c_str(), sc->approach_speed_mps);
    return 2;
  }
  struct sigaction sa{};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  RunOptions o = opt;  // the scenario's `dds:` section under what the command line gave
  if (sc->dds && !opt.dds_given.no_dds) {
    o.dds = *sc->dds;
    if (opt.dds_given.domain_id) o.dds.domain_id = opt.dds.domain_id;
    if (opt.dds_given.config_file) o.dds.config_file = opt.dds.config_file;
    if (opt.dds_given.ship_id) o.dds.ship_id = opt.dds.ship_id;
    if (opt.dds_given.state_rate_hz) o.dds.state_rate_hz = opt.dds.state_rate_hz;
  }
  const auto run = RunSession(*sc, *model, o, nullptr, g_signal_stop);
  if (!run) {
    std::fprintf(stderr, "shipsim run: %s\n", run.error().c_str());
    return 1;
  }
  const RunResult& r = *run;
  nlohmann::json out = {{"final_state", FinalStateJson(r.final_record)},
                        {"ticks", r.telemetry.ticks},
                        {"overruns", r.telemetry.overruns},
                        {"stopped_by_signal", r.stopped_by_signal}};
  if (r.can) out["can"] = CanCountersJson(*r.can);
  if (r.dds) out["dds"] = DdsCountersJson(*r.dds);
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

}  // namespace shipsim::tools

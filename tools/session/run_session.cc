#include "tools/session/run_session.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <thread>

#include <fmt/format.h>

#include "rt_core/step.h"
#include "tools/common/load_seakeeping.h"
#include "tools/output/csv.h"
#include "tools/session/can_attachment.h"
#include "tools/session/command_feeder.h"
#include "tools/session/dds_attachment.h"
#include "tools/session/status_line.h"
#include "tools/session/telemetry_file.h"
#include "tools/session/trace_writer.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Scheduling, memory locking and affinity for the loop thread; refusals are warnings.
void ApplyRealtimeOptions(std::thread& t, const RunOptions& opt) {
  if (opt.rt_priority > 0) {
    sched_param sp{};
    sp.sched_priority = opt.rt_priority;
    if (const int e = pthread_setschedparam(t.native_handle(), SCHED_FIFO, &sp); e != 0) {
      RunWarning(fmt::format("SCHED_FIFO priority {} refused ({}); running with normal scheduling", opt.rt_priority,
                       std::strerror(e)));
    }
  }
  if (opt.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(opt.cpu, &set);
    if (const int e = pthread_setaffinity_np(t.native_handle(), sizeof set, &set); e != 0) {
      RunWarning(fmt::format("pinning the loop to CPU {} refused ({})", opt.cpu, std::strerror(e)));
    }
  }
}

}  // namespace

nlohmann::json TelemetryJson(const LoopTelemetry& t, const LoopConfig& c) {
  auto us = [](int64_t ns) { return static_cast<double>(ns) / 1e3; };
  return {
      {"mode", c.mode == LoopMode::kDeterministic ? "deterministic" : "real_time"},
      {"rate_hz", c.rate_hz},
      {"speed", c.speed},
      {"prewake_us", us(c.prewake_ns)},
      {"spin_us", us(c.spin_ns)},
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
      {"worker_rejected_nonfinite", t.worker_rejected_nonfinite},
      {"worker_rejected_implausible", t.worker_rejected_implausible},
      {"worker_exceptions", t.worker_exceptions},
      {"worker_stalls", t.worker_stalls},
      {"worker_coupling", c.worker_coupling == WorkerCoupling::kBlend ? "blend" : "add"},
      {"worker_degradations", t.worker_degradations},
      {"worker_degraded_ticks", t.worker_degraded_ticks},
      {"worker_weight", t.worker_weight},
      {"worker_not_ready", t.worker_not_ready},
      {"worker_restarts", t.worker_restarts},
      {"worker_diverged", t.worker_diverged},
      {"commands_applied", t.commands_applied},
      {"script_events_applied", t.script_events_applied},
      {"commands_dropped", t.commands_dropped},
      {"commands_late", t.commands_late},
      {"rudder_watchdog_trips", t.watchdog_trips},
      {"rudder_orders_overridden", t.rudder_orders_overridden},
      {"trace_dropped", t.trace_dropped},
      {"seakeeping_speed_clamps", t.seakeeping_speed_clamps},
      {"seakeeping_frequency_clamps", t.seakeeping_frequency_clamps},
      {"step_non_finite", t.step.non_finite},
      {"step_low_speed", t.step.low_speed},
      {"step_astern", t.step.astern},
      {"rudder_orders_clipped", t.step.rudder_order_clipped},
      {"rps_orders_clipped", t.step.rps_order_clipped},
  };
}

nlohmann::json FinalStateJson(const TickRecord& r) {
  nlohmann::json j = {{"tick", r.tick}, {"rudder_order_deg", r.rudder_order_rad / kDeg}, {"rps_order", r.rps_order}};
  const std::array<double, kStateColumns> v = StateColumnValues(r, r.wave_motions);
  for (size_t i = 0; i < v.size(); ++i) j[kStateColumnNames[i]] = v[i];
  return j;
}

void RunWarning(const std::string& msg) { std::fprintf(stderr, "shipsim run: warning: %s\n", msg.c_str()); }

std::expected<RunResult, std::string> RunSession(const config::Scenario& sc, const ShipModel& model,
                                                 const RunOptions& opt, SeakeepingWorker* worker,
                                                 const std::atomic<bool>& stop) {
  LoopConfig lc = sc.loop;  // the scenario's, with the command line's overrides
  lc.mode = opt.deterministic ? LoopMode::kDeterministic : LoopMode::kRealTime;
  lc.speed = opt.speed;
  lc.prewake_ns = static_cast<int64_t>(std::llround(opt.prewake_us * 1e3));
  lc.spin_ns = static_cast<int64_t>(std::llround(opt.spin_us * 1e3));
  if (opt.rate_hz || opt.duration_s) {
    lc.rate_hz = opt.rate_hz.value_or(sc.loop.rate_hz);
    lc.max_ticks = static_cast<uint64_t>(std::llround(opt.duration_s.value_or(sc.duration_s) * lc.rate_hz));
  }
  if (!opt.can_replay_file.empty() && !opt.deterministic) {
    return std::unexpected("--can-replay needs --deterministic (a replay reproduces a run tick for tick)");
  }

  ShipState initial;
  initial.u_mps = sc.approach_speed_mps;
  const double rps = sc.rps_order ? *sc.rps_order : SelfPropulsionRps(model, sc.approach_speed_mps);
  initial.rps = std::max(0.0, rps);
  StepInput input;
  input.rps_order = initial.rps;

  // the reduced-order seakeeping of the scenario's database (drift forces and first-order motions every tick)
  auto seakeeping = LoadSeakeeping(sc);
  if (!seakeeping) return std::unexpected(seakeeping.error() + "\n" + sc.file + ": cannot use its seakeeping.database");

  Loop loop(model, lc, initial, input, sc.initial_waves);
  if (seakeeping->rom) loop.AttachSeakeeping(seakeeping->rom.get());
  std::vector<TimedCommand> script = sc.script;
  if (sc.maneuver) {
    if (sc.maneuver->type == ManeuverType::kTurning &&
        sc.maneuver->execute == ManeuverSpec::Execute::kAtTime) {
      // a turning circle's rudder program is one timed order
      TimedCommand tc;
      tc.t_s = sc.maneuver->execute_time_s;
      tc.command = {CommandKind::kRudderOrder, CommandSource::kManeuver,
                    sc.maneuver->direction * sc.maneuver->rudder_angle_rad, {}};
      script.push_back(tc);
    } else {
      // a zig-zag's orders follow the heading; a turn at a wave trough waits for the trough at midship
      loop.SetManeuverProgram(*sc.maneuver);
    }
  }
  // the script enters through the loop's inbox, as CAN and DDS commands do, fed ahead of time
  CommandFeeder script_feed(&loop.inbox(), std::move(script));
  script_feed.Feed();

  // the attachments, in this order: the loop serves its inboxes in the order they were attached
  auto can = CanAttachment::Attach(sc, model, opt, loop);
  if (!can) return std::unexpected(can.error());
  CanAttachment* const can_att = can->get();  // null: no CAN
  DdsAttachment dds(opt.dds, sc, model, lc, loop);
  // a worker that also has the waves it adds round the ship (the live panel solver): WaveField shows them
  if (const auto* d = dynamic_cast<const seakeeping::DisturbanceWaveSource*>(worker)) dds.AttachDisturbance(d);
  if (can_att) {
    if (const auto replayed = can_att->ReplaySummary()) dds.SetCanSummary(*replayed);  // known up front
  }
  std::unique_ptr<TraceWriter> trace;
  if (!opt.trace_file.empty()) {
    auto t = TraceWriter::Attach(opt.trace_file, loop, seakeeping->rom != nullptr || worker != nullptr);
    if (!t) return std::unexpected(t.error());
    trace = std::move(*t);
  }
  std::unique_ptr<WorkerThread> worker_thread;
  if (worker) {
    worker_thread = std::make_unique<WorkerThread>(worker, opt.worker_jitter_ms);
    loop.AttachWorker(worker_thread.get());
  }
  if (opt.mlock && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    RunWarning(fmt::format("mlockall refused ({}); memory may be paged", std::strerror(errno)));
  }
  TelemetryFile telemetry(opt.telemetry_file, [&](const LoopTelemetry& t) {
    nlohmann::json j = TelemetryJson(t, lc);
    if (can_att) can_att->AddTelemetry(&j);
    dds.AddTelemetry(&j);
    return j;
  });

  if (can_att) can_att->Start();
  dds.Start();
  std::atomic<bool> done{false};
  MonotonicClock clock;
  std::thread loop_thread([&] {
    loop.Run(clock, stop);
    done.store(true, std::memory_order_release);
  });
  ApplyRealtimeOptions(loop_thread, opt);

  // this thread: feeders, trace writer, live status, telemetry file (readable while running)
  StatusLine status(opt.status);
  const bool live_can = can_att && can_att->live();
  auto last_can_summary = std::chrono::steady_clock::now();
  while (!done.load(std::memory_order_acquire)) {
    script_feed.Feed();
    if (can_att) can_att->Feed();
    if (trace) trace->Drain(/*final=*/true);
    const auto now = std::chrono::steady_clock::now();
    if (dds.active() && live_can && now - last_can_summary > std::chrono::milliseconds(200)) {
      dds.SetCanSummary(can_att->Summary());
      last_can_summary = now;
    }
    if (const auto w = dds.ShipIdWarning()) {  // another simulator has shown up with our ship id
      status.Break();
      RunWarning(*w);
    }
    status.Update(loop, now);
    telemetry.Update(loop, now);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  loop_thread.join();
  if (can_att) can_att->Stop();
  if (live_can) dds.SetCanSummary(can_att->Summary());
  dds.Stop();
  if (const auto w = dds.ShipIdWarning()) {  // one seen in the last moments
    status.Break();
    RunWarning(*w);
  }
  if (trace) trace->Drain(/*final=*/true);
  status.End();

  RunResult result;
  result.telemetry = loop.Telemetry();
  loop.outbox().Update();
  result.final_record = loop.outbox().front();
  result.stopped_by_signal = stop.load();
  if (can_att) result.can = can_att->counters();
  result.dds = dds.counters();
  result.dds_error = dds.error();
  telemetry.Final(result.telemetry, result.final_record, result.stopped_by_signal);
  if (result.telemetry.commands_late > 0) {
    RunWarning(fmt::format("{} command(s) arrived after the tick they were stamped for; a replay of this run's CAN "
                           "log may differ there",
                           result.telemetry.commands_late));
  }
  return result;
}

}  // namespace shipsim::tools

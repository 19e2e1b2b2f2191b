// `shipsim maneuver` on a scenario with `seakeeping.panel`: the maneuver in the fixed-rate loop (deterministic
// mode, unpaced), the panel solver on its worker blended with the table model (docs/live_coupling.md), one sample
// per tick; then the same analysis and outputs as the table path (maneuver_command.cc).
#include <atomic>
#include <cmath>
#include <memory>
#include <numbers>
#include <thread>

#include <fmt/format.h>

#include "rt_core/loop/loop.h"
#include "rt_core/step.h"
#include "tools/commands/maneuver_command.h"
#include "tools/commands/panel_wave_pattern.h"
#include "tools/session/panel_worker.h"

namespace shipsim::tools {

std::expected<ManeuverReport, std::string> RunLiveManeuverScenario(
    const config::Scenario& sc, const ShipModel& model, const LoadedSeakeeping* seakeeping,
    const std::function<void(const std::string&)>& say, const std::vector<double>& snapshots_after_execute_s,
    const std::string& snapshot_stem, const PanelCache& cache) {
  auto begun = BeginManeuverReport(sc, model, seakeeping);
  if (!begun) return std::unexpected(begun.error());
  ManeuverReport& r = *begun;
  if (!seakeeping || !seakeeping->rom)
    return std::unexpected(sc.file + ": seakeeping.panel needs seakeeping.database too (the table model the panel "
                                     "solver is blended with, and its fallback)");
  std::vector<double> snapshot_times;
  for (double t : snapshots_after_execute_s) snapshot_times.push_back(r.spec.execute_time_s + t);
  auto panel = BuildPanelWorker(sc, /*deterministic=*/true, say, snapshot_times, cache);
  if (!panel) return std::unexpected(panel.error());
  r.seakeeping_mode = "live_panel";

  LoopConfig lc = sc.loop;
  ApplyPanelCoupling(*sc.panel, &lc);
  lc.mode = LoopMode::kDeterministic;
  lc.speed = 0;
  lc.rate_hz = 1.0 / r.spec.dt_s;
  lc.max_ticks = static_cast<uint64_t>(std::llround(r.spec.duration_s / r.spec.dt_s));
  ShipState initial;
  initial.u_mps = r.spec.approach_speed_mps;
  initial.rps = r.spec.rps_order;
  StepInput input;
  input.rps_order = r.spec.rps_order;
  Loop loop(model, lc, initial, input, sc.initial_waves);
  loop.AttachSeakeeping(seakeeping->rom.get());
  loop.SetManeuverProgram(r.spec);  // the approach autopilot, the execute (at a time or a wave trough), the orders
  auto worker = std::make_unique<WorkerThread>(panel->worker.get());
  loop.AttachWorker(worker.get());
  auto trace = std::make_unique<TraceQueue>();
  loop.AttachTrace(trace.get());
  r.samples.reserve(static_cast<size_t>(lc.max_ticks) + 1);
  r.wave_samples.reserve(static_cast<size_t>(lc.max_ticks) + 1);
  std::atomic<bool> done{false}, stop{false};
  auto take = [&] {
    TickRecord rec;
    while (trace->Pop(&rec)) {
      r.samples.push_back(static_cast<const Kinematics&>(rec));
      ManeuverWaveSample w;
      w.drift = rec.wave_forces;
      w.motions = rec.wave_motions;
      r.wave_samples.push_back(w);
    }
  };
  std::thread run([&] {
    SimulatedClock clock;
    loop.Run(clock, stop);
    done.store(true);
  });
  int last_pct = -1;
  while (!done.load()) {
    take();
    // from the records taken here (the loop's own counters are the loop thread's)
    const int pct = static_cast<int>(100.0 * static_cast<double>(r.samples.size()) / static_cast<double>(lc.max_ticks));
    if (pct / 10 != last_pct / 10) {
      say(fmt::format("live panel coupling: {}% of {:g} s", pct, r.spec.duration_s));
      last_pct = pct;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  run.join();
  // the last request may still be in flight: the worker thread is joined (its destructor waits for it) before its
  // figures and snapshots are read here
  worker.reset();
  take();
  if (last_pct != 100) say(fmt::format("live panel coupling: 100% of {:g} s", r.spec.duration_s));
  if (r.samples.size() != lc.max_ticks + 1)
    return std::unexpected(fmt::format("{}: the loop ran {} of {} ticks", sc.file, r.samples.size() - 1,
                                       lc.max_ticks));
  r.counters = loop.state().counters;
  if (const RudderProgram* p = loop.program()) r.execute_times_s = p->execute_times_s();
  const LoopTelemetry t = loop.Telemetry();
  r.panel = panel->facts;
  r.panel["restarts"] = panel->worker->restarts();
  r.panel["panel_steps"] = panel->worker->panel_steps();
  r.panel["critical_tau_snapshots"] = panel->worker->critical_tau_snapshots();
  r.panel["divergences"] = panel->worker->divergences();
  r.panel["worker_results"] = t.worker_results;
  r.panel["worker_degradations"] = t.worker_degradations;
  r.panel["worker_degraded_ticks"] = t.worker_degraded_ticks;
  r.panel["worker_weight_at_end"] = t.worker_weight;
  if (auto finished = FinishManeuverReport(sc, r); !finished) return std::unexpected(finished.error());
  // the wave patterns (the worker thread has ended: its snapshots are ours to read)
  const auto& snaps = panel->worker->snapshots();
  for (const panel::FreeSurfaceSnapshot& snap : snaps) {
    const double after = snap.requested_t_s - r.spec.execute_time_s;
    const double psi_deg = -snap.pose.heading_rad * 180 / std::numbers::pi;  // loop heading, clockwise
    const std::string label = fmt::format("{:.0f} s after the execute time, heading {:.0f} deg", after,
                                          std::fmod(std::fmod(psi_deg, 360.0) + 360.0, 360.0));
    WriteWavePatternFields(fmt::format("{}_t{:g}", snapshot_stem, after), *panel->body, panel->worker->free_surface(),
                           snap.elevation_m, snap.incident_elevation_m, snap.t_s, "shipsim maneuver (live panel)",
                           label, say);
  }
  r.panel["wave_patterns"] = snaps.size();
  return std::move(r);
}

}  // namespace shipsim::tools

#include "tools/commands/run_command.h"

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "rt_core/step.h"
#include "tools/common/dds_common.h"
#include "tools/common/load_scenario.h"
#include "tools/common/stop_signal.h"
#include "tools/session/panel_worker.h"
#include "tools/session/worker_faults.h"

namespace shipsim::tools {

namespace {
int RunFail(int code, const std::string& msg) {
  std::fprintf(stderr, "shipsim run: %s\n", msg.c_str());
  return code;
}
}  // namespace

int RunMain(const RunOptions& opt) {
  auto loaded = LoadScenarioAndShip(opt.scenario_file);
  if (!loaded) return 2;
  if (!opt.waves.empty()) {  // --waves over the scenario's waves: / initial.waves, checked as the section is
    auto w = config::ParseWavesOption(opt.waves, loaded->scenario.ship, "--waves");
    if (!w) {
      for (const auto& d : w.error()) std::fprintf(stderr, "shipsim run: %s\n", config::Format(d).c_str());
      return 2;
    }
    loaded->scenario.initial_waves = *w;
  }
  if (opt.no_panel) loaded->scenario.panel.reset();  // the table model alone
  std::vector<WorkerFaultSpec> faults;
  for (const std::string& f : opt.worker_faults) {
    auto spec = ParseWorkerFault(f);
    if (!spec) return RunFail(2, spec.error());
    faults.push_back(std::move(*spec));
  }
  if (!faults.empty() && !loaded->scenario.panel)
    return RunFail(2, "--worker-fault: this scenario runs no seakeeping worker (no seakeeping.panel section, or "
                      "--no-panel): there is nothing to inject a fault into");
  // the live panel coupling (seakeeping.panel): built before the loop starts, with its progress on stderr
  std::optional<PanelWorkerSetup> panel;
  if (loaded->scenario.panel) {
    if (!opt.waves.empty())
      return RunFail(2, "--waves: the panel solver's free surface is sized for the scenario's initial sea; give "
                        "--no-panel to run another sea on the table model, or change the scenario");
    auto built = BuildPanelWorker(loaded->scenario, opt.deterministic,
                                  [](const std::string& s) { std::fprintf(stderr, "shipsim run: %s\n", s.c_str()); },
                                  {}, PanelCache{opt.no_panel_cache ? "" : DefaultPanelCacheDir()});
    if (!built) return RunFail(1, built.error());
    panel = std::move(*built);
    ApplyPanelCoupling(*loaded->scenario.panel, &loaded->scenario.loop);
  }
  const config::Scenario* sc = &loaded->scenario;
  const ShipModel* model = &loaded->model;
  if (opt.worker_jitter_ms > 0 && !panel) {
    RunWarning("this scenario runs no seakeeping worker (no seakeeping.panel section, or --no-panel): "
               "--worker-jitter-ms has no effect");
  }
  if (!sc->rps_order && SelfPropulsionRps(*model, sc->approach_speed_mps) <= 0) {
    std::fprintf(stderr, "%s: no self-propulsion point at %.3f m/s\n", sc->file.c_str(), sc->approach_speed_mps);
    return 2;
  }
  InstallStopHandlers();

  RunOptions o = opt;  // the scenario's `dds:` section under what the command line gave
  if (sc->dds && !opt.dds_given.no_dds) {
    o.dds = *sc->dds;
    if (opt.dds_given.domain_id) o.dds.domain_id = opt.dds.domain_id;
    if (opt.dds_given.config_file) o.dds.config_file = opt.dds.config_file;
    if (opt.dds_given.ship_id) o.dds.ship_id = opt.dds.ship_id;
    if (opt.dds_given.state_rate_hz) o.dds.state_rate_hz = opt.dds.state_rate_hz;
  }
  // the live solver's waves on WaveField's grid, at its rate (the bridge adds them to the sea state's)
  if (panel && o.dds.enabled && o.dds.wavefield_rate_hz > 0)
    panel->worker->EnableDisturbanceGrid(o.dds.wavefield_n, o.dds.wavefield_spacing_m, 1.0 / o.dds.wavefield_rate_hz);
  // --worker-fault: the live solver underneath, the faults laid over its answers where the loop takes them
  std::unique_ptr<FaultInjectingWorker> injecting;
  SeakeepingWorker* worker = panel ? panel->worker.get() : nullptr;
  if (!faults.empty()) {
    injecting = std::make_unique<FaultInjectingWorker>(worker, faults, panel->worker.get(), &StopFlag());
    worker = injecting.get();
  }
  const auto run = RunSession(*sc, *model, o, worker, StopFlag());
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
  if (panel) {
    out["panel"] = panel->facts;
    out["panel"]["restarts"] = panel->worker->restarts();
    out["panel"]["panel_steps"] = panel->worker->panel_steps();
    out["panel"]["critical_tau_snapshots"] = panel->worker->critical_tau_snapshots();
    out["panel"]["divergences"] = panel->worker->divergences();
    out["panel"]["worker_degradations"] = r.telemetry.worker_degradations;
    out["panel"]["worker_weight"] = r.telemetry.worker_weight;
    // the loop's view of the worker's answers (the same counters as SimStatus and the telemetry file)
    const LoopTelemetry& t = r.telemetry;
    out["worker"] = {{"requests", t.worker_requests},
                     {"results", t.worker_results},
                     {"late", t.worker_late},
                     {"busy_skips", t.worker_busy_skips},
                     {"rejected_nonfinite", t.worker_rejected_nonfinite},
                     {"rejected_implausible", t.worker_rejected_implausible},
                     {"exceptions", t.worker_exceptions},
                     {"stalls", t.worker_stalls},
                     {"not_ready", t.worker_not_ready},
                     {"restarts", t.worker_restarts},
                     {"diverged", t.worker_diverged},
                     {"degradations", t.worker_degradations},
                     {"degraded_ticks", t.worker_degraded_ticks},
                     {"weight", t.worker_weight}};
    if (injecting) out["worker"]["injected_faults"] = injecting->Report();
  }
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

CommandHandler AddRunCommand(CLI::App* parent) {
  // what the options fill; the handler turns it into RunOptions
  struct Parsed {
    RunOptions run;
    std::string speed = "1";
    double duration = 0, rate = 0;
    bool no_status = false, no_dds = false;
    CLI::Option *dds_domain = nullptr, *dds_config = nullptr, *ship_id = nullptr, *dds_rate = nullptr;
  };
  auto p = std::make_shared<Parsed>();
  RunOptions& run = p->run;
  CLI::App* c = parent->add_subcommand(
      "run", "Run a scenario in the fixed-rate loop (real time by default), with a live status line; SIGINT/SIGTERM "
             "stop it at a tick boundary and write the final state, trace and telemetry");
  c->add_option("SCENARIO", run.scenario_file, "scenario file (any, maneuver scenarios included)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_flag("--deterministic", run.deterministic,
              "simulated clock: the worker result requested at tick k is applied at tick k + L exactly; "
              "bit-identical state history whatever the worker's timing");
  c->add_option("--speed", p->speed, "N x real time, or 'max' for as fast as possible")->capture_default_str();
  c->add_option("--duration", p->duration, "simulated duration [s] (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  c->add_option("--rate", p->rate, "loop rate [Hz] (default: the scenario's, 100 Hz)")
      ->check(CLI::Range(0.001, 10000.0));
  c->add_option("--waves", run.waves,
                "the sea from the start, over the scenario's waves: section: 'calm' or a mapping in that section's "
                "syntax, e.g. '{height: 3.5 m, period: 8.9 s, direction: 180 deg}'");
  c->add_option("--trace", run.trace_file, "write the state at every tick as CSV");
  c->add_option("--telemetry", run.telemetry_file,
                "write timing telemetry as JSON (rewritten every second while running, final at exit)");
  c->add_option("--worker-jitter-ms", run.worker_jitter_ms,
                "(tests) the seakeeping worker sleeps a random 0..MAX ms before each result")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--worker-fault", run.worker_faults,
                "(drills, tests) make the live panel worker fail on purpose: KIND@START[:DURATION] in seconds, KIND "
                "nan, diverge, throw (simulated time) or stall (DURATION of wall time); repeatable "
                "(docs/loop.md, \"Faults\")")
      ->allow_extra_args(false);  // one spec per --worker-fault: a scenario file after it stays the positional
  c->add_option("--rt-priority", run.rt_priority, "SCHED_FIFO priority of the loop thread (1-99)")
      ->check(CLI::Range(1, 99));
  c->add_flag("--mlockall", run.mlock, "lock all memory (mlockall)");
  c->add_option("--cpu", run.cpu, "pin the loop thread to this CPU")->check(CLI::NonNegativeNumber);
  // off by default: it lowers the p50 wake-up and the tick's p99, but its effect on the wake-up's p99 is not
  // resolved (docs/realtime.md, "Why the loop woke later than cyclictest at 100 Hz")
  run.prewake_us = 0;
  c->add_option("--prewake-us", run.prewake_us,
                "real time: wake this many us before each deadline, warm the tick's data and code, then sleep to the "
                "deadline (0: off; ignored when not shorter than a period)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  run.spin_us = 0;
  c->add_option("--spin-us", run.spin_us,
                "real time: sleep to this many us before each deadline and busy-wait the rest, so that the tick starts "
                "at the deadline when the wake-up was less late than that; costs up to this much CPU per period "
                "(0: off; ignored when not shorter than a period)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  c->add_option("--can", run.can_interface,
                "SocketCAN interface (vcan0, can0): take rudder/telegraph orders, send sensor PGNs (NMEA 2000)");
  c->add_option("--can-log", run.can_log_file,
                "write all CAN traffic, both directions, in candump -l format (simulation time)");
  c->add_option("--can-replay", run.can_replay_file,
                "with --deterministic: feed a recorded log's inbound frames at their recorded times")
      ->check(CLI::ExistingFile);
  c->add_flag("--no-status", p->no_status, "no live status line on the terminal");
  c->add_flag("--no-panel", run.no_panel,
              "run a scenario with a seakeeping.panel section on its table model alone (its database), without the "
              "live panel solver");
  c->add_flag("--no-panel-cache", run.no_panel_cache,
              "build the live panel solver's system (assembly, factorisation) without reading or keeping it in the "
              "cache ($SHIPSIM_CACHE_DIR, else ~/.cache/shipsim/panel)");
  c->add_flag("--no-dds", p->no_dds, "do not start the DDS bridge (it is on by default)");
  run.dds.enabled = true;
  p->dds_domain = c->add_option("--dds-domain", run.dds.domain_id, "DDS domain id")
                      ->check(CLI::Range(0, 229))
                      ->capture_default_str();
  const std::string default_dds_xml = DefaultDdsConfigFile();
  p->dds_config = c->add_option("--dds-config", run.dds.config_file,
                                "Cyclone DDS XML (default: config/dds/loopback.xml of the source tree, " +
                                    (default_dds_xml.empty() ? std::string("not found") : default_dds_xml) + ")")
                      ->check(CLI::ExistingFile);
  p->ship_id = c->add_option("--ship-id", run.dds.ship_id, "the DDS key of this ship's samples")
                   ->capture_default_str();
  p->dds_rate = c->add_option("--dds-state-rate", run.dds.state_rate_hz, "ShipState publication rate [Hz]")
                    ->check(CLI::Range(0.01, 10000.0))
                    ->capture_default_str();
  return {c, [p] {
            RunOptions o = p->run;
            if (p->speed == "max") {
              o.speed = 0;
            } else {
              try {
                size_t pos = 0;
                o.speed = std::stod(p->speed, &pos);
                if (pos != p->speed.size() || !(o.speed > 0)) throw std::invalid_argument(p->speed);
              } catch (const std::exception&) {
                std::fprintf(stderr, "shipsim run: --speed: expected a positive number or 'max', got '%s'\n",
                             p->speed.c_str());
                return 2;
              }
            }
            if (p->duration > 0) o.duration_s = p->duration;
            if (p->rate > 0) o.rate_hz = p->rate;
            o.status = !p->no_status;
            o.dds.enabled = !p->no_dds;
            o.dds_given = {static_cast<bool>(*p->dds_domain), static_cast<bool>(*p->dds_config),
                           static_cast<bool>(*p->ship_id), static_cast<bool>(*p->dds_rate), p->no_dds};
            return RunMain(o);
          }};
}

}  // namespace shipsim::tools

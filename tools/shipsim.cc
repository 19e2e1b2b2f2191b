// shipsim: the one executable. Subcommands wire config, rt_core, io and bridge; `shipsim SUBCOMMAND --help`.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tools/dds_tools.h"
#include "tools/helm_command.h"
#include "tools/maneuver_command.h"
#include "tools/panel_mesh_command.h"
#include "tools/panel_radiation_command.h"
#include "tools/run_command.h"

int main(int argc, char** argv) {
  CLI::App app{"shipsim: real-time ship-handling simulator backend (MMG 4-DOF maneuvering + seakeeping)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "shipsim 0.1.0");

  shipsim::tools::ManeuverOptions man;
  CLI::App* maneuver = app.add_subcommand(
      "maneuver", "Run a standard maneuver (turning circle, zig-zag) from a scenario file; print its indices and the "
                  "IMO MSC.137(76) criteria; write CSV, JSON and an SVG trajectory plot");
  maneuver->add_option("SCENARIO", man.scenario_file, "scenario file (config/scenarios/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  maneuver->add_option("--out", man.out_dir, "output directory for <scenario>.csv/.json/.svg")
      ->capture_default_str();
  maneuver->add_flag("--json", man.json, "print one JSON object (SI, suffix-named keys) on stdout instead of text");

  std::vector<std::string> files;
  CLI::App* check = app.add_subcommand(
      "check-config", "Validate ship and scenario files: exit 0 if all are valid, 2 if not; each error on stderr as "
                      "FILE:LINE: KEY: message");
  check->add_option("FILE", files, "ship or scenario files")->required();

  shipsim::tools::RunOptions run;
  std::string speed = "1";
  double duration = 0, rate = 0;
  CLI::App* run_cmd = app.add_subcommand(
      "run", "Run a scenario in the fixed-rate loop (real time by default), with a live status line; SIGINT/SIGTERM "
             "stop it at a tick boundary and write the final state, trace and telemetry");
  run_cmd->add_option("SCENARIO", run.scenario_file, "scenario file (any, maneuver scenarios included)")
      ->required()
      ->check(CLI::ExistingFile);
  run_cmd->add_flag("--deterministic", run.deterministic,
                    "simulated clock: the worker result requested at tick k is applied at tick k + L exactly; "
                    "bit-identical state history whatever the worker's timing");
  run_cmd->add_option("--speed", speed, "N x real time, or 'max' for as fast as possible")->capture_default_str();
  run_cmd->add_option("--duration", duration, "simulated duration [s] (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_option("--rate", rate, "loop rate [Hz] (default: the scenario's, 100 Hz)")
      ->check(CLI::Range(0.001, 10000.0));
  run_cmd->add_option("--trace", run.trace_file, "write the state at every tick as CSV");
  run_cmd->add_option("--telemetry", run.telemetry_file,
                      "write timing telemetry as JSON (rewritten every second while running, final at exit)");
  run_cmd->add_option("--worker-jitter-ms", run.worker_jitter_ms,
                      "(tests) the seakeeping worker sleeps a random 0..MAX ms before each result")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_option("--rt-priority", run.rt_priority, "SCHED_FIFO priority of the loop thread (1-99)")
      ->check(CLI::Range(1, 99));
  run_cmd->add_flag("--mlockall", run.mlock, "lock all memory (mlockall)");
  run_cmd->add_option("--cpu", run.cpu, "pin the loop thread to this CPU")->check(CLI::NonNegativeNumber);
  run_cmd->add_option("--can", run.can_interface,
                      "SocketCAN interface (vcan0, can0): take rudder/telegraph orders, send sensor PGNs (NMEA 2000)");
  run_cmd->add_option("--can-log", run.can_log_file,
                      "write all CAN traffic, both directions, in candump -l format (simulation time)");
  run_cmd->add_option("--can-replay", run.can_replay_file,
                      "with --deterministic: feed a recorded log's inbound frames at their recorded times")
      ->check(CLI::ExistingFile);
  bool no_status = false;
  run_cmd->add_flag("--no-status", no_status, "no live status line on the terminal");
  bool no_dds = false;
  run_cmd->add_flag("--no-dds", no_dds, "do not start the DDS bridge (it is on by default)");
  run.dds.enabled = true;
  auto* dds_domain_opt = run_cmd->add_option("--dds-domain", run.dds.domain_id, "DDS domain id")
                             ->check(CLI::Range(0, 229))
                             ->capture_default_str();
  const std::string default_dds_xml = shipsim::tools::DefaultDdsConfigFile();
  auto* dds_config_opt = run_cmd->add_option("--dds-config", run.dds.config_file,
                      "Cyclone DDS XML (default: config/dds/loopback.xml of the source tree, " +
                          (default_dds_xml.empty() ? std::string("not found") : default_dds_xml) + ")")
      ->check(CLI::ExistingFile);
  auto* ship_id_opt = run_cmd->add_option("--ship-id", run.dds.ship_id, "the DDS key of this ship's samples")
                          ->capture_default_str();
  auto* dds_rate_opt = run_cmd->add_option("--dds-state-rate", run.dds.state_rate_hz, "ShipState publication rate [Hz]")
      ->check(CLI::Range(0.01, 10000.0))
      ->capture_default_str();

  // DDS console side: common options
  auto add_dds_options = [&](CLI::App* c, uint32_t* domain, std::string* xml) {
    c->add_option("--dds-domain", *domain, "DDS domain id")->check(CLI::Range(0, 229))->capture_default_str();
    c->add_option("--dds-config", *xml, "Cyclone DDS XML (default: as for run)")->check(CLI::ExistingFile);
  };
  shipsim::tools::DdsEchoOptions echo;
  CLI::App* echo_cmd = app.add_subcommand(
      "dds-echo", "Subscribe to shipsim's DDS topics and print every sample as one JSON line "
                  "{\"topic\": ..., \"data\": {...}} on stdout (line-buffered)");
  echo_cmd->add_option("TOPIC", echo.topics, "ship_state, ship_info, sim_status, wave_field (default: all)");
  echo_cmd->add_option("--count", echo.count, "exit 0 after N samples")->check(CLI::PositiveNumber);
  echo_cmd->add_option("--timeout", echo.timeout_s, "exit 3 if no sample arrived within S seconds")
      ->check(CLI::PositiveNumber);
  add_dds_options(echo_cmd, &echo.domain_id, &echo.config_file);

  shipsim::tools::InstructorOptions instr;
  CLI::App* instr_cmd = app.add_subcommand(
      "instructor", "Send one instructor command over DDS and exit: pause, resume, reset, waves H_M T_S DIR_DEG, "
                    "rudder DEG, telegraph RPM. Values go out as given (the simulator validates them); exit 3 if no "
                    "simulator matched within --timeout");
  instr_cmd->add_option("ACTION", instr.action, "pause | resume | reset | waves | rudder | telegraph")
      ->required()
      ->check(CLI::IsMember({"pause", "resume", "reset", "waves", "rudder", "telegraph"}));
  instr_cmd->add_option("VALUES", instr.args, "waves: H [m] T [s] FROM [deg]; rudder: deg (+ starboard); "
                                              "telegraph: rpm (+ ahead)");
  instr_cmd->add_option("--ship-id", instr.ship_id, "the ship to command")->capture_default_str();
  instr_cmd->add_option("--timeout", instr.timeout_s, "wait up to S seconds for the simulator")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add_dds_options(instr_cmd, &instr.domain_id, &instr.config_file);

  shipsim::tools::ConsoleOptions console;
  CLI::App* console_cmd = app.add_subcommand(
      "console", "A live conning display on DDS (heading, ROT, speed, rudder, engine, position, wave drift, roll, "
                 "loop timing, rejections) with keyboard instructor commands; without a terminal, one text "
                 "snapshot per second");
  console_cmd->add_option("--ship-id", console.ship_id, "the ship to show")->capture_default_str();
  console_cmd->add_option("--duration", console.duration_s, "exit after S seconds (default: until q)")
      ->check(CLI::PositiveNumber);
  add_dds_options(console_cmd, &console.domain_id, &console.config_file);

  shipsim::tools::HelmOptions helm;
  double helm_rudder = 0, helm_rpm = 0;
  CLI::App* helm_cmd = app.add_subcommand(
      "helm", "A helm on the CAN bus: send rudder and telegraph orders (arguments or keyboard), repeated so the "
              "simulator's watchdog stays fed, and print the rudder/heading/engine feedback read back");
  helm_cmd->add_option("--can", helm.interface, "SocketCAN interface")->required();
  auto* helm_rudder_opt = helm_cmd->add_option("--rudder", helm_rudder, "rudder order [deg], + starboard")
                              ->check(CLI::Range(-90.0, 90.0));
  auto* helm_rpm_opt = helm_cmd->add_option("--telegraph", helm_rpm, "telegraph order: shaft speed [rpm], + ahead");
  helm_cmd->add_option("--source", helm.source, "our NMEA 2000 source address")->check(CLI::Range(0, 251));
  helm_cmd->add_option("--repeat", helm.repeat_hz, "order repetition rate [Hz]")->check(CLI::Range(0.1, 100.0));
  helm_cmd->add_option("--duration", helm.duration_s, "keep sending for S seconds (default: one burst / until q)")
      ->check(CLI::NonNegativeNumber);
  helm_cmd->add_option("--scenario", helm.scenario_file, "take the CAN settings from this scenario's can: section")
      ->check(CLI::ExistingFile);

  // panel method (issue #6): one group, a subcommand each
  CLI::App* panel = app.add_subcommand(
      "panel", "Panel method (issue #6): meshes and hydrostatics, radiation added mass and damping, convergence");
  panel->require_subcommand(1);
  const auto panel_mesh = shipsim::tools::AddPanelMeshCommand(panel);
  const auto panel_radiation = shipsim::tools::AddPanelRadiationCommand(panel);
  const auto panel_convergence = shipsim::tools::AddPanelConvergenceCommand(panel);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // bad command line: exit 2, as for bad config
  }
  if (*maneuver) return shipsim::tools::ManeuverMain(man);
  if (*echo_cmd) return shipsim::tools::DdsEchoMain(echo);
  if (*instr_cmd) return shipsim::tools::InstructorMain(instr);
  if (*console_cmd) return shipsim::tools::ConsoleMain(console);
  if (*check) return shipsim::tools::CheckConfigMain(files);
  if (panel->got_subcommand("mesh")) return panel_mesh();
  if (panel->got_subcommand("radiation")) return panel_radiation();
  if (panel->got_subcommand("convergence")) return panel_convergence();
  if (*helm_cmd) {
    if (*helm_rudder_opt) helm.rudder_deg = helm_rudder;
    if (*helm_rpm_opt) helm.telegraph_rpm = helm_rpm;
    return shipsim::tools::HelmMain(helm);
  }
  if (*run_cmd) {
    if (speed == "max") {
      run.speed = 0;
    } else {
      try {
        size_t pos = 0;
        run.speed = std::stod(speed, &pos);
        if (pos != speed.size() || !(run.speed > 0)) throw std::invalid_argument(speed);
      } catch (const std::exception&) {
        std::fprintf(stderr, "shipsim run: --speed: expected a positive number or 'max', got '%s'\n", speed.c_str());
        return 2;
      }
    }
    if (duration > 0) run.duration_s = duration;
    if (rate > 0) run.rate_hz = rate;
    run.status = !no_status;
    run.dds.enabled = !no_dds;
    run.dds_given = {static_cast<bool>(*dds_domain_opt), static_cast<bool>(*dds_config_opt),
                     static_cast<bool>(*ship_id_opt), static_cast<bool>(*dds_rate_opt), no_dds};
    return shipsim::tools::RunMain(run);
  }
  return 2;
}

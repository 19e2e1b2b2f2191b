// Ship and scenario files (YAML) -> validated, SI-unit parameter structs. The only user of yaml-cpp.
//
// Strict: unknown keys, missing keys, missing or wrong units, wrong types and non-physical values are errors that
// name file, line and key; every error of a file is reported at once; a file with any error yields no result.
// Quantities are written as "<number> <unit>" (e.g. `lpp: 175.0 m`, `max_rate: 2.32 deg/s`); dimensionless
// coefficients are plain numbers. Every coefficient section carries a `source:`; a single value may carry its own
// as `{value: ..., source: "..."}`. The format is documented in docs/config.md.
#pragma once

#include <expected>
#include <optional>
#include <string>
#include <vector>

#include "bridge/dds_config.h"
#include "io/can_config.h"
#include "rt_core/heading_pid.h"
#include "rt_core/loop/command.h"
#include "rt_core/loop/loop_config.h"
#include "rt_core/rudder_program.h"
#include "rt_core/ship_model.h"

namespace shipsim::config {

struct Diagnostic {
  std::string file;
  int line = 0;          // 1-based; 0 when the error concerns the whole file
  std::string key;       // dotted path, e.g. "particulars.lpp"
  std::string message;
};

// "FILE:LINE: KEY: message"
std::string Format(const Diagnostic& d);

using Diagnostics = std::vector<Diagnostic>;

// `seakeeping.panel:` of a scenario: the live panel coupling's settings, in the units of its keys (SI). The mesh and
// free-surface keys are those of `shipsim panel drift` (docs/forward_speed.md), the rest rt_core/panel/live_worker.h's
// and the loop's blend (rt_core/loop/loop_config.h). Optional fields: the tool's defaults.
struct PanelCouplingSpec {
  double time_step_s = 0.1;                 // `time_step`: the panel solver's own step
  std::optional<int> panels, n_length, n_girth;  // the hull mesh's density (`panels`) or counts
  double panels_per_wavelength = 20;        // free surface: per incident wavelength ...
  double panels_per_short_wavelength = 2;   // ... and per shortest wave at the design speed
  double domain_wavelengths = 2, beach_wavelengths = 1;
  std::optional<double> max_fs_panel_m, min_domain_m;
  double downstream_wavelengths = 0;
  int downstream_column_density = 1;
  int ramp_periods = 4;                     // the incident wave's ramp after each (re)start, encounter periods
  double restart_gap_s = 5;                 // a longer gap between snapshots restarts the solver
  double blend_time_s = 10;                 // the loop's fade between the table model and the panel solver
  double max_result_age_s = 1;              // an answer older than this is stale: the loop fades to the table
};

// A scenario: which ship, how to start, what to do.
struct Scenario {
  std::string name;
  std::string file;             // the scenario file itself
  std::string ship_file;        // resolved path of the ship file
  ShipParams ship;
  double dt_s = 0.01;
  double duration_s = 0;
  double output_interval_s = 0.1;  // CSV sampling
  double approach_speed_mps = 0;
  std::optional<double> rps_order;  // nullopt: the self-propulsion rate at the approach speed
  std::optional<ManeuverSpec> maneuver;  // rudder_angle/heading/direction/execute/duration/dt filled from the file

  // `loop:` (optional) and what else settles how `shipsim run` drives the ship, as the Loop takes it: rate_hz
  // (1/dt when `loop.rate` is absent), the worker's period and latency, max_ticks = duration * rate, the rudder
  // watchdog of the `can:` section. Mode and pacing (real time, speed) are the command line's.
  LoopConfig loop;
  WaveEnvironment initial_waves;       // `initial.waves` or the top-level `waves:` (optional): calm water when absent
  // `seakeeping.database` (optional): the hydrodynamic database file (config/hydro_db_file.h) the reduced-order
  // seakeeping (rt_core/seakeeping/reduced_order.h) is built from; absolute, normalised. Empty: none (`database:
  // none`, or no `seakeeping:` section): the waves then exert no force and the ship has no first-order motions.
  std::string hydro_database;
  // `seakeeping.panel` (optional): the panel solver on the loop's worker, live (docs/live_coupling.md); nullopt:
  // none. Needs a ship file with `hull_geometry:` and a regular initial sea (the design wave its free surface is
  // sized for).
  std::optional<PanelCouplingSpec> panel;
  // `script:` (optional): timed commands, sorted by time
  std::vector<TimedCommand> script;
  // `can:` (optional): the NMEA 2000 node; nullopt when the section is absent. `interface` stays empty (it comes
  // from the command line).
  std::optional<io::CanConfig> can;
  // `dds:` (optional): DDS bridge settings; nullopt: the defaults (bridge::DdsConfig) and the command line
  std::optional<bridge::DdsConfig> dds;
};

std::expected<ShipParams, Diagnostics> LoadShipFile(const std::string& path);
// `ship_override` (optional): read the scenario with this ship file instead of its `scenario.ship` (relative to the
// working directory), validated against it as if the file named it: the same maneuver on another ship's data.
std::expected<Scenario, Diagnostics> LoadScenarioFile(const std::string& path, const std::string& ship_override = {});
// A sea state given on the command line (`shipsim run --waves TEXT`): "calm", or a YAML flow mapping in the syntax
// of a scenario's waves: section ("{height: 3.5 m, period: 8.9 s, direction: 180 deg}", or with spectrum:
// jonswap ...), checked against `ship` as the section is. Diagnostics name `source` as their file.
std::expected<WaveEnvironment, Diagnostics> ParseWavesOption(const std::string& text, const ShipParams& ship,
                                                             const std::string& source);

// A ship file's optional `hull_geometry:` section: the hull offsets the panel mesher reads
// (config/hull_offsets.h).
struct HullGeometrySpec {
  std::string offsets_file;  // absolute, normalised path (the file gives it relative to itself)
  std::string format;        // "shipx_mgf"
  std::string source;        // where the offsets come from
};
// Validates the whole ship file as LoadShipFile does (including the offsets file the section names, which must
// read without error) and returns its `hull_geometry:`, nullopt when the file has none.
std::expected<std::optional<HullGeometrySpec>, Diagnostics> LoadHullGeometry(const std::string& ship_file);

// The reference autopilot's gains file (`shipsim autopilot --gains FILE`, config/autopilot/, docs/autopilot.md):
// one `autopilot:` map with name, source, kp (plain number, rad/rad = deg of rudder per deg of heading error),
// ki (1/s), kd (time), max_rudder (angle), max_rate (angular rate). Strict like every file: FILE:LINE: KEY errors.
struct AutopilotGains {
  std::string file, name, source;
  double kp = 0;              // rudder per heading error, rad/rad
  double ki_per_s = 0;        // rudder per integrated heading error, rad/(rad s); 0: no integral action
  double kd_s = 0;            // rudder per rate of turn, rad/(rad/s)
  double max_rudder_rad = 0;  // |order| limit
  double max_rate_radps = 0;  // |d order / dt| limit of the order
  // in the shared law's terms (rt_core/heading_pid.h: ti = kp / ki)
  HeadingPidGains pid() const;
};
std::expected<AutopilotGains, Diagnostics> LoadAutopilotGainsFile(const std::string& path);

// Validates a ship, a scenario or an autopilot gains file (told apart by their top-level key, `ship:`, `scenario:`
// or `autopilot:`). A scenario's
// ship file is validated too; its errors name the ship file. Empty result: the file is valid.
Diagnostics CheckFile(const std::string& path);

}  // namespace shipsim::config

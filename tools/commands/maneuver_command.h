// `shipsim maneuver SCENARIO...`: run a standard maneuver, compute its indices and the IMO criteria, write
// CSV, JSON and an SVG plot (tools/output/plot.h). In waves (the scenario's `initial.waves` with a `seakeeping.
// database`) the reduced-order seakeeping feeds the drift into every step and the drift per turn is reported; with
// several scenarios, `--compare-plot FILE` draws all their trajectories on one figure.
#pragma once

#include <expected>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "rt_core/analysis/maneuver.h"
#include "rt_core/ship_model.h"
#include "tools/commands/command.h"
#include "tools/common/load_seakeeping.h"
#include "tools/output/plot.h"
#include "tools/session/panel_cache.h"

namespace shipsim::tools {

struct ManeuverReport {
  std::string scenario_name, scenario_file, ship_name, model_name;
  // "table" (RunManeuver with the reduced-order seakeeping, or calm water) or "live_panel" (the fixed-rate loop in
  // deterministic mode with the panel solver on its worker, blended with the table: docs/live_coupling.md)
  std::string seakeeping_mode = "table";
  nlohmann::json panel;  // live_panel: what was built and run (panel_worker.h facts, restarts, panel steps)
  ManeuverSpec spec;
  double lpp_m = 0, breadth_m = 0;
  double g_mps2 = 0;  // the ship file's gravity (the Froude number)
  bool rps_from_self_propulsion = false;
  std::vector<ManeuverSample> samples;
  std::vector<ManeuverWaveSample> wave_samples;  // one per sample when a database is used, else empty
  std::vector<double> execute_times_s;
  double execute_time_s = 0;        // when the first rudder order was given (the wave trough's time, if so)
  size_t execute_index = 0;         // the first sample at or after it
  WaveEnvironment waves;            // the scenario's initial.waves (calm: height 0)
  std::string database, database_provenance;  // the hydrodynamic database used; empty: none
  std::optional<TurningIndices> turning;
  std::optional<ZigzagIndices> zigzag;
  std::vector<ImoCriterion> criteria;
  StepCounters counters;
};

// Runs the scenario's maneuver, in the scenario's sea when `seakeeping` holds a model (LoadSeakeeping). Errors (no
// maneuver section, no self-propulsion point, maneuver incomplete) are returned as text.
std::expected<ManeuverReport, std::string> RunManeuverScenario(const config::Scenario& scenario,
                                                               const ShipModel& model,
                                                               const LoadedSeakeeping* seakeeping = nullptr);
// The two paths' shared parts: the report's set-up (spec, rps, sea, database) and, once the samples are in, the
// execute and the analysis (turning or zig-zag indices, IMO criteria).
std::expected<ManeuverReport, std::string> BeginManeuverReport(const config::Scenario& scenario,
                                                               const ShipModel& model,
                                                               const LoadedSeakeeping* seakeeping);
std::expected<void, std::string> FinishManeuverReport(const config::Scenario& scenario, ManeuverReport& r);
// The same maneuver with the live panel coupling (the scenario's `seakeeping.panel`): the fixed-rate loop in
// deterministic mode, the panel solver on its worker (built first, progress through `say`), one sample per tick,
// the same analysis. maneuver_live.cc.
// `snapshots_after_execute_s` (with `snapshot_stem`): the wave pattern round the turning ship at these times after
// the scenario's execute_time (like the source paper's Fig. 3), written as <stem>_t<T>_waves.vtp/.png.
std::expected<ManeuverReport, std::string> RunLiveManeuverScenario(
    const config::Scenario& scenario, const ShipModel& model, const LoadedSeakeeping* seakeeping,
    const std::function<void(const std::string&)>& say, const std::vector<double>& snapshots_after_execute_s = {},
    const std::string& snapshot_stem = {}, const PanelCache& cache = {});

nlohmann::json ReportJson(const ManeuverReport& r);
std::string ReportText(const ManeuverReport& r);
// The samples at `interval_s`, kStateColumnNames (tools/output/csv.h); the error names the file.
std::expected<void, std::string> WriteCsv(const std::string& path, const ManeuverReport& r, double interval_s);
// The trajectory (with the ship outline at intervals) and, for a zig-zag, the heading and rudder history.
std::vector<PlotPanel> ManeuverPlot(const ManeuverReport& r);
// Several turns' trajectories on one panel, each from its execute, relative to the position there (x/L north,
// y/L east), with a legend naming each scenario and its sea; the first is drawn in the first colour.
std::vector<PlotPanel> ComparisonPlot(const std::vector<const ManeuverReport*>& reports);
// The legend text of a report's sea: "calm water", "regular waves H 3.5 m, lambda/L 0.70, from 0 deg", ...
std::string SeaLabel(const ManeuverReport& r);

struct ManeuverOptions {
  std::vector<std::string> scenario_files;
  std::string out_dir = "out";
  bool json = false;
  std::vector<std::string> compare_plot;  // --compare-plot FILE[,FILE]: every scenario's trajectory on one figure
  std::string ship_file;     // --ship FILE: the scenarios on this ship file instead of their own
  bool no_panel = false;     // --no-panel: scenarios with seakeeping.panel on their table model alone
  bool no_panel_cache = false;  // --no-panel-cache: build the panel system, do not read or keep it (panel_cache.h)
  std::vector<double> panel_snapshots_s;  // --panel-snapshots: wave patterns this long after the execute time
};
// The subcommand: exit code 0 ok, 2 bad input (config), 1 the run failed.
int ManeuverMain(const ManeuverOptions& opt);
CommandHandler AddManeuverCommand(CLI::App* parent);

}  // namespace shipsim::tools

// `shipsim maneuver SCENARIO`: run a standard maneuver, compute its indices and the IMO criteria, write
// CSV, JSON and an SVG plot (tools/output/plot.h).
#pragma once

#include <expected>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "rt_core/analysis/maneuver.h"
#include "rt_core/ship_model.h"
#include "tools/commands/command.h"
#include "tools/output/plot.h"

namespace shipsim::tools {

struct ManeuverReport {
  std::string scenario_name, scenario_file, ship_name, model_name;
  ManeuverSpec spec;
  double lpp_m = 0, breadth_m = 0;
  double g_mps2 = 0;  // the ship file's gravity (the Froude number)
  bool rps_from_self_propulsion = false;
  std::vector<ManeuverSample> samples;
  std::vector<double> execute_times_s;
  std::optional<TurningIndices> turning;
  std::optional<ZigzagIndices> zigzag;
  std::vector<ImoCriterion> criteria;
  StepCounters counters;
};

// Runs the scenario's maneuver. Errors (no maneuver section, no self-propulsion point, maneuver incomplete) are
// returned as text.
std::expected<ManeuverReport, std::string> RunManeuverScenario(const config::Scenario& scenario,
                                                               const ShipModel& model);

nlohmann::json ReportJson(const ManeuverReport& r);
std::string ReportText(const ManeuverReport& r);
// The samples at `interval_s`, kStateColumnNames (tools/output/csv.h); the error names the file.
std::expected<void, std::string> WriteCsv(const std::string& path, const ManeuverReport& r, double interval_s);
// The trajectory (with the ship outline at intervals) and, for a zig-zag, the heading and rudder history.
std::vector<PlotPanel> ManeuverPlot(const ManeuverReport& r);

struct ManeuverOptions {
  std::string scenario_file;
  std::string out_dir = "out";
  bool json = false;
};
// The subcommand: exit code 0 ok, 2 bad input (config), 1 the run failed.
int ManeuverMain(const ManeuverOptions& opt);
CommandHandler AddManeuverCommand(CLI::App* parent);

}  // namespace shipsim::tools

#include "tools/commands/maneuver_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <fstream>
#include <numbers>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "rt_core/step.h"
#include "tools/common/load_scenario.h"
#include "tools/output/csv.h"
#include "tools/output/json_file.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

nlohmann::json Opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

std::string Fmt(const std::optional<double>& v, const char* f) {
  return v ? fmt::format(fmt::runtime(f), *v) : std::string("not reached (run longer)");
}

}  // namespace

std::expected<ManeuverReport, std::string> RunManeuverScenario(const config::Scenario& sc, const ShipModel& model) {
  if (!sc.maneuver) return std::unexpected(sc.file + ": the scenario has no `maneuver:` section");
  ManeuverReport r;
  r.scenario_name = sc.name;
  r.scenario_file = sc.file;
  r.ship_name = model.params.name;
  r.model_name = HullModelName(model.params.hull);
  r.lpp_m = model.lpp_m();
  r.g_mps2 = model.params.env.g_mps2;
  r.breadth_m = model.particulars().breadth_m;
  r.spec = *sc.maneuver;
  if (sc.rps_order) {
    r.spec.rps_order = *sc.rps_order;
  } else {
    const double n = SelfPropulsionRps(model, sc.approach_speed_mps);
    if (n <= 0) {
      return std::unexpected(fmt::format("{}: no self-propulsion point at {:.3f} m/s within the engine's 0-{:.3f} rps",
                                         sc.file, sc.approach_speed_mps, model.params.engine.max_rps));
    }
    r.spec.rps_order = n;
    r.rps_from_self_propulsion = true;
  }
  r.samples = RunManeuver(model, r.spec, &r.execute_times_s, &r.counters);
  std::string why;
  if (r.spec.type == ManeuverType::kTurning) {
    r.turning = AnalyzeTurning(r.samples, r.spec, &why);
    if (!r.turning) return std::unexpected(sc.file + ": turning maneuver incomplete: " + why);
    r.criteria = ImoTurningCriteria(*r.turning, r.lpp_m);
  } else {
    r.zigzag = AnalyzeZigzag(r.samples, r.spec, r.execute_times_s, &why);
    if (!r.zigzag) return std::unexpected(sc.file + ": zig-zag maneuver incomplete: " + why);
    r.criteria = ImoZigzagCriteria(*r.zigzag, r.spec.rudder_angle_rad / kDeg, r.spec.heading_change_rad / kDeg,
                                   r.lpp_m, r.spec.approach_speed_mps);
  }
  return r;
}

nlohmann::json ReportJson(const ManeuverReport& r) {
  using nlohmann::json;
  json j;
  j["scenario"] = r.scenario_name;
  j["scenario_file"] = r.scenario_file;
  j["ship"] = r.ship_name;
  j["model"] = r.model_name;
  j["maneuver"] = r.spec.type == ManeuverType::kTurning ? "turning" : "zigzag";
  j["direction"] = r.spec.direction > 0 ? "starboard" : "port";
  j["rudder_angle_deg"] = r.spec.rudder_angle_rad / kDeg;
  j["lpp_m"] = r.lpp_m;
  j["approach_speed_mps"] = r.spec.approach_speed_mps;
  j["froude_number"] = r.spec.approach_speed_mps / std::sqrt(r.g_mps2 * r.lpp_m);
  j["propeller_rps"] = r.spec.rps_order;
  j["propeller_rps_source"] = r.rps_from_self_propulsion ? "self_propulsion" : "scenario";
  j["dt_s"] = r.spec.dt_s;
  j["duration_s"] = r.spec.duration_s;
  if (r.turning) {
    const TurningIndices& t = *r.turning;
    j["advance_m"] = t.advance_m;
    j["transfer_m"] = t.transfer_m;
    j["tactical_diameter_m"] = t.tactical_diameter_m;
    j["steady_diameter_m"] = Opt(t.steady_diameter_m);
    j["steady_speed_mps"] = Opt(t.steady_speed_mps);
    j["drift_angle_deg"] = Opt(t.drift_angle_deg);
    j["steady_heel_deg"] = Opt(t.steady_heel_deg);
    j["steady_rate_of_turn_degps"] = Opt(t.steady_rate_degps);
    j["max_heel_deg"] = t.max_heel_deg;
    j["time_to_90_deg_s"] = t.time_to_90_s;
    j["time_to_180_deg_s"] = t.time_to_180_s;
  }
  if (r.zigzag) {
    const ZigzagIndices& z = *r.zigzag;
    j["heading_change_deg"] = r.spec.heading_change_rad / kDeg;
    j["overshoot1_deg"] = z.overshoot1_deg;
    j["overshoot2_deg"] = z.overshoot2_deg;
    j["time_to_second_execute_s"] = z.time_to_second_execute_s;
    j["initial_turning_reach_m"] = z.initial_turning_reach_m;
    j["period_s"] = Opt(z.period_s);
  }
  json crit = json::array();
  for (const auto& c : r.criteria) {
    crit.push_back({{"criterion", c.name}, {"value", c.value}, {"limit", c.limit}, {"unit", c.unit}, {"pass", c.pass}});
  }
  j["imo_msc137_criteria"] = crit;
  j["counters"] = {{"steps", r.counters.steps}, {"non_finite", r.counters.non_finite},
                   {"low_speed", r.counters.low_speed}, {"astern", r.counters.astern}};
  return j;
}

std::string ReportText(const ManeuverReport& r) {
  const double L = r.lpp_m;
  std::string s = fmt::format("{} — {}\nmodel: {}\napproach {:.3f} m/s (Fn {:.3f}), propeller {:.4f} rps ({})\n",
                              r.scenario_name, r.ship_name, r.model_name, r.spec.approach_speed_mps,
                              r.spec.approach_speed_mps / std::sqrt(r.g_mps2 * L), r.spec.rps_order,
                              r.rps_from_self_propulsion ? "self-propulsion point" : "from the scenario");
  if (r.turning) {
    const TurningIndices& t = *r.turning;
    s += fmt::format("turning circle, rudder {:.0f} deg to {}\n", r.spec.rudder_angle_rad / kDeg,
                     r.spec.direction > 0 ? "starboard" : "port");
    s += fmt::format("  advance              {:8.1f} m  {:5.2f} L\n", t.advance_m, t.advance_m / L);
    s += fmt::format("  transfer             {:8.1f} m  {:5.2f} L\n", t.transfer_m, t.transfer_m / L);
    s += fmt::format("  tactical diameter    {:8.1f} m  {:5.2f} L\n", t.tactical_diameter_m, t.tactical_diameter_m / L);
    s += fmt::format("  steady diameter      {}\n",
                     t.steady_diameter_m ? fmt::format("{:8.1f} m  {:5.2f} L", *t.steady_diameter_m,
                                                       *t.steady_diameter_m / L)
                                         : "not reached (run longer)");
    s += fmt::format("  steady speed         {}\n", Fmt(t.steady_speed_mps, "{:8.3f} m/s"));
    s += fmt::format("  drift angle          {}\n", Fmt(t.drift_angle_deg, "{:8.2f} deg"));
    s += fmt::format("  steady heel          {}  (+ starboard down)\n", Fmt(t.steady_heel_deg, "{:8.2f} deg"));
    s += fmt::format("  time to 90 / 180 deg {:8.1f} s / {:.1f} s\n", t.time_to_90_s, t.time_to_180_s);
  }
  if (r.zigzag) {
    const ZigzagIndices& z = *r.zigzag;
    s += fmt::format("zig-zag {:.0f}/{:.0f}, first rudder to {}\n", r.spec.rudder_angle_rad / kDeg,
                     r.spec.heading_change_rad / kDeg, r.spec.direction > 0 ? "starboard" : "port");
    s += fmt::format("  first overshoot      {:8.2f} deg\n", z.overshoot1_deg);
    s += fmt::format("  second overshoot     {:8.2f} deg\n", z.overshoot2_deg);
    s += fmt::format("  time to 2nd execute  {:8.1f} s\n", z.time_to_second_execute_s);
    s += fmt::format("  initial turning reach{:8.1f} m  {:5.2f} L\n", z.initial_turning_reach_m,
                     z.initial_turning_reach_m / L);
  }
  s += "IMO MSC.137(76):\n";
  for (const auto& c : r.criteria) {
    s += fmt::format("  {:<4} {}: {:.2f} {}\n", c.pass ? "PASS" : "FAIL", c.name, c.value, c.unit);
  }
  if (r.counters.non_finite > 0) s += fmt::format("WARNING: {} non-finite steps rejected\n", r.counters.non_finite);
  return s;
}

std::expected<void, std::string> WriteCsv(const std::string& path, const ManeuverReport& r, double interval_s) {
  auto f = OpenCsv(path, StateCsvHeader());
  if (!f) return std::unexpected(f.error());
  constexpr std::array<int, 11> kDecimals = {3, 4, 4, 5, 6, 6, 6, 6, 5, 5, 6};  // per column of kStateColumnNames
  double next = 0;
  for (const auto& q : r.samples) {
    if (q.t_s + 1e-9 < next) continue;
    next += interval_s;
    const std::array<double, 11> v = StateColumnValues(q);
    for (size_t i = 0; i < v.size(); ++i)
      *f << fmt::format("{:.{}f}", v[i], kDecimals[i]) << (i + 1 < v.size() ? ',' : '\n');
  }
  if (!*f) return std::unexpected(path + ": cannot write");
  return {};
}

std::vector<PlotPanel> ManeuverPlot(const ManeuverReport& r) {
  const double L = r.lpp_m, B = r.breadth_m;
  PlotPanel traj;
  traj.title = fmt::format("{}: {}", r.ship_name, r.scenario_name);
  traj.x_label = "y / L (east)";
  traj.y_label = "x / L (north)";
  traj.equal_aspect = true;
  PlotSeries path{{}, {}, "midship track", "#c03", false};
  for (const auto& q : r.samples) {
    path.x.push_back(q.y_m / L);
    path.y.push_back(q.x_m / L);
  }
  traj.series.push_back(path);
  // ship outline (pointed bow, true scale) at 30 instants over the first 1.25 turns (later turns overlap)
  size_t last = r.samples.size();
  const double psi0 = r.samples.front().psi_rad;
  for (size_t i = 0; i < r.samples.size(); ++i) {
    if (std::abs(r.samples[i].psi_rad - psi0) > 450 * kDeg) {
      last = i;
      break;
    }
  }
  const size_t stride = std::max<size_t>(1, last / 30);
  const double ox[] = {0.5, 0.35, -0.5, -0.5, 0.35}, oy[] = {0.0, 0.5, 0.5, -0.5, -0.5};
  for (size_t i = 0; i < last; i += stride) {
    const auto& q = r.samples[i];
    PlotOutline o;
    const double c = std::cos(q.psi_rad), s = std::sin(q.psi_rad);
    for (int k = 0; k < 5; ++k) {
      const double bx = ox[k] * L, by = oy[k] * B;  // body frame
      o.y.push_back((q.y_m + bx * s + by * c) / L);
      o.x.push_back((q.x_m + bx * c - by * s) / L);
    }
    traj.outlines.push_back({o.y, o.x});
  }
  if (r.turning) {
    const auto& t = *r.turning;
    traj.notes = {fmt::format("advance {:.2f} L   transfer {:.2f} L", t.advance_m / L, t.transfer_m / L),
                  fmt::format("tactical diameter {:.2f} L", t.tactical_diameter_m / L)};
    if (t.steady_diameter_m) traj.notes.push_back(fmt::format("steady diameter {:.2f} L", *t.steady_diameter_m / L));
  }
  std::vector<PlotPanel> panels{traj};
  if (r.zigzag) {
    PlotPanel hist;
    hist.title = "heading and rudder";
    hist.x_label = "t [s]";
    hist.y_label = "angle [deg]";
    PlotSeries psi{{}, {}, "heading change psi", "#036", false}, rud{{}, {}, "rudder delta", "#c60", true};
    const double psi0 = r.samples.front().psi_rad;
    for (const auto& q : r.samples) {
      psi.x.push_back(q.t_s);
      psi.y.push_back((q.psi_rad - psi0) / kDeg);
      rud.x.push_back(q.t_s);
      rud.y.push_back(q.rudder_rad / kDeg);
    }
    hist.series = {psi, rud};
    hist.notes = {fmt::format("overshoot 1: {:.2f} deg   overshoot 2: {:.2f} deg", r.zigzag->overshoot1_deg,
                              r.zigzag->overshoot2_deg)};
    panels.push_back(hist);
  }
  return panels;
}

int ManeuverMain(const ManeuverOptions& opt) {
  const auto loaded = LoadScenarioAndShip(opt.scenario_file);
  if (!loaded) return 2;
  const config::Scenario* sc = &loaded->scenario;
  auto report = RunManeuverScenario(*sc, loaded->model);
  if (!report) {
    std::fprintf(stderr, "shipsim maneuver: %s\n", report.error().c_str());
    return 1;
  }
  std::error_code ec;
  std::filesystem::create_directories(opt.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "shipsim maneuver: cannot create %s: %s\n", opt.out_dir.c_str(), ec.message().c_str());
    return 1;
  }
  const std::string stem = (std::filesystem::path(opt.out_dir) / std::filesystem::path(opt.scenario_file).stem()).string();
  const nlohmann::json j = ReportJson(*report);
  std::expected<void, std::string> written = WriteCsv(stem + ".csv", *report, sc->output_interval_s);
  if (written && !WriteJsonFile(stem + ".json", j)) written = std::unexpected(stem + ".json: cannot write");
  if (written) written = WritePlot(stem + ".svg", ManeuverPlot(*report));
  if (!written) {
    std::fprintf(stderr, "shipsim maneuver: %s\n", written.error().c_str());
    return 1;
  }
  if (opt.json) {
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("%s", ReportText(*report).c_str());
    std::printf("wrote %s.csv, %s.json, %s.svg\n", stem.c_str(), stem.c_str(), stem.c_str());
  }
  return 0;
}

CommandHandler AddManeuverCommand(CLI::App* parent) {
  auto [c, opt] = NewCommand<ManeuverOptions>(parent,
      "maneuver", "Run a standard maneuver (turning circle, zig-zag) from a scenario file; print its indices and the "
                  "IMO MSC.137(76) criteria; write CSV, JSON and an SVG trajectory plot");
  c->add_option("SCENARIO", opt->scenario_file, "scenario file (config/scenarios/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--out", opt->out_dir, "output directory for <scenario>.csv/.json/.svg")->capture_default_str();
  c->add_flag("--json", opt->json, "print one JSON object (SI, suffix-named keys) on stdout instead of text");
  return {c, [opt] { return ManeuverMain(*opt); }};
}

}  // namespace shipsim::tools

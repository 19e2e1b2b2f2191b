#include "tools/commands/maneuver_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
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

bool Calm(const WaveEnvironment& w) { return !(w.height_m > 0) || !(w.period_s > 0); }

const char* SpectrumName(WaveSpectrum s) {
  switch (s) {
    case WaveSpectrum::kJonswap: return "jonswap";
    case WaveSpectrum::kPiersonMoskowitz: return "pierson_moskowitz";
    default: return "regular";
  }
}

// The sea state as the JSON reports it; null for calm water.
nlohmann::json WavesJson(const WaveEnvironment& w, double lpp_m, double g_mps2) {
  if (Calm(w)) return nullptr;
  nlohmann::json j;
  j["spectrum"] = SpectrumName(w.spectrum);
  j["direction_from_deg"] = w.direction_rad / kDeg;
  if (w.regular()) {
    const double lambda = waves::DeepWaterWavelength(w.period_s, g_mps2);
    j["height_m"] = w.height_m;
    j["period_s"] = w.period_s;
    j["wavelength_m"] = lambda;
    j["wavelength_ratio"] = lambda / lpp_m;
  } else {
    j["significant_height_m"] = w.height_m;
    j["peak_period_s"] = w.period_s;
    j["gamma"] = w.gamma;
    j["spreading_s"] = w.spreading_s;
    j["components"] = w.n_frequencies;
    j["directions"] = w.n_directions;
    j["seed"] = w.seed;
  }
  return j;
}

// Largest |first-order motion| over the last `window_s` of the approach (steady straight running in the sea).
std::array<double, 6> ApproachMotionAmplitudes(const ManeuverReport& r, double window_s) {
  std::array<double, 6> a{};
  if (r.wave_samples.size() != r.samples.size()) return a;
  for (size_t i = 0; i < r.execute_index && i < r.samples.size(); ++i) {
    if (r.samples[i].t_s < r.execute_time_s - window_s) continue;
    for (int d = 0; d < 6; ++d) a[d] = std::max(a[d], std::abs(r.wave_samples[i].motions[d]));
  }
  return a;
}

constexpr double kApproachWindowS = 100;  // the window of the approach motions

// The first sample within `lengths` ship lengths of track before the execute.
size_t ApproachStart(const ManeuverReport& r, double lengths) {
  size_t i = std::min(r.execute_index, r.samples.size() - 1);
  double track = 0;
  while (i > 0 && track < lengths * r.lpp_m) {
    track += std::hypot(r.samples[i].x_m - r.samples[i - 1].x_m, r.samples[i].y_m - r.samples[i - 1].y_m);
    --i;
  }
  return i;
}

}  // namespace

std::string SeaLabel(const ManeuverReport& r) {
  const WaveEnvironment& w = r.waves;
  if (Calm(w)) return "calm water";
  std::string s;
  if (w.regular()) {
    const double lambda = waves::DeepWaterWavelength(w.period_s, r.g_mps2);
    s = fmt::format("regular waves H {:g} m, lambda/L {:.2f}, from {:g} deg", w.height_m, lambda / r.lpp_m,
                    w.direction_rad / kDeg);
  } else {
    s = fmt::format("{} Hs {:g} m, Tp {:g} s, from {:g} deg", SpectrumName(w.spectrum), w.height_m, w.period_s,
                    w.direction_rad / kDeg);
  }
  if (r.database.empty()) s.append(" (no database: no wave force)");
  return s;
}

std::expected<ManeuverReport, std::string> BeginManeuverReport(const config::Scenario& sc, const ShipModel& model,
                                                               const LoadedSeakeeping* seakeeping) {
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
  r.waves = sc.initial_waves;
  if (seakeeping && seakeeping->rom) {
    r.database = seakeeping->database;
    r.database_provenance = seakeeping->provenance;
  }
  return r;
}

std::expected<void, std::string> FinishManeuverReport(const config::Scenario& sc, ManeuverReport& r) {
  r.execute_time_s = r.execute_times_s.empty() ? r.spec.execute_time_s : r.execute_times_s.front();
  while (r.execute_index < r.samples.size() && r.samples[r.execute_index].t_s < r.execute_time_s - 1e-9)
    ++r.execute_index;
  if (r.execute_index >= r.samples.size()) return std::unexpected(sc.file + ": the run ends before the execute");
  std::string why;
  if (r.spec.type == ManeuverType::kTurning) {
    r.turning = AnalyzeTurning(r.samples, r.spec, &why, r.execute_time_s);
    if (!r.turning) return std::unexpected(sc.file + ": turning maneuver incomplete: " + why);
    r.criteria = ImoTurningCriteria(*r.turning, r.lpp_m);
  } else {
    r.zigzag = AnalyzeZigzag(r.samples, r.spec, r.execute_times_s, &why);
    if (!r.zigzag) return std::unexpected(sc.file + ": zig-zag maneuver incomplete: " + why);
    r.criteria = ImoZigzagCriteria(*r.zigzag, r.spec.rudder_angle_rad / kDeg, r.spec.heading_change_rad / kDeg,
                                   r.lpp_m, r.spec.approach_speed_mps);
  }
  return {};
}

std::expected<ManeuverReport, std::string> RunManeuverScenario(const config::Scenario& sc, const ShipModel& model,
                                                               const LoadedSeakeeping* seakeeping) {
  auto begun = BeginManeuverReport(sc, model, seakeeping);
  if (!begun) return std::unexpected(begun.error());
  ManeuverReport& r = *begun;
  ManeuverSea sea;
  if (seakeeping && seakeeping->rom) {
    sea.rom = seakeeping->rom.get();
    sea.waves = sc.initial_waves;
    sea.g_mps2 = model.params.env.g_mps2;
  }
  r.samples = RunManeuver(model, r.spec, &r.execute_times_s, &r.counters, sea, sea.rom ? &r.wave_samples : nullptr);
  if (auto done = FinishManeuverReport(sc, r); !done) return std::unexpected(done.error());
  return std::move(r);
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
  j["waves"] = WavesJson(r.waves, r.lpp_m, r.g_mps2);
  j["seakeeping_mode"] = r.seakeeping_mode;
  if (!r.panel.is_null()) j["panel"] = r.panel;
  j["seakeeping_database"] = r.database.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.database);
  if (!r.database.empty()) j["seakeeping_provenance"] = r.database_provenance;
  j["execute"] = r.spec.execute == ManeuverSpec::Execute::kWaveTroughMidship ? "wave_trough_midship" : "time";
  j["execute_time_s"] = r.execute_time_s;
  {
    const auto& e = r.samples[r.execute_index];
    j["speed_at_execute_mps"] = std::hypot(e.u_mps, e.v_mps);  // the approach's speed (settled in the sea)
    j["surge_speed_at_execute_mps"] = e.u_mps;
  }
  if (!r.wave_samples.empty()) {
    const auto a = ApproachMotionAmplitudes(r, kApproachWindowS);
    j["approach_motion_window_s"] = kApproachWindowS;
    j["approach_motion_amplitude"] = {{"surge_m", a[0]},         {"sway_m", a[1]},          {"heave_m", a[2]},
                                      {"roll_deg", a[3] / kDeg}, {"pitch_deg", a[4] / kDeg}, {"yaw_deg", a[5] / kDeg}};
  }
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
    // the drift per turn: between the positions at 360 and 720 deg of heading change (null: the run is too short)
    j["drift_distance_m"] = Opt(t.drift_distance_m);
    j["drift_direction_deg"] = Opt(t.drift_direction_deg);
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
  s += fmt::format("sea: {}\n", SeaLabel(r));
  if (!r.database.empty()) s += fmt::format("seakeeping database: {}\n", r.database);
  if (r.execute_time_s > 0 || r.spec.execute != ManeuverSpec::Execute::kAtTime) {
    const auto& e = r.samples[r.execute_index];
    s += fmt::format("execute at {:.2f} s{}, speed then {:.3f} m/s\n", r.execute_time_s,
                     r.spec.execute == ManeuverSpec::Execute::kWaveTroughMidship ? " (wave trough at midship)" : "",
                     std::hypot(e.u_mps, e.v_mps));
  }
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
    s += fmt::format("  drift per turn       {}\n",
                     t.drift_distance_m && t.drift_direction_deg
                         ? fmt::format("{:8.1f} m  {:5.2f} L towards {:.0f} deg (360 -> 720 deg of heading change)",
                                       *t.drift_distance_m, *t.drift_distance_m / L, *t.drift_direction_deg)
                         : std::string("not reached (run longer)"));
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
  // per column of kStateColumnNames
  constexpr std::array<int, kStateColumns> kDecimals = {3, 4, 4, 5, 6, 6, 6, 6, 5, 5, 6, 5, 5, 5, 5, 5, 5};
  const bool motions = r.wave_samples.size() == r.samples.size();
  double next = 0;
  for (size_t k = 0; k < r.samples.size(); ++k) {
    const auto& q = r.samples[k];
    if (q.t_s + 1e-9 < next) continue;
    next += interval_s;
    const std::array<double, kStateColumns> v =
        StateColumnValues(q, motions ? r.wave_samples[k].motions : std::array<double, 6>{});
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
  // the track from 2 L before the execute (a long approach in waves would dwarf the circle)
  const size_t first = ApproachStart(r, 2.0);
  PlotSeries path{{}, {}, "midship track", "#c03", false};
  for (size_t i = first; i < r.samples.size(); ++i) {
    path.x.push_back(r.samples[i].y_m / L);
    path.y.push_back(r.samples[i].x_m / L);
  }
  traj.series.push_back(path);
  // ship outline (pointed bow, true scale) at 30 instants over the first 1.25 turns (later turns overlap)
  size_t last = r.samples.size();
  const double psi0 = r.samples[r.execute_index].psi_rad;
  for (size_t i = r.execute_index; i < r.samples.size(); ++i) {
    if (std::abs(r.samples[i].psi_rad - psi0) > 450 * kDeg) {
      last = i;
      break;
    }
  }
  const size_t stride = std::max<size_t>(1, (last - first) / 30);
  const double ox[] = {0.5, 0.35, -0.5, -0.5, 0.35}, oy[] = {0.0, 0.5, 0.5, -0.5, -0.5};
  for (size_t i = first; i < last; i += stride) {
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
    if (t.drift_distance_m && t.drift_direction_deg) {
      traj.notes.push_back(fmt::format("drift per turn {:.2f} L towards {:.0f} deg", *t.drift_distance_m / L,
                                       *t.drift_direction_deg));
    }
  }
  if (!Calm(r.waves)) {
    traj.notes.push_back(SeaLabel(r));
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

std::vector<PlotPanel> ComparisonPlot(const std::vector<const ManeuverReport*>& reports) {
  static constexpr const char* kColors[] = {"#222", "#c03", "#06c", "#093", "#c60", "#639", "#099", "#960"};
  PlotPanel p;
  p.x_label = "y / L (east), from the execute";
  p.y_label = "x / L (north), from the execute";
  p.equal_aspect = true;
  if (reports.empty()) return {p};
  const ManeuverReport& r0 = *reports.front();
  const std::string ship = r0.ship_name.substr(0, r0.ship_name.find(','));  // "S-175 container ship"
  p.title = fmt::format("{}: {:.0f} deg turn to {}, from the execute", ship, r0.spec.rudder_angle_rad / kDeg,
                        r0.spec.direction > 0 ? "starboard" : "port");
  for (size_t k = 0; k < reports.size(); ++k) {
    const ManeuverReport& r = *reports[k];
    const double L = r.lpp_m;
    const auto& e = r.samples[r.execute_index];
    PlotSeries track{{}, {}, SeaLabel(r), kColors[k % std::size(kColors)], false};
    // a point every 0.5 s of simulated time (a few metres of track at most): the figure stays small
    const size_t stride = std::max<size_t>(1, static_cast<size_t>(std::llround(0.5 / r.spec.dt_s)));
    for (size_t i = r.execute_index; i < r.samples.size(); i += stride) {
      track.x.push_back((r.samples[i].y_m - e.y_m) / L);
      track.y.push_back((r.samples[i].x_m - e.x_m) / L);
    }
    if (r.turning && r.turning->drift_distance_m && r.turning->drift_direction_deg) {
      // the scenario's name without the part the turns share ("s175_turning_35_head_07" -> "head_07")
      const size_t cut = r.scenario_name.rfind("_35_");
      const std::string name = cut == std::string::npos ? r.scenario_name : r.scenario_name.substr(cut + 4);
      p.notes.push_back(fmt::format("{}: drift/turn {:.2f} L to {:.0f} deg", name, *r.turning->drift_distance_m / L,
                                    *r.turning->drift_direction_deg));
    }
    p.series.push_back(std::move(track));
  }
  return {p};
}

int ManeuverMain(const ManeuverOptions& opt) {
  for (double t : opt.panel_snapshots_s) {
    if (!std::isfinite(t)) {
      std::fprintf(stderr, "shipsim maneuver: --panel-snapshots: expected finite times [s] after the execute\n");
      return 2;
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(opt.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "shipsim maneuver: cannot create %s: %s\n", opt.out_dir.c_str(), ec.message().c_str());
    return 1;
  }
  std::map<std::string, LoadedSeakeeping> databases;  // each database loaded once
  std::vector<ManeuverReport> reports;
  nlohmann::json all = nlohmann::json::array();
  std::string text;
  for (const std::string& file : opt.scenario_files) {
    const auto loaded = LoadScenarioAndShip(file, opt.ship_file);
    if (!loaded) return 2;
    const config::Scenario* sc = &loaded->scenario;
    const LoadedSeakeeping* sk = nullptr;
    if (!sc->hydro_database.empty()) {
      auto it = databases.find(sc->hydro_database);
      if (it == databases.end()) {
        auto db = LoadSeakeeping(*sc);
        if (!db) {
          std::fprintf(stderr, "%s\nshipsim maneuver: %s: cannot use its seakeeping.database\n", db.error().c_str(),
                       file.c_str());
          return 2;
        }
        it = databases.emplace(sc->hydro_database, std::move(*db)).first;
      }
      sk = &it->second;
    } else if (!Calm(sc->initial_waves)) {
      std::fprintf(stderr,
                   "shipsim maneuver: warning: %s has waves but no seakeeping.database: the waves exert no force\n",
                   file.c_str());
    }
    const bool live = sc->panel && !opt.no_panel;
    const std::string stem = (std::filesystem::path(opt.out_dir) / std::filesystem::path(file).stem()).string();
    if (!opt.panel_snapshots_s.empty() && !live) {
      std::fprintf(stderr, "shipsim maneuver: warning: --panel-snapshots: %s runs without the live panel solver: "
                   "no wave patterns\n", file.c_str());
    }
    auto report = live ? RunLiveManeuverScenario(*sc, loaded->model, sk,
                                                 [](const std::string& s) {
                                                   std::fprintf(stderr, "shipsim maneuver: %s\n", s.c_str());
                                                 },
                                                 opt.panel_snapshots_s, stem,
                                                 PanelCache{opt.no_panel_cache ? "" : DefaultPanelCacheDir()})
                       : RunManeuverScenario(*sc, loaded->model, sk);
    if (!report) {
      std::fprintf(stderr, "shipsim maneuver: %s\n", report.error().c_str());
      return 1;
    }
    const nlohmann::json j = ReportJson(*report);
    std::expected<void, std::string> written = WriteCsv(stem + ".csv", *report, sc->output_interval_s);
    if (written && !WriteJsonFile(stem + ".json", j)) written = std::unexpected(stem + ".json: cannot write");
    if (written) written = WritePlot(stem + ".svg", ManeuverPlot(*report));
    if (!written) {
      std::fprintf(stderr, "shipsim maneuver: %s\n", written.error().c_str());
      return 1;
    }
    all.push_back(j);
    text.append(ReportText(*report));
    text.append(fmt::format("wrote {}.csv, {}.json, {}.svg\n", stem, stem, stem));
    reports.push_back(std::move(*report));
  }
  if (!opt.compare_plot.empty()) {
    std::vector<const ManeuverReport*> turns;
    for (const auto& r : reports) {
      if (r.turning) turns.push_back(&r);
    }
    if (turns.empty()) {
      std::fprintf(stderr, "shipsim maneuver: --compare-plot: none of the scenarios is a turning circle\n");
      return 2;
    }
    const auto plot = ComparisonPlot(turns);
    for (const std::string& file : opt.compare_plot) {
      if (auto w = WritePlot(file, plot); !w) {
        std::fprintf(stderr, "shipsim maneuver: %s\n", w.error().c_str());
        return 1;
      }
      text.append(fmt::format("wrote {} ({} trajectories)\n", file, turns.size()));
    }
  }
  if (opt.json) {
    std::printf("%s\n", (all.size() == 1 ? all.front() : all).dump().c_str());
  } else {
    std::printf("%s", text.c_str());
  }
  return 0;
}

CommandHandler AddManeuverCommand(CLI::App* parent) {
  auto [c, opt] = NewCommand<ManeuverOptions>(parent,
      "maneuver", "Run a standard maneuver (turning circle, zig-zag) from a scenario file, in calm water or in the "
                  "scenario's waves (with its seakeeping database); print its indices, the drift per turn and the "
                  "IMO MSC.137(76) criteria; write CSV, JSON and an SVG trajectory plot");
  c->add_option("SCENARIO", opt->scenario_files, "scenario file(s) (config/scenarios/*.yaml), each run in turn")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--out", opt->out_dir, "output directory for <scenario>.csv/.json/.svg")->capture_default_str();
  c->add_flag("--json", opt->json,
              "print one JSON object (SI, suffix-named keys) on stdout instead of text; an array of them for "
              "several scenarios");
  c->add_option("--ship", opt->ship_file,
                 "run the scenario(s) on this ship file instead of the one they name (e.g. config/ships/"
                 "s175_sr108_derived.yaml beside s175.yaml: the spread between two data sets)")
      ->check(CLI::ExistingFile);
  c->add_flag("--no-panel", opt->no_panel,
              "scenarios with a seakeeping.panel section on their table model alone (the database), without the "
              "live panel solver");
  c->add_flag("--no-panel-cache", opt->no_panel_cache,
              "build the live panel solver's system (assembly, factorisation) without reading or keeping it in the "
              "cache ($SHIPSIM_CACHE_DIR, else ~/.cache/shipsim/panel)");
  c->add_option("--panel-snapshots", opt->panel_snapshots_s,
                "with the live panel coupling: the wave pattern round the ship (the panel solver's free surface: VTK "
                "and PNG, like the source paper's Fig. 3) at these times [s] after the scenario's execute time")
      ->delimiter(',');
  c->add_option("--compare-plot", opt->compare_plot,
                "also write the turning trajectories of all the scenarios on one figure (SVG, or PNG by extension), "
                "each from its execute; several files comma separated (a.svg,a.png: one run, both formats)")
      ->delimiter(',');
  return {c, [opt] { return ManeuverMain(*opt); }};
}

}  // namespace shipsim::tools

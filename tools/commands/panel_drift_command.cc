#include "tools/commands/panel_drift_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <variant>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config/config.h"
#include "rt_core/panel/free_decay.h"
#include "rt_core/panel/wave_response.h"
#include "tools/commands/panel_drift_setup.h"
#include "tools/commands/panel_wave_pattern.h"
#include "tools/output/plot.h"

namespace shipsim::tools {
namespace {

constexpr double kPi = std::numbers::pi;
const std::vector<std::string>& kModeNames = PanelDriftModeNames();

void Progress(const std::string& s) { std::fprintf(stderr, "shipsim panel drift: %s\n", s.c_str()); }

int Fail(int code, const std::string& msg) {
  std::fprintf(stderr, "shipsim panel drift: %s\n", msg.c_str());
  return code;
}

struct Case {
  double param = 0;        // ka or lambda/L
  double omega_radps = 0;
  panel::WaveResponseResult r;
  double wall_s = 0;
};


// The scales of one case: radiation alone in a rotation is per (xi / k)^2, as the motions are per k A, so the
// forces per rad^2 that RunWaveResponse gives are multiplied by k^2.
DriftSetup ForCase(const DriftSetup& s, double k_1pm) {
  DriftSetup c = s;
  if (s.radiation_mode >= 3) {
    c.force_scale /= k_1pm * k_1pm;
    c.moment_scale /= k_1pm * k_1pm;
  }
  return c;
}

// The nondimensional drift triple of a 6-vector of forces per A^2: (fx_nd, fy_nd, mz_nd) or (sigma_x, sigma_y,
// sigma_n).
nlohmann::json DriftNd(const DriftSetup& s, double fx, double fy, double mz) {
  if (s.ship)
    return {{"sigma_x", -fx / s.force_scale}, {"sigma_y", fy / s.force_scale}, {"sigma_n", mz / s.moment_scale}};
  return {{"fx_nd", fx / s.force_scale}, {"fy_nd", fy / s.force_scale}, {"mz_nd", mz / s.moment_scale}};
}

// Their names, in that order.
std::vector<std::string> DriftKeys(const DriftSetup& s) {
  return s.ship ? std::vector<std::string>{"sigma_x", "sigma_y", "sigma_n"}
                : std::vector<std::string>{"fx_nd", "fy_nd", "mz_nd"};
}

// Maruo's far field (force only: the yaw moment's cross term has no energy form): the first two of the triple.
nlohmann::json MaruoNd(const DriftSetup& s, double fx, double fy) {
  nlohmann::json j = DriftNd(s, fx, fy, 0.0);
  j.erase(DriftKeys(s)[2]);
  return j;
}

double Deg(std::complex<double> z) { return std::arg(z) * 180 / kPi; }

// A row's Maruo value of key k, NaN where there is none (--radiation: no incident wave).
double MaruoOf(const nlohmann::json& row, const std::string& k) {
  return row.contains("far_field_maruo") ? row.at("far_field_maruo").at(k).get<double>() : std::nan("");
}

// The near field against the far field of the same solution (zero speed only), on the contour nearest the body
// (half a wavelength out, or nearer where the beach starts before that), where its ring resolves the waves best and
// where the validation tests compare them: Maruo's form for a wave (the momentum flux for --radiation, which has no
// cross term), in the force component the far field carries most of, and near / far - 1. 3 % is the agreement
// that validates a run (issue #13); where it is not reached, docs/seakeeping.md says which to trust.
nlohmann::json NearFar(const DriftSetup& s, const nlohmann::json& j, bool radiation) {
  nlohmann::json n = {{"far_field", radiation ? "momentum_flux" : "maruo"}, {"component", nullptr}};
  const nlohmann::json& contours = j.at("far_field_contours");
  if (contours.empty()) return n;  // no ring between the body and the beach
  const nlohmann::json& c = contours.front();
  const nlohmann::json& ref = c.at(radiation ? "momentum_flux" : "maruo");
  const std::vector<std::string> keys = DriftKeys(s);
  std::string component;
  double far = 0;
  for (int i = 0; i < 2; ++i) {
    const double f = ref.at(keys[static_cast<std::size_t>(i)]).get<double>();
    if (std::isfinite(f) && std::abs(f) > std::abs(far)) {
      far = f;
      component = keys[static_cast<std::size_t>(i)];
    }
  }
  if (component.empty()) return n;  // none of it in the forces
  const double near = j.at(component).get<double>();
  const double rel = near / far - 1;  // < 0: the near field is the smaller in size
  n["component"] = component;
  n["near"] = near;
  n["far"] = far;
  n["wavelengths_out"] = c.at("wavelengths_out");
  n["distance_m"] = c.at("distance_m");
  n["ring_points_per_wavelength"] = c.at("ring_points_per_wavelength");
  n["relative_difference"] = rel;
  n["within_3_percent"] = std::abs(rel) <= 0.03;
  return n;
}

nlohmann::json CaseJson(const DriftSetup& s0, const PanelDriftOptions& o, const Case& c) {
  const panel::WaveResponseResult& r = c.r;
  const DriftSetup s = ForCase(s0, r.k_1pm);
  const bool radiation = s.radiation_mode >= 0;
  const panel::DriftTerms& d = r.drift;
  nlohmann::json j;
  if (s.ship) j["lambda_over_l"] = c.param;
  else j["ka"] = c.param;
  const nlohmann::json total = DriftNd(s, d.total(0), d.total(1), d.total(5));
  for (const auto& [k, v] : total.items()) j[k] = v;
  nlohmann::json terms = nlohmann::json::object();
  for (int i = 0; i < panel::DriftTerms::kCount; ++i)
    terms[panel::DriftTerms::Name(i)] = DriftNd(s, d[i](0), d[i](1), d[i](5));
  j["terms"] = terms;
  // the far field failed (no ring between the body and the beach): NaN, null in the JSON
  const double nan = r.far_field.ring < 0 ? std::nan("") : 0.0;
  nlohmann::json ff = DriftNd(s, r.far_field.fx_n + nan, r.far_field.fy_n + nan, r.far_field.mz_nm + nan);
  ff["ring"] = r.far_field.ring;
  ff["distance_m"] = r.far_field.mean_distance_m;
  j["far_field"] = ff;
  // Maruo's form on the same contour (an incident wave's: not with --radiation)
  if (!radiation) {
    const double nan_m = r.far_field_maruo.ring < 0 ? std::nan("") : 0.0;
    nlohmann::json fm = MaruoNd(s, r.far_field_maruo.fx_n + nan_m, r.far_field_maruo.fy_n + nan_m);
    fm["ring"] = r.far_field_maruo.ring;
    fm["scattered_power_w_per_m2"] = r.far_field_maruo.scattered_power_w;
    fm["dissipated_power_w_per_m2"] = r.far_field_maruo.dissipated_power_w;
    j["far_field_maruo"] = fm;
  }
  nlohmann::json contours = nlohmann::json::array();
  for (std::size_t i = 0; i < r.far_field_contours.size() && i < r.far_field_maruo_contours.size(); ++i) {
    const auto& [wl, f] = r.far_field_contours[i];
    const panel::MaruoDrift& m = r.far_field_maruo_contours[i].second;
    nlohmann::json row = {{"wavelengths_out", wl}, {"ring", f.ring}, {"distance_m", f.mean_distance_m},
                          {"ring_points_per_wavelength", f.ring_points_per_wavelength},
                          {"momentum_flux", DriftNd(s, f.fx_n, f.fy_n, f.mz_nm)}};
    if (!radiation) row["maruo"] = MaruoNd(s, m.fx_n, m.fy_n);
    contours.push_back(row);
  }
  j["far_field_contours"] = contours;
  if (s.speed_mps == 0) j["near_far"] = NearFar(s, j, radiation);
  j["drift_force"] = {{"fx_n_per_m2", d.total(0)}, {"fy_n_per_m2", d.total(1)}, {"fz_n_per_m2", d.total(2)},
                      {"mx_nm_per_m2", d.total(3)}, {"my_nm_per_m2", d.total(4)}, {"mz_nm_per_m2", d.total(5)},
                      {"moment_point_m", {s.ref.x(), s.ref.y(), s.ref.z()}}};
  if (radiation) {
    const std::string& mode = kModeNames[static_cast<std::size_t>(s.radiation_mode)];
    const bool rotation = s.radiation_mode >= 3;
    j["radiation"] = {
        {"mode", mode},
        {"normalised_per", rotation ? "(xi/k)^2, xi the rotation's amplitude [rad]" : "xi^2, xi the amplitude [m]"},
        {"force_per_unit_amplitude",
         [&] {
           nlohmann::json f = nlohmann::json::object();
           for (int i = 0; i < 6; ++i)
             f[kModeNames[static_cast<std::size_t>(i)]] = {{"amplitude", std::abs(r.excitation(i))},
                                                            {"phase_deg", Deg(r.excitation(i))}};
           return f;
         }()},
        {"force_units", rotation ? "N/rad, N m/rad" : "N/m, N m/m"}};
  } else {
    j["heading_deg"] = o.heading_deg;
  }
  j["omega_radps"] = r.omega_radps;
  j["k_1pm"] = r.k_1pm;
  j["wavelength_m"] = r.wavelength_m;
  j["period_s"] = 2 * kPi / r.omega_radps;  // the wave's
  if (o.froude_number != 0) {
    j["froude_number"] = o.froude_number;
    j["forward_speed_mps"] = s.speed_mps;
    j["encounter_omega_radps"] = r.encounter_omega_radps;
    j["encounter_period_s"] = r.period_s;
    j["tau"] = r.tau;
    j["near_critical_tau"] = r.near_critical_tau;
    j["short_wavelength_m"] = r.short_wavelength_m;
    j["speed_in_free_surface"] = !o.zero_speed_free_surface;
    j["courant_number_max"] = r.stability.courant_smallest_panel;
    j["courant_number_min"] = r.stability.courant_largest_panel;
    j["panel_froude_number_max"] = r.stability.panel_froude_smallest_panel;
    j["panel_froude_number_min"] = r.stability.panel_froude_largest_panel;
    j["periodicity_error"] = r.periodicity_error;
  }
  if (s.ship) {
    j["ka"] = r.k_1pm * s.beam_m / 2;  // k B/2, for orientation
    j["lpp_m"] = s.lc;
    j["beam_m"] = s.beam_m;
    j["waterline_length_m"] = s.waterline_length_m;
    j["roll_damping"] = {{"zeta", s.roll_zeta}, {"source", s.roll_zeta_source}, {"a44_inf_kgm2", s.a44_inf},
                         {"b44_nms_per_rad", s.b44}};
  } else {
    j["length_m"] = s.lc;
  }
  if (radiation) {
    // the motion is prescribed; the radiation force is under "radiation"
  } else if (s.free) {
    nlohmann::json m = nlohmann::json::object();
    for (int i = 0; i < 6; ++i) {
      const std::complex<double> q = r.motion(i);
      const double per = i < 3 ? 1.0 : r.k_1pm;  // rotations per k A
      m[kModeNames[static_cast<std::size_t>(i)]] = {{"amplitude", std::abs(q) / per},
                                                    {"phase_deg", Deg(q)},
                                                    {"per_m", std::abs(q)},
                                                    {"free", s.modes[static_cast<std::size_t>(i)]}};
    }
    j["motions"] = m;
  } else {
    nlohmann::json e = nlohmann::json::object();
    for (int i = 0; i < 6; ++i)
      e[kModeNames[static_cast<std::size_t>(i)]] = {{"amplitude_per_m", std::abs(r.excitation(i))},
                                                    {"phase_deg", Deg(r.excitation(i))},
                                                    {"froude_krylov_amplitude_per_m", std::abs(r.froude_krylov(i))},
                                                    {"froude_krylov_phase_deg", Deg(r.froude_krylov(i))}};
    j["excitation"] = e;  // N/m, N m/m
  }
  j["body"] = s.facts;
  const double analysis_s = o.analysis_periods * r.period_s;
  j["run"] = {{"n_body", r.n_body},
              {"n_fs", r.n_fs},
              {"dt_s", r.dt_s},
              {"steps_per_period", o.steps_per_period},
              {"deterministic", o.deterministic},
              {"delta_grad_by_parts", o.delta_grad_by_parts},
              {"periods", o.periods},
              {"ramp_periods", o.ramp_periods},
              {"ramp_s", r.ramp_s},
              {"analysis_periods", o.analysis_periods},
              {"analysis_start_s", r.analysis_start_s},
              {"analysis_end_s", r.analysis_start_s + analysis_s},
              {"drift_window_s", r.drift_window_s},
              {"free_surface_extent_m", r.fs_spec.outer_distance_m},
              {"free_surface_beach_m", r.fs_spec.beach_width_m},
              {"free_surface_panel_m", r.fs_spec.max_panel_m},
              {"assembly_s", r.timings.assembly_s},
              {"factor_s", r.timings.factor_s},
              {"operator_s", r.timings.operator_s},
              {"setup_s", r.setup_s},
              {"stepping_s", r.stepping_s},
              {"wall_s", c.wall_s}};
  return j;
}

}  // namespace

int PanelDriftMain(const PanelDriftOptions& opt) {
  const bool analytic = IsAnalyticBody(opt.body.body);
  // an unknown body or a missing file first: BuildPanelMesh names it
  PanelMeshOptions mo = opt.body;
  mo.no_free_surface = true;  // sized per frequency by RunWaveResponse
  if (!analytic) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(opt.body.body, ec)) {
      auto built = BuildPanelMesh(mo, {});
      if (!built) return Fail(built.error().exit_code, built.error().message);
    }
  }
  if (auto bad = CheckPanelDriftOptions(opt, analytic)) return Fail(2, *bad);

  auto built = BuildPanelBody(mo, Progress);
  if (!built) return built.error();
  const PanelMeshResult& body = *built;
  const double g = body.g_mps2;

  auto built_setup = BuildDriftSetup(opt, body, Progress);
  if (!built_setup) return Fail(built_setup.error().first, built_setup.error().second);
  const DriftSetup& s = *built_setup;

  if (opt.out_dir) {
    std::error_code ec;
    std::filesystem::create_directories(*opt.out_dir, ec);
    if (ec) return Fail(1, fmt::format("--out {}: cannot create it: {}", *opt.out_dir, ec.message()));
  }

  // ---- the runs ----
  const std::vector<double>& params = s.ship ? opt.lambda_over_l : opt.ka;
  std::vector<Case> cases;
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < params.size(); ++i) {
    Case c;
    c.param = params[i];
    // ka = omega^2 a / g; lambda = 2 pi g / omega^2
    c.omega_radps = s.ship ? std::sqrt(2 * kPi * g / (c.param * s.lc)) : std::sqrt(c.param * g / s.lc);
    panel::WaveResponseSettings w = DriftCaseSettings(s, opt, c.omega_radps, opt.heading_deg, s.speed_mps);

    const std::string head = fmt::format("{} {} ({}/{})", s.ship ? "lambda/L" : "ka", c.param, i + 1, params.size());
    int last_pct = -1;
    std::string last_stage;
    auto progress = [&](const char* stage, double f) {
      const int pct = static_cast<int>(f * 100);
      if (stage == last_stage && pct / 25 == last_pct / 25 && pct != 100) return;
      last_stage = stage;
      last_pct = pct;
      Progress(fmt::format("{}: {} {}%", head, stage, pct));
    };
    const auto t0 = std::chrono::steady_clock::now();
    auto r = panel::RunWaveResponse(body.body, w, progress);
    c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r) return Fail(1, fmt::format("{}: {}", head, r.error()));
    c.r = std::move(*r);
    const nlohmann::json row = CaseJson(s, opt, c);
    std::string line;  // the row's values (a missing far field is NaN in it)
    if (s.speed_mps != 0)
      line = fmt::format("encounter {:.4g} rad/s, tau {:.3g}{}: ", c.r.encounter_omega_radps, c.r.tau,
                         c.r.near_critical_tau ? " (near 1/4: no periodic solution, the result is not one)" : "");
    for (const std::string& k : DriftKeys(s)) {
      if (s.speed_mps != 0) {  // no far field at speed
        line.append(fmt::format("{} {:.4g}  ", k, row[k].get<double>()));
        continue;
      }
      line.append(fmt::format("{} {:.4g} (far field {:.4g}", k, row[k].get<double>(),
                              row["far_field"][k].get<double>()));
      if (row.contains("far_field_maruo") && row.at("far_field_maruo").contains(k))
        line.append(fmt::format(", Maruo {:.4g}", MaruoOf(row, k)));
      line.append(")  ");
    }
    Progress(fmt::format("{}: {}({} + {} panels, dt {:.4g} s; setup {:.1f} s, stepping {:.1f} s)", head, line,
                         c.r.n_body, c.r.n_fs, c.r.dt_s, c.r.setup_s, c.r.stepping_s));
    if (row.contains("near_far") && !row["near_far"]["component"].is_null() &&
        !row["near_far"]["within_3_percent"].get<bool>()) {
      const nlohmann::json& nf = row["near_far"];
      Progress(fmt::format("{}: warning: the near field's {} {:.4g} and the far field's ({}, {:.2g} wavelengths out) "
                           "{:.4g} differ by {:+.1f} %, "
                           "more than the 3 % that validates a run: refine the body and the free surface first "
                           "(docs/seakeeping.md, \"Convergence of the drift\"); on a hull with flat end faces in "
                           "motion the far field is the value to use (\"Flat end faces in motion\")",
                           head, nf["component"].get<std::string>(), nf["near"].get<double>(),
                           nf["far_field"].get<std::string>() == "maruo" ? "Maruo's form" : "momentum flux",
                           nf["wavelengths_out"].get<double>(), nf["far"].get<double>(),
                           100 * nf["relative_difference"].get<double>()));
    }
    if (s.speed_mps != 0 && c.r.stability.courant_smallest_panel > 0.6)
      Progress(fmt::format("{}: warning: Courant number {:.3g} on the smallest free-surface panels, above the 0.6 up "
                           "to which the march's stability was measured (docs/forward_speed.md; check it with "
                           "`shipsim panel spectrum`)", head, c.r.stability.courant_smallest_panel));
    rows.push_back(row);
    cases.push_back(std::move(c));
  }

  // ---- files ----
  if (opt.out_dir) {
    const std::string stem =
        (opt.radiation ? fmt::format("{}/{}_radiation_{}", *opt.out_dir, body.name, *opt.radiation)
                       : fmt::format("{}/{}_h{}", *opt.out_dir, body.name, opt.heading_deg)) +
        (s.speed_mps != 0 ? fmt::format("_fn{}", opt.froude_number) : std::string());
    const std::string pname = s.ship ? "lambda_over_l" : "ka";
    for (const Case& c : cases)  // the wave pattern of each case (the source paper's Fig. 3)
      WriteWavePattern(fmt::format("{}_{}{}", stem, s.ship ? "lol" : "ka", c.param), body, c.r,
                       fmt::format("{} {}{}", s.ship ? "lambda/L" : "ka", c.param,
                                   s.speed_mps != 0 ? fmt::format(", Fn {}", opt.froude_number) : std::string()),
                       Progress);
    const std::vector<std::string> keys = DriftKeys(s);
    {
      std::ofstream csv(stem + "_drift.csv");
      csv << "# shipsim panel drift " << opt.body.body
          << (opt.radiation ? " --radiation " + *opt.radiation + " (per xi^2, rotations per (xi/k)^2)"
                            : fmt::format(" --heading {}", opt.heading_deg))
          << (s.ship ? "; sigma_x = -Fx/(rho g A^2 B^2/L), sigma_y = Fy/(rho g A^2 B^2/L), sigma_n = Mz/(rho g A^2 B^2)"
                     : "; F/(rho g A^2 a), Mz/(rho g A^2 a^2)")
          << ", about G; terms of eq. (9) and the far field\n";
      csv << pname << ",omega_radps,term," << keys[0] << "," << keys[1] << "," << keys[2] << "\n";
      for (const auto& row : rows) {
        const double p = row[pname].get<double>();
        auto put = [&](const std::string& term, const nlohmann::json& v) {
          csv << fmt::format("{},{},{},{},{},{}\n", p, row["omega_radps"].get<double>(), term, v[keys[0]].get<double>(),
                             v[keys[1]].get<double>(), v[keys[2]].get<double>());
        };
        for (const auto& [term, v] : row["terms"].items()) put(term, v);
        put("far_field", row["far_field"]);
        if (row.contains("far_field_maruo")) {
          nlohmann::json m = row.at("far_field_maruo");
          m[keys[2]] = std::nan("");  // force only
          put("far_field_maruo", m);
        }
      }
    }
    {
      std::ofstream csv(stem + "_drift_history.csv");
      csv << "# running mean of the total drift over " << "the drift window, per A^2, nondimensional as " << keys[0]
          << "..\n";
      csv << pname << ",time_s,t_over_period," << keys[0] << "," << keys[1] << "," << keys[2] << "\n";
      for (const auto& c : cases) {
        const DriftSetup sc = ForCase(s, c.r.k_1pm);
        for (std::size_t k = 0; k < c.r.time_s.size(); ++k) {
          const nlohmann::json v = DriftNd(sc, c.r.drift_fx[k], c.r.drift_fy[k], c.r.drift_mz[k]);
          csv << fmt::format("{},{},{},{},{},{}\n", c.param, c.r.time_s[k], c.r.time_s[k] / c.r.period_s,
                             v[keys[0]].get<double>(), v[keys[1]].get<double>(), v[keys[2]].get<double>());
        }
      }
    }
    static const std::vector<std::string> colours = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                                     "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
    std::vector<PlotPanel> panels;
    for (int q = 0; q < 3; ++q) {
      PlotPanel p{fmt::format("{}, {}: running mean of the drift ({} window)", body.name,
                              opt.radiation ? "radiation alone in " + *opt.radiation
                                            : fmt::format("heading {} deg", opt.heading_deg),
                              "one-period"),
                  "t / T", keys[static_cast<std::size_t>(q)], {}, {}, {}, false};
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        PlotSeries ser{{}, {}, fmt::format("{} {}", pname, c.param), colours[i % colours.size()]};
        const DriftSetup sc = ForCase(s, c.r.k_1pm);
        for (std::size_t k = 0; k < c.r.time_s.size(); ++k) {
          const nlohmann::json v = DriftNd(sc, c.r.drift_fx[k], c.r.drift_fy[k], c.r.drift_mz[k]);
          ser.x.push_back(c.r.time_s[k] / c.r.period_s);
          ser.y.push_back(v[keys[static_cast<std::size_t>(q)]].get<double>());
        }
        if (!ser.x.empty()) p.series.push_back(ser);
      }
      if (!cases.empty())
        p.notes.push_back(fmt::format("analysis window: the last {} of {} periods (ramp {})", opt.analysis_periods,
                                      opt.periods, opt.ramp_periods));
      if (!p.series.empty()) panels.push_back(p);
    }
    if (!panels.empty())
      if (auto wr = WritePlot(stem + "_drift_history.svg", panels); !wr) return Fail(1, wr.error());
    Progress("wrote " + stem + "_drift.csv, " + stem + "_drift_history.csv and .svg");
  }

  if (opt.json) {
    std::printf("%s\n", rows.dump(2).c_str());
  } else {
    const std::string what =
        opt.radiation
            ? fmt::format("radiation alone in {} (no waves; per xi^2, rotations per (xi/k)^2)", *opt.radiation)
            : fmt::format("heading {} deg, {}", opt.heading_deg, s.free ? "free" : "fixed");
    std::printf("# %s, %s; %s\n", body.title.c_str(), what.c_str(),
                s.ship ? "sigma_x = -Fx/(rho g A^2 B^2/L), sigma_y = Fy/(..), sigma_n = Mz/(rho g A^2 B^2)"
                       : "F/(rho g A^2 a), Mz/(rho g A^2 a^2)");
    const std::vector<std::string> keys = DriftKeys(s);
    std::printf("%10s %12s %12s %12s %12s %12s %12s %12s %12s\n", s.ship ? "lambda/L" : "ka", keys[0].c_str(),
                keys[1].c_str(), keys[2].c_str(), ("ff_" + keys[0]).c_str(), ("ff_" + keys[1]).c_str(),
                ("ff_" + keys[2]).c_str(), ("maruo_" + keys[0]).c_str(), ("maruo_" + keys[1]).c_str());
    for (const auto& r : rows)
      std::printf("%10.4g %12.5g %12.5g %12.5g %12.5g %12.5g %12.5g %12.5g %12.5g\n",
                  r[s.ship ? "lambda_over_l" : "ka"].get<double>(), r[keys[0]].get<double>(),
                  r[keys[1]].get<double>(), r[keys[2]].get<double>(), r["far_field"][keys[0]].get<double>(),
                  r["far_field"][keys[1]].get<double>(), r["far_field"][keys[2]].get<double>(),
                  MaruoOf(r, keys[0]), MaruoOf(r, keys[1]));
  }
  return 0;
}

CommandHandler AddPanelDriftCommand(CLI::App* panel) {
  auto [c, opt] = NewCommand<PanelDriftOptions>(panel,
      "drift",
      "Mean wave drift force and yaw moment at zero or forward speed (--froude-number) in the time-domain Rankine "
      "panel solver: direct pressure "
      "integration (the source paper's eq. 9, its terms apart) and the far-field momentum flux, with the RAOs of a "
      "free body. Analytic bodies: --ka, F/(rho g A^2 a), Mz/(rho g A^2 a^2), fixed unless --free. Ship files: "
      "--lambda-over-l, sigma_x = -Fx/(rho g A^2 B^2/L) (added resistance > 0), sigma_y = Fy/(rho g A^2 B^2/L), "
      "sigma_n = Mz/(rho g A^2 B^2) (y to port, z up, about G), the ship free in 6 DOF with a linear viscous roll "
      "damping B44 = 2 zeta sqrt(C44 (I44 + A44_inf)), zeta the ship file's mmg.roll.viscous_damping_ratio. Motions: "
      "translations per A, rotations per kA. Progress on stderr");
  AddPanelBodyOptions(c, &opt->body);
  c->add_option("--ka", opt->ka, "analytic bodies: ka = omega^2 a / g, comma separated (a: radius, or half-beam)")
      ->delimiter(',');
  c->add_option("--lambda-over-l", opt->lambda_over_l, "ship files: wavelength / Lpp, comma separated")
      ->delimiter(',');
  c->add_option("--heading", opt->heading_deg,
                "wave heading relative to the body [deg]: 180 head seas, 90 beam seas from starboard, 0 following "
                "(= the direction the waves travel to, ccw from +x: Capytaine's beta)")
      ->capture_default_str();
  c->add_flag("--free", opt->free, "analytic bodies: float freely in the modes of --dof (default: held fixed)");
  c->add_flag("--fixed", opt->fixed, "ship files: hold the ship fixed (diffraction only; default: free)");
  c->add_option("--dof", opt->dof,
                "free modes, comma separated (surge,sway,heave,roll,pitch,yaw; default: analytic surge,sway,heave, "
                "ship all six)")
      ->delimiter(',');
  c->add_option("--gyration", opt->gyration_m,
                "radii of gyration about G kxx,kyy,kzz [m] (default for ships: the ship file's kxx, kzz, kzz)")
      ->delimiter(',')
      ->expected(3);
  c->add_option("--roll-damping-ratio", opt->roll_damping_ratio,
                "viscous roll damping as a fraction of critical, B44 = 2 zeta sqrt(C44 (I44 + A44_inf)) (default: "
                "the ship file's mmg.roll.viscous_damping_ratio; analytic bodies 0)");
  c->add_option("--radiation", opt->radiation,
                "radiation alone: oscillate the body in this mode (surge, sway, heave, roll, pitch, yaw) with no "
                "incident wave; the drift is then the radiated waves' own and the far field their momentum flux (no "
                "Maruo form), per xi^2 (rotations per (xi/k)^2), nondimensional as above: a check of eq. (9)'s "
                "motion terms (docs/seakeeping.md); --heading is unused");
  c->add_flag("--json", opt->json,
              "stdout: a JSON array, one object per ka / lambda/L: ka, fx_nd, fy_nd, mz_nd (or lambda_over_l, "
              "sigma_x, sigma_y, sigma_n), terms, far_field, motions (free) or excitation (fixed), run");
  c->add_option("--out", opt->out_dir,
                "write <body>_h<heading>_drift.csv (terms, far field), _drift_history.csv and .svg here "
                "(<body>_radiation_<mode>_... with --radiation)");
  const std::string g = "Time domain (ships' defaults, in brackets, keep a ship run near 4,500 panels and a minute "
                        "per wavelength)";
  auto* ppw = c->add_option("--panels-per-wavelength", opt->panels_per_wavelength,
                            "free-surface panels per wavelength [ships 12]")
                  ->capture_default_str()->group(g);
  c->add_option("--steps-per-period", opt->steps_per_period, "time steps per wave period")
      ->capture_default_str()->group(g);
  auto* periods = c->add_option("--periods", opt->periods, "wave periods simulated [ships 16]")
                      ->capture_default_str()->group(g);
  auto* ramp = c->add_option("--ramp-periods", opt->ramp_periods, "smooth start of the incident wave [ships 4]")
                   ->capture_default_str()->group(g);
  auto* analysis = c->add_option("--analysis-periods", opt->analysis_periods,
                                 "last periods analysed (RAOs, mean drift) [ships 6]")
                       ->capture_default_str()->group(g);
  auto* domain = c->add_option("--domain-wavelengths", opt->domain_wavelengths,
                               "free surface from the waterline out, in wavelengths [ships 3, at speed 2]")
                     ->capture_default_str()->group(g);
  c->add_option("--min-domain", opt->min_domain_m,
                "... and at least this [m] (default: 6 a for analytic bodies, 1.2 Lpp for ships)")
      ->group(g);
  auto* beach = c->add_option("--beach-wavelengths", opt->beach_wavelengths,
                              "numerical beach width, in wavelengths [ships 1.5, at speed 1]")
                    ->capture_default_str()->group(g);
  c->add_option("--beach-strength", opt->beach_strength, "beach damping at its outer edge / omega")
      ->capture_default_str()->group(g);
  c->add_option("--max-fs-panel", opt->max_fs_panel_m, "free-surface panels no larger than this [m]")->group(g);
  c->add_option("--far-field-wavelengths", opt->far_field_wavelengths,
                "the far-field control contour's distance from the waterline, in wavelengths (kept out of the beach)")
      ->capture_default_str()->group(g);
  c->add_option("--solve-mode", opt->solve_mode, "operator (A^-1 R formed once) | lu (substitution per step)")
      ->capture_default_str()->group(g);
  c->add_option("--froude-number", opt->froude_number,
                "forward speed U / sqrt(g L) (L: the ship's Lpp, the waterline length of the other bodies; negative: "
                "astern); the waves are met at the encounter frequency, the far-field checks are left out")
      ->capture_default_str();
  c->add_flag("--delta-grad-by-parts", opt->delta_grad_by_parts,
              "eq. (9)'s delta . grad Phi_t term with the disturbance's tangential derivative integrated by parts on "
              "each flat panel (edge values of Phi_t instead of its fitted tangential gradient): a check of the "
              "gradient fit's share of the drift (docs/seakeeping.md)");
  c->add_flag("--zero-speed-free-surface", opt->zero_speed_free_surface,
              "with --froude-number: keep the zero-speed free-surface conditions (speed in the body condition's "
              "m-terms, the pressure and the forces only, as strip theory)");
  auto* ppsw = c->add_option("--panels-per-short-wavelength", opt->panels_per_short_wavelength,
                             "at speed: free-surface panels per wavelength of the shortest wave the ship makes (0: "
                             "not sized to it) [ships 2]")
                   ->capture_default_str()->group(g);
  AddDownstreamOptions(c, opt.get(), g);
  c->add_flag("--deterministic", opt->deterministic,
              "the same bits on every CPU: the factorisation and products in fixed-order kernels instead of OpenBLAS "
              "(slower set-up: docs/seakeeping.md, \"Determinism across CPUs\")")
      ->group(g);
  // A ship at the analytic bodies' settings would take ~13,000 panels (6 GB, 10 min) per wavelength: lighter
  // defaults for ship files, each overridden by its flag (the hull at --panels 40: 820 panels; `panel mesh`'s 60
  // gives the 1,830 of the Capytaine data at about three times the cost).
  // At speed a ship's defaults are the S-175 study's base settings (docs/forward_speed.md: its result moved by < 1 %
  // from them over the free surface's panel size and extent): 2 panels per shortest wavelength, 2 wavelengths out
  // with a 1-wavelength beach.
  return {c, [opt, ppw, periods, ramp, analysis, domain, beach, ppsw] {
            PanelDriftOptions o = *opt;
            if (!IsAnalyticBody(o.body.body)) {
              if (!o.body.panels && !o.body.n_length && !o.body.n_girth) o.body.panels = 40;
              if (ppw->count() == 0) o.panels_per_wavelength = 12;
              if (periods->count() == 0) o.periods = 16;
              if (ramp->count() == 0) o.ramp_periods = 4;
              if (analysis->count() == 0) o.analysis_periods = 6;
              if (domain->count() == 0) o.domain_wavelengths = 3;
              if (beach->count() == 0) o.beach_wavelengths = 1.5;
              if (o.froude_number != 0) {
                if (ppsw->count() == 0) o.panels_per_short_wavelength = 2;
                if (domain->count() == 0) o.domain_wavelengths = 2;
                if (beach->count() == 0) o.beach_wavelengths = 1;
              }
            }
            return PanelDriftMain(o);
          }};
}

}  // namespace shipsim::tools

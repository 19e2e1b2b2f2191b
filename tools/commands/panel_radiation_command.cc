#include "tools/commands/panel_radiation_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rt_core/panel/radiation.h"
#include "rt_core/panel/spline_gradient.h"
#include "tools/output/plot.h"
#include "tools/output/png_render.h"
#include "tools/output/vtk_writer.h"

namespace shipsim::tools {

namespace {

const std::map<std::string, int> kModes = {{"surge", 0}, {"sway", 1}, {"heave", 2},
                                           {"roll", 3},  {"pitch", 4}, {"yaw", 5}};

void Progress(const std::string& s) { std::fprintf(stderr, "shipsim panel radiation: %s\n", s.c_str()); }

int Fail(int code, const std::string& msg) {
  std::fprintf(stderr, "shipsim panel radiation: %s\n", msg.c_str());
  return code;
}

struct Reference {
  std::vector<double> ka, a, b;
};

// ka,A_nd,B_nd (header and '#' lines skipped; an empty B column allowed)
std::expected<Reference, std::string> ReadReference(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::unexpected(fmt::format("--reference {}: cannot open", path));
  Reference r;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#' || line.find_first_of("0123456789") != 0) continue;
    std::stringstream ss(line);
    std::string c0, c1, c2;
    std::getline(ss, c0, ',');
    std::getline(ss, c1, ',');
    std::getline(ss, c2, ',');
    try {
      r.ka.push_back(std::stod(c0));
      r.a.push_back(std::stod(c1));
      r.b.push_back(c2.empty() ? std::nan("") : std::stod(c2));
    } catch (const std::exception&) {
      return std::unexpected(fmt::format("{}:{}: expected ka,A_nd,B_nd numbers, got \"{}\"", path, n, line));
    }
  }
  if (r.ka.empty()) return std::unexpected(fmt::format("{}: no ka,A_nd,B_nd rows", path));
  return r;
}

// Linear interpolation in the reference table, NaN outside it.
double Interp(const std::vector<double>& x, const std::vector<double>& y, double v) {
  for (std::size_t k = 0; k + 1 < x.size(); ++k)
    if (v >= x[k] && v <= x[k + 1]) return y[k] + (y[k + 1] - y[k]) * (v - x[k]) / (x[k + 1] - x[k]);
  return std::nan("");
}

// The volume the nondimensional values divide by: the smooth body's exact volume for the analytic bodies (Hulme's
// rho (2/3) pi a^3 for the hemisphere), the mesh's for ships.
double ReferenceVolume(const PanelMeshResult& r) {
  if (r.reference.is_object() && r.reference.contains("volume_m3")) return r.reference["volume_m3"].get<double>();
  return r.hydrostatics.volume_m3;
}

const char* const kModeNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

panel::RadiationSettings Settings(const PanelRadiationOptions& opt, int mode, double ka, double a,
                                  const PanelMeshResult& body) {
  panel::RadiationSettings s;
  s.mode = mode;
  s.ka = ka;
  s.length_m = a;
  s.volume_m3 = ReferenceVolume(body);
  s.rho_kgpm3 = body.rho_kgpm3;
  s.g_mps2 = body.g_mps2;
  s.panels_per_wavelength = opt.panels_per_wavelength;
  s.steps_per_period = opt.steps_per_period;
  s.periods = opt.periods;
  s.ramp_periods = opt.ramp_periods;
  s.analysis_periods = opt.analysis_periods;
  s.domain_wavelengths = opt.domain_wavelengths;
  s.beach_wavelengths = opt.beach_wavelengths;
  s.beach_strength = opt.beach_strength;
  s.system.mode = opt.solve_mode == "lu" ? panel::SolveMode::kLu : panel::SolveMode::kOperator;
  s.forward_speed_mps = opt.froude_number * std::sqrt(body.g_mps2 * FroudeLength(body));
  s.speed_in_free_surface = !opt.zero_speed_free_surface;
  return s;
}

// Checks shared by `radiation` and `convergence`; empty when fine.
std::optional<std::string> CheckOptions(const PanelRadiationOptions& opt) {
  if (!kModes.contains(opt.mode)) return fmt::format("--mode {}: expected surge, sway, heave, roll, pitch or yaw", opt.mode);
  if (opt.ka.empty()) return "--ka: give at least one ka (e.g. --ka 0.5,1,2)";
  for (double ka : opt.ka)
    if (!(std::isfinite(ka) && ka > 0 && ka <= 20)) return fmt::format("--ka {}: expected 0 < ka <= 20", ka);
  if (!(opt.panels_per_wavelength >= 4)) return "--panels-per-wavelength: at least 4";
  if (opt.steps_per_period < 8) return "--steps-per-period: at least 8";
  if (opt.analysis_periods < 1 || opt.ramp_periods < 0 || opt.ramp_periods + opt.analysis_periods > opt.periods)
    return "--periods must cover --ramp-periods and --analysis-periods";
  if (!(opt.beach_wavelengths > 0 && opt.domain_wavelengths > opt.beach_wavelengths))
    return "--domain-wavelengths must exceed --beach-wavelengths (> 0)";
  if (opt.solve_mode != "operator" && opt.solve_mode != "lu")
    return fmt::format("--solve-mode {}: expected operator or lu", opt.solve_mode);
  if (!(std::isfinite(opt.froude_number) && std::abs(opt.froude_number) <= 1.0))
    return fmt::format("--froude-number {}: expected -1 <= Fn <= 1 (negative: astern)", opt.froude_number);
  if (opt.zero_speed_free_surface && opt.froude_number == 0)
    return "--zero-speed-free-surface: only with a --froude-number other than 0";
  return std::nullopt;
}

// One ka with progress lines on stderr.
std::expected<panel::RadiationResult, std::string> RunOne(const panel::Mesh& body, const panel::RadiationSettings& s,
                                                          const std::string& head) {
  int last_pct = -1;
  std::string last_stage;
  auto progress = [&](const char* stage, double f) {
    const int pct = static_cast<int>(f * 100);
    if (stage == last_stage && pct / 25 == last_pct / 25 && pct != 100) return;
    last_stage = stage;
    last_pct = pct;
    Progress(fmt::format("{}: {} {}%", head, stage, pct));
  };
  auto r = panel::RunRadiation(body, s, progress);
  if (!r) return std::unexpected(fmt::format("{}: {}", head, r.error()));
  Progress(fmt::format("{}: A' {:.4f}  B' {:.4f}  ({} + {} panels, dt {:.4g} s; assembly {:.1f} s, LU {:.1f} s, "
                       "operator {:.1f} s, {} steps {:.1f} s)",
                       head, r->added_mass_nd, r->damping_nd, r->n_body, r->n_fs, r->dt_s, r->timings.assembly_s,
                       r->timings.factor_s, r->timings.operator_s, r->time_s.size(), r->stepping_s));
  return r;
}

std::vector<double> ToStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// The last state of one ka as VTK (body and free surface in one file) and a PNG of the wave elevation.
void WriteFields(const std::string& stem, const PanelMeshResult& body, const panel::RadiationResult& r) {
  const panel::Mesh& fs = r.free_surface;
  std::vector<VtkField> bf = GeometryFields(body.body), ff = GeometryFields(fs);
  bf.push_back({"potential_m2ps", ToStd(r.body_phi), 1});
  bf.push_back({"phi_t_m2ps2", ToStd(r.body_phi_t), 1});
  bf.push_back({"pressure_pa", ToStd(-body.rho_kgpm3 * r.body_phi_t), 1});
  ff.push_back({"elevation_m", ToStd(r.fs_elevation), 1});
  ff.push_back({"potential_m2ps", ToStd(r.fs_phi), 1});
  // fluid velocity on z = 0: the horizontal components from the B-spline gradient of phi, phi_z from the solve
  if (auto grad = panel::SplineGradient::Build(fs)) {
    Eigen::VectorXd dx(fs.size()), dy(fs.size());
    if (grad->Apply(r.fs_phi, dx, dy)) {
      std::vector<double> v;
      for (int i = 0; i < fs.size(); ++i) v.insert(v.end(), {dx(i), dy(i), r.fs_phi_z(i)});
      ff.push_back({"velocity_mps", v, 3});
    }
  } else {
    Progress("warning: no velocity field: " + grad.error());
  }
  std::vector<VtkPart> parts = {{&body.body, bf}, {&fs, ff}};
  if (auto w = WriteVtk(stem + "_fields.vtp", parts, VtkFormat::kXml,
                        fmt::format("shipsim panel radiation, ka {}, t = {:.3f} s", r.ka, r.time_s.back()));
      !w) {
    Progress("warning: " + w.error());
  }
  RenderLayer lb, lf;
  lb.mesh = &body.body;
  lf.mesh = &fs;
  lf.edges = false;
  lf.scalar = ToStd(r.fs_elevation);
  RenderOptions ro;
  ro.title = fmt::format("{}: wave elevation of the radiated waves, ka {}", body.name, r.ka);
  ro.subtitle = fmt::format("t = {:.2f} s, {} + {} panels", r.time_s.back(), r.n_body, r.n_fs);
  ro.scalar_label = "elevation [m]";
  ro.elevation_deg = 35;
  if (auto w = RenderPng(stem + "_elevation.png", {lf, lb}, ro); !w) Progress("warning: " + w.error());
}

}  // namespace

int PanelRadiationMain(const PanelRadiationOptions& opt) {
  if (auto bad = CheckOptions(opt)) return Fail(2, *bad);
  const int mode = kModes.at(opt.mode);
  std::optional<Reference> ref;
  if (opt.reference_csv) {
    auto r = ReadReference(*opt.reference_csv);
    if (!r) return Fail(2, r.error());
    ref = std::move(*r);
  }
  PanelMeshOptions mo = opt.body;
  mo.no_free_surface = true;  // sized per frequency below
  auto built = BuildPanelBody(mo, Progress);
  if (!built) return built.error();
  const PanelMeshResult& body = *built;
  const double a = CharacteristicLength(body);
  if (opt.froude_number != 0 && !(FroudeLength(body) > 0))
    return Fail(2, "--froude-number: the body has no waterline to take the Froude number's length from");
  if (opt.froude_number != 0 && ref) Progress("note: --reference is a zero-speed table: not compared at speed");
  if (opt.out_dir) {
    std::error_code ec;
    std::filesystem::create_directories(*opt.out_dir, ec);
    if (ec) return Fail(1, fmt::format("cannot create {}: {}", *opt.out_dir, ec.message()));
  }

  nlohmann::json rows = nlohmann::json::array();
  std::vector<panel::RadiationResult> results;
  for (std::size_t i = 0; i < opt.ka.size(); ++i) {
    const panel::RadiationSettings s = Settings(opt, mode, opt.ka[i], a, body);
    auto r = RunOne(body.body, s, fmt::format("ka {} ({}/{})", s.ka, i + 1, opt.ka.size()));
    if (!r) return Fail(2, r.error());
    nlohmann::json row = {{"ka", r->ka},
                          {"added_mass_nd", r->added_mass_nd},
                          {"damping_nd", r->damping_nd},
                          {"omega_radps", r->omega_radps},
                          {"wavelength_m", r->wavelength_m},
                          {"added_mass", r->added_mass},
                          {"damping", r->damping},
                          {"added_mass_infinite_frequency_nd", r->a_inf_nd},
                          {"mode", opt.mode},
                          {"length_m", a},
                          {"volume_m3", ReferenceVolume(body)},
                          {"n_body", r->n_body},
                          {"n_free_surface", r->n_fs},
                          {"dt_s", r->dt_s},
                          {"free_surface_extent_m", r->fs_outer_m},
                          {"free_surface_panel_m", r->fs_panel_m},
                          {"periodicity_error", r->periodicity_error}};
    if (opt.froude_number != 0) {
      const double rho_v = body.rho_kgpm3 * ReferenceVolume(body);
      nlohmann::json am, bm, amd, bmd;
      for (int j = 0; j < 6; ++j) {
        const double sc = rho_v * std::pow(a, (j >= 3 ? 1 : 0) + (mode >= 3 ? 1 : 0));
        am[kModeNames[j]] = r->added_mass_column(j);
        bm[kModeNames[j]] = r->damping_column(j);
        amd[kModeNames[j]] = r->added_mass_column(j) / sc;
        bmd[kModeNames[j]] = r->damping_column(j) / (sc * r->omega_radps);
      }
      const double l = FroudeLength(body);
      row["froude_number"] = opt.froude_number;
      row["froude_length_m"] = l;
      row["forward_speed_mps"] = opt.froude_number * std::sqrt(body.g_mps2 * l);
      row["tau"] = r->tau;
      row["near_critical_tau"] = r->near_critical_tau;
      if (r->near_critical_tau)
        Progress(fmt::format("warning: ka {}: tau = U omega / g = {:.3f} is within 0.05 of 1/4: the waves sent "
                             "upstream travel at the body's speed and pile up, the linear problem has no periodic "
                             "solution, and these coefficients are not meaningful",
                             r->ka, r->tau));
      row["speed_in_free_surface"] = !opt.zero_speed_free_surface;
      row["added_mass_column"] = am;
      row["damping_column"] = bm;
      row["added_mass_column_nd"] = amd;
      row["damping_column_nd"] = bmd;
      row["courant_number_max"] = r->stability.courant_smallest_panel;
      row["courant_number_min"] = r->stability.courant_largest_panel;
      row["panel_froude_number_max"] = r->stability.panel_froude_smallest_panel;
      row["panel_froude_number_min"] = r->stability.panel_froude_largest_panel;
    }
    if (ref && opt.froude_number == 0) {  // the references are zero-speed tables
      row["reference_added_mass_nd"] = Interp(ref->ka, ref->a, r->ka);
      row["reference_damping_nd"] = Interp(ref->ka, ref->b, r->ka);
    }
    rows.push_back(row);
    results.push_back(std::move(*r));
  }

  if (opt.out_dir) {
    const std::string stem = fmt::format("{}/{}_{}", *opt.out_dir, body.name, opt.mode);
    {
      std::ofstream csv(stem + "_radiation.csv");
      csv << "# shipsim panel radiation " << body.name << " --mode " << opt.mode << "; A' = A/(rho V), B' = B/(rho V "
          << "omega), ka = omega^2 a/g, a = " << a << " m, V = " << ReferenceVolume(body) << " m^3\n";
      csv << "ka,omega_radps,added_mass_nd,damping_nd,added_mass,damping,n_body,n_free_surface,dt_s\n";
      for (const auto& r : results)
        csv << fmt::format("{},{},{},{},{},{},{},{},{}\n", r.ka, r.omega_radps, r.added_mass_nd, r.damping_nd,
                           r.added_mass, r.damping, r.n_body, r.n_fs, r.dt_s);
    }
    {
      std::ofstream csv(stem + "_force.csv");
      csv << "ka,time_s,force\n";
      for (const auto& r : results)
        for (std::size_t k = 0; k < r.time_s.size(); ++k) csv << fmt::format("{},{},{}\n", r.ka, r.time_s[k], r.force[k]);
    }
    PlotSeries sa{{}, {}, "A' panel solver", "#1f77b4"}, sb{{}, {}, "B' panel solver", "#d62728"};
    for (const auto& r : results) {
      sa.x.push_back(r.ka), sa.y.push_back(r.added_mass_nd);
      sb.x.push_back(r.ka), sb.y.push_back(r.damping_nd);
    }
    PlotPanel pa{fmt::format("{} {}: added mass", body.name, opt.mode), "ka", "A / (rho V)", {sa}, {}, {}, false};
    PlotPanel pb{fmt::format("{} {}: radiation damping", body.name, opt.mode), "ka", "B / (rho V omega)", {sb}, {}, {},
             false};
    if (ref) {
      PlotSeries ra{ref->ka, ref->a, "reference", "#555555", true}, rb{{}, {}, "reference", "#555555", true};
      for (std::size_t k = 0; k < ref->ka.size(); ++k)
        if (!std::isnan(ref->b[k])) rb.x.push_back(ref->ka[k]), rb.y.push_back(ref->b[k]);
      pa.series.push_back(ra);
      pb.series.push_back(rb);
    }
    if (auto w = WritePlot(stem + "_radiation.svg", {pa, pb}); !w) return Fail(1, w.error());
    for (const auto& r : results) WriteFields(fmt::format("{}_ka{}", stem, r.ka), body, r);
    Progress("wrote " + stem + "_radiation.{csv,svg}, " + stem + "_force.csv and per ka " + stem +
             "_ka<ka>_fields.vtp (ParaView), _elevation.png");
  }

  if (opt.json) {
    std::printf("%s\n", rows.dump(2).c_str());
  } else {
    std::printf("%8s %12s %12s\n", "ka", "A'", "B'");
    for (const auto& r : rows)
      std::printf("%8.3f %12.5f %12.5f\n", r["ka"].get<double>(), r["added_mass_nd"].get<double>(),
                  r["damping_nd"].get<double>());
  }
  return 0;
}

int PanelConvergenceMain(const PanelRadiationOptions& base) {
  if (auto bad = CheckOptions(base)) return Fail(2, *bad);
  if (base.ka.size() != 1) return Fail(2, "--ka: the convergence study takes one ka");
  if (base.body.body != "hemisphere") return Fail(2, "the convergence study is for the hemisphere (BODY hemisphere)");
  const int mode = kModes.at(base.mode);
  const double ka = base.ka[0];
  std::optional<Reference> ref;
  if (base.reference_csv) {
    auto r = ReadReference(*base.reference_csv);
    if (!r) return Fail(2, r.error());
    ref = std::move(*r);
  }
  const double ref_a = ref ? Interp(ref->ka, ref->a, ka) : std::nan(""), ref_b = ref ? Interp(ref->ka, ref->b, ka) : std::nan("");
  struct Run {
    std::string study;
    double value;
    PanelRadiationOptions opt;
  };
  std::vector<Run> runs;
  for (int n : {16, 24, 32, 48}) {
    Run r{"body panels around (n_azimuth; n_polar = 3 n_azimuth / 8)", static_cast<double>(n), base};
    r.opt.body.n_azimuth = n;
    r.opt.body.n_polar = 3 * n / 8;
    runs.push_back(r);
  }
  for (double ppw : {10.0, 15.0, 20.0, 30.0}) {
    Run r{"free-surface panels per wavelength", ppw, base};
    r.opt.panels_per_wavelength = ppw;
    runs.push_back(r);
  }
  for (double dom : {3.0, 4.0, 5.0, 6.0}) {
    Run r{"free-surface extent [wavelengths] (beach 2 of them)", dom, base};
    r.opt.domain_wavelengths = dom;
    r.opt.beach_wavelengths = 2.0;
    runs.push_back(r);
  }
  for (int spp : {20, 30, 40, 80}) {
    Run r{"time steps per period", static_cast<double>(spp), base};
    r.opt.steps_per_period = spp;
    runs.push_back(r);
  }
  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, std::pair<PlotSeries, PlotSeries>> plots;
  std::vector<std::string> order;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& run = runs[i];
    auto built = BuildPanelMesh([&] { PanelMeshOptions m = run.opt.body; m.no_free_surface = true; return m; }(),
                                [](const std::string&) {});
    if (!built) return Fail(built.error().exit_code, built.error().message);
    const double a = CharacteristicLength(*built);
    const panel::RadiationSettings s = Settings(run.opt, mode, ka, a, *built);
    auto r = RunOne(built->body, s, fmt::format("run {}/{}: {} = {}", i + 1, runs.size(), run.study, run.value));
    if (!r) return Fail(2, r.error());
    rows.push_back({{"study", run.study}, {"value", run.value}, {"ka", ka}, {"added_mass_nd", r->added_mass_nd},
                    {"damping_nd", r->damping_nd}, {"n_body", r->n_body}, {"n_free_surface", r->n_fs},
                    {"dt_s", r->dt_s}, {"seconds", r->timings.assembly_s + r->timings.factor_s +
                                                       r->timings.operator_s + r->stepping_s}});
    if (!plots.contains(run.study)) {
      order.push_back(run.study);
      plots[run.study] = {PlotSeries{{}, {}, "A'", "#1f77b4"}, PlotSeries{{}, {}, "B'", "#d62728"}};
    }
    auto& [pa, pb] = plots[run.study];
    pa.x.push_back(run.value), pa.y.push_back(r->added_mass_nd);
    pb.x.push_back(run.value), pb.y.push_back(r->damping_nd);
  }
  if (base.out_dir) {
    std::error_code ec;
    std::filesystem::create_directories(*base.out_dir, ec);
    const std::string stem = fmt::format("{}/hemisphere_{}_ka{}_convergence", *base.out_dir, base.mode, ka);
    std::ofstream csv(stem + ".csv");
    csv << "study,value,ka,added_mass_nd,damping_nd,n_body,n_free_surface,dt_s,seconds\n";
    for (const auto& r : rows)
      csv << fmt::format("\"{}\",{},{},{},{},{},{},{},{}\n", r["study"].get<std::string>(), r["value"].get<double>(), ka,
                         r["added_mass_nd"].get<double>(), r["damping_nd"].get<double>(), r["n_body"].get<int>(),
                         r["n_free_surface"].get<int>(), r["dt_s"].get<double>(), r["seconds"].get<double>());
    std::vector<PlotPanel> panels;
    for (const auto& study : order) {
      auto [pa, pb] = plots[study];
      PlotPanel p{fmt::format("hemisphere {}, ka {}: {}", base.mode, ka, study), study, "A' and B'", {pa, pb}, {}, {}, false};
      if (!std::isnan(ref_a)) {
        p.series.push_back(PlotSeries{{pa.x.front(), pa.x.back()}, {ref_a, ref_a}, "A' reference", "#1f77b4", true});
        p.notes.push_back(fmt::format("reference A' {:.4f}, B' {:.4f}", ref_a, ref_b));
      }
      if (!std::isnan(ref_b))
        p.series.push_back(PlotSeries{{pb.x.front(), pb.x.back()}, {ref_b, ref_b}, "B' reference", "#d62728", true});
      panels.push_back(p);
    }
    if (auto w = WritePlot(stem + ".svg", panels); !w) return Fail(1, w.error());
    Progress("wrote " + stem + ".{csv,svg}");
  }
  std::printf("%s\n", rows.dump(2).c_str());
  return 0;
}

CommandHandler AddPanelConvergenceCommand(CLI::App* panel) {
  auto [c, opt] = NewCommand<PanelRadiationOptions>(panel,
      "convergence", "mesh, domain and time-step convergence of the hemisphere's added mass and damping at one ka");
  AddPanelBodyOptions(c, &opt->body);
  c->add_option("--mode", opt->mode, "surge | sway | heave | roll | pitch | yaw")->capture_default_str();
  c->add_option("--ka", opt->ka, "the one ka")->required();
  c->add_option("--out", opt->out_dir, "write hemisphere_<mode>_ka<ka>_convergence.csv/.svg here");
  c->add_option("--reference", opt->reference_csv, "CSV ka,A_nd,B_nd drawn as lines (e.g. Hulme 1982)");
  return {c, [opt] { return PanelConvergenceMain(*opt); }};
}

CommandHandler AddPanelRadiationCommand(CLI::App* panel) {
  auto [c, opt] = NewCommand<PanelRadiationOptions>(panel,
      "radiation", "added mass and damping from forced oscillation in the time-domain Rankine panel solver");
  AddPanelBodyOptions(c, &opt->body);
  c->add_option("--mode", opt->mode, "surge | sway | heave | roll | pitch | yaw")->capture_default_str();
  c->add_option("--ka", opt->ka, "wave numbers ka = omega^2 a / g, comma separated (e.g. 0.3,0.5,1,2)")
      ->delimiter(',')
      ->required();
  c->add_flag("--json", opt->json, "stdout: a JSON array of {ka, added_mass_nd, damping_nd, ...}");
  c->add_option("--out", opt->out_dir, "write <body>_<mode>_radiation.csv/.svg and the force histories here");
  c->add_option("--reference", opt->reference_csv, "CSV ka,A_nd,B_nd to compare with and plot (e.g. Hulme 1982)");
  const std::string g = "Time domain";
  c->add_option("--panels-per-wavelength", opt->panels_per_wavelength, "free-surface panels per wavelength")
      ->capture_default_str()->group(g);
  c->add_option("--steps-per-period", opt->steps_per_period, "time steps per oscillation period")
      ->capture_default_str()->group(g);
  c->add_option("--periods", opt->periods, "periods simulated")->capture_default_str()->group(g);
  c->add_option("--ramp-periods", opt->ramp_periods, "smooth start")->capture_default_str()->group(g);
  c->add_option("--analysis-periods", opt->analysis_periods, "last periods Fourier-analysed")
      ->capture_default_str()->group(g);
  c->add_option("--domain-wavelengths", opt->domain_wavelengths, "free surface from the waterline out, in wavelengths")
      ->capture_default_str()->group(g);
  c->add_option("--beach-wavelengths", opt->beach_wavelengths, "numerical beach width, in wavelengths")
      ->capture_default_str()->group(g);
  c->add_option("--beach-strength", opt->beach_strength, "beach damping at its outer edge / omega")
      ->capture_default_str()->group(g);
  c->add_option("--solve-mode", opt->solve_mode, "operator (A^-1 R formed once) | lu (substitution per step)")
      ->capture_default_str()->group(g);
  c->add_option("--froude-number", opt->froude_number,
                "forward speed U / sqrt(g L) (L: the ship's Lpp, the waterline length of the other bodies; negative: "
                "astern); ka is then of the encounter frequency, and the rows have the cross-coupling terms")
      ->capture_default_str();
  c->add_flag("--zero-speed-free-surface", opt->zero_speed_free_surface,
              "with --froude-number: keep the zero-speed free-surface conditions (speed in the body condition's "
              "m-terms and the forces only, as strip theory)");
  return {c, [opt] { return PanelRadiationMain(*opt); }};
}

}  // namespace shipsim::tools

#include "tools/commands/panel_spectrum_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rt_core/panel/radiation.h"
#include "rt_core/panel/step_spectrum.h"
#include "tools/commands/panel_radiation_command.h"
#include "tools/output/plot.h"

namespace shipsim::tools {
namespace {

void Say(const std::string& s) { std::fprintf(stderr, "shipsim panel spectrum: %s\n", s.c_str()); }

int Fail(int code, const std::string& msg) {
  Say(msg);
  return code;
}

std::optional<std::string> Check(const PanelSpectrumOptions& o) {
  if (!(std::isfinite(o.ka) && o.ka > 0 && o.ka <= 20)) return fmt::format("--ka {}: expected 0 < ka <= 20", o.ka);
  if (!(std::isfinite(o.froude_number) && std::abs(o.froude_number) <= 1.0))
    return fmt::format("--froude-number {}: expected -1 <= Fn <= 1", o.froude_number);
  if (o.scheme != "semi-lagrangian" && o.scheme != "explicit")
    return fmt::format("--scheme {}: expected semi-lagrangian or explicit", o.scheme);
  if (o.filter && !(std::isfinite(*o.filter) && *o.filter >= 0 && *o.filter <= 1))
    return fmt::format("--filter {}: expected 0 <= eps <= 1", *o.filter);
  if (!(o.panels_per_wavelength >= 4)) return "--panels-per-wavelength: at least 4";
  if (o.steps_per_period < 8) return "--steps-per-period: at least 8";
  if (!(o.beach_wavelengths > 0 && o.domain_wavelengths > o.beach_wavelengths))
    return "--domain-wavelengths must exceed --beach-wavelengths (> 0)";
  if (!(o.beach_strength >= 0)) return "--beach-strength: at least 0";
  return std::nullopt;
}

}  // namespace

int PanelSpectrumMain(const PanelSpectrumOptions& opt) {
  if (auto bad = Check(opt)) return Fail(2, *bad);
  PanelMeshOptions mo = opt.body;
  mo.no_free_surface = true;
  auto built = BuildPanelBody(mo, Say);
  if (!built) return built.error();
  const PanelMeshResult& body = *built;
  const double a = CharacteristicLength(body), l = FroudeLength(body);
  if (opt.froude_number != 0 && !(l > 0)) return Fail(2, "--froude-number: the body has no waterline length");
  panel::RadiationSettings rs;  // the free surface `panel radiation` would size at this ka
  rs.ka = opt.ka;
  rs.length_m = a;
  rs.panels_per_wavelength = opt.panels_per_wavelength;
  rs.domain_wavelengths = opt.domain_wavelengths;
  rs.beach_wavelengths = opt.beach_wavelengths;
  const panel::Mesh fs = panel::MakeFreeSurface(body.body, panel::RadiationFreeSurface(body.body, rs));
  if (fs.size() > opt.max_fs)
    return Fail(2, fmt::format("{} free-surface panels: more than {}, too many for a dense eigen-decomposition "
                               "(fewer --panels-per-wavelength or --domain-wavelengths)",
                               fs.size(), opt.max_fs));
  const double w = std::sqrt(opt.ka * body.g_mps2 / a);
  panel::TimeDomainOptions o;
  o.dt_s = 2 * std::numbers::pi / w / opt.steps_per_period;
  o.rho_kgpm3 = body.rho_kgpm3;
  o.g_mps2 = body.g_mps2;
  o.beach_nu_max_1ps = opt.beach_strength * w;
  o.forward_speed_mps = opt.froude_number * std::sqrt(body.g_mps2 * l);
  o.convection = opt.scheme == "explicit" ? panel::Convection::kExplicit : panel::Convection::kSemiLagrangian;
  if (opt.filter) o.speed_filter = *opt.filter;
  Say(fmt::format("{} + {} panels, dt {:.4g} s, U {:.4g} m/s: building the step matrix ({} steps)", body.body.size(),
                  fs.size(), o.dt_s, o.forward_speed_mps, 2 * fs.size()));
  auto sys = panel::BoundarySystem::Build(body.body, fs);
  if (!sys) return Fail(2, sys.error());
  auto td = panel::RankineTimeDomain::Create(body.body, fs, std::move(*sys), o);
  if (!td) return Fail(2, td.error());
  auto sp = panel::ComputeStepSpectrum(*td, opt.max_fs);
  if (!sp) return Fail(2, sp.error());
  const panel::StabilityReport& r = td->stability();
  nlohmann::json j = {{"body", body.name},
                      {"ka", opt.ka},
                      {"froude_number", opt.froude_number},
                      {"forward_speed_mps", o.forward_speed_mps},
                      {"scheme", opt.scheme},
                      {"filter", o.speed_filter},
                      {"n_body", body.body.size()},
                      {"n_fs", fs.size()},
                      {"dt_s", o.dt_s},
                      {"spectral_radius", sp->spectral_radius},
                      {"unstable_count", sp->unstable_count},
                      {"omega_max_dt", r.omega_max_radps * o.dt_s},
                      {"courant_number_max", r.courant_smallest_panel},
                      {"courant_number_min", r.courant_largest_panel},
                      {"panel_froude_number_max", r.panel_froude_smallest_panel},
                      {"panel_froude_number_min", r.panel_froude_largest_panel},
                      {"build_s", sp->build_s},
                      {"eigen_s", sp->eigen_s}};
  if (opt.out_dir) {
    std::error_code ec;
    std::filesystem::create_directories(*opt.out_dir, ec);
    if (ec) return Fail(1, fmt::format("cannot create {}: {}", *opt.out_dir, ec.message()));
    const std::string stem = fmt::format("{}/{}_spectrum", *opt.out_dir, body.name);
    std::ofstream csv(stem + ".csv");
    csv << "# shipsim panel spectrum " << body.name << " ka " << opt.ka << " Fn " << opt.froude_number << " "
        << opt.scheme << ": eigenvalues of the free surface's step matrix\nre,im,abs\n";
    for (int k = 0; k < sp->eigenvalues.size(); ++k)
      csv << fmt::format("{},{},{}\n", sp->eigenvalues(k).real(), sp->eigenvalues(k).imag(),
                         std::abs(sp->eigenvalues(k)));
    if (!csv) return Fail(1, "cannot write " + stem + ".csv");
    PlotPanel p;
    p.title = fmt::format("{}: step matrix eigenvalues, ka {}, Fn {}, {}", body.name, opt.ka, opt.froude_number,
                          opt.scheme);
    p.x_label = "Re lambda";
    p.y_label = "Im lambda";
    p.equal_aspect = true;
    PlotSeries circle{{}, {}, "|lambda| = 1", "#555555", true};
    for (int k = 0; k <= 180; ++k) {
      const double t = 2 * std::numbers::pi * k / 180;
      circle.x.push_back(std::cos(t));
      circle.y.push_back(std::sin(t));
    }
    p.series.push_back(circle);
    const double h = 0.008;  // each eigenvalue a small square
    for (int k = 0; k < sp->eigenvalues.size(); ++k) {
      const double x = sp->eigenvalues(k).real(), y = sp->eigenvalues(k).imag();
      p.outlines.push_back({{x - h, x + h, x + h, x - h}, {y - h, y - h, y + h, y + h}});
    }
    p.notes.push_back(fmt::format("spectral radius {:.6f}, {} eigenvalues above 1", sp->spectral_radius,
                                  sp->unstable_count));
    p.notes.push_back(fmt::format("Courant {:.3f}-{:.3f}, panel Froude {:.3f}-{:.3f}, filter {:.3g}",
                                  r.courant_largest_panel, r.courant_smallest_panel, r.panel_froude_largest_panel,
                                  r.panel_froude_smallest_panel, o.speed_filter));
    if (auto wr = WritePlot(stem + ".svg", {p}); !wr) return Fail(1, wr.error());
    Say("wrote " + stem + ".{csv,svg}");
  }
  if (opt.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("spectral radius %.9f (%d eigenvalues above 1) of %d; %s, Fn %g, Courant %.3g-%.3g\n",
                sp->spectral_radius, sp->unstable_count, static_cast<int>(sp->eigenvalues.size()), opt.scheme.c_str(),
                opt.froude_number, r.courant_largest_panel, r.courant_smallest_panel);
  }
  return 0;
}

CommandHandler AddPanelSpectrumCommand(CLI::App* panel) {
  auto [c, opt] = NewCommand<PanelSpectrumOptions>(
      panel, "spectrum", "eigenvalues of the free surface's time step (stability at speed and of either scheme)");
  AddPanelBodyOptions(c, &opt->body);
  c->add_option("--ka", opt->ka, "the frequency, ka = omega^2 a / g, that sizes the free surface and the time step")
      ->capture_default_str();
  c->add_option("--froude-number", opt->froude_number, "forward speed U / sqrt(g L) (as panel radiation)")
      ->capture_default_str();
  c->add_option("--scheme", opt->scheme, "semi-lagrangian | explicit (the U d/dx march)")->capture_default_str();
  c->add_option("--filter", opt->filter, "the fourth-difference filter's eps (default: the solver's 0.05)");
  c->add_option("--panels-per-wavelength", opt->panels_per_wavelength, "free-surface panels per wavelength")
      ->capture_default_str();
  c->add_option("--domain-wavelengths", opt->domain_wavelengths, "free surface out to, in wavelengths")
      ->capture_default_str();
  c->add_option("--beach-wavelengths", opt->beach_wavelengths, "beach width, in wavelengths")->capture_default_str();
  c->add_option("--beach-strength", opt->beach_strength, "beach damping / omega (0: no beach)")->capture_default_str();
  c->add_option("--steps-per-period", opt->steps_per_period, "time steps per period")->capture_default_str();
  c->add_option("--max-fs", opt->max_fs, "refuse more free-surface panels than this")->capture_default_str();
  c->add_flag("--json", opt->json, "stdout: a JSON object");
  c->add_option("--out", opt->out_dir, "write <body>_spectrum.csv and .svg here");
  return {c, [opt] { return PanelSpectrumMain(*opt); }};
}

}  // namespace shipsim::tools

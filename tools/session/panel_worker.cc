#include "tools/session/panel_worker.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "rt_core/seakeeping/frames.h"
#include "rt_core/waves.h"
#include "tools/commands/panel_drift_setup.h"
#include "tools/commands/panel_mesh_command.h"

extern "C" void openblas_set_num_threads(int num_threads);  // OpenBLAS (the BLAS Eigen uses: EIGEN_USE_BLAS)

namespace shipsim::tools {
namespace {
constexpr double kPi = std::numbers::pi;
}

void ApplyPanelCoupling(const config::PanelCouplingSpec& p, LoopConfig* lc) {
  lc->worker_coupling = WorkerCoupling::kBlend;
  lc->worker_blend_s = p.blend_time_s;
  lc->worker_max_age_s = p.max_result_age_s;
}

std::expected<PanelWorkerSetup, std::string> BuildPanelWorker(const config::Scenario& sc, bool deterministic,
                                                              const std::function<void(const std::string&)>& say,
                                                              std::vector<double> snapshot_times_s,
                                                              const PanelCache& cache) {
  if (!sc.panel) return std::unexpected(sc.file + ": no seakeeping.panel section");
  const config::PanelCouplingSpec& p = *sc.panel;
  const WaveEnvironment& sea = sc.initial_waves;
  if (!sea.regular() || !(sea.height_m > 0) || !(sea.period_s > 0))
    return std::unexpected(sc.file + ": seakeeping.panel needs a regular initial sea (its design wave)");
  PanelDriftOptions opt;
  opt.body.body = sc.ship_file;
  opt.body.no_free_surface = true;
  opt.body.panels = p.panels;
  opt.body.n_length = p.n_length;
  opt.body.n_girth = p.n_girth;
  auto built = BuildPanelBody(opt.body, say);
  if (!built) return std::unexpected(fmt::format("{}: the hull mesh of {} could not be built", sc.file, sc.ship_file));
  const PanelMeshResult& body = *built;
  const double g = body.g_mps2, l = FroudeLength(body);
  const double omega = 2 * kPi / sea.period_s;
  opt.lambda_over_l = {2 * kPi * g / (omega * omega) / l};
  opt.froude_number = sc.approach_speed_mps / std::sqrt(g * l);
  opt.panels_per_wavelength = p.panels_per_wavelength;
  opt.panels_per_short_wavelength = p.panels_per_short_wavelength;
  opt.domain_wavelengths = p.domain_wavelengths;
  opt.beach_wavelengths = p.beach_wavelengths;
  opt.max_fs_panel_m = p.max_fs_panel_m;
  opt.min_domain_m = p.min_domain_m;
  opt.downstream_wavelengths = p.downstream_wavelengths;
  opt.downstream_column_density = p.downstream_column_density;
  opt.deterministic = deterministic;
  // the design heading: the initial sea relative to the ship heading north from the origin, as the panel solver
  // counts it (travel towards, counter-clockwise from the bow, degrees)
  const waves::PlaneWave relative = seakeeping::SeakeepingWave(waves::EarthWave(sea, g), {});
  opt.heading_deg = std::remainder(relative.to_rad, 2 * kPi) * 180 / kPi;
  if (opt.heading_deg < 0) opt.heading_deg += 360;
  if (auto bad = CheckPanelDriftOptions(opt, false)) return std::unexpected(fmt::format("{}: seakeeping.panel: {}", sc.file, *bad));
  auto setup = BuildDriftSetup(opt, body, say);
  if (!setup) return std::unexpected(fmt::format("{}: seakeeping.panel: {}", sc.file, setup.error().second));
  panel::LiveWorkerSettings ls;
  ls.wave = DriftCaseSettings(*setup, opt, omega, opt.heading_deg, setup->speed_mps);
  ls.wave.amplitude_m = 0.5 * sea.height_m;
  ls.dt_s = p.time_step_s;
  ls.ramp_periods = p.ramp_periods;
  ls.restart_gap_s = p.restart_gap_s;
  ls.snapshot_times_s = std::move(snapshot_times_s);
  int last = -1;
  std::string last_stage;
  auto progress = [&](const char* stage, double f) {
    const int pct = static_cast<int>(f * 100);
    if (stage == last_stage && pct / 10 == last / 10 && pct != 100) return;
    last_stage = stage;
    last = pct;
    say(fmt::format("panel solver: {} {}%", stage, pct));
  };
  say(fmt::format("panel solver: {} body panels, design wave lambda/L {:.3g} from {:.0f} deg off the bow, Fn {:.3g}, "
                  "step {:g} s{}",
                  body.body.size(), opt.lambda_over_l[0], std::fmod(opt.heading_deg + 180, 360.0),
                  opt.froude_number, ls.dt_s, deterministic ? " (CPU-independent linear algebra)" : ""));
  PanelCacheOutcome cache_outcome = PanelCacheOutcome::kOff;
  std::string cache_file;
  ls.build_system = [&](const panel::Mesh& b, const panel::Mesh& f, const panel::BoundarySystemOptions& o,
                        const panel::ProgressFn& pr) {
    return CachedBoundarySystem(b, f, o, cache, pr, say, &cache_outcome, &cache_file);
  };
  auto worker = panel::LiveWorker::Create(body.body, ls, progress);
  ls.build_system = nullptr;  // it refers to locals
  if (!worker) return std::unexpected(fmt::format("{}: seakeeping.panel: {}", sc.file, worker.error()));
  // The set-up above used every core; the steps on the worker thread use one, so that the loop thread keeps the
  // other (OpenBLAS's threaded kernels would take both and spin; the deterministic path uses none of them).
  openblas_set_num_threads(1);
  PanelWorkerSetup out;
  out.worker = std::move(*worker);
  const panel::LiveWorker& w = *out.worker;
  out.facts = {{"body_panels", body.body.size()},
               {"free_surface_panels", w.free_surface().size()},
               {"time_step_s", ls.dt_s},
               {"design_lambda_over_l", opt.lambda_over_l[0]},
               {"design_heading_deg", opt.heading_deg},
               {"design_froude_number", opt.froude_number},
               {"design_encounter_omega_radps", w.design_encounter_omega_radps()},
               {"ramp_periods", ls.ramp_periods},
               {"deterministic_linear_algebra", deterministic},
               {"setup_s", w.setup_s()},
               {"system_cache", PanelCacheOutcomeName(cache_outcome)},
               {"system_cache_file", cache_file},
               {"stability_dt_limit_s", w.solver().stability().dt_limit_s}};
  say(fmt::format("panel solver: {} + {} panels ready in {:.1f} s (time step limit {:.3g} s)", body.body.size(),
                  w.free_surface().size(), w.setup_s(), w.solver().stability().dt_limit_s));
  out.body = std::make_unique<PanelMeshResult>(std::move(*built));  // last: `body` refers to it until here
  return out;
}

}  // namespace shipsim::tools

#include "rt_core/panel/radiation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "rt_core/det_math.h"
#include "rt_core/panel/wave_response.h"

namespace shipsim::panel {
namespace {
constexpr double kPi = std::numbers::pi;

}  // namespace

FreeSurfaceSpec RadiationFreeSurface(const Mesh& /*body*/, const RadiationSettings& s) {
  const double lambda = 2.0 * kPi * s.length_m / s.ka;
  FreeSurfaceSpec fs;
  fs.max_panel_m = lambda / s.panels_per_wavelength;
  fs.outer_distance_m = std::max(s.domain_wavelengths * lambda, s.min_domain_lengths * s.length_m);
  fs.beach_width_m = std::min(s.beach_wavelengths * lambda, 0.6 * fs.outer_distance_m);
  fs.growth = s.growth;
  return fs;
}

namespace {

// Checks common to RunRadiation and RunExcitation; empty when fine.
std::string CheckSettings(const RadiationSettings& s) {
  if (!(s.ka > 0)) return "ka must be positive";
  if (!(s.length_m > 0) || !(s.amplitude != 0) || !std::isfinite(s.amplitude))
    return "the characteristic length must be positive and the amplitude finite and non-zero";
  if (s.analysis_periods < 1 || s.analysis_periods + s.ramp_periods > s.periods)
    return "periods must cover the ramp and the analysis window";
  return {};
}

// One frequency's free surface and solver: the mesh sized to the wavelength, dt a fraction of the period, the
// beach's strength proportional to omega.
struct FrequencyRun {
  double omega_radps = 0, period_s = 0;
  FreeSurfaceSpec spec;
  Mesh fs;
  TimeDomainOptions options;
  BoundarySystem::Timings timings;
};

std::expected<RankineTimeDomain, std::string> SetUp(const Mesh& body, const RadiationSettings& s,
                                                    const ProgressFn& progress, FrequencyRun& run) {
  run.omega_radps = std::sqrt(s.ka * s.g_mps2 / s.length_m);
  run.period_s = 2.0 * kPi / run.omega_radps;
  run.spec = RadiationFreeSurface(body, s);
  run.fs = MakeFreeSurface(body, run.spec);
  run.options.dt_s = run.period_s / s.steps_per_period;
  run.options.rho_kgpm3 = s.rho_kgpm3;
  run.options.g_mps2 = s.g_mps2;
  run.options.beach_nu_max_1ps = s.beach_strength * run.omega_radps;
  run.options.forward_speed_mps = s.forward_speed_mps;
  run.options.speed_in_free_surface = s.speed_in_free_surface;
  auto system = BoundarySystem::Build(body, run.fs, s.system, progress);
  if (!system) return std::unexpected(system.error());
  run.timings = system->timings();
  return RankineTimeDomain::Create(body, run.fs, std::move(*system), run.options);
}

}  // namespace

std::expected<RadiationResult, std::string> RunRadiation(const Mesh& body, const RadiationSettings& s,
                                                         const ProgressFn& progress) {
  if (s.mode < 0 || s.mode > 5) return std::unexpected("mode must be 0..5");
  if (auto bad = CheckSettings(s); !bad.empty()) return std::unexpected(bad);
  FrequencyRun run;
  auto td = SetUp(body, s, progress, run);
  if (!td) return std::unexpected(td.error());
  RadiationResult res;
  res.ka = s.ka;
  res.omega_radps = run.omega_radps;
  res.wavelength_m = 2.0 * kPi * s.length_m / s.ka;
  res.fs_outer_m = run.spec.outer_distance_m;
  res.fs_panel_m = run.spec.max_panel_m;
  res.n_body = body.size();
  res.n_fs = run.fs.size();
  res.dt_s = run.options.dt_s;
  res.timings = run.timings;
  res.stability = td->stability();
  const double w = run.omega_radps, period = run.period_s;
  double volume = s.volume_m3;
  if (!(volume > 0)) volume = ComputeHydrostatics(body, s.rho_kgpm3, s.g_mps2, 0.0).volume_m3;
  const double scale = s.rho_kgpm3 * volume * (s.mode >= 3 ? s.length_m * s.length_m : 1.0);
  res.a_inf_nd = td->infinite_frequency_added_mass()(s.mode, s.mode) / scale;

  PrescribedMotion m;
  m.mode = s.mode;
  m.amplitude = s.amplitude;
  m.omega_radps = w;
  m.ramp_s = s.ramp_periods * period;
  if (auto st = td->SetPrescribedMotion(m); !st) return std::unexpected(st.error());
  const long total = static_cast<long>(s.periods) * s.steps_per_period;
  const long first = total - static_cast<long>(s.analysis_periods) * s.steps_per_period;
  Vector6d fc = Vector6d::Zero(), fsn = Vector6d::Zero();
  res.time_s.reserve(static_cast<std::size_t>(total));
  res.force.reserve(static_cast<std::size_t>(total));
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < total; ++k) {
    td->Step();
    const double f = td->disturbance_force()(s.mode), t = td->time_s();
    res.time_s.push_back(t);
    res.force.push_back(f);
    if (k >= first) {
      double sn = 0, c = 0;
      dmath::SinCos(w * t, &sn, &c);  // the det_math path: the same bits on every CPU
      fc += c * td->disturbance_force();
      fsn += sn * td->disturbance_force();
    }
    if (progress && (k % s.steps_per_period == 0 || k + 1 == total))
      progress("time stepping", static_cast<double>(k + 1) / static_cast<double>(total));
  }
  res.stepping_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.tau = std::abs(s.forward_speed_mps) * w / s.g_mps2;
  res.near_critical_tau = s.forward_speed_mps != 0 && NearCriticalTau(res.tau);
  res.periodicity_error = std::nan("");
  if (s.analysis_periods >= 2) {
    std::complex<double> a[2];
    for (int p = 0; p < 2; ++p) {
      const long k0 = total - static_cast<long>(2 - p) * s.steps_per_period;
      for (long k = k0; k < k0 + s.steps_per_period; ++k) {
        double sn = 0, c = 0;
        dmath::SinCos(w * res.time_s[static_cast<std::size_t>(k)], &sn, &c);
        a[p] += res.force[static_cast<std::size_t>(k)] * std::complex<double>(c, sn);
      }
    }
    res.periodicity_error = std::abs(a[1] - a[0]) / std::abs(a[1]);
  }
  const double nsamp = static_cast<double>(total - first);
  fc *= 2.0 / nsamp;
  fsn *= 2.0 / nsamp;
  res.added_mass_column = fsn / (s.amplitude * w * w);
  res.damping_column = -fc / (s.amplitude * w);
  res.added_mass = res.added_mass_column(s.mode);
  res.damping = res.damping_column(s.mode);
  res.body_phi = td->body_potential();
  res.body_phi_t = td->body_phi_t();
  res.fs_elevation = td->fs_elevation();
  res.fs_phi = td->fs_potential();
  res.fs_phi_z = td->fs_phi_z();
  res.free_surface = std::move(run.fs);
  res.added_mass_nd = res.added_mass / scale;
  res.damping_nd = res.damping / (scale * w);
  return res;
}

std::expected<ExcitationResult, std::string> RunExcitation(const Mesh& body, const RadiationSettings& s,
                                                           double direction_rad, const ProgressFn& progress) {
  if (auto bad = CheckSettings(s); !bad.empty()) return std::unexpected(bad);
  if (s.forward_speed_mps != 0)
    return std::unexpected(std::string("excitation at forward speed: not yet (the body meets the wave at the "
                                       "encounter frequency, which this driver's time step, free surface and "
                                       "analysis do not use)"));
  FrequencyRun run;
  auto td = SetUp(body, s, progress, run);
  if (!td) return std::unexpected(td.error());
  ExcitationResult res;
  res.ka = s.ka;
  res.omega_radps = run.omega_radps;
  res.n_body = body.size();
  res.n_fs = run.fs.size();
  const double w = run.omega_radps, period = run.period_s;
  AiryWave wave;
  wave.amplitude_m = s.amplitude;
  wave.omega_radps = w;
  wave.direction_rad = direction_rad;
  wave.ramp_s = s.ramp_periods * period;
  td->SetIncidentWave(wave);
  const long total = static_cast<long>(s.periods) * s.steps_per_period;
  const long first = total - static_cast<long>(s.analysis_periods) * s.steps_per_period;
  Vector6d fc = Vector6d::Zero(), fsn = Vector6d::Zero(), kc = Vector6d::Zero(), ks = Vector6d::Zero();
  for (long k = 0; k < total; ++k) {
    td->Step();
    if (k >= first) {
      double sn = 0, c = 0;
      dmath::SinCos(w * td->time_s(), &sn, &c);
      const Vector6d f = td->disturbance_force() + td->froude_krylov_force();
      fc += c * f, fsn += sn * f;
      kc += c * td->froude_krylov_force(), ks += sn * td->froude_krylov_force();
    }
    if (progress && (k % s.steps_per_period == 0 || k + 1 == total))
      progress("time stepping", static_cast<double>(k + 1) / static_cast<double>(total));
  }
  // F = Re(X e^{-i w t}) = Re X cos + Im X sin
  const double scale = 2.0 / static_cast<double>(total - first) / s.amplitude;
  for (int j = 0; j < 6; ++j) {
    res.force(j) = std::complex<double>(fc(j), fsn(j)) * scale;
    res.froude_krylov(j) = std::complex<double>(kc(j), ks(j)) * scale;
  }
  return res;
}

}  // namespace shipsim::panel

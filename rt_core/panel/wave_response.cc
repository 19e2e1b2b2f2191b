#include "rt_core/panel/wave_response.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "rt_core/det_math.h"
#include "rt_core/waves.h"

namespace shipsim::panel {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kMaxFreeSurfacePanels = 200000;  // about 640 GB of dense influence matrices: far beyond any machine here
using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }
}  // namespace

double EncounterFrequency(double omega_radps, double direction_rad, double forward_speed_mps, double g_mps2) {
  if (forward_speed_mps == 0) return omega_radps;
  const double k = waves::DeepWaterWavenumber(omega_radps, g_mps2);
  return omega_radps - k * forward_speed_mps * dmath::Cos(direction_rad);
}

double ShortestWavelengthAtSpeed(double omega_e_radps, double forward_speed_mps, double g_mps2) {
  const double u = std::abs(forward_speed_mps), we = std::abs(omega_e_radps);
  if (u == 0) return 2.0 * kPi * g_mps2 / (we * we);
  const double tau = u * we / g_mps2;
  const double k4 = g_mps2 / (2.0 * u * u) * (1.0 + 2.0 * tau + std::sqrt(1.0 + 4.0 * tau));
  return 2.0 * kPi / k4;
}

FreeSurfaceSpec WaveResponseFreeSurface(const WaveResponseSettings& s) {
  const double k = waves::DeepWaterWavenumber(s.omega_radps, s.g_mps2);
  const double lambda = 2.0 * kPi / k;
  FreeSurfaceSpec fs;
  fs.max_panel_m = lambda / s.panels_per_wavelength;
  if (s.forward_speed_mps != 0 && s.panels_per_short_wavelength > 0) {
    const double we = s.radiation_mode >= 0
                          ? s.omega_radps
                          : EncounterFrequency(s.omega_radps, s.direction_rad, s.forward_speed_mps, s.g_mps2);
    fs.max_panel_m = std::min(fs.max_panel_m, ShortestWavelengthAtSpeed(we, s.forward_speed_mps, s.g_mps2) /
                                                  s.panels_per_short_wavelength);
  }
  if (s.max_fs_panel_m > 0) fs.max_panel_m = std::min(fs.max_panel_m, s.max_fs_panel_m);
  fs.outer_distance_m = std::max(s.domain_wavelengths * lambda, s.min_domain_m);
  fs.beach_width_m = std::min(s.beach_wavelengths * lambda, 0.6 * fs.outer_distance_m);
  fs.growth = s.growth;
  fs.min_columns = s.fs_min_columns;
  if (s.forward_speed_mps != 0 && s.downstream_wavelengths > 0)
    fs.downstream_extension_m = (s.forward_speed_mps > 0 ? 1.0 : -1.0) * s.downstream_wavelengths * lambda;
  if (s.forward_speed_mps != 0) fs.downstream_column_density = s.downstream_column_density;
  return fs;
}

std::expected<Mesh, std::string> MakeWaveResponseFreeSurface(const Mesh& body, const WaveResponseSettings& s) {
  const FreeSurfaceSpec spec = WaveResponseFreeSurface(s);
  // a lower bound of the free surface's size (its area over the largest panel's): the short waves at a small speed
  // (2 pi U^2 / g) would ask for panels no machine holds
  const double min_panels = kPi * spec.outer_distance_m *
                            (spec.outer_distance_m + 0.5 * std::abs(spec.downstream_extension_m)) /
                            (spec.max_panel_m * spec.max_panel_m);
  if (!(min_panels < kMaxFreeSurfacePanels)) {
    const double we = s.radiation_mode >= 0
                          ? s.omega_radps
                          : EncounterFrequency(s.omega_radps, s.direction_rad, s.forward_speed_mps, s.g_mps2);
    return std::unexpected("the free surface would need more than " + std::to_string(static_cast<long>(min_panels)) +
                           " panels (panels of " + std::to_string(spec.max_panel_m) + " m out to " +
                           std::to_string(spec.outer_distance_m) + " m; the shortest wave at speed is " +
                           std::to_string(ShortestWavelengthAtSpeed(we, s.forward_speed_mps, s.g_mps2)) +
                           " m): lower the panels per (short) wavelength or the domain");
  }
  try {
    return MakeFreeSurface(body, spec);
  } catch (const std::exception& e) {
    return std::unexpected(std::string("free surface: ") + e.what());
  }
}

TimeDomainOptions WaveResponseTimeDomain(const WaveResponseSettings& s, double dt_s, double omega_e_radps) {
  TimeDomainOptions o;
  o.dt_s = dt_s;
  o.rho_kgpm3 = s.rho_kgpm3;
  o.g_mps2 = s.g_mps2;
  o.reference_point = s.reference_point;
  o.beach_nu_max_1ps = s.beach_strength * omega_e_radps;
  o.forward_speed_mps = s.forward_speed_mps;
  o.speed_in_free_surface = s.speed_in_free_surface;
  return o;
}

std::expected<WaveResponseResult, std::string> RunWaveResponse(const Mesh& body, const WaveResponseSettings& s,
                                                               const ProgressFn& progress) {
  if (!(s.omega_radps > 0) || !std::isfinite(s.omega_radps)) return std::unexpected("wave frequency must be positive");
  if (!(s.amplitude_m > 0) || !std::isfinite(s.amplitude_m)) return std::unexpected("wave amplitude must be positive");
  if (s.steps_per_period < 8) return std::unexpected("steps per period must be at least 8");
  if (s.analysis_periods < 1 || s.ramp_periods < 0 || s.ramp_periods + s.analysis_periods > s.periods)
    return std::unexpected("periods (" + std::to_string(s.periods) + ") must cover the ramp (" +
                           std::to_string(s.ramp_periods) + ") and the analysis window (" +
                           std::to_string(s.analysis_periods) + ")");
  if (s.drift_window_periods < 1) return std::unexpected("the drift window must be at least one period");
  if (!std::isfinite(s.forward_speed_mps)) return std::unexpected("forward speed must be finite");
  if (s.forward_speed_mps != 0 && !(s.panels_per_short_wavelength >= 0))
    return std::unexpected("panels per short wavelength must be positive (or 0: not sized to the short waves)");
  if (!(s.downstream_wavelengths >= 0 && std::isfinite(s.downstream_wavelengths)) ||
      s.downstream_column_density < 1 || s.downstream_column_density > 100)
    return std::unexpected("downstream wavelengths must be >= 0 and the downstream column density in [1, 100]");
  const bool radiation = s.radiation_mode >= 0;
  if (s.radiation_mode < -1 || s.radiation_mode > 5)
    return std::unexpected("radiation mode " + std::to_string(s.radiation_mode) + " is not one of 0..5 (or -1: off)");
  if (radiation && s.free) return std::unexpected("radiation alone prescribes the motion: the body cannot also be free");
  if (radiation && (!(s.radiation_amplitude > 0) || !std::isfinite(s.radiation_amplitude)))
    return std::unexpected("radiation amplitude must be positive");
  const auto t_setup = Clock::now();
  WaveResponseResult res;
  res.omega_radps = s.omega_radps;
  res.k_1pm = waves::DeepWaterWavenumber(s.omega_radps, s.g_mps2);
  res.wavelength_m = 2.0 * kPi / res.k_1pm;
  // the frequency the body responds at: the encounter frequency (a prescribed radiation oscillates at omega itself)
  const double we =
      radiation ? s.omega_radps : EncounterFrequency(s.omega_radps, s.direction_rad, s.forward_speed_mps, s.g_mps2);
  if (!(we > 1e-3 * s.omega_radps))
    return std::unexpected("the encounter frequency " + std::to_string(we) + " rad/s (wave " +
                           std::to_string(s.omega_radps) + " rad/s, speed " + std::to_string(s.forward_speed_mps) +
                           " m/s) is not positive: the ship keeps pace with or outruns these following waves");
  const bool speed = s.forward_speed_mps != 0;
  res.encounter_omega_radps = we;
  res.tau = std::abs(s.forward_speed_mps) * we / s.g_mps2;
  res.near_critical_tau = speed && NearCriticalTau(res.tau);
  res.short_wavelength_m = ShortestWavelengthAtSpeed(we, s.forward_speed_mps, s.g_mps2);
  res.period_s = 2.0 * kPi / we;
  res.dt_s = res.period_s / s.steps_per_period;
  res.fs_spec = WaveResponseFreeSurface(s);
  auto built_fs = MakeWaveResponseFreeSurface(body, s);
  if (!built_fs) return std::unexpected(built_fs.error());
  Mesh fs = std::move(*built_fs);
  res.n_body = body.size();
  res.n_fs = fs.size();
  const TimeDomainOptions o = WaveResponseTimeDomain(s, res.dt_s, we);
  auto system = BoundarySystem::Build(body, fs, s.system, progress);
  if (!system) return std::unexpected(system.error());
  res.timings = system->timings();
  auto td = RankineTimeDomain::Create(body, fs, std::move(*system), o);
  if (!td) return std::unexpected(td.error());
  res.stability = td->stability();
  auto drift = DriftIntegrator::Create(body, *td, s.drift);
  if (!drift) return std::unexpected(drift.error());

  AiryWave wave;
  wave.amplitude_m = s.amplitude_m;
  wave.omega_radps = s.omega_radps;
  wave.direction_rad = s.direction_rad;
  wave.ramp_s = s.ramp_periods * res.period_s;
  if (radiation) {
    PrescribedMotion pm;
    pm.mode = s.radiation_mode;
    pm.amplitude = s.radiation_amplitude;
    pm.omega_radps = s.omega_radps;
    pm.ramp_s = wave.ramp_s;
    if (auto st = td->SetPrescribedMotion(pm); !st) return std::unexpected(st.error());
  } else {
    td->SetIncidentWave(wave);
  }
  if (s.free) {
    if (auto st = td->SetFreeMotion(s.motion); !st) return std::unexpected(st.error());
  }
  res.ramp_s = wave.ramp_s;
  res.setup_s = Seconds(t_setup);

  const int spp = s.steps_per_period;
  const long total = static_cast<long>(s.periods) * spp;
  const long first = total - static_cast<long>(s.analysis_periods) * spp;
  DriftRunningMean running;
  running.Resize(s.drift_window_periods * spp);
  res.drift_window_s = s.drift_window_periods * res.period_s;
  DriftTerms inst, sum;
  sum.SetZero();
  Vector6d fc = Vector6d::Zero(), fsn = Vector6d::Zero();
  Vector6d kc = Vector6d::Zero(), ks = Vector6d::Zero();
  Eigen::Vector3cd period_last = Eigen::Vector3cd::Zero(), period_before = Eigen::Vector3cd::Zero();
  const int nf = fs.size();
  Eigen::VectorXd pc = Eigen::VectorXd::Zero(nf), psn = Eigen::VectorXd::Zero(nf);
  res.time_s.reserve(static_cast<std::size_t>(total));
  res.drift_fx.reserve(static_cast<std::size_t>(total));
  res.drift_fy.reserve(static_cast<std::size_t>(total));
  res.drift_mz.reserve(static_cast<std::size_t>(total));
  res.position.reserve(static_cast<std::size_t>(total));
  const double amplitude = radiation ? s.radiation_amplitude : s.amplitude_m;  // results are per its square
  const double inv_a2 = 1.0 / (amplitude * amplitude);
  const auto t_step = Clock::now();
  for (long k = 0; k < total; ++k) {
    td->Step();
    drift->Evaluate(*td, inst);
    running.Push(inst);
    const double t = td->time_s();
    res.time_s.push_back(t);
    res.drift_fx.push_back(running.mean().total(0) * inv_a2);
    res.drift_fy.push_back(running.mean().total(1) * inv_a2);
    res.drift_mz.push_back(running.mean().total(5) * inv_a2);
    res.position.push_back(td->position());
    if (k >= first) {
      double sn = 0, c = 0;
      dmath::SinCos(we * t, &sn, &c);
      const Vector6d f = td->disturbance_force() + td->froude_krylov_force();
      fc += c * f, fsn += sn * f;
      // the last two periods' force amplitudes, for periodicity_error
      const long from_end = total - 1 - k;
      if (from_end < 2L * spp) {
        Eigen::Vector3cd& p = from_end < spp ? period_last : period_before;
        p += f.head<3>().cast<std::complex<double>>() * std::complex<double>(c, sn);
      }
      kc += c * td->froude_krylov_force(), ks += sn * td->froude_krylov_force();
      for (int i = 0; i < DriftTerms::kCount; ++i) sum[i] += inst[i];
      const Eigen::VectorXd& phi = td->fs_potential();
      for (int i = 0; i < nf; ++i) {
        pc(i) += c * phi(i);
        psn(i) += sn * phi(i);
      }
    }
    if (progress && (k % spp == 0 || k + 1 == total))
      progress("time stepping", static_cast<double>(k + 1) / static_cast<double>(total));
  }
  res.stepping_s = Seconds(t_step);
  res.end_time_s = td->time_s();
  res.fs_elevation = td->fs_elevation();
  res.fs_incident_elevation.setZero(nf);
  if (!radiation)
    for (int i = 0; i < nf; ++i)
      res.fs_incident_elevation(i) = td->IncidentElevation(fs.panels[static_cast<std::size_t>(i)].centroid, res.end_time_s);
  res.free_surface = fs;
  res.analysis_start_s = first * res.dt_s;
  // q(t) = Re(Q e^{-i w t}) = Re Q cos + Im Q sin
  const double nsamp = static_cast<double>(total - first);
  const double scale = 2.0 / nsamp / amplitude;
  // motions: a least-squares fit of offset + drift rate + the harmonic over the window, since a free mode without
  // restoring (surge, sway, yaw) keeps whatever mean velocity the start left it
  Eigen::Matrix4d ata = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, 6> atb = Eigen::Matrix<double, 4, 6>::Zero();
  for (long k = first; k < total; ++k) {
    const double t = res.time_s[static_cast<std::size_t>(k)];
    double sn = 0, c = 0;
    dmath::SinCos(we * t, &sn, &c);
    const double tc = (t - res.time_s[static_cast<std::size_t>(first)]) / res.period_s;
    const Eigen::Vector4d row(1.0, tc, c, sn);
    ata += row * row.transpose();
    atb += row * res.position[static_cast<std::size_t>(k)].transpose();
  }
  const Eigen::Matrix<double, 4, 6> coef = ata.ldlt().solve(atb);
  for (int j = 0; j < 6; ++j) {
    res.motion(j) = std::complex<double>(coef(2, j), coef(3, j)) / amplitude;
    res.excitation(j) = std::complex<double>(fc(j), fsn(j)) * scale;
    res.froude_krylov(j) = std::complex<double>(kc(j), ks(j)) * scale;
  }
  if (!s.free) res.motion.setZero();
  for (int i = 0; i < DriftTerms::kCount; ++i) res.drift[i] = sum[i] * (inv_a2 / nsamp);
  res.periodicity_error = s.analysis_periods >= 2 && period_last.norm() > 0
                              ? (period_last - period_before).norm() / period_last.norm()
                              : std::numeric_limits<double>::quiet_NaN();
  if (speed) {  // the far-field forms are the zero-speed ones' (file comment)
    res.far_field.ring = -1;
    res.far_field_maruo.ring = -1;
    return res;
  }

  // far field: the total potential's complex amplitude on the free surface (incident: Phi_I = -i (g A / w) e^{i chi})
  Eigen::VectorXcd phi_total(nf), phi_dist(nf);
  const waves::PlaneWave w = td->IncidentPlaneWave();
  double sb = 0, cb = 0;
  dmath::SinCos(w.to_rad, &sb, &cb);
  for (int i = 0; i < nf; ++i) {
    const Eigen::Vector3d& x = fs.panels[static_cast<std::size_t>(i)].centroid;
    const double chi = w.k_1pm * (x.x() * cb + x.y() * sb) + w.phase_rad;
    double sc = 0, cc = 0;
    dmath::SinCos(chi, &sc, &cc);
    const std::complex<double> inc =
        radiation ? std::complex<double>(0, 0)
                  : std::complex<double>(0, -s.g_mps2 * s.amplitude_m / s.omega_radps) * std::complex<double>(cc, sc);
    phi_dist(i) = std::complex<double>(pc(i), psn(i)) * (2.0 / nsamp);
    phi_total(i) = inc + phi_dist(i);
  }
  // the extra damping's mean power at amplitude A: 1/2 omega^2 Re(xi^H B xi)
  double dissipated_w = 0;
  if (s.free) {
    const Vector6cd xi = res.motion * s.amplitude_m;
    const std::complex<double> q = xi.adjoint() * s.motion.extra_damping.cast<std::complex<double>>() * xi;
    dissipated_w = std::max(0.0, 0.5 * we * we * q.real());
  }
  res.dissipated_power_w = dissipated_w * inv_a2;
  // the waterline's own extent: the largest distance of a ring-0 vertex
  double r_wl = 0;
  for (int j = 0; j < fs.cols; ++j) {
    const Eigen::Vector3d& v = fs.vertices[static_cast<std::size_t>(j)];
    r_wl = std::max(r_wl, std::sqrt(v.x() * v.x() + v.y() * v.y()));
  }
  auto contour = [&](double wavelengths, FarFieldDrift& out, MaruoDrift& maruo) {
    int ring = RingAtDistance(fs, r_wl + wavelengths * res.wavelength_m);
    if (ring < 0) return false;
    // in the clear water: the ring and its neighbours of the radial stencil (3 either side) not in the beach
    while (ring > 0 && fs.panels[static_cast<std::size_t>(std::min(ring + 3, fs.rows - 1) * fs.cols)].beach_weight > 0)
      --ring;
    if (ring < 3) return false;  // squeezed against the body by the beach: no contour in clear water
    auto ff = MomentumFluxDrift(fs, phi_total, ring, s.omega_radps, s.rho_kgpm3, s.g_mps2, s.reference_point);
    if (!ff) return false;
    out = *ff;
    if (radiation) {  // no incident wave: the momentum flux is the radiated waves' own, Maruo's form does not apply
      maruo = MaruoDrift{};
      maruo.ring = -1;
    } else {
      auto fm = MaruoFarFieldDrift(fs, phi_dist, ring, s.omega_radps, s.rho_kgpm3, s.g_mps2, s.direction_rad,
                                   dissipated_w);
      if (!fm) return false;
      maruo = *fm;
    }
    out.fx_n *= inv_a2;
    out.fy_n *= inv_a2;
    out.mz_nm *= inv_a2;
    out.energy_flux_w *= inv_a2;
    maruo.fx_n *= inv_a2;
    maruo.fy_n *= inv_a2;
    maruo.scattered_power_w *= inv_a2;
    maruo.dissipated_power_w *= inv_a2;
    return true;
  };
  if (!contour(s.far_field_wavelengths, res.far_field, res.far_field_maruo)) {
    res.far_field.ring = -1;
    res.far_field_maruo.ring = -1;
  }
  for (double d : {0.5, 1.0, 1.5, 2.0, 2.5}) {
    FarFieldDrift f;
    MaruoDrift m;
    if (contour(d, f, m) && (res.far_field_contours.empty() || res.far_field_contours.back().second.ring != f.ring)) {
      res.far_field_contours.emplace_back(d, f);
      res.far_field_maruo_contours.emplace_back(d, m);
    }
  }
  return res;
}

}  // namespace shipsim::panel

#include "rt_core/panel/turning_response.h"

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
using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }
}  // namespace

FreeSurfaceSnapshot SnapshotFreeSurface(const RankineTimeDomain& td, const Mesh& fs, double requested_t_s,
                                        double t_s) {
  const double inv_a = 1.0 / td.incident_wave().amplitude_m;
  FreeSurfaceSnapshot snap;
  snap.requested_t_s = requested_t_s;
  snap.t_s = t_s;
  snap.pose = td.frame_pose();
  snap.elevation_m = td.fs_elevation() * inv_a;
  snap.incident_elevation_m.resize(fs.size());
  for (int i = 0; i < fs.size(); ++i)
    snap.incident_elevation_m(i) =
        td.IncidentElevation(fs.panels[static_cast<std::size_t>(i)].centroid, td.time_s()) * inv_a;
  return snap;
}

BasisFlow InterpolateManeuver(const std::vector<ManeuverSample>& m, double t) {
  if (m.empty()) return {};
  if (t <= m.front().t_s) return m.front().basis;
  if (t >= m.back().t_s) return m.back().basis;
  const auto it = std::upper_bound(m.begin(), m.end(), t, [](double v, const ManeuverSample& s) { return v < s.t_s; });
  const ManeuverSample& b = *it;
  const ManeuverSample& a = *(it - 1);
  const double f = (t - a.t_s) / (b.t_s - a.t_s);
  auto lerp = [f](double x, double y) { return x + f * (y - x); };
  return {lerp(a.basis.u0_mps, b.basis.u0_mps), lerp(a.basis.v0_mps, b.basis.v0_mps),
          lerp(a.basis.r0_radps, b.basis.r0_radps)};
}

std::expected<TurningResult, std::string> RunTurningResponse(const Mesh& body, const TurningSettings& s,
                                                             const ProgressFn& progress) {
  const WaveResponseSettings& w = s.wave;
  if (s.maneuver.empty()) return std::unexpected("maneuver: no samples");
  for (std::size_t i = 0; i < s.maneuver.size(); ++i) {
    const ManeuverSample& m = s.maneuver[i];
    if (!std::isfinite(m.t_s) || !std::isfinite(m.basis.u0_mps) || !std::isfinite(m.basis.v0_mps) ||
        !std::isfinite(m.basis.r0_radps))
      return std::unexpected("maneuver sample " + std::to_string(i) + ": not finite");
    if (i == 0 ? m.t_s != 0 : !(m.t_s > s.maneuver[i - 1].t_s))
      return std::unexpected("maneuver sample " + std::to_string(i) + ": times must start at 0 and increase");
  }
  if (s.settle_periods < 5) return std::unexpected("settle periods: at least 5 (the ramp takes 4)");
  if (!(w.omega_radps > 0) || !(w.amplitude_m > 0) || w.steps_per_period < 8 || w.radiation_mode >= 0)
    return std::unexpected("the wave: a positive frequency and amplitude, at least 8 steps per period, no radiation");
  const auto t_setup = Clock::now();
  // the straight course: the maneuver's first speed, not its turn
  const BasisFlow first{s.maneuver.front().basis.u0_mps, s.maneuver.front().basis.v0_mps, 0.0};
  WaveResponseSettings ws = w;
  ws.forward_speed_mps = first.u0_mps;
  const double k = waves::DeepWaterWavenumber(w.omega_radps, w.g_mps2);
  auto encounter = [&](const BasisFlow& b, double heading) {
    double sn = 0, cs = 1;
    dmath::SinCos(w.direction_rad - heading, &sn, &cs);
    return w.omega_radps - k * (b.u0_mps * cs + b.v0_mps * sn);
  };
  const double we0 = encounter(first, 0.0);
  if (!(we0 > 1e-3 * w.omega_radps))
    return std::unexpected("the encounter frequency at the start, " + std::to_string(we0) +
                           " rad/s, is not positive: the ship keeps pace with or outruns these following waves");
  TurningResult res;
  res.initial_encounter_omega_radps = we0;
  const double period = 2 * kPi / we0;
  res.dt_s = period / w.steps_per_period;
  res.settle_s = s.settle_periods * period;
  auto built_fs = MakeWaveResponseFreeSurface(body, ws);
  if (!built_fs) return std::unexpected(built_fs.error());
  Mesh fs = std::move(*built_fs);
  res.n_body = body.size();
  res.n_fs = fs.size();
  TimeDomainOptions o = WaveResponseTimeDomain(ws, res.dt_s, we0);  // (its forward speed: the first u0)
  o.maneuvering = true;
  o.rotation_m_terms = s.rotation_m_terms;
  auto system = BoundarySystem::Build(body, fs, w.system, progress);
  if (!system) return std::unexpected(system.error());
  auto td = RankineTimeDomain::Create(body, fs, std::move(*system), o);
  if (!td) return std::unexpected(td.error());
  res.stability = td->stability();
  auto drift = DriftIntegrator::Create(body, *td, w.drift);
  if (!drift) return std::unexpected(drift.error());
  AiryWave wave;
  wave.amplitude_m = w.amplitude_m;
  wave.omega_radps = w.omega_radps;
  wave.direction_rad = w.direction_rad;
  wave.ramp_s = std::min(4, s.settle_periods - 1) * period;
  td->SetIncidentWave(wave);
  if (w.free) {
    if (auto st = td->SetFreeMotion(w.motion); !st) return std::unexpected(st.error());
  }
  td->SetBasisFlow(first);
  res.setup_s = Seconds(t_setup);

  const double duration = s.maneuver.back().t_s;
  const long total = static_cast<long>(std::ceil((res.settle_s + duration) / res.dt_s - 1e-9));
  const double inv_a = 1.0 / w.amplitude_m, inv_a2 = inv_a * inv_a;
  std::vector<double> snapshots = s.snapshot_times_s;
  std::sort(snapshots.begin(), snapshots.end());
  std::size_t next_snapshot = 0;
  std::vector<Vector6d> prefix(1, Vector6d::Zero());  // prefix sums of the drift
  for (auto* v : {&res.time_s, &res.encounter_omega_radps, &res.tau}) v->reserve(static_cast<std::size_t>(total));
  DriftTerms inst;
  const auto t_step = Clock::now();
  for (long step = 0; step < total; ++step) {
    // the basis flow over this step: the maneuver's at the step's middle (the straight course before it)
    const double t_mid = td->time_s() + 0.5 * res.dt_s - res.settle_s;
    if (t_mid > 0) td->SetBasisFlow(InterpolateManeuver(s.maneuver, t_mid));
    td->Step();
    drift->Evaluate(*td, inst);
    const double t = td->time_s() - res.settle_s;
    const BasisFlow& b = td->basis_flow();
    const double we = encounter(b, td->frame_pose().heading_rad);
    res.time_s.push_back(t);
    res.pose.push_back(td->frame_pose());
    res.basis.push_back(b);
    res.encounter_omega_radps.push_back(we);
    res.tau.push_back(std::hypot(b.u0_mps, b.v0_mps) * std::abs(we) / w.g_mps2);
    res.position.push_back(td->position() * inv_a);
    res.drift.push_back(inst.total * inv_a2);
    prefix.push_back(prefix.back() + res.drift.back());
    // the mean over the local encounter period ending here
    const long n = std::lround(2 * kPi / std::max(std::abs(we), 1e-3 * w.omega_radps) / res.dt_s);
    const long have = static_cast<long>(res.drift.size());
    res.drift_mean.push_back(n >= 1 && n <= have
                                 ? Vector6d((prefix.back() - prefix[static_cast<std::size_t>(have - n)]) / n)
                                 : Vector6d::Constant(std::numeric_limits<double>::quiet_NaN()));
    while (next_snapshot < snapshots.size() && t >= snapshots[next_snapshot] - 0.5 * res.dt_s) {
      res.snapshots.push_back(SnapshotFreeSurface(*td, fs, snapshots[next_snapshot], t));
      ++next_snapshot;
    }
    if (progress && (step % w.steps_per_period == 0 || step + 1 == total))
      progress(t < 0 ? "straight course" : "maneuver", static_cast<double>(step + 1) / static_cast<double>(total));
  }
  res.stepping_s = Seconds(t_step);
  res.convection_misses = td->convection_misses();
  res.free_surface = std::move(fs);
  return res;
}

}  // namespace shipsim::panel

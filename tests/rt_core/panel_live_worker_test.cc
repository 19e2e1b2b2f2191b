// The panel solver as the loop's worker (rt_core/panel/live_worker.h): its answers against the offline turning
// driver (turning_response.h) on the same body, wave and maneuver, fed as the loop's snapshots in the maneuvering
// model's axes and the loop's earth frame (so that the frame conversions of the one seam are checked against a
// computation that never saw them); its warm-up and restarts; determinism; and a restarted solver against a fresh one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "rt_core/panel/body_meshes.h"
#include "rt_core/panel/live_worker.h"
#include "rt_core/panel/turning_response.h"
#include "rt_core/seakeeping/frames.h"
#include "rt_core/waves.h"
#include "tests/rt_core/counting_allocator.h"

namespace shipsim::panel {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

// A hemisphere of radius 1 m, free in heave, at Fn 0.3 (on its radius) in head waves of ka = 1: small enough for CI
// (16 x 6 body panels and a short domain), with the forward-speed and maneuvering terms all running.
WaveResponseSettings Hemisphere() {
  WaveResponseSettings s;
  s.omega_radps = std::sqrt(kG);
  s.direction_rad = kPi;
  s.panels_per_wavelength = 10;
  s.panels_per_short_wavelength = 0;
  s.domain_wavelengths = 1.5;
  s.beach_wavelengths = 0.6;
  s.forward_speed_mps = 0.3 * std::sqrt(kG);
  s.free = true;
  s.motion.mass.diagonal() << 2146, 2146, 2146, 500, 500, 500;
  s.motion.restoring(2, 2) = 1025.0 * kG * kPi;
  s.motion.free = {false, false, true, false, false, false};
  s.amplitude_m = 0.05;
  return s;
}

// The body held, a coarse free surface, 20 steps per design encounter period, a ramp of one period: the settings
// of the tests on the worker's bookkeeping (not its physics).
LiveWorkerSettings HeldCoarse() {
  LiveWorkerSettings ls;
  ls.wave = Hemisphere();
  ls.wave.panels_per_wavelength = 6;
  ls.wave.free = false;
  ls.dt_s = 2 * kPi / EncounterFrequency(ls.wave.omega_radps, ls.wave.direction_rad, ls.wave.forward_speed_mps, kG) / 20;
  ls.ramp_periods = 1;
  return ls;
}

// The speed at which Hemisphere()'s head sea is met at tau = 1/4: u (omega + k u) / g = 1/4, k = 1, omega = sqrt(g).
double CriticalSpeed() { return 0.5 * (-std::sqrt(kG) + std::sqrt(kG + 4 * 0.25 * kG)); }

// The loop's snapshots of a maneuver given in its own axes (y to starboard, r > 0 to starboard, heading clockwise
// from north), integrated exactly (constant u, v, r over each interval), starting at the origin heading north.
struct LoopTrack {
  double u = 0, v = 0, r = 0;
  WorkerSnapshot At(double t, const WaveEnvironment& sea) const {
    WorkerSnapshot s;
    s.t_s = t;
    s.u_mps = u, s.v_mps = v, s.r_radps = r;
    s.psi_rad = r * t;
    // d(x + i y)/dt = (u + i v) e^{i psi}: x north, y east, psi clockwise
    if (r == 0) {
      s.x_m = u * t;
      s.y_m = v * t;
    } else {
      const double sn = std::sin(r * t), cs = std::cos(r * t);
      s.x_m = (u * sn - v * (1 - cs)) / r;
      s.y_m = (u * (1 - cs) + v * sn) / r;
    }
    s.waves = sea;
    return s;
  }
};

// The sea of the loop in which the offline driver's wave (travel towards direction_rad from the frame's initial x,
// counter-clockwise, phase 0 at the origin at t = 0) meets a ship heading north from the origin.
WaveEnvironment SeaFor(const WaveResponseSettings& w) {
  WaveEnvironment e;
  e.height_m = 2 * w.amplitude_m;
  e.period_s = 2 * kPi / w.omega_radps;
  // the loop's travel direction (from north towards east) is -direction_rad; the sea is given by where it comes from
  e.direction_rad = std::remainder(-w.direction_rad - kPi, 2 * kPi);
  return e;
}

GTEST_TEST(PanelLiveWorkerTest, ARestartedSolverIsAFreshOne) {
  WaveResponseSettings w = Hemisphere();
  const Mesh body = MakeHemisphere(1.0, 16, 6);
  auto fs = MakeWaveResponseFreeSurface(body, w);
  ASSERT_TRUE(fs) << fs.error();
  const double we = EncounterFrequency(w.omega_radps, w.direction_rad, w.forward_speed_mps, kG);
  TimeDomainOptions o = WaveResponseTimeDomain(w, 2 * kPi / we / 30, we);
  o.maneuvering = true;
  auto make = [&] {
    auto sys = BoundarySystem::Build(body, *fs, w.system);
    EXPECT_TRUE(sys);
    auto td = RankineTimeDomain::Create(body, *fs, std::move(*sys), o);
    EXPECT_TRUE(td) << td.error();
    EXPECT_TRUE(td->SetFreeMotion(w.motion));
    td->SetIncidentWave({w.amplitude_m, w.omega_radps, w.direction_rad, 0.3, 2.0});
    return std::move(*td);
  };
  RankineTimeDomain a = make(), b = make();
  // a: 40 steps of a turn, then a restart; b: fresh. Then both the same 60 steps of another turn.
  for (int i = 0; i < 40; ++i) {
    a.SetBasisFlow({w.forward_speed_mps, 0.1, 0.05});
    a.Step();
  }
  a.Restart();
  EXPECT_EQ(a.time_s(), 0.0);
  for (int i = 0; i < 60; ++i) {
    const BasisFlow f{w.forward_speed_mps * (1 - 0.002 * i), -0.05, -0.02};
    a.SetBasisFlow(f);
    b.SetBasisFlow(f);
    a.Step();
    b.Step();
  }
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(a.position()(j), b.position()(j)) << j;
    EXPECT_EQ(a.disturbance_force()(j), b.disturbance_force()(j)) << j;
  }
  EXPECT_EQ((a.fs_elevation() - b.fs_elevation()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.frame_pose().heading_rad, b.frame_pose().heading_rad);
}

// The live worker fed a starboard turn as the loop's snapshots (every panel step) gives what the offline driver gives
// for the same turn in the panel frame: the running-mean drift and the heave, to rounding. The turn's sway and yaw
// rate ramp in linearly over ramp_s (the worker interpolates the snapshots' velocities linearly; the offline driver
// its samples) and the loop's track is integrated in the loop's own frame (x north, y east, psi clockwise), each
// step at its middle's velocities. The offline driver gets the turn as (u, -v, -r) and a wave with phase 0 at the
// start; nothing else of the loop's frames. A wrong sign of the pose's heading, of the wave's direction or of the
// time origin's phase moves the answers by far more than 1e-6.
GTEST_TEST(PanelLiveWorkerTest, TheLiveWorkerIsTheOfflineTurningDriverFedTheLoopsSnapshots) {
  const Mesh body = MakeHemisphere(1.0, 16, 6);
  WaveResponseSettings w = Hemisphere();
  w.direction_rad = 0.75 * kPi;  // in the panel frame: travelling to the port bow's side, from the starboard quarter
  const double we = EncounterFrequency(w.omega_radps, w.direction_rad, w.forward_speed_mps, kG);
  const int settle_periods = 6;
  const double u = w.forward_speed_mps, v = 0.08, r = 0.04;  // sway to starboard, turning to starboard
  TurningSettings ts;
  ts.wave = w;
  ts.wave.steps_per_period = 30;
  ts.settle_periods = settle_periods;
  const double dt = 2 * kPi / we / 30, ramp_s = 20 * dt, turn_s = 12.0;
  ts.maneuver = {{0.0, {u, 0, 0}}, {ramp_s, {u, -v, -r}}, {turn_s, {u, -v, -r}}};
  auto off = RunTurningResponse(body, ts);
  ASSERT_TRUE(off) << off.error();
  ASSERT_NEAR(off->dt_s, dt, 1e-15);
  const double settle_s = off->settle_s;

  LiveWorkerSettings ls;
  ls.wave = w;
  ls.dt_s = off->dt_s;
  ls.ramp_periods = 4;  // the offline driver's
  auto lw = LiveWorker::Create(body, ls);
  ASSERT_TRUE(lw) << lw.error();
  const WaveEnvironment sea = SeaFor(w);
  // the loop's velocities at time t (its axes), and its track
  auto velocity = [&](double t) {
    const double f = std::clamp((t - settle_s) / ramp_s, 0.0, 1.0);
    return Eigen::Vector3d(u, f * v, f * r);
  };
  WorkerSnapshot s;
  s.waves = sea;
  const int total = static_cast<int>(off->time_s.size());
  WorkerResult res;
  long not_ready = 0;
  std::vector<WorkerResult> answers;
  for (int n = 0; n <= total; ++n) {
    s.tick = static_cast<uint64_t>(n);
    s.t_s = n * dt;
    const Eigen::Vector3d vel = velocity(s.t_s);
    s.u_mps = vel(0), s.v_mps = vel(1), s.r_radps = vel(2);
    lw.value()->Compute(s, &res);
    if (res.status & kWorkerNotReady) ++not_ready;
    answers.push_back(res);
    // the next step: constant (u, v, r) at its middle; d(x + i y)/dt = (u + i v) e^{i psi}
    const Eigen::Vector3d m = velocity(s.t_s + 0.5 * dt);
    const double a = m(2) * dt;
    const double ds = a != 0 ? std::sin(a) / m(2) : dt, dc = a != 0 ? (1 - std::cos(a)) / m(2) : 0;
    const double lx = ds * m(0) - dc * m(1), ly = dc * m(0) + ds * m(1);
    const double c = std::cos(s.psi_rad), sn = std::sin(s.psi_rad);
    s.x_m += c * lx - sn * ly;
    s.y_m += sn * lx + c * ly;
    s.psi_rad += a;
  }
  EXPECT_EQ(lw.value()->restarts(), 1);
  // not ready while the ramp (4 periods) and the first window (1 period) run: snapshots 0 to 5 x 30 - 1
  EXPECT_EQ(not_ready, 5 * 30);
  EXPECT_GT(std::abs(s.psi_rad), 0.4);  // the turn happened (0.04 rad/s for 12 s)
  // compare at the end of each step of the turn's last half
  double worst_drift = 0, worst_heave = 0, scale = 0;
  int compared = 0;
  for (int i = total / 2; i < total; ++i) {
    const WorkerResult& a = answers[static_cast<std::size_t>(i + 1)];  // snapshot i + 1 ends offline step i
    const Vector6d d_off = off->drift_mean[static_cast<std::size_t>(i)] * (w.amplitude_m * w.amplitude_m);
    if (!std::isfinite(d_off(0))) continue;
    ++compared;
    // the offline drift is about the reference point (0 here) in panel axes; the worker's in maneuvering axes
    const Vector4d expect = seakeeping::ManeuveringForces(d_off);
    scale = std::max(scale, expect.head<2>().norm());
    worst_drift = std::max(worst_drift, (a.wave_forces - expect).cwiseAbs().maxCoeff());
    const double heave_off = off->position[static_cast<std::size_t>(i)](2) * w.amplitude_m;
    worst_heave = std::max(worst_heave, std::abs(a.motions[2] - (-heave_off)));  // z down
  }
  std::printf("live vs offline over %d steps: drift %.3g N of %.3g N, heave %.3g m\n", compared, worst_drift, scale,
              worst_heave);
  EXPECT_GT(compared, total / 4);
  ASSERT_GT(scale, 1e-3);  // a drift to compare
  EXPECT_LT(worst_drift, 1e-6 * scale);
  EXPECT_LT(worst_heave, 1e-6 * w.amplitude_m);
}

GTEST_TEST(PanelLiveWorkerTest, ItWarmsUpRestartsAfterAGapAResetOrANewSeaAndRefusesSeasItWasNotBuiltFor) {
  const Mesh body = MakeHemisphere(1.0, 12, 4);
  LiveWorkerSettings ls;
  ls.wave = Hemisphere();
  ls.wave.panels_per_wavelength = 6;
  ls.wave.free = false;
  const double we = EncounterFrequency(ls.wave.omega_radps, ls.wave.direction_rad, ls.wave.forward_speed_mps, kG);
  ls.dt_s = 2 * kPi / we / 20;
  ls.ramp_periods = 2;
  ls.restart_gap_s = 1.0;
  auto created = LiveWorker::Create(body, ls);
  ASSERT_TRUE(created) << created.error();
  LiveWorker& lw = **created;
  const WaveEnvironment sea = SeaFor(ls.wave);
  const LoopTrack track{ls.wave.forward_speed_mps, 0, 0};
  WorkerResult r;
  auto at = [&](double t, const WaveEnvironment& e) {
    WorkerSnapshot s = track.At(t, e);
    lw.Compute(s, &r);
    return r.status;
  };
  // warming up: the ramp (2 periods) and a window (1): not ready until 3 periods have run
  const double period = 2 * kPi / we;
  EXPECT_EQ(at(0, sea), kWorkerNotReady | kLiveWarmingUp | kLiveRestarted | kWorkerRestarted);
  double t = 0;
  for (; t < 3 * period - 2 * ls.dt_s; t += ls.dt_s) EXPECT_TRUE(at(t, sea) & kWorkerNotReady) << t;
  for (t += 4 * ls.dt_s; t < 4 * period; t += ls.dt_s) EXPECT_EQ(at(t, sea), 0u) << t;
  EXPECT_EQ(lw.restarts(), 1);
  // a gap longer than restart_gap_s: a new ramp
  t += 1.5;
  EXPECT_EQ(at(t, sea), kWorkerNotReady | kLiveWarmingUp | kLiveRestarted | kWorkerRestarted);
  EXPECT_EQ(lw.restarts(), 2);
  // a gap shorter than it: caught up, no restart
  t += 0.5;
  EXPECT_EQ(at(t, sea) & kLiveRestarted, 0u);
  // back in time (the loop was reset)
  EXPECT_EQ(at(0.0, sea) & kLiveRestarted, kLiveRestarted);
  // the sea changed (its height): a restart
  WaveEnvironment higher = sea;
  higher.height_m *= 2;
  EXPECT_EQ(at(ls.dt_s, higher) & kLiveRestarted, kLiveRestarted);
  EXPECT_EQ(lw.restarts(), 4);
  // seas it does not take: zeros, not ready, and a restart when a good one comes back
  WaveEnvironment other = sea;
  other.period_s *= 1.2;
  WaveEnvironment irregular = sea;
  irregular.spectrum = WaveSpectrum::kJonswap;
  for (const WaveEnvironment& e : {WaveEnvironment{}, other, irregular}) {
    EXPECT_EQ(at(2 * ls.dt_s, e), kWorkerNotReady | kLiveUnsupportedSea);
    EXPECT_EQ(r.wave_forces.norm(), 0.0);
  }
  EXPECT_EQ(at(3 * ls.dt_s, higher) & kLiveRestarted, kLiveRestarted);
  // a snapshot with a NaN velocity is refused without stepping
  const long steps = lw.panel_steps();
  WorkerSnapshot bad = track.At(4 * ls.dt_s, higher);
  bad.r_radps = std::nan("");
  lw.Compute(bad, &r);
  EXPECT_EQ(r.status, kWorkerNotReady | kLiveBadSnapshot);
  EXPECT_EQ(lw.panel_steps(), steps);
}

GTEST_TEST(PanelLiveWorkerTest, ItDoesNotAnswerNearTauAQuarterAndRestartsWhenTheShipLeavesIt) {
  // the design case (Fn 0.3 head seas, ka 1) is at tau 0.39; the same sea met at u 0.649 m/s is at tau 0.25:
  // u (omega + k u) / g = 1/4 with k = 1, omega = sqrt(g)
  const Mesh body = MakeHemisphere(1.0, 12, 4);
  const LiveWorkerSettings ls = HeldCoarse();
  const double we = EncounterFrequency(ls.wave.omega_radps, ls.wave.direction_rad, ls.wave.forward_speed_mps, kG);
  auto created = LiveWorker::Create(body, ls);
  ASSERT_TRUE(created) << created.error();
  LiveWorker& lw = **created;
  const WaveEnvironment sea = SeaFor(ls.wave);
  const double u_critical = CriticalSpeed();
  const LoopTrack design{ls.wave.forward_speed_mps, 0, 0}, slow{u_critical, 0, 0}, near{1.15 * u_critical, 0, 0};
  EXPECT_NEAR(lw.SnapshotTau(design.At(0, sea)), ls.wave.forward_speed_mps * we / kG, 1e-12);
  EXPECT_NEAR(lw.SnapshotTau(slow.At(0, sea)), 0.25, 1e-12);
  // sway counts in the speed and in the encounter: the same tau from (u, v) turned by the drift angle with the sea
  WorkerSnapshot drifting = slow.At(0, sea);
  drifting.u_mps = u_critical * std::cos(0.3), drifting.v_mps = u_critical * std::sin(0.3), drifting.psi_rad = -0.3;
  EXPECT_NEAR(lw.SnapshotTau(drifting), 0.25, 1e-12);
  WorkerResult r;
  double t = 0;
  for (; t < 3 * 2 * kPi / we; t += ls.dt_s) lw.Compute(design.At(t, sea), &r);
  ASSERT_EQ(r.status, 0u);
  const long steps = lw.panel_steps();
  lw.Compute(slow.At(t, sea), &r);
  EXPECT_EQ(r.status, kWorkerNotReady | kLiveCriticalTau);
  EXPECT_EQ(r.wave_forces.norm(), 0.0);
  EXPECT_EQ(lw.panel_steps(), steps);  // nothing stepped inside the band
  t += ls.dt_s;
  ASSERT_LT(std::abs(lw.SnapshotTau(near.At(t, sea)) - 0.25), kCriticalTauBand);  // 1.15 u: still inside
  lw.Compute(near.At(t, sea), &r);
  EXPECT_EQ(r.status, kWorkerNotReady | kLiveCriticalTau);
  EXPECT_EQ(lw.critical_tau_snapshots(), 2);
  t += ls.dt_s;
  lw.Compute(design.At(t, sea), &r);  // out of the band: a new ramp
  EXPECT_EQ(r.status, kWorkerNotReady | kLiveWarmingUp | kLiveRestarted | kWorkerRestarted);
  EXPECT_EQ(lw.restarts(), 2);
  EXPECT_EQ(lw.divergences(), 0);
}

GTEST_TEST(PanelLiveWorkerTest, ASolutionBeyondFirstOrderIsDroppedAndTheSolverRestarted) {
  // free in heave in a 5 cm wave: its heave of centimetres is made a "divergence" by a bound of 1 cm (half a
  // percent of its 2 m length); the default bound (a quarter length) never trips on it
  const Mesh body = MakeHemisphere(1.0, 12, 4);
  LiveWorkerSettings ls;
  ls.wave = Hemisphere();
  ls.wave.panels_per_wavelength = 6;
  const double we = EncounterFrequency(ls.wave.omega_radps, ls.wave.direction_rad, ls.wave.forward_speed_mps, kG);
  ls.dt_s = 2 * kPi / we / 20;
  ls.ramp_periods = 1;
  const WaveEnvironment sea = SeaFor(ls.wave);
  const LoopTrack track{ls.wave.forward_speed_mps, 0, 0};
  std::vector<uint32_t> status[2];
  long divergences[2] = {0, 0};
  for (int tight = 0; tight < 2; ++tight) {
    if (tight) ls.max_translation_lengths = 0.005;
    auto created = LiveWorker::Create(body, ls);
    ASSERT_TRUE(created) << created.error();
    LiveWorker& lw = **created;
    WorkerResult r;
    for (double t = 0; t < 4 * 2 * kPi / we; t += ls.dt_s) {
      lw.Compute(track.At(t, sea), &r);
      status[tight].push_back(r.status);
      if (r.status & kLiveDiverged) {
        EXPECT_EQ(r.wave_forces.norm(), 0.0);
        EXPECT_TRUE(r.status & kWorkerNotReady);
        EXPECT_TRUE(r.status & kWorkerDiverged);  // the loop's generic bit: counted there, reported in SimStatus
      }
      EXPECT_EQ((r.status & kLiveRestarted) != 0, (r.status & kWorkerRestarted) != 0) << t;
    }
    divergences[tight] = lw.divergences();
    if (tight) {
      EXPECT_EQ(lw.restarts(), 1 + lw.divergences());  // each divergence, then a restart
    }
  }
  EXPECT_EQ(divergences[0], 0);
  EXPECT_EQ(status[0].back(), 0u);  // the default bound: ready, answering
  EXPECT_GT(divergences[1], 0);
  // the snapshot after a divergence restarts
  for (size_t i = 0; i + 1 < status[1].size(); ++i) {
    if (status[1][i] & kLiveDiverged) {
      EXPECT_TRUE(status[1][i + 1] & kLiveRestarted) << i;
    }
  }
}

GTEST_TEST(PanelLiveWorkerTest, TheDisturbanceGridIsTheFreeSurfaceRoundTheShipInTheLoopsFrameOnceRamped) {
  // the waves the solver adds (its free surface's elevation) where WaveField shows them: every free-surface panel's
  // elevation found at its centroid taken to the loop's earth frame (x north, y east) through the frame's pose on a
  // turning track; zero off the free surface; none during the ramp or in the tau band
  const Mesh body = MakeHemisphere(1.0, 12, 4);
  const LiveWorkerSettings ls = HeldCoarse();
  const double we = EncounterFrequency(ls.wave.omega_radps, ls.wave.direction_rad, ls.wave.forward_speed_mps, kG);
  auto created = LiveWorker::Create(body, ls);
  ASSERT_TRUE(created) << created.error();
  LiveWorker& lw = **created;
  lw.EnableDisturbanceGrid(9, 0.5, 0.0);
  const WaveEnvironment sea = SeaFor(ls.wave);
  const LoopTrack track{ls.wave.forward_speed_mps, 0.05, 0.08};  // turning to starboard
  WorkerResult r;
  seakeeping::DisturbanceGrid g;
  double t = 0;
  for (; t < 2 * kPi / we - 1.5 * ls.dt_s; t += ls.dt_s) {
    lw.Compute(track.At(t, sea), &r);
    EXPECT_FALSE(lw.LatestDisturbance(&g)) << t;  // ramping
  }
  for (; t < 2.5 * 2 * kPi / we; t += ls.dt_s) lw.Compute(track.At(t, sea), &r);
  ASSERT_TRUE(lw.LatestDisturbance(&g));
  const WorkerSnapshot last = track.At(t - ls.dt_s, sea);
  EXPECT_EQ(g.n, 9);
  EXPECT_EQ(g.elevation_m.size(), 81u);
  EXPECT_DOUBLE_EQ(g.t_s, lw.solver_time_s());
  EXPECT_NEAR(g.center_x_m, last.x_m, 1e-3);  // the frame on the loop's track
  EXPECT_NEAR(g.center_y_m, last.y_m, 1e-3);
  const FramePose f = lw.solver().frame_pose();
  const Eigen::VectorXd& zeta = lw.solver().fs_elevation();
  ASSERT_GT(zeta.cwiseAbs().maxCoeff(), 1e-3);
  for (int i = 0; i < lw.free_surface().size(); ++i) {
    const Eigen::Vector3d& c = lw.free_surface().panels[static_cast<std::size_t>(i)].centroid;
    const double xs = f.x_m + std::cos(f.heading_rad) * c.x() - std::sin(f.heading_rad) * c.y();
    const double ys = f.y_m + std::sin(f.heading_rad) * c.x() + std::cos(f.heading_rad) * c.y();
    ASSERT_EQ(lw.DisturbanceAt(xs, -ys), zeta(i)) << i;
  }
  EXPECT_EQ(lw.DisturbanceAt(last.x_m + 1000, last.y_m), 0.0);  // beyond the domain
  EXPECT_EQ(lw.DisturbanceAt(g.center_x_m, g.center_y_m), 0.0);  // inside the waterline
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      EXPECT_EQ(g.elevation_m[static_cast<std::size_t>(i * 9 + j)],
                static_cast<float>(lw.DisturbanceAt(g.center_x_m + (i - 4) * 0.5, g.center_y_m + (j - 4) * 0.5)));
  // in the tau band: none
  const double u_critical = CriticalSpeed();
  WorkerSnapshot slow = track.At(t, sea);
  slow.u_mps = u_critical, slow.v_mps = 0;
  slow.psi_rad = 0;
  lw.Compute(slow, &r);
  ASSERT_EQ(r.status, kWorkerNotReady | kLiveCriticalTau);
  EXPECT_FALSE(lw.LatestDisturbance(&g));
}

// The worker started later, elsewhere and on another heading, in a sea turned with the ship and met at the same
// phase, gives the same answers as one started at the origin at t = 0: the earth-to-panel seam's heading, direction
// and time origin. The start is a quarter period after three whole ones, at the place where the wave's phase
// k.x - omega t0 is back to 0: a sign error in the time origin's phase turns the wave upside down (pi), an error in
// the heading or the sea's direction turns the wave relative to the hull.
GTEST_TEST(PanelLiveWorkerTest, AStartLaterElsewhereOnAnotherHeadingIsTheSameRelativeProblem) {
  const Mesh body = MakeHemisphere(1.0, 12, 4);
  LiveWorkerSettings ls;
  ls.wave = Hemisphere();
  ls.wave.panels_per_wavelength = 6;
  ls.wave.direction_rad = 0.8 * kPi;
  const double we = EncounterFrequency(ls.wave.omega_radps, ls.wave.direction_rad, ls.wave.forward_speed_mps, kG);
  ls.dt_s = 2 * kPi / we / 20;
  ls.ramp_periods = 1;
  auto a = LiveWorker::Create(body, ls);
  auto b = LiveWorker::Create(body, ls);
  ASSERT_TRUE(a && b);
  const WaveEnvironment sea_a = SeaFor(ls.wave);
  const double psi0 = 0.7, u = ls.wave.forward_speed_mps;
  WaveEnvironment sea_b = sea_a;
  sea_b.direction_rad = std::remainder(sea_a.direction_rad + psi0, 2 * kPi);
  const waves::PlaneWave wb = waves::EarthWave(sea_b, kG);
  const double t0 = 3.25 * 2 * kPi / wb.omega_radps;
  const double d = wb.omega_radps * t0 / wb.k_1pm;  // k d = omega t0: the phase there and then is 0
  const double x0 = d * std::cos(wb.to_rad), y0 = d * std::sin(wb.to_rad);
  WorkerResult ra, rb;
  double worst = 0, scale = 0, worst_heave = 0;
  for (int n = 0; n <= 80; ++n) {
    const double tau = n * ls.dt_s;
    WorkerSnapshot sa, sb;
    sa.t_s = tau, sa.u_mps = u, sa.x_m = u * tau, sa.waves = sea_a;
    sb.t_s = t0 + tau, sb.u_mps = u, sb.psi_rad = psi0, sb.waves = sea_b;
    sb.x_m = x0 + u * tau * std::cos(psi0), sb.y_m = y0 + u * tau * std::sin(psi0);
    (*a)->Compute(sa, &ra);
    (*b)->Compute(sb, &rb);
    ASSERT_EQ(ra.status, rb.status) << n;
    if (ra.status & kWorkerNotReady) continue;
    scale = std::max(scale, ra.wave_forces.head<2>().norm());
    worst = std::max(worst, (ra.wave_forces - rb.wave_forces).cwiseAbs().maxCoeff());
    worst_heave = std::max(worst_heave, std::abs(ra.motions[2] - rb.motions[2]));
  }
  std::printf("later, elsewhere, turned: drift differs by %.3g N of %.3g N, heave by %.3g m\n", worst, scale,
              worst_heave);
  ASSERT_GT(scale, 1e-3);
  EXPECT_LT(worst, 1e-6 * scale);
  EXPECT_LT(worst_heave, 1e-6 * ls.wave.amplitude_m);
}

// The answers are a function of the snapshots alone: two workers built alike (deterministic linear algebra) and fed
// the same turning snapshots give the same bits, answer for answer.
GTEST_TEST(PanelLiveWorkerTest, TheAnswersAreAFunctionOfTheSnapshotsAlone) {
  const Mesh body = MakeHemisphere(1.0, 12, 4);
  LiveWorkerSettings ls;
  ls.wave = Hemisphere();
  ls.wave.panels_per_wavelength = 6;
  ls.wave.system.deterministic = true;
  const double we = EncounterFrequency(ls.wave.omega_radps, ls.wave.direction_rad, ls.wave.forward_speed_mps, kG);
  ls.dt_s = 2 * kPi / we / 20;
  ls.ramp_periods = 1;
  auto a = LiveWorker::Create(body, ls);
  auto b = LiveWorker::Create(body, ls);
  ASSERT_TRUE(a && b);
  const WaveEnvironment sea = SeaFor(ls.wave);
  const LoopTrack track{ls.wave.forward_speed_mps, 0.02, 0.05};
  WorkerResult ra, rb;
  int ready = 0;
  for (int n = 0; n <= 160; ++n) {
    // two snapshots per panel step on odd n: the worker steps only when a whole step fits
    const WorkerSnapshot s = track.At(0.5 * n * ls.dt_s, sea);
    (*a)->Compute(s, &ra);
    (*b)->Compute(s, &rb);
    for (int j = 0; j < 4; ++j) ASSERT_EQ(ra.wave_forces(j), rb.wave_forces(j)) << n << " " << j;
    ASSERT_EQ(ra.motions, rb.motions) << n;
    ASSERT_EQ(ra.status, rb.status) << n;
    if (!(ra.status & kWorkerNotReady)) ++ready;
  }
  EXPECT_GT(ready, 60);
  EXPECT_EQ((*a)->panel_steps(), 80);
}

GTEST_TEST(PanelLiveWorkerTest, AnExceptionWhileSteppingRestartsTheSolutionAtTheNextSnapshot) {
  // Compute runs on the worker thread and may throw: here a real std::bad_alloc from inside it (the free surface's
  // snapshot at 1.2 periods is kept while the solver steps through it, and that allocation fails), after some of the
  // snapshot's steps are done. The WorkerThread catches it (the loop counts worker_exceptions); what matters here
  // is the solution it leaves: half-stepped. The next snapshot must restart it, not step on from there: its answers
  // from then on are those of a fresh worker started at that snapshot, to the bit.
  const Mesh body = MakeHemisphere(1.0, 12, 4);
  LiveWorkerSettings ls = HeldCoarse();
  ls.wave.system.deterministic = true;
  const double period = 2 * kPi / EncounterFrequency(ls.wave.omega_radps, ls.wave.direction_rad,
                                                     ls.wave.forward_speed_mps, kG);
  ls.snapshot_times_s = {1.2 * period};
  auto a = LiveWorker::Create(body, ls);
  ASSERT_TRUE(a) << a.error();
  ls.snapshot_times_s.clear();
  auto b = LiveWorker::Create(body, ls);
  ASSERT_TRUE(b) << b.error();
  const WaveEnvironment sea = SeaFor(ls.wave);
  const LoopTrack track{ls.wave.forward_speed_mps, 0.02, 0.05};
  WorkerResult ra, rb;
  // snapshots every 5 panel steps; the one past 1.2 periods holds the step that takes the free-surface snapshot
  const double every = 5 * ls.dt_s;
  int n = 0;
  for (; n * every < 1.2 * period - 0.5 * ls.dt_s; ++n) (*a)->Compute(track.At(n * every, sea), &ra);
  const long steps_before = (*a)->panel_steps();
  {
    shipsim::testing::AllocationFailure fail(1);
    EXPECT_THROW((*a)->Compute(track.At(n * every, sea), &ra), std::bad_alloc);
    EXPECT_TRUE(fail.fired());
  }
  const long stepped = (*a)->panel_steps() - steps_before;
  EXPECT_GT(stepped, 0);  // half-stepped: some of the snapshot's 5 steps were done
  EXPECT_LT(stepped, 5);
  const long restarts = (*a)->restarts();
  int ready = 0;
  for (int k = n + 1; k <= n + 40; ++k) {
    const WorkerSnapshot s = track.At(k * every, sea);
    (*a)->Compute(s, &ra);
    (*b)->Compute(s, &rb);
    if (k == n + 1) {
      EXPECT_EQ(ra.status & (kLiveRestarted | kWorkerRestarted), kLiveRestarted | kWorkerRestarted);
      EXPECT_EQ((*a)->restarts(), restarts + 1);
    }
    for (int j = 0; j < 4; ++j) ASSERT_EQ(ra.wave_forces(j), rb.wave_forces(j)) << k << " " << j;
    ASSERT_EQ(ra.motions, rb.motions) << k;
    ASSERT_EQ(ra.status, rb.status) << k;
    if (!(ra.status & kWorkerNotReady)) ++ready;
  }
  EXPECT_GT(ready, 20);  // and it answers again once warmed up
}

}  // namespace
}  // namespace shipsim::panel

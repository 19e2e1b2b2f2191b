// Waves on a ship at forward speed (Neumann-Kelvin; wave_response.h, drift.h): the shortest wave the free surface
// must carry, the second derivative the drift's pressure gradient needs at speed, the drift's zero-speed limit, the
// no-allocation rule for the drift at speed, and the free body's motions at speed against the frequency-domain
// solution assembled from the forced runs (fixed body in the wave, each mode oscillated alone) on the same mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "rt_core/panel/body_meshes.h"
#include "rt_core/panel/drift.h"
#include "rt_core/panel/free_decay.h"
#include "rt_core/panel/hydrostatics.h"
#include "rt_core/panel/surface_gradient.h"
#include "rt_core/panel/wave_response.h"
#include "tests/rt_core/counting_allocator.h"

namespace shipsim::panel {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;
constexpr double kRho = 1025.0;

GTEST_TEST(PanelMotionsAtSpeedTest, TheShortestWaveIsTheDownstreamRootOfTheMovingFramesDispersionRelation) {
  // the number: the S-175 (Lpp 175 m) at Fn 0.15 in head seas of lambda/L 0.7 makes waves of about 12 m
  const double l = 175, u = 0.15 * std::sqrt(kG * l), w = std::sqrt(kG * 2 * kPi / (0.7 * l));
  const double we = EncounterFrequency(w, kPi, u, kG);
  EXPECT_NEAR(we, w + (w * w / kG) * u, 1e-12);  // head seas: omega + k U
  EXPECT_NEAR(EncounterFrequency(w, 0.0, u, kG), w - (w * w / kG) * u, 1e-12);  // following seas
  const double lambda = ShortestWavelengthAtSpeed(we, u, kG);
  EXPECT_NEAR(lambda, 11.8, 0.1);
  // it solves (omega_e - k U)^2 = g k, and it is the larger of that equation's two roots
  const double k = 2 * kPi / lambda;
  EXPECT_NEAR((we - k * u) * (we - k * u), kG * k, 1e-9 * kG * k);
  const double k3 = kG / (2 * u * u) * (1 + 2 * we * u / kG - std::sqrt(1 + 4 * we * u / kG));
  EXPECT_LT(k3, k);
  // zero speed: the wave of the frequency itself
  EXPECT_NEAR(ShortestWavelengthAtSpeed(w, 0.0, kG), 0.7 * l, 1e-9);
}

// phi = x^2 - z^2 + xy + yz + xz is harmonic with Hessian [[2,1,1],[1,0,1],[1,1,-2]], so d/dn phi_x = 2 n_x + n_y +
// n_z; its gradient is linear, which the surface fit differentiates exactly. The normal-normal entry
// n^T H n is not 0 here, so a wrong trace term would show.
GTEST_TEST(PanelMotionsAtSpeedTest, TheNormalDerivativeOfPhiXComesFromTheTangentialHessianAndLaplace) {
  for (const Mesh& body : {MakeHemisphere(1.0, 24, 8), MakeWigley(WigleyForm{}, 24, 6)}) {
    auto grad = SurfaceGradient::Build(body);
    ASSERT_TRUE(grad) << grad.error();
    const int nb = body.size();
    Eigen::Matrix3Xd normals(3, nb), g(3, nb);
    Eigen::VectorXd expected(nb), component, out(nb);
    for (int i = 0; i < nb; ++i) {
      const Panel& p = body.panels[static_cast<std::size_t>(i)];
      const Eigen::Vector3d& x = p.centroid;
      normals.col(i) = p.normal;
      g.col(i) = Eigen::Vector3d(2 * x.x() + x.y() + x.z(), x.x() + x.z(), x.x() + x.y() - 2 * x.z());
      expected(i) = 2 * p.normal.x() + p.normal.y() + p.normal.z();
    }
    std::array<Eigen::Matrix3Xd, 3> work;
    NormalDerivativeOfDx(*grad, normals, g, component, work, out);
    const double err = (out - expected).cwiseAbs().maxCoeff(), rms = (out - expected).norm() / std::sqrt(nb);
    std::printf("%s: d/dn phi_x max error %.3g, rms %.3g (of values up to 2.4)\n", body.name.c_str(), err, rms);
    EXPECT_LT(err, 1e-9);  // exact: the fit reproduces linear fields
  }
}

// A hemisphere (radius 1 m, 16 x 6 panels) free in heave in head waves, ka 1: U = 1e-7 sqrt(g a) takes the whole
// forward-speed path of the drift (the pressure phi_t - U phi_x, its gradient with d/dn phi_x, the wave at x + U t,
// the m-terms) and must give U = 0's drift to the order of U.
WaveResponseSettings HemisphereInHeadWaves(double speed) {
  WaveResponseSettings s;
  s.omega_radps = std::sqrt(kG);
  s.direction_rad = kPi;
  s.panels_per_wavelength = 10;
  s.domain_wavelengths = 1.5;
  s.beach_wavelengths = 0.6;
  s.steps_per_period = 30;
  s.periods = 7;
  s.ramp_periods = 2;
  s.analysis_periods = 3;
  s.forward_speed_mps = speed;
  s.free = true;
  s.motion.mass.diagonal() << 2146, 2146, 2146, 500, 500, 500;  // rho V of the hemisphere, 2/3 pi rho
  s.motion.restoring(2, 2) = kRho * kG * kPi;
  s.motion.free = {false, false, true, false, false, false};
  return s;
}

GTEST_TEST(PanelMotionsAtSpeedTest, TheDriftAtSpeedTendsToTheZeroSpeedDrift) {
  const Mesh body = MakeHemisphere(1.0, 16, 6);
  auto a = RunWaveResponse(body, HemisphereInHeadWaves(0.0));
  WaveResponseSettings slow = HemisphereInHeadWaves(1e-7 * std::sqrt(kG));
  // sized to the short waves at this speed (2 pi U^2 / g = 6e-14 m) the free surface cannot be built, and says so
  auto refused = RunWaveResponse(body, slow);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("free surface would need"), std::string::npos) << refused.error();
  slow.panels_per_short_wavelength = 0;  // the zero-speed free surface's panels
  auto b = RunWaveResponse(body, slow);
  ASSERT_TRUE(a) << a.error();
  ASSERT_TRUE(b) << b.error();
  ASSERT_EQ(a->n_fs, b->n_fs);
  const double scale = a->drift.total.head<3>().norm();
  ASSERT_GT(scale, 0.0);
  for (int i = 0; i < DriftTerms::kCount; ++i)
    EXPECT_LT((a->drift[i] - b->drift[i]).head<3>().norm(), 1e-4 * scale) << DriftTerms::Name(i);
  EXPECT_NEAR(std::abs(b->motion(2)), std::abs(a->motion(2)), 1e-5 * std::abs(a->motion(2)));
  EXPECT_EQ(a->far_field.ring >= 0, true);  // the far field at zero speed; at speed it is not computed
  EXPECT_EQ(b->far_field.ring, -1);
}

GTEST_TEST(PanelMotionsAtSpeedTest, TheDriftAtSpeedAllocatesNothing) {
  const Mesh body = MakeHemisphere(1.0, 16, 6);
  FreeSurfaceSpec spec;
  spec.outer_distance_m = 8.0;
  spec.max_panel_m = 0.5;
  spec.beach_width_m = 3.2;
  const Mesh fs = MakeFreeSurface(body, spec);
  TimeDomainOptions o;
  o.dt_s = 2 * kPi / std::sqrt(kG) / 40;
  o.beach_nu_max_1ps = std::sqrt(kG);
  o.forward_speed_mps = 0.3 * std::sqrt(kG);
  auto sys = BoundarySystem::Build(body, fs);
  ASSERT_TRUE(sys) << sys.error();
  auto td = RankineTimeDomain::Create(body, fs, std::move(*sys), o);
  ASSERT_TRUE(td) << td.error();
  td->SetIncidentWave({0.1, std::sqrt(kG), kPi, 0.0, 3.0});
  FreeMotion fm = HemisphereInHeadWaves(0).motion;
  fm.free = {false, false, true, false, true, false};
  fm.restoring(4, 4) = 500;
  ASSERT_TRUE(td->SetFreeMotion(fm).has_value());
  auto drift = DriftIntegrator::Create(body, *td);
  ASSERT_TRUE(drift) << drift.error();
  DriftTerms terms;
  for (int k = 0; k < 5; ++k) td->Step();
  drift->Evaluate(*td, terms);
  shipsim::testing::AllocationCounter counter;
  for (int k = 0; k < 20; ++k) {
    td->Step();
    drift->Evaluate(*td, terms);
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(terms.total.head<3>().norm(), 0.0);
}

// The free body at speed is one linear system; so is the frequency-domain solution assembled from its parts:
//   (-w_e^2 M + C - Z(w_e)) xi = F(w_e),
// Z the radiation force per unit complex motion (each mode oscillated alone at w_e: added mass, damping and the
// speed's couplings) and F the exciting force on the body held fixed in the wave at speed, both from the same solver
// on the same mesh. The free run must land on the same RAOs. It checks the free motion's speed terms (the m-terms of
// xi and xi_dot in the body conditions of phi and phi_t, with A_inf split off) against the forced ones: dropping the
// m-term of xi_dot in the free motion's phi_t condition takes the heave RAO to 0.60 of this (measured), and the
// time step's error at 40 steps per period is 1-2 % (at 80 and 160: within 0.5 %, measured).
// Wigley I at ship scale (L 175 m, 24 x 4 panels a side), Fn 0.2, head seas of lambda/L 0.8 (w_e = 1.035 rad/s,
// tau 0.875, away from the heave-pitch resonance, where a slowly decaying transient blurs the comparison), the full
// Neumann-Kelvin free surface, 12 m panels: a coarse mesh (the short waves of 18 m get 1.5 panels), which the check
// does not need to be fine, since both sides use it.
GTEST_TEST(PanelMotionsAtSpeedTest, FreeMotionsAtSpeedAreTheForcedRunsFrequencyDomainSolution) {
  const double l = 175, b = l / 10;
  WigleyForm form;
  form.length_m = l;
  form.beam_m = b;
  form.draft_m = l / 16;
  const Mesh body = MakeWigley(form, 24, 4);
  const double u = 0.2 * std::sqrt(kG * l), k = 2 * kPi / (0.8 * l), w = std::sqrt(kG * k);
  const double we = EncounterFrequency(w, kPi, u, kG);
  const Hydrostatics h = ComputeHydrostatics(body, kRho, kG, 0.0);
  const double m = kRho * h.volume_m3;
  const Eigen::Vector3d k_gyr(0.35 * b, 0.25 * l, 0.25 * l);
  const Matrix6d mass = RigidBodyMassMatrix(m, Eigen::Vector3d(h.centre_of_buoyancy_m.x(), 0, 0),
                                            m * k_gyr.cwiseProduct(k_gyr).asDiagonal().toDenseMatrix());
  const Matrix6d restoring = RestoringMatrix(h);
  // one mesh for all four runs: panel size, domain and beach fixed (not sized to each run's wavelength)
  auto base = [&] {
    WaveResponseSettings s;
    s.omega_radps = w;
    s.direction_rad = kPi;
    s.forward_speed_mps = u;
    s.panels_per_wavelength = 1;
    s.panels_per_short_wavelength = 0;
    s.max_fs_panel_m = 12;
    s.domain_wavelengths = 0;
    s.min_domain_m = 2 * l;
    s.beach_wavelengths = 100;  // 0.6 of the domain
    s.steps_per_period = 80;
    s.periods = 14;
    s.ramp_periods = 4;
    s.analysis_periods = 5;
    return s;
  };
  WaveResponseSettings sf = base();
  sf.free = true;
  sf.motion.mass = mass;
  sf.motion.restoring = restoring;
  sf.motion.free = {false, false, true, false, true, false};
  auto free_run = RunWaveResponse(body, sf);
  ASSERT_TRUE(free_run) << free_run.error();
  EXPECT_NEAR(free_run->encounter_omega_radps, we, 1e-12);
  EXPECT_FALSE(free_run->near_critical_tau);
  auto fixed_run = RunWaveResponse(body, base());
  ASSERT_TRUE(fixed_run) << fixed_run.error();
  const int modes[2] = {2, 4};
  Eigen::Matrix2cd z;
  for (int c = 0; c < 2; ++c) {
    WaveResponseSettings sr = base();
    sr.omega_radps = we;
    sr.radiation_mode = modes[c];
    sr.radiation_amplitude = modes[c] == 2 ? 1.0 : 1.0 / l;
    auto r = RunWaveResponse(body, sr);
    ASSERT_TRUE(r) << r.error();
    ASSERT_EQ(r->n_fs, free_run->n_fs);
    // xi = a sin(w_e t) is the complex amplitude i a (Re(Q e^{-i w t})); the result is per a
    for (int j = 0; j < 2; ++j) z(j, c) = r->excitation(modes[j]) / std::complex<double>(0, 1);
  }
  Eigen::Matrix2cd a;
  Eigen::Vector2cd f;
  for (int i = 0; i < 2; ++i) {
    f(i) = fixed_run->excitation(modes[i]);
    for (int j = 0; j < 2; ++j)
      a(i, j) = -we * we * mass(modes[i], modes[j]) + restoring(modes[i], modes[j]) - z(i, j);
  }
  const Eigen::Vector2cd xi = a.lu().solve(f);
  for (int i = 0; i < 2; ++i) {
    const std::complex<double> ratio = free_run->motion(modes[i]) / xi(i);
    std::printf("mode %d: free %.4f, frequency domain %.4f (per m, rad/m); ratio %.4f, phase %+.4f rad\n",
                modes[i], std::abs(free_run->motion(modes[i])), std::abs(xi(i)), std::abs(ratio), std::arg(ratio));
    EXPECT_NEAR(std::abs(ratio), 1.0, 0.015) << "mode " << modes[i];
    EXPECT_NEAR(std::arg(ratio), 0.0, 0.015) << "mode " << modes[i];
  }
  std::printf("Courant %.3f..%.3f, panel Froude %.2f..%.2f, periodicity %.2g\n",
              free_run->stability.courant_largest_panel, free_run->stability.courant_smallest_panel,
              free_run->stability.panel_froude_largest_panel, free_run->stability.panel_froude_smallest_panel,
              free_run->periodicity_error);
}

GTEST_TEST(PanelMotionsAtSpeedTest, FollowingWavesTheShipOutrunsAreRefusedWithTheReason) {
  const Mesh body = MakeHemisphere(1.0, 16, 6);
  WaveResponseSettings s = HemisphereInHeadWaves(2.0 * std::sqrt(kG));  // U k / w = 2: omega_e = -w
  s.direction_rad = 0;
  auto r = RunWaveResponse(body, s);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("encounter frequency"), std::string::npos) << r.error();
  s.direction_rad = kPi;
  s.panels_per_short_wavelength = -1;
  r = RunWaveResponse(body, s);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("panels per short wavelength"), std::string::npos) << r.error();
}

}  // namespace
}  // namespace shipsim::panel

// Unit tests of the mean drift machinery (rt_core/panel/drift.h) on small meshes: the running mean over an encounter
// period, the real-time rules of DriftIntegrator::Evaluate (no allocation; bit-identical repeats), terms that must
// vanish, and RunWaveResponse's input errors. The validation against exact and peer values is
// panel_drift_validation_test.cc (slow).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rt_core/panel/drift.h"
#include "rt_core/panel/free_decay.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/wave_response.h"
#include "tests/rt_core/counting_allocator.h"
#include "tests/rt_core/quasi_static_pitch.h"

namespace shipsim::panel {
namespace {
constexpr double kPi = std::numbers::pi;

DriftTerms Sample(double v) {
  DriftTerms t;
  t.SetZero();
  for (int i = 0; i < DriftTerms::kCount; ++i) t[i].setConstant(v * (i + 1));
  return t;
}

GTEST_TEST(DriftRunningMeanTest, MeanOverOnePeriodIsTheMeanOfTheSignal) {
  // f = 2 + 3 cos(2 pi k / N): over a whole period its mean is 2; before the window is full, the mean of what came
  DriftRunningMean m;
  const int n = 40;
  m.Resize(n);
  double partial = 0;
  for (int k = 0; k < 5 * n + 7; ++k) {
    const double f = 2.0 + 3.0 * std::cos(2 * kPi * k / n);
    m.Push(Sample(f));
    if (k < n) {
      partial += f;
      EXPECT_FALSE(m.full() && k < n - 1);
      EXPECT_NEAR(m.mean().waterline(0), partial / (k + 1), 1e-12);
    } else {
      EXPECT_TRUE(m.full());
      EXPECT_NEAR(m.mean().waterline(0), 2.0, 1e-12) << k;
      EXPECT_NEAR(m.mean().total(3), 2.0 * DriftTerms::kCount, 1e-11) << k;
    }
  }
}

GTEST_TEST(DriftRunningMeanTest, FollowsAChangingMean) {
  DriftRunningMean m;
  m.Resize(10);
  for (int k = 0; k < 10; ++k) m.Push(Sample(1.0));
  for (int k = 0; k < 10; ++k) m.Push(Sample(5.0));
  EXPECT_NEAR(m.mean().waterline(0), 5.0, 1e-12);
}

GTEST_TEST(DriftTermsTest, NamesAndIndexing) {
  DriftTerms t;
  t.SetZero();
  t[DriftTerms::kCount - 1](0) = 1;
  EXPECT_EQ(t.total(0), 1);
  EXPECT_STREQ(DriftTerms::Name(0), "waterline");
  EXPECT_STREQ(DriftTerms::Name(DriftTerms::kCount - 1), "total");
}

struct Small {
  Mesh body, fs;
};

Small SmallHemisphere(int n_azimuth = 16, int n_polar = 6) {
  Small s;
  s.body = MakeHemisphere(1.0, n_azimuth, n_polar);
  FreeSurfaceSpec spec;
  spec.outer_distance_m = 6;
  spec.beach_width_m = 2.5;
  spec.max_panel_m = 0.5;
  s.fs = MakeFreeSurface(s.body, spec);
  return s;
}

RankineTimeDomain MakeSolver(const Small& m, bool free) {
  TimeDomainOptions o;
  o.dt_s = 0.05;
  o.beach_nu_max_1ps = 3.0;
  auto sys = BoundarySystem::Build(m.body, m.fs);
  EXPECT_TRUE(sys.has_value());
  auto td = RankineTimeDomain::Create(m.body, m.fs, std::move(*sys), o);
  EXPECT_TRUE(td.has_value()) << td.error();
  AiryWave w;
  w.amplitude_m = 0.1;
  w.omega_radps = 3.0;
  w.direction_rad = 0.7;
  w.ramp_s = 1.0;
  td->SetIncidentWave(w);
  if (free) {
    FreeMotion f;
    const double mass = 1025.0 * 2.0 / 3.0 * kPi;
    f.mass = RigidBodyMassMatrix(mass, Eigen::Vector3d(0, 0, -0.2), Eigen::Matrix3d::Identity() * 0.4 * mass);
    f.restoring.setZero();
    f.restoring(2, 2) = 1025.0 * 9.81 * kPi;
    f.restoring(3, 3) = f.restoring(4, 4) = 0.2 * mass * 9.81;
    f.free = {true, true, true, true, true, true};
    EXPECT_TRUE(td->SetFreeMotion(f).has_value());
  }
  return std::move(*td);
}

GTEST_TEST(DriftIntegratorTest, EvaluateAllocatesNothingAndRepeatsBitForBit) {
  const Small m = SmallHemisphere();
  RankineTimeDomain td = MakeSolver(m, true);
  auto d = DriftIntegrator::Create(m.body, td);
  ASSERT_TRUE(d.has_value()) << d.error();
  DriftTerms a, b;
  for (int k = 0; k < 30; ++k) td.Step();
  long allocations = 0;
  {
    testing::AllocationCounter counter;
    d->Evaluate(td, a);
    d->Evaluate(td, b);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  for (int i = 0; i < DriftTerms::kCount; ++i) {
    EXPECT_EQ(a[i], b[i]) << DriftTerms::Name(i);
    EXPECT_TRUE(a[i].allFinite()) << DriftTerms::Name(i);
  }
  // a free body in an oblique wave moves in every mode: every term is there
  for (int i = 0; i < DriftTerms::kCount; ++i) EXPECT_GT(a[i].norm(), 0.0) << DriftTerms::Name(i);
  // the total is the sum of the terms
  Vector6d sum = Vector6d::Zero();
  for (int i = 0; i < DriftTerms::kCount - 1; ++i) sum += a[i];
  EXPECT_LT((sum - a.total).norm(), 1e-12 * a.total.norm() + 1e-300);
}

// The difference of the two forms' delta_grad (force, and moment against the force x the radius: the mean moment is a
// near-cancellation) after 40 steps of the small free hemisphere in an oblique wave, on a body of n_azimuth x n_polar
struct ByPartsDifference {
  double force = 0, moment = 0;
};
ByPartsDifference DeltaGradFormsApart(int n_azimuth, int n_polar) {
  const Small m = SmallHemisphere(n_azimuth, n_polar);
  RankineTimeDomain td = MakeSolver(m, true);
  DriftOptions parts;
  parts.delta_grad_by_parts = true;
  auto fitted = DriftIntegrator::Create(m.body, td);
  auto by_parts = DriftIntegrator::Create(m.body, td, parts);
  EXPECT_TRUE(fitted.has_value()) << fitted.error();
  EXPECT_TRUE(by_parts.has_value()) << by_parts.error();
  if (!fitted || !by_parts) return {1e9, 1e9};
  EXPECT_EQ(by_parts->open_edges(), 0);
  for (int k = 0; k < 40; ++k) td.Step();
  DriftTerms a, b;
  fitted->Evaluate(td, a);
  long allocations = 0;
  {
    testing::AllocationCounter counter;
    by_parts->Evaluate(td, b);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  for (int i = 0; i < DriftTerms::kCount - 1; ++i) {
    if (&a[i] == &a.delta_grad) continue;
    EXPECT_EQ(a[i], b[i]) << DriftTerms::Name(i);
  }
  const double f = a.delta_grad.head<3>().norm();
  EXPECT_GT(f, 0.0);
  ByPartsDifference d{(a.delta_grad.head<3>() - b.delta_grad.head<3>()).norm() / f,
                      (a.delta_grad.tail<3>() - b.delta_grad.tail<3>()).norm() / f};
  std::printf("%d x %d: delta_grad fitted (%.4g %.4g %.4g | %.4g %.4g %.4g), by parts (%.4g %.4g %.4g | %.4g %.4g "
              "%.4g): force %.2f %%, moment %.2f %% (of the force x a) apart\n",
              n_azimuth, n_polar, a.delta_grad(0), a.delta_grad(1), a.delta_grad(2), a.delta_grad(3),
              a.delta_grad(4), a.delta_grad(5), b.delta_grad(0), b.delta_grad(1), b.delta_grad(2), b.delta_grad(3),
              b.delta_grad(4), b.delta_grad(5), 100 * d.force, 100 * d.moment);
  return d;
}

// eq. (9)'s delta . grad Phi_t with the disturbance's tangential derivative integrated by parts on each flat panel
// (DriftOptions::delta_grad_by_parts: the edge values of Phi_t, the waterline's extrapolated, and no fitted
// gradient) is the same integral as the fitted gradient's: the two differ by the discretisation's error, which
// shrinks as the body is refined; every other term is the same to the bit; every edge of the hemisphere bounds two
// panels or lies on the waterline; the by-parts form allocates nothing either.
GTEST_TEST(DriftIntegratorTest, DeltaGradByPartsIsTheFittedGradientsIntegral) {
  const ByPartsDifference coarse = DeltaGradFormsApart(16, 6), fine = DeltaGradFormsApart(32, 12);
  EXPECT_LT(coarse.force, 0.05);
  EXPECT_LT(coarse.moment, 0.05);
  EXPECT_LT(fine.force, 0.5 * coarse.force);
  EXPECT_LT(fine.moment, 0.5 * coarse.moment);
}

GTEST_TEST(DriftIntegratorTest, CalmWaterAtRestGivesNothing) {
  const Small m = SmallHemisphere();
  TimeDomainOptions o;
  o.dt_s = 0.05;
  auto sys = BoundarySystem::Build(m.body, m.fs);
  ASSERT_TRUE(sys.has_value());
  auto td = RankineTimeDomain::Create(m.body, m.fs, std::move(*sys), o);
  ASSERT_TRUE(td.has_value());
  auto d = DriftIntegrator::Create(m.body, *td);
  ASSERT_TRUE(d.has_value());
  for (int k = 0; k < 5; ++k) td->Step();
  DriftTerms t;
  d->Evaluate(*td, t);
  for (int i = 0; i < DriftTerms::kCount; ++i) EXPECT_EQ(t[i].norm(), 0.0) << DriftTerms::Name(i);
}

// The rotation terms against an exact identity: a body pitched quasi-statically about a point x_r off its centre
// of flotation in calm water. The static pressure on the displaced body must give no horizontal force (buoyancy
// stays vertical), so the waterline term's -1/2 rho g oint (a5 (x - x_r))^2 n_x dl = -rho g a5^2 int_WP (x - x_r) dA
// and the first-order hydrostatic term rho g int (-a5 (x - x_r)) (alpha x n)_x dS = +rho g a5^2 int_WP (x - x_r) dA
// cancel: each is rho g a5^2 |x_r| A_wp, their sum zero to the discretisation of the waterline integral (midpoint
// rule on the edges). On a flared Wigley hull, so that the waterline's n / |n_h| is tested too. The motion is slow
// (omega 0.02 rad/s), so that the radiated waves' part of the relative elevation is negligible beside a5 (x - x_r).
GTEST_TEST(DriftIntegratorTest, PitchAboutAPointOffTheCentreOfFlotationGivesNoHorizontalForce) {
  WigleyForm form;  // Wigley I, 3 m
  const Mesh body = MakeWigley(form, 24, 6);
  FreeSurfaceSpec spec;
  spec.outer_distance_m = 4;
  spec.beach_width_m = 1.5;
  spec.max_panel_m = 0.4;
  const Mesh fs = MakeFreeSurface(body, spec);
  TimeDomainOptions o;
  o.dt_s = 0.02;
  o.beach_nu_max_1ps = 1.0;
  o.reference_point = Eigen::Vector3d(-0.6, 0.0, 0.05);
  const auto q = testing::RunQuasiStaticPitch(body, fs, o, 0.05, 0.02, 1000);  // 20 s: 0.05 sin(0.4) = 0.019 rad
  ASSERT_TRUE(q.has_value()) << q.error();
  const DriftTerms& t = q->terms;
  const double a5 = q->a5_rad, expected = q->expected_fx_n;
  std::printf("pitch %.4f rad about x_r = %.2f m: waterline Fx %.5f N, hydrostatic_n1 Fx %.5f N (exact %+.5f), "
              "sum %.2e N\n",
              a5, o.reference_point.x(), t.waterline(0), t.hydrostatic_n1(0), expected,
              t.waterline(0) + t.hydrostatic_n1(0));
  EXPECT_NEAR(t.hydrostatic_n1(0), expected, 1e-9 * std::abs(expected));  // the panels close on the polygon exactly
  EXPECT_NEAR(t.waterline(0), -expected, 0.02 * std::abs(expected));
  EXPECT_LT(std::abs(t.waterline(0) + t.hydrostatic_n1(0)), 0.02 * std::abs(expected));
  // no side force or yaw moment on a body symmetric about y = 0 pitching
  EXPECT_LT(std::abs(t.total(1)), 1e-9 * std::abs(expected));
  EXPECT_LT(std::abs(t.total(5)), 1e-9 * std::abs(expected));
}

// All the second-order static terms together (waterline, hydrostatic_n1, hydrostatic_n2 with the paper's H,
// displacement_2) against the same identity for a body rolled, pitched and yawed at once: buoyancy stays vertical,
// so Fx, Fy and Mz must vanish to the discretisation while the terms apart do not. A body so heavy that nothing
// accelerates (no dynamic pressure), held at the rotation in calm water, about a point off the centre of flotation.
GTEST_TEST(DriftIntegratorTest, StaticTermsCancelHorizontallyForRollPitchAndYaw) {
  WigleyForm form;
  const Mesh body = MakeWigley(form, 24, 6);
  FreeSurfaceSpec spec;
  spec.outer_distance_m = 4;
  spec.beach_width_m = 1.5;
  spec.max_panel_m = 0.4;
  const Mesh fs = MakeFreeSurface(body, spec);
  TimeDomainOptions o;
  o.dt_s = 0.02;
  o.reference_point = Eigen::Vector3d(-0.6, 0.0, 0.05);
  auto sys = BoundarySystem::Build(body, fs);
  ASSERT_TRUE(sys.has_value());
  auto td = RankineTimeDomain::Create(body, fs, std::move(*sys), o);
  ASSERT_TRUE(td.has_value()) << td.error();
  FreeMotion f;
  f.mass = 1e15 * Matrix6d::Identity();
  f.free = {true, true, true, true, true, true};
  f.initial_position << 0.0, 0.0, 0.0, 0.03, 0.02, 0.04;
  ASSERT_TRUE(td->SetFreeMotion(f).has_value());
  auto d = DriftIntegrator::Create(body, *td);
  ASSERT_TRUE(d.has_value()) << d.error();
  DriftTerms t;
  d->Evaluate(*td, t);
  double scale = 0;
  for (int i : {0, 1, 3, 6}) scale = std::max(scale, t[i].cwiseAbs().maxCoeff());
  std::printf("roll 0.03, pitch 0.02, yaw 0.04 rad, static: Fx %.2e, Fy %.2e, Mz %.2e against terms up to %.3e "
              "(waterline Fy %.4f, hydrostatic_n1 Fy %.4f, hydrostatic_n2 Fy %.4f, displacement_2 Fy %.4f)\n",
              t.total(0), t.total(1), t.total(5), scale, t.waterline(1), t.hydrostatic_n1(1), t.hydrostatic_n2(1),
              t.displacement_2(1));
  EXPECT_GT(std::abs(t.displacement_2(0)), 1e-3 * scale);  // the term the paper leaves out is not negligible here
  EXPECT_LT(std::abs(t.total(0)), 0.02 * scale);
  EXPECT_LT(std::abs(t.total(1)), 0.02 * scale);
  EXPECT_LT(std::abs(t.total(5)), 0.02 * scale * form.length_m);
}

GTEST_TEST(DriftIntegratorTest, RejectsAMeshOfAnotherSize) {
  const Small m = SmallHemisphere();
  RankineTimeDomain td = MakeSolver(m, false);
  auto d = DriftIntegrator::Create(MakeHemisphere(1.0, 12, 4), td);
  ASSERT_FALSE(d.has_value());
  EXPECT_NE(d.error().find("panels"), std::string::npos) << d.error();
}

GTEST_TEST(WaveResponseTest, BadSettingsAreNamed) {
  const Mesh body = MakeHemisphere(1.0, 16, 6);
  WaveResponseSettings s;
  s.omega_radps = -1;
  EXPECT_NE(RunWaveResponse(body, s).error().find("frequency"), std::string::npos);
  s.omega_radps = 3;
  s.periods = 4;
  EXPECT_NE(RunWaveResponse(body, s).error().find("periods"), std::string::npos);
  s.periods = 14;
  s.steps_per_period = 3;
  EXPECT_NE(RunWaveResponse(body, s).error().find("steps per period"), std::string::npos);
  s.steps_per_period = 40;
  s.radiation_mode = 6;
  EXPECT_NE(RunWaveResponse(body, s).error().find("radiation mode 6"), std::string::npos);
  s.radiation_mode = 2;
  s.radiation_amplitude = 0;
  EXPECT_NE(RunWaveResponse(body, s).error().find("radiation amplitude"), std::string::npos);
  s.radiation_amplitude = 0.1;
  s.free = true;
  EXPECT_NE(RunWaveResponse(body, s).error().find("cannot also be free"), std::string::npos);
}

}  // namespace
}  // namespace shipsim::panel

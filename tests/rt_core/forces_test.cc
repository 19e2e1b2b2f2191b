// Tests for rt_core/forces: each force component against values derived by hand from its formula.
// The expected numbers come from tests/rt_core/mmg_hand_values.py and son_nomoto_hand_values.py, independent
// Python re-derivations from the published formulas (Yasukawa & Yoshimura 2015 eqs. 9-27; MSS container.m).
#include <cmath>

#include <gtest/gtest.h>

#include "rt_core/forces/mmg.h"
#include "rt_core/forces/son_nomoto.h"
#include "rt_core/step.h"
#include "tests/rt_core/test_ships.h"

namespace shipsim {
namespace {

using testing::kDeg;

::testing::AssertionResult Near(double actual, double expected, double rel = 1e-8) {
  if (std::abs(actual - expected) <= rel * std::abs(expected)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << actual << " expected " << expected;
}

GTEST_TEST(MmgForcesTest, HullPropellerRudderMatchHandDerivation) {
  const ShipModel model = testing::Build(testing::Kvlcc2Params());
  const auto& hull = std::get<MmgHull>(model.params.hull);
  ForceBreakdown b;
  MmgForces(model, hull, BodyMotion{7.5, -0.4, 0, 0.003, 0}, 15 * kDeg, 2.0, &b);
  // hull, eqs. 9-11
  EXPECT_TRUE(Near(b.hull[kSurge], -4222043.961));
  EXPECT_TRUE(Near(b.hull[kSway], 5411426.736));
  EXPECT_TRUE(Near(b.hull[kYaw], 52717925.91));
  EXPECT_EQ(b.hull[kRoll], 0.0);  // 3-DOF set: no roll moment
  // propeller, eqs. 12-16: wake with drift (beta_P = 0.1146 > 0, so C_2 = 1.6)
  EXPECT_TRUE(Near(b.wake_fraction, 0.3262406009));
  EXPECT_TRUE(Near(b.advance_ratio, 0.256247236));
  EXPECT_TRUE(Near(b.propeller[kSurge], 6452148.775));
  // rudder, eqs. 17-27
  EXPECT_TRUE(Near(b.rudder_angle_of_attack_rad, 0.1885724701));
  EXPECT_TRUE(Near(b.rudder_normal_force_N, 2658805.811));
  EXPECT_TRUE(Near(b.rudder[kSurge], -421835.6933));
  EXPECT_TRUE(Near(b.rudder[kSway], -3369490.471));
  EXPECT_TRUE(Near(b.rudder[kYaw], 529887715.1));
}

GTEST_TEST(MmgForcesTest, WakeUsesNegativeSideCoefficientForNegativeInflowAngle) {
  const ShipModel model = testing::Build(testing::Kvlcc2Params());
  const auto& hull = std::get<MmgHull>(model.params.hull);
  ForceBreakdown b;
  // v > 0, r = 0: beta_P = beta < 0, so C_2 = 1.1:  1 - w = 0.6 (1 + (1 - e^{-2|beta|}) 0.1)
  const double u = 7.5, v = 0.4, beta = std::atan(-v / u);
  MmgForces(model, hull, BodyMotion{u, v, 0, 0, 0}, 0, 2.0, &b);
  EXPECT_TRUE(Near(b.wake_fraction, 1 - 0.6 * (1 + (1 - std::exp(-2 * std::abs(beta))) * 0.1), 1e-12));
}

GTEST_TEST(MmgForcesTest, RollExtensionMoments) {
  ShipParams p = testing::Kvlcc2Params();
  auto& h = std::get<MmgHull>(p.hull);
  h.has_roll = true, h.z_h_m = 10.4, h.z_r_m = 12.0, h.roll_damping_ratio = 0.05, h.j_xx_kgm2 = 1e10;
  const ShipModel model = testing::Build(p);
  ForceBreakdown b;
  const double phi = 2 * kDeg, pr = 0.01;
  MmgForces(model, std::get<MmgHull>(model.params.hull), BodyMotion{7.5, -0.4, pr, 0.003, phi}, 15 * kDeg, 2.0, &b);
  // K_H = -z_H Y_H - B44 p - rho g V GM sin(phi); K_R = -z_R Y_R
  const double w = 1025.0 * 9.81 * 312600, ixx = p.particulars.mass_kg * (23.2 * 23.2) + 1e10;
  const double b44 = 2 * 0.05 * std::sqrt(ixx * w * 5.71);
  EXPECT_TRUE(Near(b.hull[kRoll], -10.4 * 5411426.736 - b44 * pr - w * 5.71 * std::sin(phi)));
  EXPECT_TRUE(Near(b.rudder[kRoll], -12.0 * -3369490.471));
}

GTEST_TEST(SonNomotoForcesTest, TotalsMatchHandDerivation) {
  const ShipModel model = testing::Build(testing::Sr108Params());
  ForceBreakdown b;
  const BodyMotion k{7.0, -0.2, 0.001, 0.004, 0.02};
  const Vector4d tau = ComputeForces(model, k, 10 * kDeg, 1.2, Vector4d::Zero(), &b);
  EXPECT_TRUE(Near(b.advance_ratio, 0.7350160142));
  EXPECT_TRUE(Near(b.rudder_angle_of_attack_rad, 0.1546060752));
  EXPECT_TRUE(Near(tau[kSurge], 36059.78933, 1e-7));
  EXPECT_TRUE(Near(tau[kSway], -557737.4763));
  EXPECT_TRUE(Near(tau[kRoll], -1115901.526));
  EXPECT_TRUE(Near(tau[kYaw], 17827917.67));
}

GTEST_TEST(ComputeForcesTest, WaveForcesAddToTheRightHandSide) {
  const ShipModel model = testing::Build(testing::Kvlcc2Params());
  const BodyMotion k{7.5, -0.4, 0, 0.003, 0};
  const Vector4d wave(1e5, -2e5, 3e5, -4e6);
  const Vector4d a = ComputeForces(model, k, 0.1, 2.0, Vector4d::Zero(), nullptr);
  const Vector4d b = ComputeForces(model, k, 0.1, 2.0, wave, nullptr);
  EXPECT_TRUE(((b - a) - wave).cwiseAbs().maxCoeff() < 1e-6);
}

}  // namespace
}  // namespace shipsim

// Physical behaviour of the shipped ship models (config/ships/*.yaml through the config loader): straight running
// at the self-propulsion point, mirror symmetry of turns, speed loss and outward heel in a steady turn, the rudder
// within its rate and limit during a maneuver, bit-identical repeat runs.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "rt_core/analysis/maneuver.h"
#include "rt_core/step.h"
#include "tests/rt_core/test_ships.h"

namespace shipsim {
namespace {

using testing::kDeg;

ManeuverSpec Turn(const ShipModel& m, double u0, int dir, double duration) {
  ManeuverSpec s;
  s.rudder_angle_rad = 35 * kDeg;
  s.direction = dir;
  s.approach_speed_mps = u0;
  s.rps_order = SelfPropulsionRps(m, u0);
  s.duration_s = duration;
  s.execute_time_s = 10;
  return s;
}

class ShippedShipTest : public ::testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(ShippedShipTest, StraightRunningAtSelfPropulsionHoldsCourseAndSpeed) {
  const ShipModel m = testing::LoadShip(GetParam().first);
  const double u0 = GetParam().second;
  const double n = SelfPropulsionRps(m, u0);
  ASSERT_GT(n, 0);
  ShipState st;
  st.u_mps = u0;
  st.rps = n;
  const StepInput in{0, n, Vector4d::Zero()};
  for (int i = 0; i < 60000; ++i) Step(m, in, 0.01, &st);  // 600 s
  EXPECT_NEAR(st.u_mps, u0, 1e-6);
  EXPECT_EQ(st.psi_rad, 0.0);
  EXPECT_EQ(st.v_mps, 0.0);
  EXPECT_EQ(st.phi_rad, 0.0);
  EXPECT_NEAR(st.x_m, 600 * u0, 1e-3);
}

TEST_P(ShippedShipTest, SpeedFallsAndHeelIsOutwardInASteadyTurn) {
  const ShipModel m = testing::LoadShip(GetParam().first);
  const double u0 = GetParam().second;
  for (int dir : {+1, -1}) {
    const ManeuverSpec spec = Turn(m, u0, dir, 2500);
    const auto s = RunManeuver(m, spec);
    std::string why;
    const auto t = AnalyzeTurning(s, spec, &why);
    ASSERT_TRUE(t && t->steady_speed_mps) << why;
    EXPECT_LT(*t->steady_speed_mps, 0.8 * u0);
    EXPECT_GT(*t->drift_angle_deg, 0);  // bow inside the circle
    EXPECT_GT(s.back().r_radps * dir, 0);
    if (m.has_roll) {
      EXPECT_LT(*t->steady_heel_deg * dir, 0) << "heel must be outward (to port in a starboard turn)";
    }
  }
}

TEST_P(ShippedShipTest, RudderStaysWithinRateAndLimitDuringAZigzag) {
  const ShipModel m = testing::LoadShip(GetParam().first);
  ManeuverSpec spec = Turn(m, GetParam().second, +1, 600);
  spec.type = ManeuverType::kZigzag;
  spec.rudder_angle_rad = 20 * kDeg;
  spec.heading_change_rad = 20 * kDeg;
  const auto s = RunManeuver(m, spec);
  const SteeringGear& g = m.params.steering;
  for (size_t i = 1; i < s.size(); ++i) {
    ASSERT_LE(std::abs(s[i].rudder_rad - s[i - 1].rudder_rad), g.max_rate_radps * spec.dt_s * (1 + 1e-12)) << i;
    ASSERT_LE(std::abs(s[i].rudder_rad), g.max_angle_rad);
  }
}

TEST_P(ShippedShipTest, RepeatRunsAreBitIdentical) {
  const ShipModel m = testing::LoadShip(GetParam().first);
  const ManeuverSpec spec = Turn(m, GetParam().second, +1, 300);
  const auto a = RunManeuver(m, spec), b = RunManeuver(m, spec);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(ManeuverSample)), 0);
}

INSTANTIATE_TEST_SUITE_P(Ships, ShippedShipTest,
                         ::testing::Values(std::make_pair("s175.yaml", 6.215), std::make_pair("sr108.yaml", 7.3),
                                           std::make_pair("kvlcc2.yaml", 7.974)),
                         [](const auto& info) {
                           std::string n = info.param.first;
                           return n.substr(0, n.find('.'));
                         });

// Ships whose coefficients are symmetric (no propeller-side asymmetry in wake or flow straightening) turn as
// mirror images: x equal, y, psi, phi, v, r, p opposite.
GTEST_TEST(MirrorSymmetryTest, PortAndStarboardTurnsAreMirrorImages) {
  for (const auto& [file, u0] : {std::make_pair("s175.yaml", 6.215), std::make_pair("sr108.yaml", 7.3)}) {
    const ShipModel m = testing::LoadShip(file);
    const auto s = RunManeuver(m, Turn(m, u0, +1, 1200));
    const auto p = RunManeuver(m, Turn(m, u0, -1, 1200));
    ASSERT_EQ(s.size(), p.size());
    for (size_t i = 0; i < s.size(); i += 100) {
      ASSERT_NEAR(s[i].x_m, p[i].x_m, 1e-9 * (1 + std::abs(s[i].x_m))) << file << " t=" << s[i].t_s;
      ASSERT_NEAR(s[i].y_m, -p[i].y_m, 1e-9 * (1 + std::abs(s[i].y_m))) << file;
      ASSERT_NEAR(s[i].psi_rad, -p[i].psi_rad, 1e-12) << file;
      ASSERT_NEAR(s[i].phi_rad, -p[i].phi_rad, 1e-12) << file;
      ASSERT_NEAR(s[i].u_mps, p[i].u_mps, 1e-12) << file;
    }
  }
}

// KVLCC2's flow-straightening coefficient differs with the sign of beta_R (0.395 / 0.640) and its wake with the
// sign of beta_P (C_2 1.1 / 1.6): port and starboard turns must differ, as in the MMG standard's results.
GTEST_TEST(MirrorSymmetryTest, Kvlcc2TurnsAreAsymmetric) {
  const ShipModel m = testing::LoadShip("kvlcc2.yaml");
  const auto s = RunManeuver(m, Turn(m, 7.974, +1, 600));
  const auto p = RunManeuver(m, Turn(m, 7.974, -1, 600));
  EXPECT_GT(std::abs(s.back().y_m + p.back().y_m), 1.0);
}

}  // namespace
}  // namespace shipsim

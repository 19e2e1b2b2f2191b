// Tests for rt_core/maneuver: the index definitions on synthetic trajectories whose indices are known exactly,
// the zig-zag rudder program, and the IMO MSC.137(76) criteria.
#include <cmath>

#include <gtest/gtest.h>

#include "rt_core/analysis/maneuver.h"
#include "tests/rt_core/test_ships.h"

namespace shipsim {
namespace {

using testing::kDeg;

// A ship running north at U until t0, then on a circle of radius R to starboard (r = U/R) for `turns` turns.
std::vector<ManeuverSample> Circle(double U, double R, double t0, double turns, double dt) {
  std::vector<ManeuverSample> s;
  const double r = U / R, t_end = t0 + turns * 2 * std::numbers::pi / r;
  for (double t = 0; t <= t_end + 1e-9; t += dt) {
    ManeuverSample q{};
    q.t_s = t;
    q.u_mps = U;
    if (t < t0) {
      q.x_m = U * t;
    } else {
      const double a = r * (t - t0);
      q.x_m = U * t0 + R * std::sin(a);
      q.y_m = R * (1 - std::cos(a));
      q.psi_rad = a;
      q.r_radps = r;
    }
    s.push_back(q);
  }
  return s;
}

GTEST_TEST(TurningIndicesTest, IdealCircleHasKnownIndices) {
  const double U = 5, R = 400;
  const auto s = Circle(U, R, 50, 2.5, 0.05);
  ManeuverSpec spec;
  spec.execute_time_s = 50;
  std::string why;
  const auto t = AnalyzeTurning(s, spec, &why);
  ASSERT_TRUE(t) << why;
  // advance: distance along the original course at 90 deg = R; transfer = R; tactical diameter = 2R
  EXPECT_NEAR(t->advance_m, R, 0.05);
  EXPECT_NEAR(t->transfer_m, R, 0.05);
  EXPECT_NEAR(t->tactical_diameter_m, 2 * R, 0.05);
  ASSERT_TRUE(t->steady_diameter_m);
  EXPECT_NEAR(*t->steady_diameter_m, 2 * R, 1e-6);
  EXPECT_NEAR(*t->steady_speed_mps, U, 1e-12);
  EXPECT_NEAR(t->time_to_90_s, 0.5 * std::numbers::pi * R / U, 0.05);
}

GTEST_TEST(TurningIndicesTest, ShortRunHasNoSteadyValues) {
  const auto s = Circle(5, 400, 0, 1.2, 0.05);
  ManeuverSpec spec;
  std::string why;
  const auto t = AnalyzeTurning(s, spec, &why);
  ASSERT_TRUE(t);
  EXPECT_FALSE(t->steady_diameter_m);
  const auto none = AnalyzeTurning(Circle(5, 400, 0, 0.3, 0.05), spec, &why);
  EXPECT_FALSE(none);
  EXPECT_NE(why.find("180"), std::string::npos);
}

GTEST_TEST(ZigzagProgramTest, ReversesAtTheHeadingThreshold) {
  ManeuverSpec spec;
  spec.type = ManeuverType::kZigzag;
  spec.rudder_angle_rad = 10 * kDeg;
  spec.heading_change_rad = 10 * kDeg;
  spec.direction = -1;  // port first
  RudderProgram prog(spec, 0.0);
  EXPECT_DOUBLE_EQ(prog.Order(0, 0), -10 * kDeg);
  EXPECT_DOUBLE_EQ(prog.Order(1, -9.9 * kDeg), -10 * kDeg);
  EXPECT_DOUBLE_EQ(prog.Order(2, -10 * kDeg), 10 * kDeg);  // heading reached 10 deg to port: reverse
  EXPECT_DOUBLE_EQ(prog.Order(3, -15 * kDeg), 10 * kDeg);  // overshoot: hold
  EXPECT_DOUBLE_EQ(prog.Order(4, 10 * kDeg), -10 * kDeg);
  EXPECT_EQ(prog.execute_times_s().size(), 3u);
}

GTEST_TEST(ZigzagIndicesTest, SyntheticHeadingGivesKnownOvershoots) {
  // heading psi(t) = A sin(w t) with rudder reversals where |psi| crosses 10 deg: overshoots = A - 10 deg
  ManeuverSpec spec;
  spec.type = ManeuverType::kZigzag;
  spec.rudder_angle_rad = 10 * kDeg;
  spec.heading_change_rad = 10 * kDeg;
  const double A = 17 * kDeg, w = 0.05;
  std::vector<ManeuverSample> s;
  for (double t = 0; t < 400; t += 0.05) {
    ManeuverSample q{};
    q.t_s = t, q.psi_rad = A * std::sin(w * t), q.u_mps = 5;
    q.x_m = 5 * t;
    s.push_back(q);
  }
  RudderProgram prog(spec, 0);
  for (const auto& q : s) prog.Order(q.t_s, q.psi_rad);
  std::string why;
  const auto z = AnalyzeZigzag(s, spec, prog.execute_times_s(), &why);
  ASSERT_TRUE(z) << why;
  EXPECT_NEAR(z->overshoot1_deg, 7.0, 1e-3);
  EXPECT_NEAR(z->overshoot2_deg, 7.0, 1e-3);
  EXPECT_NEAR(z->time_to_second_execute_s, std::asin(10.0 / 17) / w, 0.06);
  EXPECT_NEAR(z->initial_turning_reach_m, 5 * std::asin(10.0 / 17) / w, 0.3);
}

GTEST_TEST(ImoCriteriaTest, LimitsDependOnLengthOverSpeed) {
  ZigzagIndices z;
  z.overshoot1_deg = 12, z.overshoot2_deg = 26, z.initial_turning_reach_m = 2.0 * 175;
  // L/V = 175/7 = 25 s: first <= 5 + 12.5 = 17.5 deg, second <= 17.5 + 18.75 = 36.25 deg
  const auto c = ImoZigzagCriteria(z, 10, 10, 175, 7);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c[0].limit, 17.5);
  EXPECT_DOUBLE_EQ(c[1].limit, 36.25);
  EXPECT_TRUE(c[0].pass && c[1].pass && c[2].pass);
  EXPECT_DOUBLE_EQ(ImoZigzagCriteria(z, 10, 10, 175, 20)[0].limit, 10.0);  // L/V < 10 s
  EXPECT_DOUBLE_EQ(ImoZigzagCriteria(z, 10, 10, 320, 7.97)[1].limit, 40.0);  // L/V >= 30 s
  TurningIndices t;
  t.advance_m = 4.6 * 175, t.tactical_diameter_m = 4.9 * 175;
  const auto tc = ImoTurningCriteria(t, 175);
  EXPECT_FALSE(tc[0].pass);
  EXPECT_TRUE(tc[1].pass);
}

}  // namespace
}  // namespace shipsim

// rt_core/rudder_program.h: the approach autopilot (heading hold before the execute). Its law by hand: a PID on the
// heading error wrapped to (-pi, pi], the yaw rate as the derivative, an integral frozen while the order saturates;
// without it the rudder stays amidships until the execute, bit for bit as before.
#include "rt_core/rudder_program.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace shipsim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

ManeuverSpec Turn() {
  ManeuverSpec s;
  s.rudder_angle_rad = 35 * kDeg;
  s.execute_time_s = 100;
  return s;
}

GTEST_TEST(RudderProgramTest, WithoutTheAutopilotTheRudderStaysAmidshipsUntilTheExecute) {
  RudderProgram p(Turn(), 0.0);
  const double o = p.Order(50, 0.3, false, 0.01);
  EXPECT_EQ(o, 0.0);
  EXPECT_FALSE(std::signbit(o));
  EXPECT_DOUBLE_EQ(p.Order(100, 0.3, false, 0.01), 35 * kDeg);
}

GTEST_TEST(RudderProgramTest, ApproachAutopilotIsAPidOnTheWrappedHeadingError) {
  ManeuverSpec s = Turn();
  s.approach_autopilot = {true, 2.0, 50.0, 100.0, 15 * kDeg};
  RudderProgram p(s, 10 * kDeg);
  // first call: no integral yet; error +1 deg (to starboard of the set heading), turning to starboard at 0.01 deg/s
  const double e = 1 * kDeg, r = 0.01 * kDeg;
  EXPECT_NEAR(p.Order(0, 11 * kDeg, false, r), -2.0 * e - 50 * r, 1e-15);
  // after 10 s at the same error: integral 10 e, over ti = 100 s
  EXPECT_NEAR(p.Order(10, 11 * kDeg, false, r), -2.0 * (e + 10 * e / 100) - 50 * r, 1e-15);
  // the error wraps: a heading of 9 deg - 360 deg is 1 deg to port
  RudderProgram q(s, 10 * kDeg);
  EXPECT_NEAR(q.Order(0, 9 * kDeg - 2 * std::numbers::pi, false, 0), 2.0 * e, 1e-12);
  // the order saturates at max_rudder, and the integral does not wind up meanwhile
  RudderProgram w(s, 0.0);
  for (int i = 0; i <= 50; ++i) EXPECT_NEAR(w.Order(i, 30 * kDeg, false, 0), -15 * kDeg, 1e-15);
  // the integral from before is still zero: only this second's error is in it
  EXPECT_NEAR(w.Order(51, 1 * kDeg, false, 0), -2.0 * (e + e / 100), 1e-15);
  // at the execute the maneuver's order takes over
  EXPECT_DOUBLE_EQ(p.Order(100, 11 * kDeg, false, r), 35 * kDeg);
}

GTEST_TEST(RudderProgramTest, ApproachAutopilotHoldsUntilTheWaveTrough) {
  ManeuverSpec s = Turn();
  s.execute = ManeuverSpec::Execute::kWaveTroughMidship;
  s.approach_autopilot = {true, 2.0, 0.0, 0.0, 15 * kDeg};
  RudderProgram p(s, 0.0);
  EXPECT_NEAR(p.Order(105, 1 * kDeg, false, 0), -2 * kDeg, 1e-15);  // past the time, no trough yet: still holding
  EXPECT_DOUBLE_EQ(p.Order(106, 1 * kDeg, true, 0), 35 * kDeg);
  p.Restart(0.0);
  EXPECT_NEAR(p.Order(0, -1 * kDeg, false, 0), 2 * kDeg, 1e-15);
}

}  // namespace
}  // namespace shipsim

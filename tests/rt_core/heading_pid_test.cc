// The shared heading PID (rt_core/heading_pid.h): the law, its limits, anti-windup, the wrap of the error, and that
// the approach autopilot of a maneuver (rt_core/rudder_program.h) is this law bit for bit.
#include "rt_core/heading_pid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "rt_core/kinematics.h"
#include "rt_core/rudder_program.h"

namespace shipsim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

HeadingPidGains Gains() { return {.kp = 2.0, .ti_s = 100.0, .kd_s = 50.0, .max_rudder_rad = 20 * kDeg, .max_rate_radps = 0}; }

TEST(HeadingPid, ProportionalAndDerivativeOnTheMeasuredRate) {
  HeadingPidGains g = Gains();
  g.ti_s = 0;
  HeadingPid pid(g);
  // 2 deg to starboard of the course, turning to starboard at 0.05 deg/s: rudder to port, 2*2 + 50*0.05 = 6.5 deg
  EXPECT_NEAR(pid.Order(0, 0, 2 * kDeg, 0.05 * kDeg), -6.5 * kDeg, 1e-12);
  EXPECT_NEAR(pid.last_error_rad(), 2 * kDeg, 1e-15);
  // no derivative kick from a step of the set course: only the error term changes
  EXPECT_NEAR(pid.Order(0.1, 10 * kDeg, 2 * kDeg, 0), 16 * kDeg, 1e-12);
}

TEST(HeadingPid, ErrorWrapsAcrossNorth) {
  HeadingPidGains g = Gains();
  g.ti_s = 0;
  g.kd_s = 0;
  HeadingPid pid(g);
  // heading 359 deg, course 1 deg: 2 deg to port of the course, not 358 to starboard -> rudder to starboard
  EXPECT_NEAR(pid.Order(0, 1 * kDeg, 359 * kDeg, 0), 4 * kDeg, 1e-12);
  EXPECT_NEAR(HeadingDifference(1 * kDeg, 359 * kDeg), 2 * kDeg, 1e-12);
  EXPECT_NEAR(HeadingDifference(359 * kDeg, 1 * kDeg), -2 * kDeg, 1e-12);
}

TEST(HeadingPid, IntegralRemovesASteadyDisturbance) {
  // a standing error of 1 deg for 10 s of 0.1 s steps: the integral is 10 deg s, its term kp * I / ti = 0.2 deg
  HeadingPid pid(Gains());
  double order = 0;
  for (int i = 0; i <= 100; ++i) order = pid.Order(i * 0.1, 0, 1 * kDeg, 0);
  EXPECT_NEAR(pid.integral_rad_s(), 10 * kDeg, 1e-9);
  EXPECT_NEAR(order, -(2 * kDeg + 2 * 10 * kDeg / 100), 1e-9);
}

TEST(HeadingPid, LimitsTheOrderAndFreezesTheIntegralWhileLimited) {
  HeadingPid pid(Gains());
  // 30 deg error: raw 60 deg, limited to 20 deg; the integral must not grow while saturated
  for (int i = 0; i <= 50; ++i) EXPECT_DOUBLE_EQ(pid.Order(i * 0.1, 0, 30 * kDeg, 0), -20 * kDeg);
  EXPECT_TRUE(pid.limited());
  EXPECT_EQ(pid.integral_rad_s(), 0.0);
}

TEST(HeadingPid, RateLimitMovesTheOrderAtMostMaxRateTimesDt) {
  HeadingPidGains g = Gains();
  g.max_rate_radps = 2 * kDeg;
  HeadingPid pid(g);
  EXPECT_DOUBLE_EQ(pid.Order(0, 0, 0, 0), 0.0);  // the first call: no rate limit to apply (dt = 0)
  // a 5 deg error asks for -10 deg at once; at 2 deg/s and 0.1 s steps the order moves 0.2 deg per step
  double prev = 0;
  for (int i = 1; i <= 20; ++i) {
    const double o = pid.Order(i * 0.1, 0, 5 * kDeg, 0);
    EXPECT_NEAR(prev - o, 0.2 * kDeg, 1e-12) << "step " << i;
    EXPECT_TRUE(pid.limited());
    prev = o;
  }
  EXPECT_EQ(pid.integral_rad_s(), 0.0);  // rate-limited steps do not wind up the integral either
  // at 10 deg after 50 steps the raw order is reached and the limit lets go
  for (int i = 21; i <= 60; ++i) prev = pid.Order(i * 0.1, 0, 5 * kDeg, 0);
  EXPECT_NEAR(prev, -10 * kDeg - 2 * pid.integral_rad_s() / 100, 1e-12);
  EXPECT_FALSE(pid.limited());
  EXPECT_GT(pid.integral_rad_s(), 0.0);
}

TEST(HeadingPid, ResetStartsAgain) {
  HeadingPid pid(Gains());
  for (int i = 0; i <= 10; ++i) pid.Order(i * 0.1, 0, 1 * kDeg, 0);
  pid.Reset();
  EXPECT_EQ(pid.integral_rad_s(), 0.0);
  EXPECT_NEAR(pid.Order(5, 0, 1 * kDeg, 0), -2 * kDeg, 1e-15);  // dt = 0 on the first call after a reset
}

// The approach autopilot's law as it was written in rudder_program.cc before it moved here: the scenario files'
// trajectories depend on its arithmetic, so the shared law must give the same bits.
double OldApproachOrder(const ManeuverSpec::ApproachAutopilot& ap, double psi0, double t, double psi, double r,
                        double* integral, double* last_t, bool* started) {
  const double dt = *started ? t - *last_t : 0.0;
  *started = true;
  *last_t = t;
  const double e = WrapTwoPi(psi - psi0 + std::numbers::pi) - std::numbers::pi;
  const double lim = ap.max_rudder_rad;
  const double in = ap.ti_s > 0 && dt > 0 ? *integral + e * dt : *integral;
  const double raw = -ap.kp * (e + (ap.ti_s > 0 ? in / ap.ti_s : 0.0)) - ap.kd_s * r;
  if (std::abs(raw) < lim) *integral = in;
  return std::clamp(raw, -lim, lim);
}

TEST(HeadingPid, IsTheApproachAutopilotBitForBit) {
  ManeuverSpec spec;
  spec.execute_time_s = 1e9;  // the approach only
  spec.approach_autopilot = {.enabled = true, .kp = 2.0, .kd_s = 50, .ti_s = 150, .max_rudder_rad = 35 * kDeg};
  RudderProgram program(spec, 0.3);
  double integral = 0, last_t = 0;
  bool started = false;
  for (int i = 0; i < 20000; ++i) {
    const double t = i * 0.01;
    const double psi = 0.3 + 0.6 * std::sin(0.013 * t) + 0.01 * std::sin(1.7 * t);  // saturates at times
    const double r = 0.6 * 0.013 * std::cos(0.013 * t);
    const double a = program.Order(t, psi, false, r);
    const double b = OldApproachOrder(spec.approach_autopilot, 0.3, t, psi, r, &integral, &last_t, &started);
    ASSERT_EQ(std::bit_cast<uint64_t>(a), std::bit_cast<uint64_t>(b)) << "t " << t;
  }
}

}  // namespace
}  // namespace shipsim

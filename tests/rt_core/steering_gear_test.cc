// Tests for the steering gear's optional first-order lag (rt_core/step.cc AdvanceRudder, SteeringGear::time_constant_s).
// The references are derived independently of the implementation: the analytic solution of
// delta_dot = clamp((order - delta)/T, +-r) (a ramp at the rate limit while |order - delta| > r T, then an exponential
// decay with time constant T), a fine explicit-Euler integration of MSS container.m's rudder equation
// (delta_dot = delta_c - delta, |delta_dot| <= 5 deg/s, |delta_c| <= delta_max), and the pure rate limit as it was
// before the lag existed.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "config/config.h"
#include "rt_core/step.h"
#include "tests/rt_core/test_ships.h"
#include "tests/support/source_dir.h"

namespace shipsim {
namespace {

using testing::kDeg;

// Analytic solution from delta(0) = d0 towards a constant target (already inside the angle limit).
double AnalyticLag(double d0, double target, double T, double rate, double t) {
  const double e0 = target - d0;
  const double s = e0 < 0 ? -1.0 : 1.0;
  const double e_lin = T * rate;
  double e = std::abs(e0);
  if (e > e_lin) {
    const double t_ramp = (e - e_lin) / rate;
    if (t <= t_ramp) return d0 + s * rate * t;
    return target - s * e_lin * std::exp(-(t - t_ramp) / T);
  }
  return target - e0 * std::exp(-t / T);
}

double RunGear(const SteeringGear& gear, double d0, double order, double dt, int steps) {
  double d = d0;
  for (int i = 0; i < steps; ++i) d = AdvanceRudder(gear, d, order, dt);
  return d;
}

GTEST_TEST(SteeringLagTest, SmallStepIsTheExponentialForAnyDt) {
  // 3 deg order with T = 1 s, 5 deg/s: the initial rate 3 deg/s is below the limit, so delta = 3 (1 - e^-t)
  const SteeringGear gear{35 * kDeg, 5 * kDeg, 1.0};
  for (double dt : {0.001, 0.01, 0.1, 0.5, 1.0, 2.0}) {
    const int n = static_cast<int>(std::lround(4.0 / dt));
    EXPECT_NEAR(RunGear(gear, 0, 3 * kDeg, dt, n), AnalyticLag(0, 3 * kDeg, 1.0, 5 * kDeg, 4.0), 1e-12) << "dt " << dt;
  }
  // one step of dt = T lands at 1 - 1/e of the way
  EXPECT_NEAR(AdvanceRudder(gear, 0, 3 * kDeg, 1.0), 3 * kDeg * (1 - std::exp(-1.0)), 1e-15);
}

GTEST_TEST(SteeringLagTest, LargeStepRampsThenDecays) {
  // 35 deg hard over with T = 2 s, 2.32 deg/s: ramp until 4.64 deg short of the order, then exponential
  const SteeringGear gear{35 * kDeg, 2.32 * kDeg, 2.0};
  const double t_ramp = (35 - 2 * 2.32) / 2.32;  // 13.086 s
  for (double t : {1.0, 10.0, t_ramp, 14.0, 20.0, 30.0}) {
    const double ref = AnalyticLag(0, 35 * kDeg, 2.0, 2.32 * kDeg, t);
    for (double dt : {0.01, 0.05, 0.25}) {
      const int n = static_cast<int>(std::lround(t / dt));
      const double t_run = n * dt;
      EXPECT_NEAR(RunGear(gear, 0, 35 * kDeg, dt, n), AnalyticLag(0, 35 * kDeg, 2.0, 2.32 * kDeg, t_run), 1e-12)
          << "t " << t << " dt " << dt;
      EXPECT_NEAR(RunGear(gear, 0, 35 * kDeg, dt, n), ref, 2.32 * kDeg * std::abs(t - t_run) + 1e-12);
    }
  }
  // a step that spans the switch from ramp to lag is exact too
  EXPECT_NEAR(RunGear(gear, 0, 35 * kDeg, 7.0, 2), AnalyticLag(0, 35 * kDeg, 2.0, 2.32 * kDeg, 14.0), 1e-12);
}

GTEST_TEST(SteeringLagTest, RateAndAngleLimitsStillHold) {
  const SteeringGear gear{35 * kDeg, 2.32 * kDeg, 1.5};
  double d = 0;
  const double orders[] = {90 * kDeg, -90 * kDeg, 10 * kDeg, 35 * kDeg, -35 * kDeg, 0.5 * kDeg};
  for (double dt : {0.01, 0.2, 3.0}) {
    for (double order : orders) {
      for (int i = 0; i < static_cast<int>(60 / dt); ++i) {
        const double next = AdvanceRudder(gear, d, order, dt);
        ASSERT_LE(std::abs(next - d), gear.max_rate_radps * dt * (1 + 1e-12));
        ASSERT_LE(std::abs(next), gear.max_angle_rad);
        // never overshoots its (limited) order
        const double target = std::clamp(order, -gear.max_angle_rad, gear.max_angle_rad);
        ASSERT_GE((target - next) * (target - d), -1e-30);
        d = next;
      }
    }
  }
}

GTEST_TEST(SteeringLagTest, NoTimeConstantIsThePureRateLimitBitForBit) {
  // the rule before the lag existed, written out independently
  auto old_rule = [](double max_angle, double max_rate, double d, double order, double dt) {
    const double target = std::clamp(order, -max_angle, max_angle);
    const double m = max_rate * dt;
    return d + std::clamp(target - d, -m, m);
  };
  const SteeringGear gear{35 * kDeg, 2.32 * kDeg};  // time_constant_s defaults to 0
  EXPECT_EQ(gear.time_constant_s, 0.0);
  double d = 0.1, d_old = 0.1;
  const double orders[] = {35 * kDeg, -12.3 * kDeg, 0.0, 90 * kDeg, 1e-3};
  for (double order : orders) {
    for (int i = 0; i < 3000; ++i) {
      d = AdvanceRudder(gear, d, order, 0.01);
      d_old = old_rule(35 * kDeg, 2.32 * kDeg, d_old, order, 0.01);
      ASSERT_EQ(std::memcmp(&d, &d_old, sizeof d), 0);
    }
  }
}

GTEST_TEST(SteeringLagTest, Sr108FileIsContainerMsRudder) {
  // config/ships/sr108.yaml must carry container.m's gear: delta_dot = delta_c - delta (T = 1 s), 5 deg/s
  const auto ship = config::LoadShipFile(shipsim_test::SourcePath("config/ships/sr108.yaml"));
  ASSERT_TRUE(ship.has_value());
  const SteeringGear& gear = ship->steering;
  EXPECT_DOUBLE_EQ(gear.time_constant_s, 1.0);
  EXPECT_NEAR(gear.max_rate_radps, 5 * kDeg, 1e-15);
  // container.m's equation integrated by explicit Euler with h = 1e-4 s, for 10 deg and 2 deg orders
  for (double order : {10 * kDeg, -2 * kDeg}) {
    double d_ref = 0;
    const double h = 1e-4;
    for (int i = 0; i < 100000; ++i) {  // 10 s
      const double rate = std::clamp(order - d_ref, -5 * kDeg, 5 * kDeg);
      d_ref += h * rate;
      if (i == 9999 || i == 29999 || i == 99999) {
        const double t = (i + 1) * h;
        const double ours = RunGear(gear, 0, order, 0.05, static_cast<int>(std::lround(t / 0.05)));
        EXPECT_NEAR(ours, d_ref, 2e-4 * std::abs(order) + 1e-9) << "t " << t;
      }
    }
  }
}

GTEST_TEST(SteeringLagTest, StepUsesTheLag) {
  // Step() moves st.rudder_rad with the same exact solution
  ShipParams p = testing::Sr108Params();
  p.steering = {35 * kDeg, 5 * kDeg, 1.0};
  const auto model = BuildShipModel(p);
  ASSERT_TRUE(model.has_value());
  ShipState st;
  st.u_mps = 7.0;
  st.rps = 70.0 / 60;
  StepInput in;
  in.rudder_order_rad = 2 * kDeg;
  in.rps_order = st.rps;
  for (int i = 0; i < 100; ++i) ASSERT_EQ(Step(*model, in, 0.02, &st), StepStatus::kOk);
  EXPECT_NEAR(st.rudder_rad, 2 * kDeg * (1 - std::exp(-2.0)), 1e-12);
}

}  // namespace
}  // namespace shipsim

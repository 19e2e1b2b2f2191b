// Tests for rt_core/step: actuators, integration, determinism, fault handling.
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "rt_core/step.h"
#include "tests/rt_core/test_ships.h"

namespace shipsim {
namespace {

using testing::kDeg;

GTEST_TEST(SteeringGearTest, NeverExceedsRateOrLimit) {
  const SteeringGear gear{35 * kDeg, 2.32 * kDeg};
  double d = 0;
  const double dt = 0.01;
  const double orders[] = {90 * kDeg, -90 * kDeg, 10 * kDeg, 35 * kDeg, -35 * kDeg};
  for (double order : orders) {
    for (int i = 0; i < 5000; ++i) {
      const double next = AdvanceRudder(gear, d, order, dt);
      ASSERT_LE(std::abs(next - d), gear.max_rate_radps * dt * (1 + 1e-12));
      ASSERT_LE(std::abs(next), gear.max_angle_rad);
      d = next;
    }
    EXPECT_DOUBLE_EQ(d, std::clamp(order, -35 * kDeg, 35 * kDeg));
  }
}

GTEST_TEST(SteeringGearTest, SolasHardOverTime) {
  // SOLAS II-1/29.3.2: 35 deg on one side to 30 deg on the other in 28 s, i.e. 65/28 = 2.3214 deg/s. The
  // default 2.32 deg/s is that figure rounded: the swing takes 65/2.32 = 28.02 s, to one step.
  const SteeringGear gear{35 * kDeg, 2.32 * kDeg};
  double d = 35 * kDeg, t = 0;
  while (d > -30 * kDeg) d = AdvanceRudder(gear, d, -35 * kDeg, 0.01), t += 0.01;
  EXPECT_NEAR(t, 65.0 / 2.32, 0.011);
}

GTEST_TEST(EngineTest, FirstOrderLagIsExact) {
  Engine e;
  e.max_rps = 3;
  e.time_constant_s = 10;
  double n = 0;
  for (int i = 0; i < 1000; ++i) n = AdvanceShaft(e, n, 2.0, 0.01);  // 10 s = one time constant
  EXPECT_NEAR(n, 2.0 * (1 - std::exp(-1.0)), 1e-12);
  EXPECT_DOUBLE_EQ(AdvanceShaft(e, 0, 99, 1e9), 3.0);  // order clipped to the limit
  e.time_constant_s = 0;
  EXPECT_DOUBLE_EQ(AdvanceShaft(e, 0, 1.5, 0.01), 1.5);
}

GTEST_TEST(EngineTest, SonNomotoRateDependentLag) {
  Engine e;
  e.max_rps = 160.0 / 60, e.time_constant_s = 18.83, e.inverse_rps_coefficient = 5.65, e.inverse_rps_threshold_rps = 0.3;
  // n = 1 rps > 0.3: T = 5.65 s
  EXPECT_NEAR(AdvanceShaft(e, 1.0, 2.0, 0.01), 2.0 - std::exp(-0.01 / 5.65), 1e-12);
  // n = 0.1 rps: T = 18.83 s
  EXPECT_NEAR(AdvanceShaft(e, 0.1, 2.0, 0.01), 2.0 - 1.9 * std::exp(-0.01 / 18.83), 1e-12);
}

GTEST_TEST(StepTest, RudderInStateFollowsGear) {
  const ShipModel model = testing::Build(testing::Kvlcc2Params());
  ShipState st;
  st.u_mps = 7.97;
  st.rps = SelfPropulsionRps(model, st.u_mps);
  StepInput in{35 * kDeg, st.rps, Vector4d::Zero()};
  double prev = 0;
  for (int i = 0; i < 3000; ++i) {
    Step(model, in, 0.01, &st);
    ASSERT_LE(std::abs(st.rudder_rad - prev), 2.34 * kDeg * 0.01 * (1 + 1e-12));
    ASSERT_LE(std::abs(st.rudder_rad), 35 * kDeg);
    prev = st.rudder_rad;
  }
  EXPECT_DOUBLE_EQ(st.rudder_rad, 35 * kDeg);
  in.rudder_order_rad = 50 * kDeg;
  Step(model, in, 0.01, &st);
  EXPECT_EQ(st.counters.rudder_order_clipped, 1u);
}

GTEST_TEST(StepTest, BitIdenticalForSameInputs) {
  const ShipModel model = testing::Build(testing::Sr108Params());
  auto run = [&] {
    ShipState st;
    st.u_mps = 7.3;
    st.rps = 70.0 / 60;
    for (int i = 0; i < 20000; ++i) {
      StepInput in{(i / 3000) % 2 ? -20 * kDeg : 20 * kDeg, 70.0 / 60, Vector4d::Zero()};
      Step(model, in, 0.01, &st);
    }
    return st;
  };
  const ShipState a = run(), b = run();
  const double va[] = {a.x_m, a.y_m, a.psi_rad, a.phi_rad, a.u_mps, a.v_mps, a.p_radps, a.r_radps, a.rps};
  const double vb[] = {b.x_m, b.y_m, b.psi_rad, b.phi_rad, b.u_mps, b.v_mps, b.p_radps, b.r_radps, b.rps};
  EXPECT_EQ(std::memcmp(va, vb, sizeof va), 0);
}

GTEST_TEST(StepTest, NonFiniteInputKeepsStateAndCounts) {
  const ShipModel model = testing::Build(testing::Kvlcc2Params());
  ShipState st;
  st.u_mps = 7.97;
  st.rps = 2.0;
  const ShipState before = st;
  StepInput in;
  in.rps_order = 2.0;
  in.wave_forces[kSway] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Step(model, in, 0.01, &st), StepStatus::kNonFinite);
  EXPECT_EQ(st.counters.non_finite, 1u);
  EXPECT_EQ(st.u_mps, before.u_mps);
  EXPECT_EQ(st.t_s, before.t_s);
}

GTEST_TEST(StepTest, Rk4IsFourthOrder) {
  // halving dt cuts the error by ~16: compare with a dt/8 reference over a 60 s hard-over turn
  const ShipModel model = testing::Build(testing::Kvlcc2Params());
  auto run = [&](double dt) {
    ShipState st;
    st.u_mps = 7.97;
    st.rps = 2.5;
    st.rudder_rad = 35 * kDeg;  // rudder already hard over: no actuator kinks inside a step
    const int n = static_cast<int>(std::lround(60.0 / dt));
    const StepInput hold{35 * kDeg, 2.5, Vector4d::Zero()};
    for (int i = 0; i < n; ++i) Step(model, hold, dt, &st);
    return st.r_radps;
  };
  const double ref = run(0.0125), e1 = std::abs(run(0.2) - ref), e2 = std::abs(run(0.1) - ref);
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
}

}  // namespace
}  // namespace shipsim

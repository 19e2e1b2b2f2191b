// The reference autopilot (tools/common/autopilot.h, `shipsim autopilot`): the course schedule, the report's metrics
// on known histories, the node's frames over a socketpair, and the whole node closing the loop on the S-175 model in
// the beam sea of tests/testdata/scenarios/s175_autopilot_beam.yaml with the shipped gains
// (config/autopilot/s175.yaml): the host-side twin of the VM test (tests/vcan/shipsim_autopilot_vm_test.sh), in
// simulated time, with the same bounds.
#include "tests/support/source_dir.h"
#include "tools/common/autopilot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "config/config.h"
#include "io/n2k.h"
#include "rt_core/kinematics.h"
#include "rt_core/sea_state.h"
#include "rt_core/step.h"
#include "tools/common/load_scenario.h"
#include "tools/common/load_seakeeping.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(CourseSchedule, StepsAtEachChangeAndWraps) {
  const CourseSchedule s(350 * kDeg, {{100, -20 * kDeg}, {40, 30 * kDeg}});  // given out of order
  EXPECT_NEAR(s.CourseAt(0), 350 * kDeg, 1e-12);
  EXPECT_NEAR(s.CourseAt(39.99), 350 * kDeg, 1e-12);
  EXPECT_NEAR(s.CourseAt(40), 20 * kDeg, 1e-12);  // 350 + 30, wrapped
  EXPECT_NEAR(s.CourseAt(100), 0, 1e-12);
  EXPECT_EQ(s.changes().front().at_s, 40);
}

// A history sampled at 10 Hz: heading(t) given, orders given.
std::vector<AutopilotSample> History(double end_s, auto heading_deg, auto order_deg, const CourseSchedule& s) {
  std::vector<AutopilotSample> h;
  for (int i = 0; i * 0.1 <= end_s + 1e-9; ++i) {
    const double t = i * 0.1;
    h.push_back({t, s.CourseAt(t), WrapTwoPi(heading_deg(t) * kDeg), 0, order_deg(t) * kDeg, 0});
  }
  return h;
}

TEST(AutopilotMetrics, SteadyErrorOvershootAndRudderActivity) {
  const CourseSchedule s(0, {{100, 30 * kDeg}});
  // 1 deg sine about the course before the change; after it: a ramp to 35 deg at 130 s, then back to 30 by 160 s
  auto heading = [](double t) {
    if (t < 100) return std::sin(2 * std::numbers::pi * t / 10);
    if (t < 130) return 35 * (t - 100) / 30;
    if (t < 160) return 35 - 5 * (t - 130) / 30;
    return 30.0;
  };
  auto order = [](double t) { return t < 100 ? 0.0 : (t < 101 ? -(t - 100) * 10 : -10.0); };
  const auto m = ComputeAutopilotMetrics(History(220, heading, order, s), s, 60);
  EXPECT_EQ(m.samples, 2201u);
  EXPECT_NEAR(m.duration_s, 220, 1e-9);
  // steady windows: 60-100 s (the sine: RMS 1/sqrt 2, max 1) and 160-220 s (exactly on course)
  EXPECT_NEAR(m.heading_error_max_deg, 1.0, 1e-3);
  const double rms = std::sqrt(0.5 * 400.0 / 1001.0);  // 400 sine samples of mean square 1/2 among 1001 steady ones
  EXPECT_NEAR(m.heading_error_rms_deg, rms, 0.01);
  EXPECT_NEAR(m.steady_time_s, 100, 0.2);
  ASSERT_EQ(m.changes.size(), 1u);
  EXPECT_NEAR(m.changes[0].overshoot_deg, 5.0, 1e-6);
  EXPECT_NEAR(m.overshoot_deg, 5.0, 1e-6);
  ASSERT_TRUE(m.changes[0].time_to_course_s);
  EXPECT_NEAR(*m.changes[0].time_to_course_s, 30 * 30.0 / 35, 0.11);
  EXPECT_NEAR(m.rudder_max_abs_deg, 10, 1e-9);
  EXPECT_NEAR(m.rudder_rate_mean_abs_degps, 10.0 / 220, 1e-9);  // 10 deg of order movement in 220 s
  // -10 deg from 101 s to 220 s (1191 samples), the ramp 0..-9 deg before (285 deg^2)
  EXPECT_NEAR(m.rudder_rms_deg, std::sqrt((1191 * 100.0 + 285) / 2201.0), 1e-9);
  // a change to port: the overshoot is measured to port
  const CourseSchedule p(0, {{10, -30 * kDeg}});
  const auto mp = ComputeAutopilotMetrics(
      History(60, [](double t) { return t < 10 ? 0.0 : std::max(-34.0, -(t - 10)); }, [](double) { return 0.0; }, p),
      p, 20);
  EXPECT_NEAR(mp.overshoot_deg, 4.0, 1e-6);
}

struct Bus {
  Bus() {
    auto p = io::SocketPairTransport::CreatePair();
    EXPECT_TRUE(p) << p.error();
    sim = std::move(p->first);
    ap = std::move(p->second);
  }
  void SendSensors(double psi, double r, double rudder, const io::CanConfig& cfg, uint8_t sid) {
    io::SensorValues v;
    v.heading_rad = WrapTwoPi(psi);
    v.rate_of_turn_radps = r;
    v.rudder_angle_rad = rudder;
    v.sid = sid;
    for (uint32_t pgn : {io::kPgnRudder, io::kPgnVesselHeading, io::kPgnRateOfTurn}) {  // shipsim's order
      can_frame f{};
      ASSERT_TRUE(io::EncodeSensorFrame(pgn, v, cfg, 2, &f));
      ASSERT_EQ(sim->Send(f), io::IoStatus::kOk);
    }
  }
  // the rudder orders the autopilot sent, decoded with the simulator's own checks
  std::vector<double> Orders(const io::CanConfig& cfg) {
    std::vector<double> out;
    can_frame f;
    io::RxInfo info;
    io::FastPacketAssembler fp;
    while (sim->Receive(&f, &info) == io::IoStatus::kOk) {
      io::RejectReason why{};
      const auto c = io::DecodeCommandFrame(f, &fp, cfg, {.max_rudder_rad = 35 * kDeg, .max_rps = 10}, &why);
      EXPECT_TRUE(c) << io::RejectReasonName(why);
      if (c) {
        EXPECT_EQ(c->source, 0x23);
        out.push_back(c->value);
      }
    }
    return out;
  }
  std::unique_ptr<io::SocketPairTransport> sim, ap;
};

TEST(AutopilotNode, OneOrderPerHeadingFromTheSimulatorOnly) {
  Bus bus;
  io::CanConfig cfg;
  const HeadingPidGains g{.kp = 2, .ti_s = 0, .kd_s = 50, .max_rudder_rad = 20 * kDeg, .max_rate_radps = 0};
  AutopilotNode node(*bus.ap, cfg, 0x23, g, CourseSchedule(10 * kDeg, {}));
  EXPECT_EQ(node.Poll(5.0), 0);  // nothing heard: no order
  EXPECT_FALSE(node.started());
  // a heading from another source (0x41) is ignored
  io::CanConfig other = cfg;
  other.source_address = 0x41;
  bus.SendSensors(0, 0, 0, other, 1);
  EXPECT_EQ(node.Poll(5.1), 0);
  // the simulator's: 12 deg, turning 0.02 deg/s to starboard; the ROT arrives after the heading, so the first step
  // has none (r = 0) and the second uses it
  bus.SendSensors(12 * kDeg, 0.02 * kDeg, 1 * kDeg, cfg, 2);
  EXPECT_EQ(node.Poll(5.2), 1);
  bus.SendSensors(12 * kDeg, 0.02 * kDeg, 1 * kDeg, cfg, 3);
  EXPECT_EQ(node.Poll(5.3), 1);
  const auto orders = bus.Orders(cfg);
  ASSERT_EQ(orders.size(), 2u);
  EXPECT_NEAR(orders[0], -4 * kDeg, 2e-4);  // -kp e (heading and order each rounded to the frames' 1e-4 rad)
  EXPECT_NEAR(orders[1], -(4 + 50 * 0.02) * kDeg, 2e-4);
  ASSERT_EQ(node.samples().size(), 2u);
  EXPECT_NEAR(node.samples()[1].t_s, 0.1, 1e-12);     // the node's time starts at the first heading
  EXPECT_NEAR(node.samples()[1].rudder_rad, 1 * kDeg, 1e-4);
  EXPECT_EQ(node.orders_sent(), 2u);
}

// The whole node on the S-175 in the test scenario's beam sea: heading, ROT and rudder frames every 0.1 s from the
// model, the node's order frames decoded by the simulator's checks and applied at the next tick (as the CAN node
// does). Course 0 deg, hold for 120 s, then +30 deg; 276 s in all, as the VM test's autopilot.
TEST(AutopilotS175, HoldsCourseInBeamSeasAndChangesCourse30Deg) {
  const auto loaded =
      LoadScenarioAndShip(shipsim_test::SourcePath("tests/testdata/scenarios/s175_autopilot_beam.yaml"));
  ASSERT_TRUE(loaded);
  const auto& sc = loaded->scenario;
  const ShipModel& model = loaded->model;
  auto sk = LoadSeakeeping(sc);
  ASSERT_TRUE(sk) << sk.error();
  ASSERT_TRUE(sk->rom);
  const auto gains = config::LoadAutopilotGainsFile(shipsim_test::SourcePath("config/autopilot/s175.yaml"));
  ASSERT_TRUE(gains);
  SeaState sea;
  BuildSeaState(sc.initial_waves, model.params.env.g_mps2, &sea);
  seakeeping::PreparedSea prepared(*sk->rom);
  sk->rom->Prepare(sea, &prepared);

  const double change_at = 120, end = 276, settle = 80;  // the VM test's timeline (the autopilot's part of it)  // the VM test's timeline
  Bus bus;
  const io::CanConfig cfg = *sc.can;
  AutopilotNode node(*bus.ap, cfg, 0x23, gains->pid(), CourseSchedule(0, {{change_at, 30 * kDeg}}));
  ShipState st;
  st.u_mps = sc.approach_speed_mps;
  st.rps = SelfPropulsionRps(model, sc.approach_speed_mps);
  StepInput in;
  in.rps_order = st.rps;
  const double dt = sc.dt_s;
  const int ticks = static_cast<int>(std::lround(end / dt));
  for (int i = 0; i < ticks; ++i) {
    if (i % 10 == 0) {  // the 0.1 s sensor interval of the scenario's can: defaults
      bus.SendSensors(st.psi_rad, st.r_radps, st.rudder_rad, cfg, static_cast<uint8_t>(i / 10 % 250));
      node.Poll(st.t_s);
      for (double o : bus.Orders(cfg)) in.rudder_order_rad = o;
    }
    in.wave_forces = sk->rom->Evaluate(sea, prepared, st).drift;
    Step(model, in, dt, &st);
    st.t_s = (i + 1) * dt;
  }
  const auto m = ComputeAutopilotMetrics(node.samples(), node.schedule(), settle);
  std::printf("S-175 beam sea: heading error RMS %.3f deg, max %.3f deg; overshoot %.3f deg, time to course %.1f s; "
              "rudder RMS %.2f deg, max %.2f deg, mean |rate| %.4f deg/s; %zu orders\n",
              m.heading_error_rms_deg, m.heading_error_max_deg, m.overshoot_deg,
              m.changes.at(0).time_to_course_s.value_or(-1), m.rudder_rms_deg, m.rudder_max_abs_deg,
              m.rudder_rate_mean_abs_degps, static_cast<size_t>(node.orders_sent()));
  EXPECT_EQ(node.orders_sent(), static_cast<uint64_t>(ticks / 10));
  // the bounds of the VM test (tests/vcan/shipsim_autopilot_vm_test.sh, where they are explained)
  EXPECT_LT(m.heading_error_rms_deg, 1.0);
  EXPECT_LT(m.heading_error_max_deg, 3.0);
  EXPECT_LT(m.overshoot_deg, 5.0);
  EXPECT_GT(m.overshoot_deg, 0.0);  // reached and passed the new course
  ASSERT_TRUE(m.changes.at(0).time_to_course_s);
  EXPECT_LT(m.rudder_rate_mean_abs_degps, 1.0);
  EXPECT_LT(m.rudder_rms_deg, 20.0);
  EXPECT_LE(m.rudder_max_abs_deg, gains->max_rudder_rad / kDeg + 1e-9);
  // the course actually held: the heading at the end is within 2 deg of 30 deg
  EXPECT_NEAR(HeadingDifference(st.psi_rad, 30 * kDeg) / kDeg, 0.0, 2.0);
}

}  // namespace
}  // namespace shipsim::tools

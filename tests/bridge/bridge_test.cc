// DDS bridge tests. Each test case is its own process in its own network namespace (netns_main.cc)
// and uses its own domain id, with config/dds/loopback.xml. In one process the bridge and the client share the
// domain (Cyclone allows one instance of a domain id per process: in-process delivery); CrossProcess runs the
// client in a second process, over the loopback in the namespace.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <thread>

#include "bridge/dds_bridge.h"
#include "tests/bridge/bridge_rig.h"
#include "bridge/dds_client.h"
#include "bridge/validation.h"
#include "rt_core/geodesy.h"
#include "rt_core/sea_state.h"

using namespace shipsim;
using namespace shipsim::bridge;
using nlohmann::json;

using namespace shipsim::bridge::testing;

TEST(DdsBridge, EmptyConfigFileIsAnError) {
  DdsConfig cfg = Cfg(10);
  cfg.config_file.clear();
  CommandInbox inbox;
  TripleBuffer<TickRecord> st;
  TripleBuffer<LoopTelemetry> tel;
  auto b = DdsBridge::Create(cfg, Info(), LoopMode::kRealTime, 100, &inbox, &st, &tel);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().find("config_file is empty"), std::string::npos) << b.error();
  cfg.config_file = "/nonexistent.xml";
  auto c = DdsClient::Create(cfg, {Topic::kShipState});
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().find("/nonexistent.xml"), std::string::npos) << c.error();
}

TEST(DdsBridge, ShipStateRoundTrip) {
  const DdsConfig cfg = Cfg(11);
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  rig.bridge->Start();
  auto client = Client(cfg, {Topic::kShipState});
  ASSERT_TRUE(client);

  // the loop at 100 Hz simulated, the bridge decimates to 50 Hz on the sim-time grid
  const double dt = 0.01;
  std::map<uint64_t, TickRecord> sent;
  uint64_t tick = 0;
  std::vector<json> got;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (got.size() < 20 && std::chrono::steady_clock::now() < end) {
    const TickRecord r = Record(++tick, dt);
    sent[r.tick] = r;
    rig.state.Write(r);
    for (const Sample& s : client->Poll(3))
      if (s.topic == Topic::kShipState) got.push_back(s.data);
  }
  ASSERT_GE(got.size(), 20u);
  const GeodeticPoint origin{Info().origin_lat_deg, Info().origin_lon_deg};
  const double wall = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  double prev_t = -1;
  for (const json& j : got) {
    const uint64_t k = j["tick"].get<uint64_t>();
    ASSERT_TRUE(sent.count(k)) << k;
    const TickRecord& r = sent[k];
    EXPECT_EQ(j["ship_id"], "ship1");
    const double t = j["sim_time_s"].get<double>();
    EXPECT_DOUBLE_EQ(t, r.t_s);
    // decimation on the absolute 1/50 s grid of simulated time: at most one sample per grid interval
    if (prev_t >= 0) {
      EXPECT_GT(std::floor((t + 1e-9) / 0.02), std::floor((prev_t + 1e-9) / 0.02)) << t << " after " << prev_t;
    }
    prev_t = t;
    EXPECT_NEAR(j["utc_time_s"].get<double>(), wall, 15.0);
    EXPECT_DOUBLE_EQ(j["x_m"].get<double>(), r.x_m);
    EXPECT_DOUBLE_EQ(j["y_m"].get<double>(), r.y_m);
    const GeodeticPoint g = LocalToGeodetic(origin, r.x_m, r.y_m);
    EXPECT_DOUBLE_EQ(j["lat_deg"].get<double>(), g.lat_deg);
    EXPECT_DOUBLE_EQ(j["lon_deg"].get<double>(), g.lon_deg);
    EXPECT_GT(j["lat_deg"].get<double>(), origin.lat_deg);  // 1.2 km north
    EXPECT_LT(j["lon_deg"].get<double>(), origin.lon_deg);  // 340 m west
    EXPECT_NEAR(j["heading_rad"].get<double>(), 2 * kPi - 0.5, 1e-12);
    // course over ground: the velocity (u, v cos phi) turned by the heading
    const double xd = r.u_mps * std::cos(r.psi_rad) - r.v_mps * std::sin(r.psi_rad) * std::cos(r.phi_rad);
    const double yd = r.u_mps * std::sin(r.psi_rad) + r.v_mps * std::cos(r.psi_rad) * std::cos(r.phi_rad);
    EXPECT_NEAR(j["cog_rad"].get<double>(), std::atan2(yd, xd) + 2 * kPi, 1e-12);
    EXPECT_NEAR(j["sog_mps"].get<double>(), std::hypot(xd, yd), 1e-12);
    EXPECT_DOUBLE_EQ(j["u_mps"].get<double>(), 7.5);
    EXPECT_DOUBLE_EQ(j["v_mps"].get<double>(), -0.4);
    EXPECT_DOUBLE_EQ(j["r_radps"].get<double>(), 0.01);
    EXPECT_DOUBLE_EQ(j["roll_rad"].get<double>(), 0.05);
    EXPECT_DOUBLE_EQ(j["roll_rate_radps"].get<double>(), 0.002);
    EXPECT_EQ(j["pitch_rad"].get<double>(), 0);
    EXPECT_EQ(j["heave_m"].get<double>(), 0);
    EXPECT_EQ(j["pitch_rate_radps"].get<double>(), 0);
    EXPECT_EQ(j["heave_rate_mps"].get<double>(), 0);
    EXPECT_DOUBLE_EQ(j["rudder_ordered_rad"].get<double>(), 0.2);
    EXPECT_DOUBLE_EQ(j["rudder_actual_rad"].get<double>(), 0.1);
    EXPECT_DOUBLE_EQ(j["rps_ordered"].get<double>(), 1.6);
    EXPECT_DOUBLE_EQ(j["rps_actual"].get<double>(), 1.5);
    EXPECT_DOUBLE_EQ(j["wave_x_n"].get<double>(), 1e4);
    EXPECT_DOUBLE_EQ(j["wave_y_n"].get<double>(), -2e4);
    EXPECT_DOUBLE_EQ(j["wave_k_nm"].get<double>(), 3e5);
    EXPECT_DOUBLE_EQ(j["wave_n_nm"].get<double>(), -4e5);
    EXPECT_EQ(j["status_flags"].get<uint32_t>(), (1u << 0) | (1u << 3) | (1u << 4));  // watchdog, non-finite, program
    // the first-order wave motions, appended at the struct's end
    EXPECT_DOUBLE_EQ(j["wave_surge_m"].get<double>(), 0.11);
    EXPECT_DOUBLE_EQ(j["wave_sway_m"].get<double>(), -0.22);
    EXPECT_DOUBLE_EQ(j["wave_heave_m"].get<double>(), 0.33);
    EXPECT_DOUBLE_EQ(j["wave_roll_rad"].get<double>(), 0.044);
    EXPECT_DOUBLE_EQ(j["wave_pitch_rad"].get<double>(), -0.055);
    EXPECT_DOUBLE_EQ(j["wave_yaw_rad"].get<double>(), 0.0066);
  }
  // the counter follows dds_write's return, the in-process delivery may be quicker
  for (int i = 0; i < 100 && rig.bridge->counters().state_published < got.size(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_GE(rig.bridge->counters().state_published, got.size());
  EXPECT_EQ(rig.bridge->counters().write_errors, 0u);
}

TEST(DdsBridge, PausedStateKeepsFlowingWithFlag) {
  const DdsConfig cfg = Cfg(12);
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  TickRecord r = Record(500, 0.01);
  r.flags = kFlagPaused | kFlagWorkerLate | kFlagWorkerRejected | kFlagWorkerStalled | kFlagWorkerDegraded;
  rig.state.Write(r);  // simulated time stands still
  rig.bridge->Start();
  auto client = Client(cfg, {Topic::kShipState});
  ASSERT_TRUE(client);
  int n = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (n < 5 && std::chrono::steady_clock::now() < end)
    for (const Sample& s : client->Poll(20)) {
      EXPECT_EQ(s.data["tick"], 500u);
      // degraded seakeeping, paused, worker result rejected, worker stalled, on the table model
      EXPECT_EQ(s.data["status_flags"].get<uint32_t>(), (1u << 1) | (1u << 2) | (1u << 5) | (1u << 6) | (1u << 7));
      ++n;
    }
  EXPECT_GE(n, 5);
}

TEST(DdsBridge, LateJoinerGetsShipInfo) {
  const DdsConfig cfg = Cfg(13);
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  rig.bridge->Start();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // published long before the client exists
  auto client = Client(cfg, {Topic::kShipInfo});
  ASSERT_TRUE(client);
  auto info = PollFor(*client, Topic::kShipInfo, 5, [](const json&) { return true; });
  ASSERT_TRUE(info);
  const StaticInfo i = Info();
  EXPECT_EQ((*info)["ship_id"], "ship1");
  EXPECT_EQ((*info)["name"], i.name);
  EXPECT_EQ((*info)["scenario"], i.scenario);
  EXPECT_EQ((*info)["hull_model"], i.hull_model);
  EXPECT_EQ((*info)["ship_file"], i.ship_file);
  EXPECT_DOUBLE_EQ((*info)["lpp_m"].get<double>(), i.lpp_m);
  EXPECT_DOUBLE_EQ((*info)["breadth_m"].get<double>(), i.breadth_m);
  EXPECT_DOUBLE_EQ((*info)["draft_m"].get<double>(), i.draft_m);
  EXPECT_DOUBLE_EQ((*info)["displacement_m3"].get<double>(), i.displacement_m3);
  EXPECT_DOUBLE_EQ((*info)["mass_kg"].get<double>(), i.mass_kg);
  EXPECT_DOUBLE_EQ((*info)["gm_m"].get<double>(), i.gm_m);
  EXPECT_DOUBLE_EQ((*info)["max_rudder_rad"].get<double>(), i.max_rudder_rad);
  EXPECT_DOUBLE_EQ((*info)["max_rudder_rate_radps"].get<double>(), i.max_rudder_rate_radps);
  EXPECT_DOUBLE_EQ((*info)["max_rps"].get<double>(), i.max_rps);
  EXPECT_DOUBLE_EQ((*info)["origin_lat_deg"].get<double>(), i.origin_lat_deg);
  EXPECT_DOUBLE_EQ((*info)["origin_lon_deg"].get<double>(), i.origin_lon_deg);
}

TEST(DdsBridge, SimStatusCarriesTelemetry) {
  const DdsConfig cfg = Cfg(14);
  Rig rig(cfg, LoopMode::kDeterministic, 200);
  ASSERT_TRUE(rig.bridge);
  LoopTelemetry t;
  t.ticks = 12345, t.overruns = 7, t.paused = true;
  t.tick_compute_ns_p50 = 15'000, t.tick_compute_ns_p99 = 42'000;
  t.wake_latency_ns_p99 = 80'000, t.wake_latency_ns_max = 250'000;
  t.worker_results = 1234, t.worker_late = 3, t.worker_latency_ns_p99 = 9'500'000;
  t.watchdog_trips = 2, t.rudder_orders_overridden = 11;
  t.worker_rejected_nonfinite = 5, t.worker_rejected_implausible = 6, t.worker_exceptions = 8, t.worker_stalls = 9;
  t.worker_degradations = 2, t.worker_degraded_ticks = 345, t.worker_weight = 0.25;
  t.worker_not_ready = 71, t.worker_restarts = 3, t.worker_diverged = 1;
  rig.telemetry.Write(t);
  rig.state.Write(Record(12345, 0.005));
  CanSummary can;
  can.rx_frames = 100, can.tx_frames = 200, can.commands_accepted = 30, can.rejected = 4;
  can.error_frames = 5, can.bus_off = 2, can.error_passive = 1, can.error_warning = 1, can.restarted = 2;
  can.tx_timeout = 3, can.interface_down = 1, can.reopened = 1, can.rx_kernel_dropped = 99, can.rx_backlogged = 17;
  can.inbox_full = 6, can.tx_queue_full = 8;
  can.rejected_by_reason[0] = {"source_not_accepted", 3};
  can.rejected_by_reason[1] = {"wrong_length", 1};
  can.n_reasons = 2;
  can.source_rejected[0] = {127245, 2};
  can.source_rejected[1] = {65305, 1};
  can.n_source_pgns = 2;
  rig.bridge->SetCanSummary(can);
  rig.bridge->Start();
  auto client = Client(cfg, {Topic::kSimStatus});
  ASSERT_TRUE(client);
  auto st = PollFor(*client, Topic::kSimStatus, 5, [](const json& j) { return j["ticks"] == 12345u; });
  ASSERT_TRUE(st);
  const json& j = *st;
  EXPECT_EQ(j["ship_id"], "ship1");
  EXPECT_EQ(j["mode"], "deterministic");
  EXPECT_EQ(j["paused"], true);
  EXPECT_DOUBLE_EQ(j["rate_hz"].get<double>(), 200);
  EXPECT_DOUBLE_EQ(j["sim_time_s"].get<double>(), 12345 * 0.005);
  EXPECT_EQ(j["overruns"], 7u);
  EXPECT_DOUBLE_EQ(j["tick_compute_us_p50"].get<double>(), 15);
  EXPECT_DOUBLE_EQ(j["tick_compute_us_p99"].get<double>(), 42);
  EXPECT_DOUBLE_EQ(j["wake_latency_us_p99"].get<double>(), 80);
  EXPECT_DOUBLE_EQ(j["wake_latency_us_max"].get<double>(), 250);
  EXPECT_EQ(j["worker_results"], 1234u);
  EXPECT_EQ(j["worker_late"], 3u);
  EXPECT_DOUBLE_EQ(j["worker_latency_us_p99"].get<double>(), 9500);
  // the worker faults (appended at the struct's end)
  EXPECT_EQ(j["worker_rejected_nonfinite"], 5u);
  EXPECT_EQ(j["worker_rejected_implausible"], 6u);
  EXPECT_EQ(j["worker_exceptions"], 8u);
  EXPECT_EQ(j["worker_stalls"], 9u);
  EXPECT_EQ(j["worker_degradations"], 2u);
  EXPECT_EQ(j["worker_degraded_ticks"], 345u);
  EXPECT_EQ(j["worker_weight"], 0.25);
  EXPECT_EQ(j["worker_not_ready"], 71u);
  EXPECT_EQ(j["worker_restarts"], 3u);
  EXPECT_EQ(j["worker_diverged"], 1u);
  EXPECT_EQ(j["can_rx_frames"], 100u);
  EXPECT_EQ(j["can_tx_frames"], 200u);
  EXPECT_EQ(j["can_commands_accepted"], 30u);
  EXPECT_EQ(j["can_rejected"], 4u);
  EXPECT_EQ(j["can_error_frames"], 5u);
  EXPECT_EQ(j["can_bus_off"], 2u);
  EXPECT_EQ(j["can_error_passive"], 1u);
  EXPECT_EQ(j["can_error_warning"], 1u);
  EXPECT_EQ(j["can_restarted"], 2u);
  EXPECT_EQ(j["can_tx_timeout"], 3u);
  EXPECT_EQ(j["can_interface_down"], 1u);
  EXPECT_EQ(j["can_reopened"], 1u);
  EXPECT_EQ(j["can_rx_kernel_dropped"], 99u);
  EXPECT_EQ(j["can_rx_backlogged"], 17u);
  EXPECT_EQ(j["can_inbox_full"], 6u);
  EXPECT_EQ(j["can_tx_queue_full"], 8u);
  EXPECT_EQ(j["can_rejected_by_reason"], (json{{"source_not_accepted", 3}, {"wrong_length", 1}}));
  EXPECT_EQ(j["can_source_rejected"], (json{{"127245", 2}, {"65305", 1}}));
  EXPECT_EQ(j["dds_commands_accepted"], 0u);
  EXPECT_EQ(j["dds_commands_rejected"], 0u);
  EXPECT_EQ(j["rudder_watchdog_trips"], 2u);
  EXPECT_EQ(j["rudder_orders_overridden"], 11u);
  EXPECT_TRUE(j["recent_rejections"].empty());
  EXPECT_EQ(j["ship_id_clashes"], 0u);  // alone on the domain: its own ShipInfo is not a clash
  EXPECT_GE(rig.bridge->counters().status_published, 1u);
  EXPECT_EQ(rig.bridge->counters().ship_id_clashes, 0u);
  EXPECT_TRUE(rig.bridge->ship_id_check_error().empty()) << rig.bridge->ship_id_check_error();
}

TEST(DdsBridge, EveryInstructorActionReachesTheInbox) {
  const DdsConfig cfg = Cfg(16);
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  rig.bridge->Start();
  auto client = Client(cfg, {});
  ASSERT_TRUE(client);
  ASSERT_TRUE(client->WaitForSimulator(5000));
  using A = InstructorRequest::Action;
  std::vector<InstructorRequest> reqs(6);
  reqs[0].action = A::kPause;
  reqs[1].action = A::kResume;
  reqs[2].action = A::kReset;
  reqs[3].action = A::kSetWaves, reqs[3].wave_height_m = 2.5, reqs[3].wave_period_s = 7,
  reqs[3].wave_direction_rad = -kPi / 2;  // from the west: normalised to 3 pi / 2
  reqs[4].action = A::kSetRudder, reqs[4].rudder_rad = -Info().max_rudder_rad;  // at the limit
  reqs[5].action = A::kSetTelegraph, reqs[5].rps = -1.2;                        // astern
  for (const auto& r : reqs) ASSERT_TRUE(client->Send(r));

  std::vector<TimedCommand> got;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (got.size() < 6 && std::chrono::steady_clock::now() < end) {
    TimedCommand c;
    if (rig.inbox.Pop(&c)) {
      got.push_back(c);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  ASSERT_EQ(got.size(), 6u);
  const CommandKind kinds[] = {CommandKind::kPause,  CommandKind::kResume,      CommandKind::kReset,
                               CommandKind::kWaves, CommandKind::kRudderOrder, CommandKind::kRpsOrder};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(got[i].t_s, 0.0) << i;  // the next tick
    EXPECT_EQ(got[i].command.kind, kinds[i]) << i;
    EXPECT_EQ(got[i].command.source, CommandSource::kDds) << i;
  }
  EXPECT_DOUBLE_EQ(got[3].command.waves.height_m, 2.5);
  EXPECT_DOUBLE_EQ(got[3].command.waves.period_s, 7);
  EXPECT_NEAR(got[3].command.waves.direction_rad, 1.5 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(got[4].command.value, -Info().max_rudder_rad);
  EXPECT_DOUBLE_EQ(got[5].command.value, -1.2);
  const DdsCounters c = rig.bridge->counters();
  EXPECT_EQ(c.commands_accepted, 6u);
  EXPECT_EQ(c.commands_rejected, 0u);
}

TEST(DdsBridge, MalformedCommandsAreRejectedWithReason) {
  const DdsConfig cfg = Cfg(17);
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  rig.state.Write(Record(4200, 0.01));  // sim time 42 s
  rig.bridge->Start();
  auto client = Client(cfg, {Topic::kSimStatus});
  ASSERT_TRUE(client);
  ASSERT_TRUE(client->WaitForSimulator(5000));
  using A = InstructorRequest::Action;
  struct Case {
    InstructorRequest r;
    std::string reason;  // a substring of the reported reason
  };
  auto req = [](A a) {
    InstructorRequest r;
    r.action = a;
    return r;
  };
  std::vector<Case> cases;
  {
    InstructorRequest r = req(A::kPause);
    r.ship_id = "";  // names no ship: malformed (another ship's id is ignored instead: CommandsForAnotherShip...)
    cases.push_back({r, "ship_id is empty (this simulator is 'ship1')"});
  }
  {
    InstructorRequest r = req(A::kSetRudder);
    r.rudder_rad = std::nan("");
    cases.push_back({r, "SET_RUDDER: rudder_rad is not finite"});
  }
  {
    InstructorRequest r = req(A::kPause);
    r.rps = INFINITY;  // any double, whatever the action
    cases.push_back({r, "PAUSE: rps is not finite"});
  }
  {
    InstructorRequest r = req(A::kSetWaves);
    r.wave_height_m = 40, r.wave_period_s = 20;
    cases.push_back({r, "SET_WAVES: height 40 m above 30 m"});
  }
  {
    InstructorRequest r = req(A::kSetWaves);
    r.wave_height_m = 0.01, r.wave_period_s = 0.5;
    cases.push_back({r, "SET_WAVES: period 0.5 s below 1 s"});
  }
  {
    InstructorRequest r = req(A::kSetWaves);
    r.wave_height_m = 10, r.wave_period_s = 3;  // lambda 14 m
    cases.push_back({r, "SET_WAVES: too steep"});
  }
  {
    InstructorRequest r = req(A::kSetRudder);
    r.rudder_rad = Info().max_rudder_rad + 1e-3;
    cases.push_back({r, "SET_RUDDER: |rudder|"});
  }
  {
    InstructorRequest r = req(A::kSetTelegraph);
    r.rps = -2.5;
    cases.push_back({r, "SET_TELEGRAPH: |rps| -2.5 rev/s beyond the limit 2 rev/s"});
  }
  size_t sent = 0;
  for (const auto& c : cases) {
    ASSERT_TRUE(client->Send(c.r)) << c.reason;
    ++sent;
  }
  // An action value outside the enum is not sent here: Cyclone 0.10.2's writer refuses to serialise it (Bad
  // Parameter) and leaks 256 bytes on that path (LeakSanitizer, in libddsc). The bridge's own check is tested on
  // the validator (ValidatorRejectsBadActions).

  auto st = PollFor(*client, Topic::kSimStatus, 5,
                    [&](const json& j) { return j["dds_commands_rejected"].get<uint64_t>() == sent; });
  ASSERT_TRUE(st) << "no SimStatus with " << sent << " rejections";
  const json& rej = (*st)["recent_rejections"];
  ASSERT_EQ(rej.size(), sent);
  for (size_t i = 0; i < sent; ++i) {
    EXPECT_NE(rej[i]["reason"].get<std::string>().find(cases[i].reason), std::string::npos)
        << "got '" << rej[i]["reason"] << "', want '" << cases[i].reason << "'";
    EXPECT_EQ(rej[i]["source"], "dds");
    EXPECT_DOUBLE_EQ(rej[i]["sim_time_s"].get<double>(), 42.0);
  }
  EXPECT_EQ((*st)["dds_commands_accepted"], 0u);
  TimedCommand c;
  EXPECT_FALSE(rig.inbox.Pop(&c)) << "a rejected command reached the loop";
  EXPECT_EQ(rig.bridge->counters().commands_rejected, sent);
  EXPECT_EQ(rig.bridge->counters().commands_accepted, 0u);
  EXPECT_EQ(rig.bridge->counters().commands_ignored, 0u);
  EXPECT_EQ((*st)["dds_commands_ignored"], 0u);
}

// The command topic is shared by every simulator of an exercise: a command for another ship, even a malformed one,
// is counted as ignored ("not for this ship"), is not validated, is not a rejection and changes nothing; this
// ship's own commands around it are taken as usual.
TEST(DdsBridge, CommandsForAnotherShipAreIgnoredNotRejected) {
  const DdsConfig cfg = Cfg(22);
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  rig.state.Write(Record(100, 0.01));
  rig.bridge->Start();
  auto client = Client(cfg, {Topic::kSimStatus});
  ASSERT_TRUE(client);
  ASSERT_TRUE(client->WaitForSimulator(5000));
  using A = InstructorRequest::Action;
  InstructorRequest other;
  other.ship_id = "ship2";
  other.action = A::kPause;
  ASSERT_TRUE(client->Send(other));
  other.action = A::kSetRudder;
  other.rudder_rad = 3.0;  // beyond this ship's limit too: still ignored, not rejected
  ASSERT_TRUE(client->Send(other));
  other.ship_id = "SHIP1";  // ids are compared exactly
  other.action = A::kReset;
  ASSERT_TRUE(client->Send(other));
  InstructorRequest mine;  // ship1
  mine.action = A::kResume;
  ASSERT_TRUE(client->Send(mine));
  mine.action = A::kSetTelegraph;
  mine.rps = 9;  // beyond max_rps: rejected
  ASSERT_TRUE(client->Send(mine));

  auto st = PollFor(*client, Topic::kSimStatus, 5, [](const json& j) {
    return j["dds_commands_ignored"] == 3u && j["dds_commands_accepted"] == 1u && j["dds_commands_rejected"] == 1u;
  });
  ASSERT_TRUE(st) << "no SimStatus with 3 ignored, 1 accepted, 1 rejected";
  ASSERT_EQ((*st)["recent_rejections"].size(), 1u);
  EXPECT_NE((*st)["recent_rejections"][0]["reason"].get<std::string>().find("SET_TELEGRAPH"), std::string::npos);
  TimedCommand c;
  ASSERT_TRUE(rig.inbox.Pop(&c));
  EXPECT_EQ(c.command.kind, CommandKind::kResume);
  EXPECT_FALSE(rig.inbox.Pop(&c)) << "another ship's command reached the loop";
  const DdsCounters k = rig.bridge->counters();
  EXPECT_EQ(k.commands_ignored, 3u);
  EXPECT_EQ(k.commands_accepted, 1u);
  EXPECT_EQ(k.commands_rejected, 1u);
}

// Two simulators with one ship id would merge their samples under one key: each bridge counts the other writers of
// its own id's ShipInfo (distinct writers, its own excluded), whichever started first (transient local), and
// reports the count in SimStatus; a ship with another id beside them counts nothing and is not counted.
TEST(DdsBridge, AnotherWriterOfOurShipIdIsAClash) {
  const DdsConfig cfg = Cfg(23);
  DdsConfig other_cfg = cfg;
  other_cfg.ship_id = "ship2";
  Rig first(cfg);
  ASSERT_TRUE(first.bridge);
  first.bridge->Start();
  Rig other(other_cfg);  // another ship of the exercise
  ASSERT_TRUE(other.bridge);
  other.bridge->Start();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // both ShipInfo written long before the next one
  Rig second(cfg);  // the operator's mistake: ship1 again
  ASSERT_TRUE(second.bridge);
  second.bridge->Start();
  auto clashes = [](Rig& r) { return r.bridge->counters().ship_id_clashes; };
  auto wait_for = [&](const std::function<bool()>& pred) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!pred() && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return pred();
  };
  // the first sees the second's ShipInfo as it is written; the second gets the first's from its history
  ASSERT_TRUE(wait_for([&] { return clashes(first) == 1 && clashes(second) == 1; }))
      << "first " << clashes(first) << ", second " << clashes(second);
  auto client = Client(cfg, {Topic::kSimStatus});
  ASSERT_TRUE(client);
  std::map<std::string, uint64_t> by_ship;  // the latest SimStatus count per ship id
  auto st = PollFor(*client, Topic::kSimStatus, 5, [&](const json& j) {
    by_ship[j["ship_id"].get<std::string>()] = j["ship_id_clashes"].get<uint64_t>();
    return by_ship.count("ship1") && by_ship.count("ship2");
  });
  ASSERT_TRUE(st) << "no SimStatus of both ships";
  EXPECT_EQ(by_ship["ship1"], 1u);
  EXPECT_EQ(by_ship["ship2"], 0u);

  // a third writer of ship1: each counts the two others; its own sample and the first two are told apart
  Rig third(cfg);
  ASSERT_TRUE(third.bridge);
  third.bridge->Start();
  ASSERT_TRUE(wait_for([&] { return clashes(first) == 2 && clashes(second) == 2 && clashes(third) == 2; }))
      << "first " << clashes(first) << ", second " << clashes(second) << ", third " << clashes(third);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // several checks later: writers, not samples
  EXPECT_EQ(clashes(first), 2u);
  EXPECT_EQ(clashes(second), 2u);
  EXPECT_EQ(clashes(third), 2u);
  EXPECT_EQ(clashes(other), 0u) << "ship2 counted another ship's writers";
  for (Rig* r : {&first, &second, &third, &other})
    EXPECT_TRUE(r->bridge->ship_id_check_error().empty()) << r->bridge->ship_id_check_error();
}

TEST(DdsBridge, ForAnotherShipOnlyForAnotherNonEmptyId) {
  CommandLimitsDds lim;
  lim.ship_id = "own1";
  InstructorFields f;
  f.ship_id = "own2";
  EXPECT_TRUE(ForAnotherShip(f, lim));
  f.ship_id = "own1";
  EXPECT_FALSE(ForAnotherShip(f, lim));
  f.ship_id = "";
  EXPECT_FALSE(ForAnotherShip(f, lim));  // names no ship: the validator rejects it
  auto r = ValidateInstructorCommand(f, lim);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), "ship_id is empty (this simulator is 'own1')");
  f.ship_id = "own10";
  EXPECT_TRUE(ForAnotherShip(f, lim));
}

TEST(DdsBridge, FullInboxIsARejection) {
  const DdsConfig cfg = Cfg(18);
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  for (size_t i = 0; i < CommandInbox::kCapacity; ++i) ASSERT_TRUE(rig.inbox.Push(Command{}));
  rig.bridge->Start();
  auto client = Client(cfg, {Topic::kSimStatus});
  ASSERT_TRUE(client);
  ASSERT_TRUE(client->WaitForSimulator(5000));
  InstructorRequest r;
  r.action = InstructorRequest::Action::kPause;
  ASSERT_TRUE(client->Send(r));
  auto st = PollFor(*client, Topic::kSimStatus, 5, [](const json& j) { return j["dds_commands_rejected"] == 1u; });
  ASSERT_TRUE(st);
  EXPECT_EQ((*st)["recent_rejections"][0]["reason"], "PAUSE: inbox full");
  EXPECT_EQ(rig.bridge->counters().inbox_full, 1u);
}

TEST(DdsBridge, RecreatedClientDoesNotDisturbTheBridge) {
  const DdsConfig cfg = Cfg(19);
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  rig.bridge->Start();
  uint64_t tick = 0;
  auto feed = [&] { rig.state.Write(Record(++tick, 0.02)); };
  for (int round = 0; round < 3; ++round) {
    auto client = Client(cfg, {Topic::kShipState, Topic::kShipInfo});
    ASSERT_TRUE(client);
    const uint64_t first = tick;
    auto s = PollFor(*client, Topic::kShipState, 5, [&](const json& j) { return j["tick"].get<uint64_t>() > first; },
                     feed);
    ASSERT_TRUE(s) << "round " << round;
    ASSERT_TRUE(client->WaitForSimulator(5000));
    InstructorRequest r;
    r.action = InstructorRequest::Action::kSetTelegraph;
    r.rps = 0.5 * round;
    ASSERT_TRUE(client->Send(r));
    TimedCommand c;
    bool popped = false;
    for (int i = 0; i < 2500 && !popped; ++i) {
      popped = rig.inbox.Pop(&c);
      if (!popped) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_TRUE(popped) << "round " << round;
    EXPECT_DOUBLE_EQ(c.command.value, 0.5 * round);
  }  // each client is destroyed here, the next one created
  const DdsCounters c = rig.bridge->counters();
  EXPECT_EQ(c.commands_accepted, 3u);
  EXPECT_EQ(c.write_errors, 0u);
}

TEST(DdsBridge, ValidatorRejectsBadActionsAndChecksLimits) {
  const CommandLimitsDds lim{"ship1", 0.6, 2.0, 9.81};
  InstructorFields f;
  f.ship_id = "ship1";
  for (int64_t a : {-1, 6, 9, 1 << 20}) {
    f.action = a;
    auto r = ValidateInstructorCommand(f, lim);
    ASSERT_FALSE(r) << a;
    EXPECT_NE(r.error().find("out of range"), std::string::npos) << r.error();
  }
  f.action = 4;  // SET_RUDDER: half the 1e-6 tolerance beyond the limit
  f.rudder_rad = 0.6 + 0.4e-6;
  EXPECT_TRUE(ValidateInstructorCommand(f, lim));
  f.rudder_rad = -(0.6 + 0.6e-6);
  EXPECT_FALSE(ValidateInstructorCommand(f, lim));
  f.rudder_rad = 0;
  f.action = 5;
  f.rps = 2.0;
  EXPECT_TRUE(ValidateInstructorCommand(f, lim));
  f.rps = 2.0000001;
  EXPECT_FALSE(ValidateInstructorCommand(f, lim));
  f.rps = 0;
  f.action = 3;  // SET_WAVES
  f.wave_period_s = 10;
  f.wave_height_m = 9.81 * 10 * 10 / (2 * kPi) / 7;  // exactly at the breaking limit: lambda = g T^2 / (2 pi)
  EXPECT_TRUE(ValidateInstructorCommand(f, lim));
  f.wave_height_m *= 1.001;
  EXPECT_FALSE(ValidateInstructorCommand(f, lim));
  f.wave_height_m = 0;  // calm water
  f.wave_direction_rad = 7 * kPi;
  auto w = ValidateInstructorCommand(f, lim);
  ASSERT_TRUE(w);
  EXPECT_NEAR(w->waves.direction_rad, kPi, 1e-12);
  f.wave_direction_rad = -1e-18;
  w = ValidateInstructorCommand(f, lim);
  ASSERT_TRUE(w);
  EXPECT_GE(w->waves.direction_rad, 0);
  EXPECT_LT(w->waves.direction_rad, 2 * kPi);
  f.wave_period_s = 31;
  EXPECT_FALSE(ValidateInstructorCommand(f, lim));
  f.wave_period_s = 10, f.wave_height_m = -0.1;
  EXPECT_FALSE(ValidateInstructorCommand(f, lim));
}

TEST(DdsBridge, ValidatorChecksIrregularSeas) {
  const CommandLimitsDds lim{"ship1", 0.6, 2.0, 9.81};
  InstructorFields f;
  f.ship_id = "ship1";
  f.action = 3;  // SET_WAVES
  f.wave_height_m = 4, f.wave_period_s = 10, f.wave_direction_rad = 0.5;
  f.wave_spectrum = 1, f.wave_gamma = 2.5, f.wave_spreading_s = 4, f.wave_directions = 9, f.wave_components = 60;
  f.wave_seed = 42;
  auto w = ValidateInstructorCommand(f, lim);
  ASSERT_TRUE(w) << w.error();
  EXPECT_EQ(w->waves.spectrum, WaveSpectrum::kJonswap);
  EXPECT_DOUBLE_EQ(w->waves.height_m, 4);
  EXPECT_DOUBLE_EQ(w->waves.period_s, 10);
  EXPECT_DOUBLE_EQ(w->waves.gamma, 2.5);
  EXPECT_DOUBLE_EQ(w->waves.spreading_s, 4);
  EXPECT_EQ(w->waves.n_directions, 9);
  EXPECT_EQ(w->waves.n_frequencies, 60);
  EXPECT_EQ(w->waves.seed, 42u);
  f.wave_spectrum = 2;  // Pierson-Moskowitz: gamma 1 whatever was sent
  w = ValidateInstructorCommand(f, lim);
  ASSERT_TRUE(w) << w.error();
  EXPECT_DOUBLE_EQ(w->waves.gamma, 1.0);
  f.wave_spectrum = 0;  // regular: the irregular fields are ignored, the old three-field command
  w = ValidateInstructorCommand(f, lim);
  ASSERT_TRUE(w) << w.error();
  EXPECT_TRUE(w->waves.regular());
  EXPECT_DOUBLE_EQ(w->waves.spreading_s, 0);
  EXPECT_EQ(w->waves.n_directions, 1);
  struct Case {
    std::function<void(InstructorFields*)> set;
    std::string reason;
  };
  const Case cases[] = {
      {[](InstructorFields* g) { g->wave_spectrum = 3; }, "SET_WAVES: spectrum 3 out of range 0..2"},
      {[](InstructorFields* g) { g->wave_gamma = 0.5; }, "SET_WAVES: JONSWAP gamma 0.5 outside [1, 20]"},
      {[](InstructorFields* g) { g->wave_gamma = NAN; }, "SET_WAVES: wave_gamma is not finite"},
      {[](InstructorFields* g) { g->wave_spreading_s = -1; }, "SET_WAVES: spreading exponent s = -1 outside"},
      {[](InstructorFields* g) { g->wave_spreading_s = 0; }, "9 directions need a directional spreading"},
      {[](InstructorFields* g) { g->wave_directions = 1; }, "needs 5 or more directions"},
      {[](InstructorFields* g) { g->wave_directions = 65; }, "65 directions outside [1, 64]"},
      {[](InstructorFields* g) { g->wave_components = 500; }, "500 frequency components outside [0, 400]"},
      {[](InstructorFields* g) { g->wave_components = 400, g->wave_directions = 11; },
       "400 components x 11 directions exceed"},
      {[](InstructorFields* g) { g->wave_period_s = 3; }, "too steep: Hs/lambda_p"},
  };
  for (const Case& c : cases) {
    InstructorFields g = f;
    g.wave_spectrum = 1;
    c.set(&g);
    const auto r = ValidateInstructorCommand(g, lim);
    ASSERT_FALSE(r) << c.reason;
    EXPECT_NE(r.error().find(c.reason), std::string::npos) << r.error();
  }
}

// ---- a second process: the client over the loopback of the namespace, not in-process delivery ----------------

// bridge_test --dds-helper DOMAIN: prints the first ShipState's tick and the ShipInfo's name, sends a PAUSE.
int DdsHelperMain(int argc, char** argv) {
  if (argc < 3) return 2;
  DdsConfig cfg = Cfg(static_cast<uint32_t>(std::atoi(argv[2])));
  auto c = DdsClient::Create(cfg, {Topic::kShipState, Topic::kShipInfo});
  if (!c) {
    std::fprintf(stderr, "helper: %s\n", c.error().c_str());
    return 3;
  }
  std::optional<uint64_t> tick;
  std::optional<std::string> name;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((!tick || !name) && std::chrono::steady_clock::now() < end)
    for (const Sample& s : (*c)->Poll(50)) {
      if (s.topic == Topic::kShipState) tick = s.data["tick"].get<uint64_t>();
      if (s.topic == Topic::kShipInfo) name = s.data["name"].get<std::string>();
    }
  if (!tick || !name) return 4;
  if (!(*c)->WaitForSimulator(10000)) return 5;
  InstructorRequest r;
  r.action = InstructorRequest::Action::kPause;
  if (!(*c)->Send(r)) return 6;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the reliable write be acknowledged
  std::printf("tick %llu name %s\n", static_cast<unsigned long long>(*tick), name->c_str());
  return 0;
}

TEST(DdsBridge, CrossProcessOverLoopback) {
  const DdsConfig cfg = Cfg(20);
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  rig.bridge->Start();
  const std::string cmd = "/proc/" + std::to_string(getpid()) + "/exe --dds-helper 20";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_TRUE(p);
  std::string out;
  std::atomic<bool> done{false};
  std::thread reader([&] {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    done = true;
  });
  uint64_t tick = 0;
  bool paused = false;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!done && std::chrono::steady_clock::now() < end) {
    rig.state.Write(Record(++tick, 0.02));
    TimedCommand c;
    if (rig.inbox.Pop(&c)) paused = c.command.kind == CommandKind::kPause;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  reader.join();
  const int rc = pclose(p);
  TimedCommand c;
  while (rig.inbox.Pop(&c)) paused = paused || c.command.kind == CommandKind::kPause;
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("name KCS test"), std::string::npos) << out;
  EXPECT_TRUE(paused) << "the helper's PAUSE did not arrive";
}

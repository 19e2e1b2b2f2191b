// Tests for io/can_node and io/candump_log with a socketpair carrying struct can_frame (SocketCAN itself is
// tested on a real vcan in a VM: tests/vcan/). Commands in, sensor frames out, the safety counters, the rudder
// watchdog, and record/replay reproducing a live session bit for bit.
#include <linux/can/error.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <thread>

#include <gtest/gtest.h>

#include "io/can_node.h"
#include "io/candump_log.h"
#include "rt_core/loop/loop.h"
#include "rt_core/step.h"
#include "tests/rt_core/test_ships.h"

namespace shipsim::io {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Bench {
  ShipModel model = shipsim::testing::Build(shipsim::testing::Kvlcc2Params());
  CanConfig cfg;
  CommandLimits limits{35 * kDeg, 4.0};
  std::unique_ptr<SocketPairTransport> peer;  // the bus as the helm sees it
  CommandInbox inbox;
  TripleBuffer<TickRecord> state;
  std::unique_ptr<CanNode> node;
  std::FILE* log = nullptr;

  explicit Bench(std::FILE* log_file = nullptr) : log(log_file) {
    auto pair = SocketPairTransport::CreatePair();
    EXPECT_TRUE(pair.has_value());
    peer = std::move(pair->second);
    node = std::make_unique<CanNode>(cfg, limits, std::move(pair->first), &inbox, &state, 0.01, log);
  }
  void PeerSend(const can_frame& f) { ASSERT_EQ(peer->Send(f), IoStatus::kOk); }
  can_frame Rudder(double deg, uint8_t src = 0x23) {
    can_frame f{};
    EXPECT_TRUE(EncodeRudderOrderFrame(deg * kDeg, cfg, src, &f));
    return f;
  }
};

GTEST_TEST(CanNodeTest, AcceptedOrderReachesTheInboxStampedForTheNextTick) {
  Bench b;
  TickRecord r;
  r.t_s = 12.34;
  b.state.Write(r);
  b.PeerSend(b.Rudder(15));
  b.node->Poll(50);
  TimedCommand c;
  ASSERT_TRUE(b.inbox.Pop(&c));
  EXPECT_EQ(c.command.kind, CommandKind::kRudderOrder);
  EXPECT_EQ(c.command.source, CommandSource::kCan);
  EXPECT_NEAR(c.command.value, 15 * kDeg, 1e-4);  // 1e-4 rad resolution
  EXPECT_DOUBLE_EQ(c.t_s, 12.34 + 0.01);
  EXPECT_EQ(b.node->counters().commands_accepted, 1u);
}

GTEST_TEST(CanNodeTest, UnacceptedSourceOutOfRangeAndGarbageAreCountedAndDropped) {
  Bench b;
  b.PeerSend(b.Rudder(10, 0x30));  // not an accepted source
  b.PeerSend(b.Rudder(80));        // beyond the steering gear's 35 deg
  can_frame std_frame{};
  std_frame.can_id = 0x123;
  std_frame.len = 4;
  b.PeerSend(std_frame);  // not NMEA 2000
  can_frame short_frame = b.Rudder(5);
  short_frame.len = 5;  // wrong DLC
  b.PeerSend(short_frame);
  b.node->Poll(50);
  TimedCommand c;
  EXPECT_FALSE(b.inbox.Pop(&c));
  const CanCounters k = b.node->counters();
  EXPECT_EQ(k.rejected[static_cast<size_t>(RejectReason::kSourceNotAccepted)], 1u);
  EXPECT_EQ(k.rejected[static_cast<size_t>(RejectReason::kOutOfRange)], 1u);
  EXPECT_EQ(k.rejected[static_cast<size_t>(RejectReason::kNotN2k)], 1u);
  EXPECT_EQ(k.rejected[static_cast<size_t>(RejectReason::kWrongLength)], 1u);
  EXPECT_EQ(k.commands_accepted, 0u);
}

GTEST_TEST(CanNodeTest, SensorFramesGoOutAtTheirRatesAndDecodeToTheState) {
  Bench b;
  TickRecord r;
  r.psi_rad = 30 * kDeg, r.rudder_rad = -12 * kDeg, r.rps = 1.5, r.u_mps = 7, r.r_radps = 0.01;
  int heading_frames = 0, attitude_frames = 0;
  for (int k = 0; k <= 100; ++k) {  // 1 s of simulation time
    r.t_s = 0.01 * k;
    b.state.Write(r);
    b.node->Poll(0);
    can_frame f;
    RxInfo info;
    while (b.peer->Receive(&f, &info) == IoStatus::kOk) {
      const auto id = ParseCanId(f.can_id);
      ASSERT_TRUE(id);
      EXPECT_EQ(id->source, b.cfg.source_address);
      SensorValues v;
      if (id->pgn == kPgnVesselHeading) {
        ++heading_frames;
        ASSERT_TRUE(DecodeSensorFrame(*id, f, &v));
        EXPECT_NEAR(v.heading_rad, 30 * kDeg, 1e-4);
      }
      if (id->pgn == kPgnRudder) {
        ASSERT_TRUE(DecodeSensorFrame(*id, f, &v));
        EXPECT_NEAR(v.rudder_angle_rad, -12 * kDeg, 1e-4);
      }
      if (id->pgn == kPgnEngineRapid) {
        ASSERT_TRUE(DecodeSensorFrame(*id, f, &v));
        EXPECT_NEAR(v.engine_rpm, 90, 0.25);
      }
      if (id->pgn == kPgnAttitude) ++attitude_frames;
    }
  }
  EXPECT_EQ(heading_frames, 11);  // 100 ms: t = 0, 0.1, ..., 1.0
  EXPECT_EQ(attitude_frames, 2);  // 1 s: t = 0, 1.0
}

GTEST_TEST(CanNodeTest, PeerGoneIsCountedAndNothingBlocks) {
  Bench b;
  b.peer.reset();  // the other end closes: like an interface going away
  TickRecord r;
  b.state.Write(r);
  for (int i = 0; i < 5; ++i) b.node->Poll(1);
  EXPECT_GE(b.node->counters().interface_down, 1u);
}

GTEST_TEST(CanNodeTest, FullSendQueueIsCountedAndNeverBlocks) {
  Bench b;  // the peer never reads: its receive buffer fills, then our sends would block
  TickRecord r;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 20000; ++k) {  // 200 s of outputs, ~50 frames per simulated second
    r.t_s = 0.01 * k;
    b.state.Write(r);
    b.node->Poll(0);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const CanCounters c = b.node->counters();
  EXPECT_GT(c.tx_queue_full, 0u);
  EXPECT_GT(c.tx_frames, 0u);
  EXPECT_LT(wall, 30.0);  // generous: a blocking send would hang here forever, not take 30 s
}

GTEST_TEST(CanNodeTest, ErrorFramesAreCountedByClass) {
  Bench b;
  can_frame e{};
  e.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  e.len = CAN_ERR_DLC;
  b.PeerSend(e);
  e.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  e.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  b.PeerSend(e);
  e.can_id = CAN_ERR_FLAG | CAN_ERR_RESTARTED;
  e.data[1] = 0;
  b.PeerSend(e);
  b.node->Poll(50);
  const CanCounters c = b.node->counters();
  EXPECT_EQ(c.error_frames, 3u);
  EXPECT_EQ(c.bus_off, 1u);
  EXPECT_EQ(c.error_passive, 1u);
  EXPECT_EQ(c.restarted, 1u);
  EXPECT_EQ(c.rejected_total(), 0u);  // error frames are bus status, not rejected commands
}

GTEST_TEST(CandumpLogTest, FormatAndParseRoundTrip) {
  can_frame f{};
  f.can_id = 0x09F10D40 | CAN_EFF_FLAG;
  f.len = 8;
  for (int i = 0; i < 8; ++i) f.data[i] = static_cast<uint8_t>(0x10 * i + 1);
  const std::string line = FormatLogLine(12.345678, "can0", f);
  EXPECT_EQ(line, "(0000000012.345678) can0 09F10D40#0111213141516171");
  const auto p = ParseLogLine(line);
  ASSERT_TRUE(p) << p.error();
  EXPECT_DOUBLE_EQ(p->t_s, 12.345678);
  EXPECT_EQ(p->interface, "can0");
  EXPECT_EQ(p->frame.can_id, f.can_id);
  EXPECT_EQ(std::memcmp(p->frame.data, f.data, 8), 0);
  EXPECT_FALSE(ParseLogLine("(12.3) can0 9F10D40#01"));      // 7 hex digits: neither form
  EXPECT_FALSE(ParseLogLine("(12.3) can0 09F10D40#0"));      // odd hex
  EXPECT_FALSE(ParseLogLine("12.3 can0 09F10D40#00"));       // no timestamp
  EXPECT_TRUE(ParseLogLine("(1.0) vcan0 123#DEADBEEF"));
}

// Found by tests/fuzz (candump target; the inputs are in tests/fuzz/corpus/candump/crash-*): a time that does not
// fit candump's ten digits of seconds was accepted and then converted to long long in FormatLogLine (UB for 1e300);
// now it is an error that names the timestamp. Negative times likewise.
GTEST_TEST(CandumpLogTest, RejectsATimeOutsideTenDigitsOfSeconds) {
  for (const char* line : {"(1e300) vcan0 123#00", "(-5.5) vcan0 123#00", "(10000000000.0) vcan0 123#00"}) {
    const auto p = ParseLogLine(line);
    ASSERT_FALSE(p) << line;
    EXPECT_NE(p.error().find("timestamp"), std::string::npos) << p.error();
    EXPECT_NE(p.error().find("outside 0 .. 9999999999.999999 s"), std::string::npos) << p.error();
  }
  const auto top = ParseLogLine("(9999999999.999998) vcan0 123#00");
  ASSERT_TRUE(top) << top.error();
  EXPECT_EQ(FormatLogLine(top->t_s, top->interface, top->frame).substr(0, 19), "(9999999999.999998)");
}

// Found by tests/fuzz: an interface name longer than FormatLogLine's 96-byte buffer (ParseLogLine takes any
// length) made it write past the buffer. Now any name formats, and the line parses back.
GTEST_TEST(CandumpLogTest, FormatsAnInterfaceNameOfAnyLength) {
  const std::string name(300, 'v');
  can_frame f{};
  f.can_id = 0x123;
  f.len = 1;
  f.data[0] = 0xAB;
  const std::string line = FormatLogLine(1.5, name, f);
  EXPECT_EQ(line, "(0000000001.500000) " + name + " 123#AB");
  const auto p = ParseLogLine(line);
  ASSERT_TRUE(p) << p.error();
  EXPECT_EQ(p->interface, name);
  EXPECT_EQ(p->frame.data[0], 0xAB);
}

// The rudder watchdog lives in the loop (so that a replay trips it at the same tick) and watches the inboxes
// attached with watchdog = true, whatever transport fills them.
// A deterministic loop with a 0.5 s rudder watchdog of the given policy.
struct WatchdogRig {
  const ShipModel model = shipsim::testing::Build(shipsim::testing::Kvlcc2Params());
  std::unique_ptr<Loop> loop;
  explicit WatchdogRig(WatchdogPolicy policy) {
    LoopConfig lc;
    lc.mode = LoopMode::kDeterministic;
    lc.rudder_watchdog_s = 0.5;
    lc.watchdog_policy = policy;
    ShipState s0;
    s0.u_mps = 7.9;
    s0.rps = 2;
    StepInput in;
    in.rps_order = 2;
    loop = std::make_unique<Loop>(model, lc, s0, in, WaveEnvironment{});
  }
};

GTEST_TEST(RudderWatchdogTest, PoliciesAndFlag) {
  for (WatchdogPolicy policy : {WatchdogPolicy::kHoldLast, WatchdogPolicy::kMidships}) {
    WatchdogRig rig(policy);
    Loop& loop = *rig.loop;
    CommandInbox helm;
    ASSERT_TRUE(loop.AttachInbox(&helm, /*watchdog=*/true));
    helm.Push(TimedCommand{0.2, {CommandKind::kRudderOrder, CommandSource::kCan, 20 * kDeg, {}}});
    for (int k = 0; k < 70; ++k) loop.Tick(0);  // t = 0.7 s: last order at 0.2 s, watchdog 0.5 s -> not yet
    loop.outbox().Update();
    EXPECT_FALSE(loop.outbox().front().flags & kFlagRudderWatchdog);
    for (int k = 0; k < 2; ++k) loop.Tick(0);
    loop.outbox().Update();
    EXPECT_TRUE(loop.outbox().front().flags & kFlagRudderWatchdog);
    EXPECT_EQ(loop.outbox().front().rudder_order_rad, policy == WatchdogPolicy::kMidships ? 0.0 : 20 * kDeg);
    EXPECT_EQ(loop.Telemetry().watchdog_trips, 1u);
    // a valid order clears it
    helm.Push(Command{CommandKind::kRudderOrder, CommandSource::kCan, -5 * kDeg, {}});
    loop.Tick(0);
    loop.outbox().Update();
    EXPECT_FALSE(loop.outbox().front().flags & kFlagRudderWatchdog);
    EXPECT_EQ(loop.outbox().front().rudder_order_rad, -5 * kDeg);
  }
}

// The watchdog knows inboxes, not transports: an order tagged CAN through an unwatched inbox does not feed it, an
// order tagged DDS through a watched one does.
GTEST_TEST(RudderWatchdogTest, WatchesInboxesNotSourceTags) {
  WatchdogRig rig(WatchdogPolicy::kMidships);
  Loop& loop = *rig.loop;
  CommandInbox watched, unwatched;
  ASSERT_TRUE(loop.AttachInbox(&watched, /*watchdog=*/true));
  ASSERT_TRUE(loop.AttachInbox(&unwatched));
  for (int k = 0; k < 40; ++k) {  // 4 s of orders every 0.1 s through the unwatched inbox
    unwatched.Push(Command{CommandKind::kRudderOrder, CommandSource::kCan, 10 * kDeg, {}});
    for (int j = 0; j < 10; ++j) loop.Tick(0);
  }
  EXPECT_EQ(loop.Telemetry().watchdog_trips, 1u);
  loop.outbox().Update();
  EXPECT_TRUE(loop.outbox().front().flags & kFlagRudderWatchdog);
  watched.Push(Command{CommandKind::kRudderOrder, CommandSource::kDds, 5 * kDeg, {}});
  loop.Tick(0);
  loop.outbox().Update();
  EXPECT_FALSE(loop.outbox().front().flags & kFlagRudderWatchdog);
  EXPECT_EQ(loop.outbox().front().rudder_order_rad, 5 * kDeg);
}

// A live session (real-time loop, CAN node thread, a helm thread sending orders at wall-clock moments) recorded
// with its CAN log, then replayed deterministically from the log: the state histories are bit-identical.
GTEST_TEST(CanRecordReplayTest, RecordedSessionReproducesBitIdentically) {
  const std::string log_path = ::testing::TempDir() + "can_session.log";
  const ShipModel model = shipsim::testing::Build(shipsim::testing::Kvlcc2Params());
  ShipState s0;
  s0.u_mps = 7.9;
  s0.rps = SelfPropulsionRps(model, 7.9);
  StepInput in;
  in.rps_order = s0.rps;
  const uint64_t ticks = 300;  // 3 s at 100 Hz
  auto record = [&](Loop* loop, std::vector<TickRecord>* out) {
    auto trace = std::make_unique<TraceQueue>();
    loop->AttachTrace(trace.get());
    std::atomic<bool> done{false}, stop{false};
    std::thread consumer([&] {
      TickRecord r;
      while (!done.load() || trace->SizeApprox() > 0) {
        while (trace->Pop(&r)) out->push_back(r);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
    MonotonicClock clock;
    loop->Run(clock, stop);
    done = true;
    consumer.join();
  };

  // live
  std::vector<TickRecord> live;
  uint64_t late = 0;
  {
    std::FILE* log = std::fopen(log_path.c_str(), "w");
    ASSERT_NE(log, nullptr);
    Bench b(log);
    LoopConfig lc;
    lc.mode = LoopMode::kRealTime;
    lc.max_ticks = ticks;
    lc.rudder_watchdog_s = 1.0;
    Loop loop(model, lc, s0, in, {});
    loop.AttachInbox(&b.inbox, /*watchdog=*/true);
    loop.AttachOutbox(&b.state);
    b.node->Start();
    std::thread helm([&] {
      const double orders[] = {10, 25, -15, 35, 0};
      for (double o : orders) {
        std::this_thread::sleep_for(std::chrono::milliseconds(430));
        b.PeerSend(b.Rudder(o));
      }
    });
    record(&loop, &live);
    helm.join();
    b.node->Stop();
    std::fclose(log);
    late = loop.Telemetry().commands_late;
    EXPECT_EQ(b.node->counters().commands_accepted, 5u);
  }
  // replay
  std::vector<TickRecord> replay;
  {
    CanConfig cfg;
    auto rp = LoadReplay(log_path, cfg, CommandLimits{35 * kDeg, 4.0});
    ASSERT_TRUE(rp) << rp.error();
    EXPECT_EQ(rp->commands.size(), 5u);
    LoopConfig lc;
    lc.mode = LoopMode::kDeterministic;
    lc.speed = 0;
    lc.max_ticks = ticks;
    lc.rudder_watchdog_s = 1.0;
    Loop loop(model, lc, s0, in, {});
    CommandInbox replay_inbox;
    for (const auto& c : rp->commands) ASSERT_TRUE(replay_inbox.Push(c));
    replay_inbox.Close();
    loop.AttachInbox(&replay_inbox, /*watchdog=*/true);
    record(&loop, &replay);
  }
  ASSERT_EQ(live.size(), replay.size());
  if (late > 0) GTEST_SKIP() << late << " command(s) reached the loop after their tick (VM scheduling); not comparable";
  for (size_t i = 0; i < live.size(); ++i) {
    ASSERT_EQ(std::memcmp(&live[i].psi_rad, &replay[i].psi_rad, sizeof(double)), 0) << "tick " << i;
    ASSERT_EQ(std::memcmp(&live[i].x_m, &replay[i].x_m, sizeof(double)), 0) << "tick " << i;
    ASSERT_EQ(live[i].rudder_order_rad, replay[i].rudder_order_rad) << "tick " << i;
    ASSERT_EQ(live[i].flags, replay[i].flags) << "tick " << i;
  }
  EXPECT_NE(live.back().psi_rad, 0.0);
  std::remove(log_path.c_str());
}

}  // namespace
}  // namespace shipsim::io

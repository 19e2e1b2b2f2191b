// CAN faults at the node and loop level (issue #16 §4; docs/can.md "Faults"), through the socketpair transport:
// a spoofed source against the per-PGN allow-list, a babbling node flooding the node far above bus rate, malformed
// frames and invalid values, bus-off and restart error frames. In each case: the fault is counted, the loop keeps
// its schedule on simulated time, the state stays finite, the last valid order stays, the outputs go on. The
// decoders themselves are fuzzed (tests/fuzz); SocketCAN's side of the same faults runs in the VM
// (tests/vcan/shipsim_can_faults_vm_test.sh).
#include <linux/can/error.h>
#include <sys/socket.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "io/can_node.h"
#include "rt_core/loop/loop.h"
#include "rt_core/step.h"
#include "tests/rt_core/counting_allocator.h"
#include "tests/rt_core/test_ships.h"

namespace shipsim::io {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 0.01;
constexpr double kRes = 0.5e-4 + 1e-12;  // half the 1e-4 rad resolution of the angle fields

size_t Reason(RejectReason r) { return static_cast<size_t>(r); }

// A node on a socketpair (`peer` is the bus as the other nodes see it) and a deterministic loop fed by it, ticked
// by hand: the test decides when the node polls and when the loop ticks.
struct Rig {
  ShipModel model = shipsim::testing::Build(shipsim::testing::Kvlcc2Params());
  CanConfig cfg;
  CommandLimits limits{35 * kDeg, 4.0};
  std::unique_ptr<SocketPairTransport> peer;
  CommandInbox inbox;
  TripleBuffer<TickRecord> state;
  std::unique_ptr<CanNode> node;
  std::unique_ptr<Loop> loop;
  std::unique_ptr<TraceQueue> trace = std::make_unique<TraceQueue>();  // large: not on the stack
  std::vector<TickRecord> rows;     // the loop's trace
  std::vector<can_frame> outputs;   // what the node sent

  explicit Rig(CanConfig c = {}) : cfg(std::move(c)) {
    auto pair = SocketPairTransport::CreatePair();
    EXPECT_TRUE(pair.has_value());
    peer = std::move(pair->second);
    node = std::make_unique<CanNode>(cfg, limits, std::move(pair->first), &inbox, &state, kDt, nullptr);
    LoopConfig lc;
    lc.mode = LoopMode::kDeterministic;
    lc.rate_hz = 1 / kDt;
    lc.rudder_watchdog_s = 1000;  // the faults here must not be hidden by a watchdog trip
    ShipState s0;
    s0.u_mps = 7.9;
    s0.rps = SelfPropulsionRps(model, 7.9);
    StepInput in;
    in.rps_order = s0.rps;
    loop = std::make_unique<Loop>(model, lc, s0, in, WaveEnvironment{});
    EXPECT_TRUE(loop->AttachInbox(&inbox, /*watchdog=*/true));
    loop->AttachOutbox(&state);
    loop->AttachTrace(trace.get());
  }
  void Send(const can_frame& f) { ASSERT_EQ(peer->Send(f), IoStatus::kOk); }
  can_frame Rudder(double deg, uint8_t src = 0x23) const {
    can_frame f{};
    EXPECT_TRUE(EncodeRudderOrderFrame(deg * kDeg, cfg, src, &f));
    return f;
  }
  can_frame Telegraph(double rps, uint8_t src = 0x23) const {
    can_frame f{};
    EXPECT_TRUE(EncodeTelegraphOrderFrame(rps, cfg, src, &f));
    return f;
  }
  // Polls until the node has taken every frame sent so far (the real node polls every 2 ms, 5 times a tick).
  void Drain(uint64_t sent_total) {
    for (int i = 0; i < 1000 && node->counters().rx_frames < sent_total; ++i) node->Poll(0);
    ASSERT_EQ(node->counters().rx_frames, sent_total);
  }
  void Tick() {
    loop->Tick(0);
    TickRecord r;
    while (trace->Pop(&r)) rows.push_back(r);
    can_frame f;
    RxInfo info;
    while (peer->Receive(&f, &info) == IoStatus::kOk) outputs.push_back(f);
  }
  const TickRecord& last() const { return rows.back(); }
};

bool Finite(const TickRecord& r) {
  for (double v : {r.x_m, r.y_m, r.psi_rad, r.phi_rad, r.u_mps, r.v_mps, r.r_radps, r.p_radps, r.rudder_rad, r.rps,
                   r.rudder_order_rad, r.rps_order}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// The schedule on simulated time: one row per tick, t = tick * dt, no tick skipped or repeated; the state finite.
void ExpectOnSchedule(const std::vector<TickRecord>& rows, size_t ticks) {
  ASSERT_EQ(rows.size(), ticks);
  for (size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].tick, k + 1) << "row " << k;
    ASSERT_EQ(rows[k].t_s, static_cast<double>(k + 1) * kDt) << "row " << k;
    ASSERT_TRUE(Finite(rows[k])) << "row " << k;
  }
}

size_t CountPgn(const std::vector<can_frame>& frames, uint32_t pgn) {
  size_t n = 0;
  for (const can_frame& f : frames) {
    const auto id = ParseCanId(f.can_id);
    if (id && id->pgn == pgn) ++n;
  }
  return n;
}

// ---- a spoofed source: the per-PGN allow-list (can.allow_sources) -------------------------------------------------

// 0x30 is a known node (its telegraph orders are obeyed through accepted_sources) but not the helm: its rudder
// orders are dropped and counted per PGN, the helm's own order stays applied.
GTEST_TEST(CanFaultsTest, AllowListDropsASpoofedRudderOrderAndKeepsTheHelmsOne) {
  CanConfig cfg;
  cfg.accepted_sources = {0x23, 0x30};
  cfg.allow_sources = {{kPgnRudder, {0x23}}};
  Rig rig(cfg);
  uint64_t sent = 0;
  rig.Send(rig.Rudder(10)), ++sent;  // the helm
  rig.Drain(sent);
  for (int k = 0; k < 10; ++k) rig.Tick();
  EXPECT_NEAR(rig.last().rudder_order_rad, (10) * kDeg, kRes);
  rig.Send(rig.Rudder(-30, 0x30)), ++sent;  // the spoofer, with a hard-over order
  rig.Send(rig.Telegraph(1.5, 0x30)), ++sent;  // its telegraph order: allowed (no list for 65305)
  rig.Drain(sent);
  for (int k = 0; k < 10; ++k) rig.Tick();
  EXPECT_NEAR(rig.last().rudder_order_rad, (10) * kDeg, kRes);  // the helm's, not -30 deg
  EXPECT_NEAR(rig.last().rps_order, 1.5, 1e-12);
  const CanCounters c = rig.node->counters();
  EXPECT_EQ(c.commands_accepted, 2u);
  EXPECT_EQ(c.rejected[Reason(RejectReason::kSourceNotAccepted)], 1u);
  EXPECT_EQ(c.source_rejected[static_cast<size_t>(CommandPgnIndex(kPgnRudder))], 1u);
  EXPECT_EQ(c.source_rejected[static_cast<size_t>(CommandPgnIndex(kPgnTelegraphOrder))], 0u);
  EXPECT_EQ(c.source_rejected[static_cast<size_t>(CommandPgnIndex(kPgnHeadingTrackControl))], 0u);
  ExpectOnSchedule(rig.rows, 20);
}

// Without allow_sources (the default) the same frame from an accepted source is obeyed: nothing changed there.
GTEST_TEST(CanFaultsTest, WithoutAnAllowListEveryAcceptedSourceIsObeyed) {
  CanConfig cfg;
  cfg.accepted_sources = {0x23, 0x30};
  Rig rig(cfg);
  rig.Send(rig.Rudder(-30, 0x30));
  rig.Drain(1);
  rig.Tick(), rig.Tick();  // stamped for the tick after the one being computed
  EXPECT_NEAR(rig.last().rudder_order_rad, (-30) * kDeg, kRes);
  const CanCounters c = rig.node->counters();
  EXPECT_EQ(c.rejected_total(), 0u);
  for (uint64_t n : c.source_rejected) EXPECT_EQ(n, 0u);
}

// A 127237 message (Follow-Up mode, commanded rudder angle `deg`) as fast-packet frames from `src`.
size_t HeadingTrackControl(double deg, uint8_t src, uint8_t seq, std::array<can_frame, 32>* frames) {
  uint8_t p[21];
  std::memset(p, 0xFF, sizeof p);
  p[1] = static_cast<uint8_t>((p[1] & ~0x07u) | kSteeringModeFollowUp);
  const auto raw = static_cast<int16_t>(std::lround(deg * kDeg * 1e4));
  p[3] = static_cast<uint8_t>(raw & 0xFF), p[4] = static_cast<uint8_t>((raw >> 8) & 0xFF);
  return EncodeFastPacket({2, kPgnHeadingTrackControl, src, 0xFF}, p, sizeof p, seq, frames);
}

// Sources are checked before reassembly: a babbling spoofer starting a fast packet from each of 40 addresses
// cannot evict the helm's half-received 127237 from the assembler's 16 streams.
GTEST_TEST(CanFaultsTest, SpoofedFastPacketsCannotEvictTheHelmsMessage) {
  CanConfig cfg;
  cfg.allow_sources = {{kPgnHeadingTrackControl, {0x23}}};
  Rig rig(cfg);
  std::array<can_frame, 32> helm{}, spoof{};
  ASSERT_EQ(HeadingTrackControl(12, 0x23, 1, &helm), 4u);
  uint64_t sent = 0;
  rig.Send(helm[0]), ++sent;
  for (uint8_t src = 0x50; src < 0x50 + 40; ++src) {
    ASSERT_EQ(HeadingTrackControl(-20, src, 0, &spoof), 4u);
    rig.Send(spoof[0]), ++sent;
  }
  for (size_t i = 1; i < 4; ++i) rig.Send(helm[i]), ++sent;
  rig.Drain(sent);
  rig.Tick(), rig.Tick();
  EXPECT_NEAR(rig.last().rudder_order_rad, (12) * kDeg, kRes);
  const CanCounters c = rig.node->counters();
  EXPECT_EQ(c.commands_accepted, 1u);
  EXPECT_EQ(c.source_rejected[static_cast<size_t>(CommandPgnIndex(kPgnHeadingTrackControl))], 40u);
  EXPECT_EQ(c.rejected[Reason(RejectReason::kSourceNotAccepted)], 40u);
  EXPECT_EQ(c.rejected_total(), 40u);
}

// ---- a babbling node -----------------------------------------------------------------------------------------------

// Frames of a babbling node: a spoofed hard-over rudder order, a PGN nobody asked for, a malformed 127245, in turn.
can_frame Babble(const Rig& rig, uint64_t i) {
  switch (i % 3) {
    case 0: return rig.Rudder(35, 0x31);
    case 1: {
      can_frame f{};
      f.can_id = MakeCanId({6, 126992, 0x31, 0xFF});  // system time
      f.len = 8;
      return f;
    }
    default: {
      can_frame f = rig.Rudder(-35);
      f.len = 3;
      return f;
    }
  }
}

struct FloodRun {
  std::vector<TickRecord> rows;
  std::vector<can_frame> outputs;
  CanCounters counters;
  uint64_t flood_frames = 0;
  long allocations = 0;
};

// 300 ticks (3 s) with a helm order every half second; with `flood`, before every tick the bus is filled to the
// transport's limit (~300 to ~1,300 frames, i.e. 30,000 to 130,000 frames/s of simulated time against a 250 kbit/s
// bus's ~2,000) and the node polls until it has taken them all.
FloodRun RunWithHelm(bool flood) {
  Rig rig;
  // a larger send buffer (up to net.core.wmem_max) puts more frames on the "bus" per tick
  const int sndbuf = 1 << 20;
  EXPECT_EQ(setsockopt(rig.peer->fd(), SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof sndbuf), 0);
  FloodRun out;
  uint64_t sent = 0;
  const double orders_deg[] = {10, 35, -20, 0, -35, 15};
  for (int k = 0; k < 300; ++k) {
    if (k % 50 == 5) rig.Send(rig.Rudder(orders_deg[(k / 50) % 6])), ++sent;
    if (flood) {
      for (;;) {
        if (rig.peer->Send(Babble(rig, out.flood_frames)) != IoStatus::kOk) break;
        ++out.flood_frames, ++sent;
      }
    }
    {
      shipsim::testing::AllocationCounter alloc;
      for (int i = 0; i < 1000 && rig.node->counters().rx_frames < sent; ++i) rig.node->Poll(0);
      rig.node->Poll(0);  // the outputs of the state the loop published last
      out.allocations += alloc.count();
    }
    EXPECT_EQ(rig.node->counters().rx_frames, sent);
    rig.Tick();
  }
  out.rows = rig.rows;
  out.outputs = rig.outputs;
  out.counters = rig.node->counters();
  return out;
}

// The flood is taken in bounded bursts, every frame of it counted and dropped, nothing allocated; the helm's orders
// still act at their ticks: the trace is bit for bit the one of the same run on a quiet bus, and so are the sensor
// frames the node sends.
GTEST_TEST(CanFaultsTest, ABabblingNodeChangesNothingButTheCounters) {
  const FloodRun quiet = RunWithHelm(false);
  const FloodRun flood = RunWithHelm(true);
  ExpectOnSchedule(quiet.rows, 300);
  ExpectOnSchedule(flood.rows, 300);
  ASSERT_GT(flood.flood_frames, 300u * CanNode::kRxBurst) << "the flood must exceed the node's per-poll burst";
  std::printf("flood: %llu frames in 300 ticks (%.0f frames/s of simulated time), %llu polls at the burst limit\n",
              static_cast<unsigned long long>(flood.flood_frames), static_cast<double>(flood.flood_frames) / 3.0,
              static_cast<unsigned long long>(flood.counters.rx_backlogged));
  const CanCounters& c = flood.counters;
  EXPECT_GT(c.rx_backlogged, 0u);  // polls that reached the burst limit: the flood is seen as one
  EXPECT_EQ(quiet.counters.rx_backlogged, 0u);
  EXPECT_EQ(c.rx_frames, flood.flood_frames + 6);
  EXPECT_EQ(c.commands_accepted, 6u);
  const uint64_t third = flood.flood_frames / 3;
  EXPECT_GE(c.rejected[Reason(RejectReason::kSourceNotAccepted)], third);
  EXPECT_GE(c.rejected[Reason(RejectReason::kUnknownPgn)], third);
  EXPECT_GE(c.rejected[Reason(RejectReason::kWrongLength)], third);
  EXPECT_EQ(c.rejected_total(), flood.flood_frames);
  EXPECT_EQ(c.inbox_full, 0u);
  EXPECT_EQ(flood.allocations, 0) << "the node allocated while taking the flood";
  for (size_t k = 0; k < quiet.rows.size(); ++k) {
    ASSERT_EQ(std::memcmp(&quiet.rows[k].psi_rad, &flood.rows[k].psi_rad, sizeof(double)), 0) << "tick " << k;
    ASSERT_EQ(std::memcmp(&quiet.rows[k].x_m, &flood.rows[k].x_m, sizeof(double)), 0) << "tick " << k;
    ASSERT_EQ(quiet.rows[k].rudder_order_rad, flood.rows[k].rudder_order_rad) << "tick " << k;
  }
  EXPECT_NE(flood.rows.back().psi_rad, flood.rows.front().psi_rad);  // the helm's orders did turn the ship
  EXPECT_EQ(flood.outputs.size(), quiet.outputs.size());
  EXPECT_EQ(CountPgn(flood.outputs, kPgnVesselHeading), CountPgn(quiet.outputs, kPgnVesselHeading));
  EXPECT_EQ(CountPgn(flood.outputs, kPgnVesselHeading), 30u);  // 10 Hz for 3 s
  EXPECT_EQ(c.tx_frames, quiet.counters.tx_frames);
}

// A babbler that floods with valid-looking orders from an accepted source while the loop stalls: the inbox holds
// kCapacity orders and no more, the rest are dropped and counted (inbox_full), nothing blocks; once the loop runs
// again it applies what the inbox held, ending on the last order that fitted.
GTEST_TEST(CanFaultsTest, AFloodOfOrdersIsBoundedByTheInbox) {
  Rig rig;
  rig.Tick();
  const uint64_t n = 4 * CommandInbox::kCapacity;
  uint64_t sent = 0;
  auto angle = [](uint64_t i) { return static_cast<double>(i % 61) - 30; };  // -30 .. 30 deg
  shipsim::testing::AllocationCounter alloc;
  while (sent < n) {
    while (sent < n && rig.peer->Send(rig.Rudder(angle(sent))) == IoStatus::kOk) ++sent;
    for (int i = 0; i < 100 && rig.node->counters().rx_frames < sent; ++i) rig.node->Poll(0);
  }
  alloc.Pause();
  const CanCounters c = rig.node->counters();
  EXPECT_EQ(c.rx_frames, n);
  EXPECT_EQ(c.commands_accepted, n);
  EXPECT_EQ(c.inbox_full, n - CommandInbox::kCapacity);
  EXPECT_EQ(alloc.count(), 0);
  for (int k = 0; k < 5; ++k) rig.Tick();
  EXPECT_NEAR(rig.last().rudder_order_rad, (angle(CommandInbox::kCapacity - 1)) * kDeg, kRes);
  ExpectOnSchedule(rig.rows, 6);
  TimedCommand left;
  EXPECT_FALSE(rig.inbox.Pop(&left));
}

// ---- malformed frames and invalid values ---------------------------------------------------------------------------

// Every kind of bad frame after a valid order: each is counted under its reason, none changes the orders, the
// state stays finite and on schedule; the assembler recovers and the next valid 127237 is obeyed.
GTEST_TEST(CanFaultsTest, MalformedFramesAreCountedAndTheLastValidOrderStays) {
  Rig rig;
  uint64_t sent = 0;
  rig.Send(rig.Rudder(10)), ++sent;
  rig.Send(rig.Telegraph(1.2)), ++sent;
  rig.Drain(sent);
  rig.Tick(), rig.Tick();
  const double order = rig.last().rudder_order_rad, rps = rig.last().rps_order;
  ASSERT_NEAR(order, (10) * kDeg, kRes);
  ASSERT_NEAR(rps, 1.2, 1e-12);

  std::vector<std::pair<can_frame, RejectReason>> bad;
  auto with_angle_raw = [&](uint16_t raw) {  // 127245 with a raw angle order field (bytes 2-3)
    can_frame f = rig.Rudder(0);
    f.data[2] = static_cast<uint8_t>(raw & 0xFF), f.data[3] = static_cast<uint8_t>(raw >> 8);
    return f;
  };
  can_frame f = rig.Rudder(-20);
  f.len = 5;
  bad.push_back({f, RejectReason::kWrongLength});       // bad DLC
  f.len = 0;
  bad.push_back({f, RejectReason::kWrongLength});       // empty
  f.len = 15;
  bad.push_back({f, RejectReason::kWrongLength});       // DLC beyond 8 (a classic frame cannot carry it)
  bad.push_back({with_angle_raw(0x7FFF), RejectReason::kNotAvailable});  // "not available"
  bad.push_back({with_angle_raw(0x7FFE), RejectReason::kOutOfRange});    // "error / out of range"
  bad.push_back({with_angle_raw(0x7FFD), RejectReason::kOutOfRange});    // reserved
  bad.push_back({rig.Rudder(40), RejectReason::kOutOfRange});            // beyond the steering gear's 35 deg
  bad.push_back({with_angle_raw(static_cast<uint16_t>(-7854)), RejectReason::kOutOfRange});  // -45 deg
  f = rig.Rudder(-20);
  f.data[0] = 7;
  bad.push_back({f, RejectReason::kWrongInstance});
  can_frame t = rig.Telegraph(-3);
  t.data[0] ^= 0x01;  // another manufacturer
  bad.push_back({t, RejectReason::kWrongManufacturer});
  t = rig.Telegraph(-3);
  t.data[3] = 0xFF, t.data[4] = 0x7F;  // shaft speed n/a
  bad.push_back({t, RejectReason::kNotAvailable});
  t = rig.Telegraph(-3);
  t.data[3] = 0x00, t.data[4] = 0x80;  // -8192 rpm: beyond the engine
  bad.push_back({t, RejectReason::kOutOfRange});
  f = rig.Rudder(-20);
  f.can_id |= CAN_RTR_FLAG;
  bad.push_back({f, RejectReason::kNotN2k});            // remote request
  f = rig.Rudder(-20);
  f.can_id = 0x123;
  bad.push_back({f, RejectReason::kNotN2k});            // 11-bit
  // fast packets (127237, 4 frames)
  std::array<can_frame, 32> fp{}, fp2{};
  ASSERT_EQ(HeadingTrackControl(-25, 0x23, 2, &fp), 4u);
  ASSERT_EQ(HeadingTrackControl(-25, 0x23, 3, &fp2), 4u);
  bad.push_back({fp[2], RejectReason::kMalformedFastPacket});           // a continuation without its start
  bad.push_back({fp[0], RejectReason::kNone});                          // a start ...
  bad.push_back({fp[1], RejectReason::kNone});
  bad.push_back({fp2[2], RejectReason::kInterleavedFastPacket});        // ... and another message's frame
  bad.push_back({fp[0], RejectReason::kNone});                          // truncated: two frames of four, then
  bad.push_back({fp[1], RejectReason::kNone});
  bad.push_back({fp2[0], RejectReason::kInterleavedFastPacket});        // the next message starts
  bad.push_back({fp2[1], RejectReason::kNone});
  bad.push_back({fp2[1], RejectReason::kMalformedFastPacket});          // a duplicate frame
  can_frame len0 = fp[0];
  len0.data[1] = 0;
  bad.push_back({len0, RejectReason::kMalformedFastPacket});            // length byte 0
  can_frame len224 = fp[0];
  len224.data[1] = 224;
  bad.push_back({len224, RejectReason::kMalformedFastPacket});          // length byte beyond 223
  can_frame idx = fp[0];
  idx.data[0] = static_cast<uint8_t>((2 << 5) | 7);                    // frame 7 of a 4-frame message
  bad.push_back({fp[0], RejectReason::kNone});
  bad.push_back({idx, RejectReason::kMalformedFastPacket});
  std::array<uint64_t, static_cast<size_t>(RejectReason::kCount)> expected{};
  for (const auto& [frame, why] : bad) {
    rig.Send(frame), ++sent;
    rig.Drain(sent);
    rig.Tick();
    if (why != RejectReason::kNone) ++expected[static_cast<size_t>(why)];
    ASSERT_EQ(rig.node->counters().rejected, expected) << "after frame " << sent;
    ASSERT_EQ(rig.last().rudder_order_rad, order) << "after frame " << sent;
    ASSERT_EQ(rig.last().rps_order, rps) << "after frame " << sent;
  }
  EXPECT_EQ(rig.node->counters().commands_accepted, 2u);
  // a complete message after all that is obeyed
  std::array<can_frame, 32> ok{};
  ASSERT_EQ(HeadingTrackControl(-7, 0x23, 5, &ok), 4u);
  for (size_t i = 0; i < 4; ++i) rig.Send(ok[i]), ++sent;
  rig.Drain(sent);
  rig.Tick(), rig.Tick();
  EXPECT_NEAR(rig.last().rudder_order_rad, (-7) * kDeg, kRes);
  EXPECT_EQ(rig.node->counters().commands_accepted, 3u);
  ExpectOnSchedule(rig.rows, bad.size() + 4);
}

// ---- bus-off -------------------------------------------------------------------------------------------------------

// The controller's error frames (on vcan there is no real bus-off; a CAN driver sends these): bus-off, then the
// restart, error-passive and warning states; counted by class, not as rejected commands and not as an interface
// loss; the node keeps taking orders and sending its PGNs.
GTEST_TEST(CanFaultsTest, BusOffAndRestartAreCountedAndTheNodeKeepsGoing) {
  Rig rig;
  uint64_t sent = 0;
  for (int k = 0; k < 20; ++k) rig.Tick(), rig.node->Poll(0);
  const size_t heading_before = CountPgn(rig.outputs, kPgnVesselHeading);
  ASSERT_GT(heading_before, 0u);
  can_frame e{};
  e.len = CAN_ERR_DLC;
  e.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  rig.Send(e), ++sent;
  e.can_id = CAN_ERR_FLAG | CAN_ERR_RESTARTED;
  rig.Send(e), ++sent;
  e.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  e.data[1] = CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_WARNING;
  rig.Send(e), ++sent;
  e.can_id = CAN_ERR_FLAG | CAN_ERR_TX_TIMEOUT;
  e.data[1] = 0;
  rig.Send(e), ++sent;
  rig.Drain(sent);
  rig.Send(rig.Rudder(-15)), ++sent;
  rig.Drain(sent);
  for (int k = 0; k < 20; ++k) rig.Tick(), rig.node->Poll(0);
  const CanCounters c = rig.node->counters();
  EXPECT_EQ(c.error_frames, 4u);
  EXPECT_EQ(c.bus_off, 1u);
  EXPECT_EQ(c.restarted, 1u);
  EXPECT_EQ(c.error_passive, 1u);
  EXPECT_EQ(c.error_warning, 1u);
  EXPECT_EQ(c.tx_timeout, 1u);
  EXPECT_EQ(c.interface_down, 0u);
  EXPECT_EQ(c.rejected_total(), 0u);
  EXPECT_EQ(c.commands_accepted, 1u);
  EXPECT_NEAR(rig.last().rudder_order_rad, (-15) * kDeg, kRes);
  EXPECT_GT(CountPgn(rig.outputs, kPgnVesselHeading), heading_before);
  ExpectOnSchedule(rig.rows, 40);
}

}  // namespace
}  // namespace shipsim::io

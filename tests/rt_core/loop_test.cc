// Tests for rt_core/loop: the overrun policy and worker interleaving on simulated time (never wall-clock
// pass/fail thresholds), deterministic application at k + L, late workers in both modes, inputs, histograms,
// mailboxes.
#include <atomic>
#include <bit>
#include <cstring>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "rt_core/loop/loop.h"
#include "rt_core/step.h"
#include "tests/rt_core/test_ships.h"
#include "tests/rt_core/test_worker.h"

namespace shipsim {
namespace {

using testing::kDeg;

struct Fixture {
  ShipModel model = testing::Build(testing::Kvlcc2Params());
  ShipState initial;
  StepInput input;
  Fixture() {
    initial.u_mps = 7.97;
    initial.rps = SelfPropulsionRps(model, initial.u_mps);
    input.rps_order = initial.rps;
  }
  LoopConfig Config(LoopMode mode, uint64_t ticks) const {
    LoopConfig c;
    c.mode = mode;
    c.max_ticks = ticks;
    c.rate_hz = 100;
    c.worker_period_ticks = 10;
    c.worker_latency_ticks = 4;
    return c;
  }
};

// The state's bits, field by field (a memcmp of the struct would compare its padding too).
std::vector<uint64_t> StateBits(const ShipState& s) {
  const double v[] = {s.t_s, s.x_m, s.y_m, s.psi_rad, s.phi_rad, s.u_mps, s.v_mps, s.p_radps, s.r_radps,
                      s.rudder_rad, s.rps};
  std::vector<uint64_t> out;
  for (double d : v) out.push_back(std::bit_cast<uint64_t>(d));
  return out;
}

GTEST_TEST(LoopOverrunTest, MissedPeriodsAreSkippedAndCountedNeverBurst) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kRealTime, 100), f.initial, f.input, {});
  SimulatedClock clock;
  // the 11th wake-up comes 35 ms late: periods 10 ms, so 3 whole periods are missed
  ASSERT_TRUE(clock.ScheduleLateWake(10, 35'000'000));
  std::atomic<bool> stop{false};
  loop.Run(clock, stop);
  const LoopTelemetry t = loop.Telemetry();
  EXPECT_EQ(t.ticks, 100u);
  EXPECT_EQ(t.overruns, 3u);
  // no burst: one tick per wake-up, and the deadlines keep their phase after the skip
  EXPECT_EQ(clock.sleeps(), 100u);
  EXPECT_EQ(clock.NowNs(), (100 + 3) * 10'000'000LL);
  EXPECT_EQ(t.wake_latency_ns_max, 35'000'000);
  // the skipped periods do not advance simulated time: 100 steps of 10 ms
  EXPECT_DOUBLE_EQ(loop.state().t_s, 1.0);
}

// The pre-wake (LoopConfig::prewake_ns): one more sleep per period, to deadline - prewake, then the sleep to the
// deadline itself; the wake latency is measured after the second, the deadlines keep their phase, the warm-up
// changes nothing of the state, and a pre-wake of a period or more is ignored.
GTEST_TEST(LoopPrewakeTest, SleepsTwiceAPeriodAndChangesNothing) {
  auto run = [](int64_t prewake_ns, uint64_t* sleeps, int64_t* now, LoopTelemetry* tel) -> ShipState {
    Fixture f;
    LoopConfig c = f.Config(LoopMode::kRealTime, 200);
    c.prewake_ns = prewake_ns;
    Loop loop(f.model, c, f.initial, f.input, {});
    loop.inbox().Push(TimedCommand{0.5, {CommandKind::kRudderOrder, CommandSource::kScript, 0.3, {}}});
    SimulatedClock clock;
    EXPECT_TRUE(clock.ScheduleLateWake(prewake_ns > 0 && prewake_ns < 10'000'000 ? 21 : 10, 3'000'000));
    std::atomic<bool> stop{false};
    loop.Run(clock, stop);
    *sleeps = clock.sleeps();
    *now = clock.NowNs();
    *tel = loop.Telemetry();
    return loop.state();
  };
  uint64_t s0 = 0, s1 = 0, s2 = 0;
  int64_t n0 = 0, n1 = 0, n2 = 0;
  LoopTelemetry t0, t1, t2;
  const ShipState a = run(0, &s0, &n0, &t0);
  const ShipState b = run(200'000, &s1, &n1, &t1);          // 0.2 ms before each 10 ms deadline
  const ShipState c = run(10'000'000, &s2, &n2, &t2);       // a whole period: ignored
  EXPECT_EQ(s0, 200u);
  EXPECT_EQ(s1, 400u);
  EXPECT_EQ(s2, 200u);
  EXPECT_EQ(n0, n1);  // the same deadlines: the pre-wake does not shift the phase
  // the 11th deadline's wake is 3 ms late in all three (sleep 10 without, sleep 21 - the 11th deadline's - with)
  EXPECT_EQ(t0.wake_latency_ns_max, 3'000'000);
  EXPECT_EQ(t1.wake_latency_ns_max, 3'000'000);
  EXPECT_EQ(t1.ticks, 200u);
  EXPECT_NE(a.rudder_rad, 0.0);  // the order at 0.5 s acted
  EXPECT_EQ(StateBits(a), StateBits(b));
  EXPECT_EQ(StateBits(a), StateBits(c));
}

// The spin (LoopConfig::spin_ns): each period one sleep, to deadline - spin, then a busy-wait to the deadline. A
// sleep that wakes late by less than the spin is absorbed (the tick starts at the deadline: latency 0); one late by
// more starts the tick late by the excess only. The deadlines keep their phase, the state is the same bit for bit,
// and a spin of a period or more is ignored.
GTEST_TEST(LoopSpinTest, BusyWaitsTheLastStretchAndAbsorbsAWakeLessLateThanTheSpin) {
  struct Out {
    ShipState state;
    uint64_t sleeps, spins;
    int64_t now;
    LoopTelemetry tel;
  };
  auto run = [](int64_t spin_ns, std::initializer_list<std::pair<uint64_t, int64_t>> late) -> Out {
    Fixture f;
    LoopConfig c = f.Config(LoopMode::kRealTime, 200);
    c.spin_ns = spin_ns;
    Loop loop(f.model, c, f.initial, f.input, {});
    loop.inbox().Push(TimedCommand{0.5, {CommandKind::kRudderOrder, CommandSource::kScript, 0.3, {}}});
    SimulatedClock clock;
    for (const auto& [index, late_ns] : late) EXPECT_TRUE(clock.ScheduleLateWake(index, late_ns));
    std::atomic<bool> stop{false};
    loop.Run(clock, stop);
    return {loop.state(), clock.sleeps(), clock.spins(), clock.NowNs(), loop.Telemetry()};
  };
  const Out plain = run(0, {});
  // 1 ms spin at 100 Hz; sleep 10 wakes 0.4 ms late (absorbed), sleep 50 wakes 3 ms late (2 ms past the deadline)
  const Out spin = run(1'000'000, {{10, 400'000}, {50, 3'000'000}});
  const Out whole = run(10'000'000, {});  // a whole period: ignored
  EXPECT_EQ(plain.sleeps, 200u);
  EXPECT_EQ(plain.spins, 0u);
  EXPECT_EQ(spin.sleeps, 200u);  // one sleep a period, as without: to the deadline minus the spin
  EXPECT_EQ(spin.spins, 200u);
  EXPECT_EQ(whole.sleeps, 200u);
  EXPECT_EQ(whole.spins, 0u);
  EXPECT_EQ(spin.now, plain.now);  // the same deadlines: the spin does not shift the phase
  EXPECT_EQ(spin.tel.wake_latency_ns_max, 2'000'000);  // the 3 ms late wake less the 1 ms spin; the 0.4 ms: none
  EXPECT_EQ(spin.tel.overruns, 0u);
  EXPECT_EQ(spin.tel.ticks, 200u);
  EXPECT_NE(plain.state.rudder_rad, 0.0);
  EXPECT_EQ(StateBits(plain.state), StateBits(spin.state));
  EXPECT_EQ(StateBits(plain.state), StateBits(whole.state));
  // only the 3 ms wake was late at the tick: the p50 is in the histogram's lowest bucket (under 64 ns: on time)
  EXPECT_LE(spin.tel.wake_latency_ns_p50, 64);
}

// The spin on the real clock: it returns at or after the deadline, and at once for a deadline already past.
GTEST_TEST(LoopSpinTest, MonotonicSpinEndsAtOrAfterTheDeadline) {
  MonotonicClock clock;
  const int64_t t0 = clock.NowNs();
  clock.SpinUntilNs(t0 + 200'000);
  EXPECT_GE(clock.NowNs(), t0 + 200'000);
  clock.SpinUntilNs(t0);  // a deadline already past returns at once (a hang would time the test out)
}

GTEST_TEST(LoopOverrunTest, LateByLessThanAPeriodIsNoOverrun) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kRealTime, 50), f.initial, f.input, {});
  SimulatedClock clock;
  clock.ScheduleLateWake(5, 9'999'999);
  std::atomic<bool> stop{false};
  loop.Run(clock, stop);
  EXPECT_EQ(loop.Telemetry().overruns, 0u);
  EXPECT_EQ(loop.Telemetry().ticks, 50u);
}

// Records every tick through the trace queue (a consumer thread drains it).
std::vector<TickRecord> RunWithWorker(LoopMode mode, double worker_delay_ms, double worker_extra_ms,
                                      uint64_t ticks, LoopTelemetry* tel, bool simulated_clock = true,
                                      int latency_ticks = 4) {
  Fixture f;
  LoopConfig c = f.Config(mode, ticks);
  c.worker_latency_ticks = latency_ticks;
  c.speed = simulated_clock ? 1.0 : 0.0;
  Loop loop(f.model, c, f.initial, f.input, {});
  testing::TestWorker w(worker_delay_ms, worker_extra_ms);
  WorkerThread wt(&w);
  loop.AttachWorker(&wt);
  auto trace = std::make_unique<TraceQueue>();
  loop.AttachTrace(trace.get());
  std::vector<TickRecord> out;
  std::atomic<bool> done{false}, stop{false};
  std::thread consumer([&] {
    TickRecord r;
    while (!done.load() || trace->SizeApprox() > 0) {
      while (trace->Pop(&r)) out.push_back(r);
      std::this_thread::yield();
    }
  });
  SimulatedClock clock;
  loop.Run(clock, stop);
  done.store(true);
  consumer.join();
  *tel = loop.Telemetry();
  return out;
}

GTEST_TEST(LoopDeterministicTest, ResultRequestedAtKIsAppliedAtKPlusL) {
  LoopTelemetry tel;
  const auto rec = RunWithWorker(LoopMode::kDeterministic, 0, 3, 400, &tel);
  ASSERT_EQ(rec.size(), 401u);  // tick 0 (initial state) .. 400
  // requests at ticks 10, 20, ...; the result of request k enters the step of tick k + 4 and so shows in the
  // record of tick k + 5 (records are taken after the step)
  for (uint64_t k = 10; k + 5 <= 400; k += 10) {
    EXPECT_EQ(rec[k + 4].wave_forces, rec[k].wave_forces) << k;  // not yet
    EXPECT_NE(rec[k + 5].wave_forces, rec[k + 4].wave_forces) << k;
  }
  EXPECT_EQ(tel.worker_late, 0u);
  EXPECT_EQ(tel.worker_results, 39u);  // the request at tick 400 is not answered within the run
}

GTEST_TEST(LoopDeterministicTest, ALatencyOfOneWholePeriodKeepsEveryRequest) {
  // L == M == 10: the answer to request k is applied in the step of tick k + 10 and the next request is made at
  // tick k + 10 all the same (before the fix every other request was skipped as busy: the loop still held k's
  // answer when k + 10 was due, and the panel scenarios, L = M, ran on a snapshot every 2 M ticks)
  LoopTelemetry tel;
  const auto rec = RunWithWorker(LoopMode::kDeterministic, 0, 3, 400, &tel, true, 10);
  ASSERT_EQ(rec.size(), 401u);
  for (uint64_t k = 10; k + 11 <= 400; k += 10) {
    EXPECT_EQ(rec[k + 10].wave_forces, rec[k + 9].wave_forces) << k;  // not yet
    EXPECT_NE(rec[k + 11].wave_forces, rec[k + 10].wave_forces) << k;  // in the step of tick k + 10: record k + 11
  }
  EXPECT_EQ(tel.worker_busy_skips, 0u);
  EXPECT_EQ(tel.worker_requests, 40u);  // ticks 10, 20, ..., 400
  EXPECT_EQ(tel.worker_results, 38u);   // 390's is due in the step of tick 400, past the run; 400's later still
  // and the run is the same bits with a slow, jittery worker (the early take waits as the late one did)
  LoopTelemetry slow_tel;
  const auto slow = RunWithWorker(LoopMode::kDeterministic, 5, 10, 400, &slow_tel, true, 10);
  ASSERT_EQ(slow.size(), rec.size());
  for (size_t i = 0; i < rec.size(); ++i) {
    ASSERT_EQ(std::memcmp(&rec[i].wave_forces, &slow[i].wave_forces, sizeof rec[i].wave_forces), 0) << i;
    ASSERT_EQ(rec[i].x_m, slow[i].x_m) << i;
  }
}

GTEST_TEST(LoopDeterministicTest, LateWorkerIsWaitedForAndChangesNothing) {
  LoopTelemetry a_tel, b_tel;
  const auto a = RunWithWorker(LoopMode::kDeterministic, 0, 0, 300, &a_tel);
  const auto b = RunWithWorker(LoopMode::kDeterministic, 25, 10, 300, &b_tel);  // 25-35 ms per result
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {  // every simulated field, bit for bit (not the wall-clock stamp)
    const TickRecord &x = a[i], &y = b[i];
    const double xs[] = {x.t_s, x.x_m, x.y_m, x.psi_rad, x.u_mps, x.v_mps, x.r_radps, x.p_radps, x.phi_rad,
                         x.rudder_rad, x.rps, x.rudder_order_rad, x.rps_order, x.wave_forces[0], x.wave_forces[1],
                         x.wave_forces[2], x.wave_forces[3]};
    const double ys[] = {y.t_s, y.x_m, y.y_m, y.psi_rad, y.u_mps, y.v_mps, y.r_radps, y.p_radps, y.phi_rad,
                         y.rudder_rad, y.rps, y.rudder_order_rad, y.rps_order, y.wave_forces[0], y.wave_forces[1],
                         y.wave_forces[2], y.wave_forces[3]};
    ASSERT_EQ(std::memcmp(xs, ys, sizeof xs), 0) << "tick " << i;
    ASSERT_EQ(x.tick, y.tick);
    ASSERT_EQ(x.flags, y.flags);
  }
  EXPECT_EQ(b_tel.worker_late, 0u);
}

GTEST_TEST(LoopRealTimeTest, StalledWorkerNeverStallsTheLoopAndIsCountedLate) {
  // simulated clock, so the loop runs its 300 ticks in far less wall time than the worker's 30 ms per result
  LoopTelemetry tel;
  const auto rec = RunWithWorker(LoopMode::kRealTime, 30, 0, 300, &tel);
  EXPECT_EQ(tel.ticks, 300u);
  EXPECT_EQ(rec.size(), 301u);
  EXPECT_GT(tel.worker_busy_skips, 0u);  // requests due while the worker was still busy were skipped
  EXPECT_EQ(tel.worker_requests + tel.worker_busy_skips, 30u);
  if (tel.worker_results > 0) {
    EXPECT_EQ(tel.worker_late, tel.worker_results);
    EXPECT_GT(tel.worker_lateness_ticks_max, 0u);
  }
}

GTEST_TEST(LoopRealTimeTest, PromptWorkerIsAppliedOnTheFirstTickAfterArrival) {
  // a result that arrives at once is applied on the next tick: within L, so not late
  Fixture f;
  LoopConfig c = f.Config(LoopMode::kRealTime, 0);
  Loop loop(f.model, c, f.initial, f.input, {});
  testing::TestWorker w;
  WorkerThread wt(&w);
  loop.AttachWorker(&wt);
  for (int i = 0; i < 10; ++i) loop.Tick(0);  // request at tick 10
  ASSERT_EQ(loop.Telemetry().worker_requests, 1u);
  while (!wt.ready()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  loop.Tick(0);
  EXPECT_EQ(loop.Telemetry().worker_results, 1u);
  EXPECT_EQ(loop.Telemetry().worker_late, 0u);
}

GTEST_TEST(LoopInputTest, TimedAndImmediateCommandsTakeEffectAtTheirTick) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kDeterministic, 0), f.initial, f.input, {});
  CommandInbox& in = loop.inbox();
  ASSERT_TRUE(in.Push(TimedCommand{1.0, {CommandKind::kWaves, CommandSource::kScript, 0, {3.5, 10.6, 0.0}}}));
  ASSERT_TRUE(in.Push(TimedCommand{0.5, {CommandKind::kRudderOrder, CommandSource::kScript, 10 * kDeg, {}}}));
  for (int i = 0; i < 50; ++i) loop.Tick(0);
  loop.outbox().Update();
  EXPECT_EQ(loop.outbox().front().rudder_order_rad, 0.0);  // ticks 0..49 start at t <= 0.49 s
  loop.Tick(0);                                            // tick 50 starts at t = 0.5 s
  loop.outbox().Update();
  EXPECT_EQ(loop.outbox().front().rudder_order_rad, 10 * kDeg);
  ASSERT_TRUE(in.Push(Command{CommandKind::kRpsOrder, CommandSource::kTest, 1.5, {}}));  // immediate
  loop.Tick(0);
  loop.outbox().Update();
  EXPECT_EQ(loop.outbox().front().rps_order, 1.5);
  for (int i = 0; i < 60; ++i) loop.Tick(0);
  loop.outbox().Update();
  EXPECT_EQ(loop.outbox().front().waves.height_m, 3.5);
  EXPECT_EQ(loop.Telemetry().script_events_applied, 2u);
  EXPECT_EQ(loop.Telemetry().commands_applied, 3u);
}

// A scenario maneuver owns the rudder: orders from other producers are overridden on the next tick, and that is
// visible (a flag on every record, a counter in the telemetry), not silent.
GTEST_TEST(LoopInputTest, ManeuverProgramOverridesOrdersVisibly) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kDeterministic, 0), f.initial, f.input, {});
  ManeuverSpec turn;
  turn.type = ManeuverType::kTurning;
  turn.rudder_angle_rad = 35 * kDeg;
  turn.execute_time_s = 0.05;
  loop.SetManeuverProgram(turn);
  CommandInbox helm;
  ASSERT_TRUE(loop.AttachInbox(&helm));
  for (int k = 0; k < 10; ++k) loop.Tick(0);
  EXPECT_EQ(loop.Telemetry().rudder_orders_overridden, 0u);
  helm.Push(Command{CommandKind::kRudderOrder, CommandSource::kDds, -10 * kDeg, {}});
  helm.Push(Command{CommandKind::kRudderOrder, CommandSource::kCan, -20 * kDeg, {}});
  loop.Tick(0);
  loop.outbox().Update();
  EXPECT_EQ(loop.outbox().front().rudder_order_rad, 35 * kDeg);
  EXPECT_TRUE(loop.outbox().front().flags & kFlagRudderProgram);
  EXPECT_EQ(loop.Telemetry().rudder_orders_overridden, 2u);
  // the engine order is not the program's: it goes through
  helm.Push(Command{CommandKind::kRpsOrder, CommandSource::kDds, 1.0, {}});
  loop.Tick(0);
  loop.outbox().Update();
  EXPECT_EQ(loop.outbox().front().rps_order, 1.0);
  EXPECT_EQ(loop.Telemetry().rudder_orders_overridden, 2u);
}

// Without a program nothing is overridden and the flag stays clear.
GTEST_TEST(LoopInputTest, NoProgramNoOverride) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kDeterministic, 0), f.initial, f.input, {});
  loop.inbox().Push(Command{CommandKind::kRudderOrder, CommandSource::kTest, 10 * kDeg, {}});
  loop.Tick(0);
  loop.outbox().Update();
  EXPECT_EQ(loop.outbox().front().rudder_order_rad, 10 * kDeg);
  EXPECT_FALSE(loop.outbox().front().flags & kFlagRudderProgram);
  EXPECT_EQ(loop.Telemetry().rudder_orders_overridden, 0u);
}

// A producer that feeds a timed script slowly, from its own thread, gives the same deterministic trace as one
// that pushed everything before the start: the loop waits for the producer's watermark.
GTEST_TEST(LoopInputTest, DeterministicModeWaitsForTheFeedWatermark) {
  auto run = [](bool slow_feeder) {
    Fixture f;
    Loop loop(f.model, f.Config(LoopMode::kDeterministic, 3000), f.initial, f.input, {});
    CommandInbox feed;
    loop.AttachInbox(&feed);
    feed.SetWatermark(-1);
    std::vector<TimedCommand> script;
    for (int i = 0; i < 40; ++i) {
      script.push_back({0.7 * i + 0.013, {CommandKind::kRudderOrder, CommandSource::kCan, (i % 2 ? -1 : 1) * 0.3, {}}});
    }
    std::thread producer([&] {
      for (size_t i = 0; i < script.size(); ++i) {
        if (slow_feeder) std::this_thread::sleep_for(std::chrono::milliseconds(2));
        while (!feed.Push(script[i])) std::this_thread::yield();
        feed.SetWatermark(i + 1 < script.size() ? std::nextafter(script[i + 1].t_s, -1.0) : 1e300);
      }
      feed.Close();
    });
    std::vector<double> psi;
    std::atomic<bool> stop{false};
    for (int k = 0; k < 3000; ++k) {
      loop.Tick(0);
      psi.push_back(loop.state().psi_rad);
    }
    producer.join();
    return psi;
  };
  const auto fast = run(false), slow = run(true);
  ASSERT_EQ(fast.size(), slow.size());
  EXPECT_EQ(std::memcmp(fast.data(), slow.data(), fast.size() * sizeof(double)), 0);
  EXPECT_NE(fast.back(), 0.0);
}

// A feed far ahead of time and longer than the pending buffer (a replayed hour of helm orders: thousands of
// commands, pushed as fast as the inbox takes them) loses nothing: what does not fit waits in its inbox, every
// command is applied at its own tick, and a command due at the same time from an earlier inbox (the script's)
// still gets in and is applied first. Before, the loop took everything it could pop and dropped what overflowed
// the pending buffer (how many depended on how far ahead the feeder ran).
GTEST_TEST(LoopInputTest, ALongFeedAheadOfTimeLosesNothing) {
  Fixture f;
  constexpr int kTicks = 20000, kOrders = 4 * static_cast<int>(kPendingCapacity) + 100;  // one every 4 ticks
  Loop loop(f.model, f.Config(LoopMode::kDeterministic, kTicks), f.initial, f.input, {});
  CommandInbox feed;
  ASSERT_TRUE(loop.AttachInbox(&feed));
  feed.SetWatermark(-1);
  std::vector<TimedCommand> orders;
  for (int i = 0; i < kOrders; ++i) {  // t = 0.04 i + 0.008: due at tick 4 i + 1 (not late), the order i * 1e-4 rad
    orders.push_back({0.04 * i + 0.008, {CommandKind::kRudderOrder, CommandSource::kCan, i * 1e-4, {}}});
  }
  // the script (the loop's own inbox, attached first) orders 0.25 rad at the time of order 1000: applied before it
  ASSERT_TRUE(loop.inbox().Push(TimedCommand{orders[1000].t_s, {CommandKind::kRudderOrder, CommandSource::kScript, 0.25, {}}}));
  // the feeder (tools/session/command_feeder.h) between ticks, as fast as it goes: the inbox kept full
  size_t next = 0;
  auto feed_all = [&] {
    while (next < orders.size() && feed.Push(orders[next])) ++next;
    if (next == orders.size()) feed.Close();
    else feed.SetWatermark(std::nextafter(orders[next].t_s, -1.0));
  };
  int wrong = 0;
  for (int k = 0; k < kTicks; ++k) {
    feed_all();
    loop.Tick(0);
    loop.outbox().Update();
    // the k-th tick (from 0) starts at k dt and applies the orders with 0.04 i + 0.008 <= 0.01 k: i <= (k - 1) / 4
    const int due = k >= 1 ? std::min((k - 1) / 4, kOrders - 1) : -1;
    const double want = due < 0 ? 0.0 : due * 1e-4;
    if (loop.outbox().front().rudder_order_rad != want) ++wrong;
  }
  EXPECT_EQ(wrong, 0);
  const LoopTelemetry t = loop.Telemetry();
  EXPECT_EQ(t.commands_dropped, 0u);
  EXPECT_EQ(t.commands_late, 0u);
  EXPECT_EQ(t.commands_applied, static_cast<uint64_t>(kOrders) + 1);
  EXPECT_EQ(t.script_events_applied, 1u);
}

GTEST_TEST(LatencyHistogramTest, QuantilesWithinBucketResolution) {
  LatencyHistogram h;
  for (int i = 1; i <= 10000; ++i) h.Record(i * 1000);  // 1 us .. 10 ms uniformly
  EXPECT_NEAR(h.QuantileNs(0.5), 5'000'000, 5'000'000 * 0.07);
  EXPECT_NEAR(h.QuantileNs(0.99), 9'900'000, 9'900'000 * 0.07);
  EXPECT_EQ(h.QuantileNs(1.0), 10'000'000);
  EXPECT_EQ(h.max_ns(), 10'000'000);
  EXPECT_EQ(h.count(), 10000u);
}

GTEST_TEST(MailboxTest, SpscQueueDeliversEverythingInOrderAcrossThreads) {
  auto q = std::make_unique<SpscQueue<uint64_t, 1024>>();
  constexpr uint64_t kN = 200000;
  std::thread producer([&] {
    for (uint64_t i = 0; i < kN; ++i) {
      while (!q->Push(i)) std::this_thread::yield();
    }
  });
  uint64_t expect = 0, v;
  while (expect < kN) {
    if (q->Pop(&v)) {
      ASSERT_EQ(v, expect);
      ++expect;
    }
  }
  producer.join();
  EXPECT_FALSE(q->Pop(&v));
}

GTEST_TEST(MailboxTest, TripleBufferGivesTheNewestCompleteValue) {
  TripleBuffer<std::array<uint64_t, 8>> tb;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (uint64_t i = 1; i <= 100000; ++i) {
      tb.back().fill(i);
      tb.Publish();
    }
    done = true;
  });
  uint64_t last = 0;
  while (!done.load()) {
    tb.Update();
    const auto& v = tb.front();
    for (uint64_t x : v) ASSERT_EQ(x, v[0]);  // never torn
    ASSERT_GE(v[0], last);                    // never older than what was read before
    last = v[0];
  }
  writer.join();
  tb.Update();
  EXPECT_EQ(tb.front()[0], 100000u);
}

}  // namespace
}  // namespace shipsim

namespace shipsim {
namespace {

GTEST_TEST(LoopInstructorTest, PauseFreezesSimulatedTimeResumeContinuesResetRestarts) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kRealTime, 0), f.initial, f.input, {});
  loop.inbox().Push(Command{CommandKind::kRudderOrder, CommandSource::kDds, 0.3, {}});
  for (int i = 0; i < 200; ++i) loop.Tick(0);
  const ShipState before = loop.state();
  EXPECT_DOUBLE_EQ(before.t_s, 2.0);
  loop.inbox().Push(Command{CommandKind::kPause, CommandSource::kDds, 0, {}});
  for (int i = 0; i < 50; ++i) loop.Tick(0);
  loop.outbox().Update();
  EXPECT_TRUE(loop.outbox().front().flags & kFlagPaused);
  EXPECT_EQ(loop.state().t_s, before.t_s);  // frozen, not a step taken
  EXPECT_EQ(loop.state().x_m, before.x_m);
  EXPECT_EQ(loop.tick(), 250u);             // the loop itself kept ticking
  EXPECT_TRUE(loop.Telemetry().paused);
  loop.inbox().Push(Command{CommandKind::kResume, CommandSource::kDds, 0, {}});
  for (int i = 0; i < 10; ++i) loop.Tick(0);
  EXPECT_DOUBLE_EQ(loop.state().t_s, 2.1);
  EXPECT_GT(loop.state().x_m, before.x_m);
  loop.inbox().Push(Command{CommandKind::kReset, CommandSource::kDds, 0, {}});
  loop.Tick(0);
  EXPECT_DOUBLE_EQ(loop.state().t_s, 0.01);  // back to the start, one step taken
  loop.outbox().Update();
  EXPECT_EQ(loop.outbox().front().rudder_order_rad, 0.0);  // the scenario's initial orders
  EXPECT_NEAR(loop.state().x_m, f.initial.u_mps * 0.01, 1e-3);
  EXPECT_EQ(loop.Telemetry().resets, 1u);
}

GTEST_TEST(LoopInstructorTest, TickNotifierCountsEveryTick) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kRealTime, 0), f.initial, f.input, {});
  std::atomic<uint32_t> n{0};
  loop.AttachTickNotifier(&n);
  for (int i = 0; i < 7; ++i) loop.Tick(0);
  EXPECT_EQ(n.load(), 7u);
}

}  // namespace
}  // namespace shipsim

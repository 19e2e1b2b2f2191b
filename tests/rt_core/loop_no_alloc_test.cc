// Proves the real-time rule for the loop's tick: no heap allocation after warm-up, with the seakeeping worker
// running. The counting operator new counts only allocations made on the loop thread (the worker may allocate).
#include <atomic>
#include <cstdlib>
#include <chrono>
#include <new>
#include <optional>
#include <thread>

#include <gtest/gtest.h>

#include "rt_core/loop/loop.h"
#include "rt_core/step.h"
#include "tests/rt_core/counting_allocator.h"
#include "tests/rt_core/synthetic_hydro_db.h"
#include "tests/rt_core/test_ships.h"
#include "tests/rt_core/test_worker.h"

namespace shipsim {
namespace {

GTEST_TEST(LoopNoAllocationTest, CounterCountsOnlyWhileArmed) {
  long n = 0;
  {
    testing::AllocationCounter counter;
    void* p = ::operator new(32);
    ::operator delete(p);
    counter.Pause();  // std::thread's own state is allocated by this thread
    std::thread other([] { ::operator delete(::operator new(8)); });  // another thread's: not counted
    counter.Resume();
    other.join();
    n = counter.count();
  }
  EXPECT_EQ(n, 1);
}

// `faulty`: the worker misbehaves (tests/rt_core/test_worker.h FaultWorker) from its third answer on, so the
// ticks run the rejection path (or, kStall in real time, the stall count) instead of applying results.
LoopTelemetry ExpectTicksAllocateNothing(LoopMode mode, bool seakeeping = false,
                                         std::optional<testing::WorkerFault> faulty = std::nullopt,
                                         WorkerCoupling coupling = WorkerCoupling::kAdd) {
  ShipParams params = testing::Kvlcc2Params();
  const ShipModel model = testing::Build(params);
  ShipState init;
  init.u_mps = 7.97;
  init.rps = SelfPropulsionRps(model, init.u_mps);
  StepInput in;
  in.rps_order = init.rps;
  LoopConfig c;
  c.mode = mode;
  c.worker_period_ticks = 5;
  c.worker_latency_ticks = 2;
  c.worker_coupling = coupling;
  c.worker_blend_s = 0.5;  // several fades in and out within the counted ticks (the faults, the reset)
  // the reduced-order seakeeping in a short-crested sea, a live `waves` command (rebuilt in the tick) and a reset
  auto drift = [](double u, double b, double w, int d) { return 1e4 * (d + 1) * (1 + u) * std::cos(b) * w; };
  auto rao = [](double, double b, double w, int d) { return std::polar(0.01 * (d + 1), b - w); };
  const auto rom = *seakeeping::ReducedOrderSeakeeping::Build(testing::SyntheticDb({0, 4, 8}, 15, 0.2, 0.05, 2.5,
                                                                                   drift, rao));
  WaveEnvironment sea0;
  if (seakeeping) {
    sea0.spectrum = WaveSpectrum::kJonswap, sea0.height_m = 3, sea0.period_s = 9, sea0.spreading_s = 2;
    sea0.n_frequencies = 200, sea0.n_directions = 20;
  }
  WaveEnvironment sea1 = sea0;
  sea1.height_m = 4, sea1.seed = 9, sea1.direction_rad = 1.0;
  Loop loop(model, c, init, in, sea0);
  if (seakeeping) {
    loop.AttachSeakeeping(&rom);
    Command wc{CommandKind::kWaves, CommandSource::kTest, 0, sea1};
    loop.inbox().Push(TimedCommand{25.0, wc});
    loop.inbox().Push(TimedCommand{45.0, Command{CommandKind::kReset, CommandSource::kTest, 0, {}}});
  }
  loop.inbox().Push(TimedCommand{1.0, {CommandKind::kRudderOrder, CommandSource::kScript, 0.5, {}}});
  loop.inbox().Push(TimedCommand{30.0, {CommandKind::kRudderOrder, CommandSource::kScript, -0.5, {}}});
  ManeuverSpec zz;
  zz.type = ManeuverType::kZigzag, zz.rudder_angle_rad = 0.2, zz.heading_change_rad = 0.05;
  loop.SetManeuverProgram(zz);
  testing::TestWorker good(0.2, 0.5);
  std::optional<testing::FaultWorker> bad;
  if (faulty) bad.emplace(*faulty, 2);
  SeakeepingWorker* const w = bad ? static_cast<SeakeepingWorker*>(&*bad) : &good;
  WorkerThread wt(w);
  loop.AttachWorker(&wt);
  auto trace = std::make_unique<TraceQueue>();
  loop.AttachTrace(trace.get());
  for (int i = 0; i < 100; ++i) loop.Tick(0);  // warm-up
  TickRecord r;
  while (trace->Pop(&r)) {
  }
  testing::AllocationCounter counter;
  for (int i = 0; i < 5000; ++i) {
    loop.Tick(i * 10'000'000LL);
    if (mode == LoopMode::kRealTime) std::this_thread::sleep_for(std::chrono::microseconds(100));  // let it answer
    if (i % 1000 == 999) {
      counter.Pause();  // the trace consumer is another thread's job in a real run
      while (trace->Pop(&r)) {
      }
      counter.Resume();
    }
    if (i == 2000) loop.inbox().Push(Command{CommandKind::kRpsOrder, CommandSource::kTest, 1.0, {}});
    if (i == 2500) loop.inbox().Push(TimedCommand{40.0, {CommandKind::kRpsOrder, CommandSource::kTest, 1.1, {}}});
  }
  EXPECT_EQ(counter.count(), 0);
  const LoopTelemetry t = loop.Telemetry();
  if (bad) {
    bad->Release();  // a stalled one, before the WorkerThread's destructor waits for it
  } else {
    EXPECT_GT(t.worker_results, 10u);
    EXPECT_GT(good.calls, 10);
  }
  return t;
}

GTEST_TEST(LoopNoAllocationTest, RejectingBadWorkerResultsAllocatesNothing) {
  for (const auto mode : {LoopMode::kRealTime, LoopMode::kDeterministic}) {
    const LoopTelemetry nan = ExpectTicksAllocateNothing(mode, true, testing::WorkerFault::kNanForce);
    EXPECT_GT(nan.worker_rejected_nonfinite, 10u);
    const LoopTelemetry big = ExpectTicksAllocateNothing(mode, false, testing::WorkerFault::kImplausibleMotion);
    EXPECT_GT(big.worker_rejected_implausible, 10u);
    // the exception is thrown and caught on the worker thread (which may allocate); the loop only sees the mark
    const LoopTelemetry threw = ExpectTicksAllocateNothing(mode, false, testing::WorkerFault::kThrow);
    EXPECT_GT(threw.worker_exceptions, 10u);
  }
}

GTEST_TEST(LoopNoAllocationTest, CountingAStalledWorkerAllocatesNothing) {
  const LoopTelemetry t = ExpectTicksAllocateNothing(LoopMode::kRealTime, false, testing::WorkerFault::kStall);
  // at least the one that never returns; on a loaded machine an earlier, slow answer can count too (these ticks
  // are 100 us apart in wall time, 10 ms in simulated time): the exact count is loop_fault_test's, on simulated time
  EXPECT_GE(t.worker_stalls, 1u);
  EXPECT_GT(t.worker_busy_skips, 100u);
}

GTEST_TEST(LoopNoAllocationTest, RealTimeTicksWithWorkerAllocateNothing) { ExpectTicksAllocateNothing(LoopMode::kRealTime); }

GTEST_TEST(LoopNoAllocationTest, DeterministicTicksWithWorkerAllocateNothing) {
  ExpectTicksAllocateNothing(LoopMode::kDeterministic);
}

GTEST_TEST(LoopNoAllocationTest, TicksWithSeakeepingAndALiveWavesCommandAllocateNothing) {
  ExpectTicksAllocateNothing(LoopMode::kDeterministic, true);
}

// The blended coupling of the panel solver (docs/live_coupling.md): the weight, the interpolation between answers,
// the fade to the table on faults and a reset, with the seakeeping attached.
GTEST_TEST(LoopNoAllocationTest, BlendedCouplingAllocatesNothing) {
  for (const auto mode : {LoopMode::kRealTime, LoopMode::kDeterministic}) {
    const LoopTelemetry good = ExpectTicksAllocateNothing(mode, true, std::nullopt, WorkerCoupling::kBlend);
    // deterministic: every answer on time, so the worker is fully in by the end (real time: whatever the timing)
    if (mode == LoopMode::kDeterministic) {
      EXPECT_EQ(good.worker_weight, 1.0);
    }
    const LoopTelemetry nan = ExpectTicksAllocateNothing(mode, true, testing::WorkerFault::kNanForce,
                                                         WorkerCoupling::kBlend);
    EXPECT_GT(nan.worker_degradations, 0u);
  }
}

// Loop::Run in real time on the monotonic clock with the pre-wake (its warm-up step) and the spin: the sleeps,
// the spin and the ticks allocate nothing on the loop thread (here the test's own thread).
GTEST_TEST(LoopNoAllocationTest, RealTimeRunWithPrewakeAndSpinAllocatesNothing) {
  ShipParams params = testing::Kvlcc2Params();
  const ShipModel model = testing::Build(params);
  ShipState init;
  init.u_mps = 7.97;
  init.rps = SelfPropulsionRps(model, init.u_mps);
  StepInput in;
  in.rps_order = init.rps;
  LoopConfig c;
  c.mode = LoopMode::kRealTime;
  c.rate_hz = 1000;
  c.speed = 1;
  c.max_ticks = 400;  // 300 in Run after the 100 of warm-up
  c.prewake_ns = 300'000;
  c.spin_ns = 200'000;
  Loop loop(model, c, init, in, {});
  loop.inbox().Push(TimedCommand{0.1, {CommandKind::kRudderOrder, CommandSource::kScript, 0.5, {}}});
  for (int i = 0; i < 100; ++i) loop.Tick(0);  // warm-up
  MonotonicClock clock;
  std::atomic<bool> stop{false};
  long n = 0;
  {
    testing::AllocationCounter counter;
    loop.Run(clock, stop);
    n = counter.count();
  }
  EXPECT_EQ(n, 0);
  EXPECT_EQ(loop.Telemetry().ticks, 400u);
  EXPECT_NE(loop.state().rudder_rad, 0.0);
}

}  // namespace
}  // namespace shipsim

// Seakeeping-worker faults (issue #16 §4, docs/loop.md "Faults"): a worker returning NaN or Inf, diverging, beyond
// the ship's plausibility bound, throwing from Compute, stalling for seconds. In every case the loop keeps its
// schedule on simulated time, the state stays finite, the bad result is rejected (the worker's share of the wave
// forces goes to zero) and counted. Timing never decides a pass: deterministic mode, or real-time ticks driven by
// hand, one worker answer per request, with stalls held and released by the test.
#include <atomic>
#include <cmath>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "rt_core/loop/loop.h"
#include "rt_core/step.h"
#include "tests/rt_core/test_ships.h"
#include "tests/rt_core/test_worker.h"

namespace shipsim {
namespace {

using testing::FaultWorker;
using testing::WorkerFault;

constexpr double kDt = 0.01;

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
    c.worker_period_ticks = 10;  // requests at ticks 10, 20, ...
    c.worker_latency_ticks = 4;  // request k's result enters the step of tick k + 4, shows in record k + 5
    return c;
  }
};

// Deterministic mode, every record through the trace queue (drained by a consumer thread).
std::vector<TickRecord> RunDeterministic(SeakeepingWorker* w, uint64_t ticks, LoopTelemetry* tel,
                                         double jitter_ms = 0) {
  Fixture f;
  LoopConfig c = f.Config(LoopMode::kDeterministic, ticks);
  c.speed = 0;  // unpaced: simulated time only
  Loop loop(f.model, c, f.initial, f.input, {});
  WorkerThread wt(w, jitter_ms);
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

bool Finite(const TickRecord& r) {
  const double v[] = {r.t_s, r.x_m, r.y_m, r.psi_rad, r.u_mps, r.v_mps, r.r_radps, r.p_radps, r.phi_rad, r.rudder_rad,
                      r.rps, r.wave_forces[0], r.wave_forces[1], r.wave_forces[2], r.wave_forces[3]};
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// The schedule on simulated time: one record per tick, tick k at k * dt, every value finite.
void ExpectScheduleKeptAndFinite(const std::vector<TickRecord>& rec, uint64_t ticks) {
  ASSERT_EQ(rec.size(), ticks + 1);
  for (uint64_t k = 0; k <= ticks; ++k) {
    ASSERT_EQ(rec[k].tick, k);
    ASSERT_DOUBLE_EQ(rec[k].t_s, static_cast<double>(k) * kDt) << k;
    ASSERT_TRUE(Finite(rec[k])) << "tick " << k;
  }
}

// A worker whose answers from call `good` on are bad: those results are rejected from record 10 (good + 1) + 5 on,
// the worker's forces are zero there, the flag is set; before, the last good result is applied as ever.
void ExpectRejectedFrom(const std::vector<TickRecord>& rec, int good) {
  const size_t first_bad = static_cast<size_t>(10 * (good + 1) + 5);
  for (size_t k = 0; k < first_bad && k < rec.size(); ++k) EXPECT_FALSE(rec[k].flags & kFlagWorkerRejected) << k;
  if (good > 0) {
    EXPECT_NE(rec[first_bad - 1].wave_forces, Vector4d::Zero());  // the last good one, applied
  }
  for (size_t k = first_bad; k < rec.size(); ++k) {
    ASSERT_EQ(rec[k].wave_forces, Vector4d::Zero()) << "tick " << k;
    ASSERT_TRUE(rec[k].flags & kFlagWorkerRejected) << "tick " << k;
  }
}

// 400 ticks: requests at 10 .. 400, 39 answered within the run (the one at 400 is not due)
constexpr uint64_t kTicks = 400;
constexpr uint64_t kResults = 39;

GTEST_TEST(LoopWorkerFaultTest, NanForceIsRejectedCountedAndNeverApplied) {
  FaultWorker w(WorkerFault::kNanForce, 3);
  LoopTelemetry tel;
  const auto rec = RunDeterministic(&w, kTicks, &tel);
  ExpectScheduleKeptAndFinite(rec, kTicks);
  ExpectRejectedFrom(rec, 3);
  EXPECT_EQ(tel.ticks, kTicks);
  EXPECT_EQ(tel.worker_results, kResults);
  EXPECT_EQ(tel.worker_rejected_nonfinite, kResults - 3);
  EXPECT_EQ(tel.worker_rejected_implausible, 0u);
  EXPECT_EQ(tel.worker_exceptions, 0u);
  EXPECT_EQ(tel.step.non_finite, 0u);  // the NaN never reached the step
}

GTEST_TEST(LoopWorkerFaultTest, InfMotionRejectsTheWholeResult) {
  // the loop does not use the motions yet, but a result with a non-finite part is not trusted in any part
  FaultWorker w(WorkerFault::kInfMotion, 2);
  LoopTelemetry tel;
  const auto rec = RunDeterministic(&w, kTicks, &tel);
  ExpectScheduleKeptAndFinite(rec, kTicks);
  ExpectRejectedFrom(rec, 2);
  EXPECT_EQ(tel.worker_rejected_nonfinite, kResults - 2);
}

GTEST_TEST(LoopWorkerFaultTest, ImplausibleMotionIsRejected) {
  FaultWorker w(WorkerFault::kImplausibleMotion, 1);
  LoopTelemetry tel;
  const auto rec = RunDeterministic(&w, kTicks, &tel);
  ExpectScheduleKeptAndFinite(rec, kTicks);
  ExpectRejectedFrom(rec, 1);
  EXPECT_EQ(tel.worker_rejected_implausible, kResults - 1);
  EXPECT_EQ(tel.worker_rejected_nonfinite, 0u);
}

GTEST_TEST(LoopWorkerFaultTest, DivergingWorkerIsAppliedUntilItCrossesTheBoundThenRejected) {
  // forces x4 per answer from 1 MN: X = 4^n MN; the KVLCC2's bound 2 W is about 6.3 GN, so answers 0..6 (up to
  // 4.1 GN) pass and 7 (16.8 GN) is the first one rejected
  Fixture f;
  const WorkerBounds b = WorkerBounds::For(f.model);
  ASSERT_DOUBLE_EQ(b.force_n, 2 * f.model.weight_N);
  ASSERT_GT(b.force_n, 1e6 * std::pow(4.0, 6));
  ASSERT_LT(b.force_n, 1e6 * std::pow(4.0, 7));
  ASSERT_GT(b.moment_nm, 1e8 * std::pow(4.0, 6));  // N = 100 X, K = 0.1 X: the force bound decides
  ASSERT_GT(b.roll_moment_nm, 1e5 * std::pow(4.0, 6));
  FaultWorker w(WorkerFault::kDiverge, 0);
  LoopTelemetry tel;
  const auto rec = RunDeterministic(&w, kTicks, &tel);
  ExpectScheduleKeptAndFinite(rec, kTicks);
  for (int n = 0; n < 7; ++n) EXPECT_DOUBLE_EQ(rec[static_cast<size_t>(10 * (n + 1) + 5)].wave_forces[0], 1e6 * std::pow(4.0, n)) << n;
  ExpectRejectedFrom(rec, 7);
  EXPECT_EQ(tel.worker_rejected_implausible, kResults - 7);
  EXPECT_EQ(tel.step.non_finite, 0u);
}

GTEST_TEST(LoopWorkerFaultTest, PlausibilityBoundIsInclusiveAndPerComponent) {
  Fixture f;
  const WorkerBounds b = WorkerBounds::For(f.model);
  EXPECT_DOUBLE_EQ(b.moment_nm, 2 * f.model.weight_N * f.model.lpp_m());
  EXPECT_DOUBLE_EQ(b.translation_m, f.model.lpp_m());
  WorkerResult r;
  EXPECT_EQ(CheckWorkerResult(r, b), WorkerVerdict::kAccepted);
  r.wave_forces(1) = -b.force_n;
  EXPECT_EQ(CheckWorkerResult(r, b), WorkerVerdict::kAccepted);
  r.wave_forces(1) = -std::nextafter(b.force_n, 1e300);
  EXPECT_EQ(CheckWorkerResult(r, b), WorkerVerdict::kImplausible);
  r = {};
  r.wave_forces(3) = 1.01 * b.moment_nm;
  EXPECT_EQ(CheckWorkerResult(r, b), WorkerVerdict::kImplausible);
  r = {};
  r.motions[4] = 1.6;  // pitch beyond 90 degrees
  EXPECT_EQ(CheckWorkerResult(r, b), WorkerVerdict::kImplausible);
  r.motions[0] = std::numeric_limits<double>::quiet_NaN();  // non-finite wins over implausible
  EXPECT_EQ(CheckWorkerResult(r, b), WorkerVerdict::kNonFinite);
  r.status = kWorkerThrew;
  EXPECT_EQ(CheckWorkerResult(r, b), WorkerVerdict::kThrew);
}

GTEST_TEST(LoopWorkerFaultTest, TheRollMomentIsBoundedByTheShipsOwnStabilityNotItsLength) {
  // W GM sin 30 deg (the KVLCC2's GM 5.71 m): a K that heels the ship more than 30 degrees is a runaway solver's,
  // though far below 2 W Lpp; a model without roll keeps the length bound for K (the MMG ignores it there)
  Fixture f;
  ShipModel rolling = f.model;  // the fixture's KVLCC2 is 3-DOF: its bounds with the roll extension
  rolling.has_roll = true;
  const WorkerBounds b = WorkerBounds::For(rolling);
  EXPECT_DOUBLE_EQ(b.roll_moment_nm, f.model.weight_N * f.model.params.particulars.gm_m * 0.5);
  EXPECT_LT(b.roll_moment_nm, 1e-2 * b.moment_nm);
  WorkerResult r;
  r.wave_forces(2) = -b.roll_moment_nm;
  EXPECT_EQ(CheckWorkerResult(r, b), WorkerVerdict::kAccepted);
  r.wave_forces(2) = -std::nextafter(b.roll_moment_nm, 1e300);
  EXPECT_EQ(CheckWorkerResult(r, b), WorkerVerdict::kImplausible);
  r.wave_forces(2) = 0;
  r.wave_forces(3) = 0.5 * b.moment_nm;  // yaw keeps the length bound
  EXPECT_EQ(CheckWorkerResult(r, b), WorkerVerdict::kAccepted);
  EXPECT_DOUBLE_EQ(WorkerBounds::For(f.model).roll_moment_nm, b.moment_nm);
}

GTEST_TEST(LoopWorkerFaultTest, ThrowingWorkerIsCaughtOnItsThreadAndCounted) {
  // without the catch in WorkerThread the exception would end this process (std::terminate)
  FaultWorker w(WorkerFault::kThrow, 3);
  LoopTelemetry tel;
  const auto rec = RunDeterministic(&w, kTicks, &tel);
  ExpectScheduleKeptAndFinite(rec, kTicks);
  ExpectRejectedFrom(rec, 3);
  EXPECT_EQ(tel.worker_exceptions, kResults - 3);
  EXPECT_EQ(tel.worker_results, kResults);
  EXPECT_GE(w.calls.load(), static_cast<int>(kResults));  // the thread went on answering after each throw
}

GTEST_TEST(LoopWorkerFaultTest, RejectionsKeepTheDeterministicHistoryBitIdenticalUnderWorkerJitter) {
  LoopTelemetry a_tel, b_tel;
  FaultWorker wa(WorkerFault::kThrow, 5), wb(WorkerFault::kThrow, 5);
  const auto a = RunDeterministic(&wa, 300, &a_tel);
  const auto b = RunDeterministic(&wb, 300, &b_tel, /*jitter_ms=*/3);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    const TickRecord &x = a[i], &y = b[i];
    const double xs[] = {x.x_m, x.y_m, x.psi_rad, x.u_mps, x.v_mps, x.r_radps, x.p_radps, x.phi_rad,
                         x.wave_forces[0], x.wave_forces[1], x.wave_forces[2], x.wave_forces[3]};
    const double ys[] = {y.x_m, y.y_m, y.psi_rad, y.u_mps, y.v_mps, y.r_radps, y.p_radps, y.phi_rad,
                         y.wave_forces[0], y.wave_forces[1], y.wave_forces[2], y.wave_forces[3]};
    ASSERT_EQ(std::memcmp(xs, ys, sizeof xs), 0) << "tick " << i;
    ASSERT_EQ(x.flags, y.flags) << "tick " << i;
  }
  EXPECT_EQ(a_tel.worker_exceptions, b_tel.worker_exceptions);
}

// A worker that reports on its own answers (loop/worker.h status bits), as the live panel solver does: call 0
// restarts and is not ready, 1..2 warm up (not ready), 3..5 are ready, 6 is a solution it found diverging (dropped,
// not ready), 7 restarts, 8 throws after setting bits (the WorkerThread replaces the answer with kWorkerThrew alone,
// so they never reach the loop), the rest are ready.
class ReportingWorker final : public SeakeepingWorker {
 public:
  void Compute(const WorkerSnapshot& s, WorkerResult* r) override {
    const int call = calls++;
    r->wave_forces = testing::TestWorker::Forces(s);
    r->status = 0;
    if (call == 0 || call == 7) r->status |= kWorkerRestarted | kWorkerNotReady;
    if (call == 1 || call == 2 || call == 8) r->status |= kWorkerNotReady;
    if (call == 6) {
      r->wave_forces.setZero();
      r->status = kWorkerDiverged | kWorkerNotReady;
    }
    if (call == 8) {
      r->status |= kWorkerRestarted | kWorkerDiverged;
      throw std::runtime_error("half-way");
    }
  }
  int calls = 0;
};

GTEST_TEST(LoopWorkerFaultTest, WhatTheWorkerSaysOfItsAnswersIsCountedAsTheyAreTaken) {
  ReportingWorker w;
  LoopTelemetry tel;
  const auto rec = RunDeterministic(&w, kTicks, &tel);
  ExpectScheduleKeptAndFinite(rec, kTicks);
  EXPECT_EQ(tel.worker_results, kResults);
  EXPECT_EQ(tel.worker_restarts, 2u);
  EXPECT_EQ(tel.worker_diverged, 1u);
  EXPECT_EQ(tel.worker_not_ready, 5u);  // 0, 1, 2, 6, 7 (8 threw: counted as an exception, not by its bits)
  EXPECT_EQ(tel.worker_exceptions, 1u);
  EXPECT_EQ(tel.worker_rejected_nonfinite + tel.worker_rejected_implausible, 0u);
}

// Real-time mode driven by hand on simulated time: tick i at i * period; the worker answers each request before the
// next tick unless it stalls (then the loop goes on without waiting).
void TickRealTime(Loop& loop, WorkerThread& wt, const FaultWorker& w, int n, std::vector<TickRecord>* rec) {
  for (int i = 0; i < n; ++i) {
    while (wt.in_flight() && !wt.ready() && !w.stalled_now()) std::this_thread::sleep_for(std::chrono::microseconds(50));
    loop.Tick(static_cast<int64_t>(loop.tick()) * loop.period_ns());
    loop.outbox().Update();
    rec->push_back(loop.outbox().front());
  }
}

GTEST_TEST(LoopWorkerFaultTest, RealTimeThrowingAndNanWorkersAreRejectedWithoutLateness) {
  for (const WorkerFault fault : {WorkerFault::kThrow, WorkerFault::kNanForce}) {
    Fixture f;
    Loop loop(f.model, f.Config(LoopMode::kRealTime, 0), f.initial, f.input, {});
    FaultWorker w(fault, 2);
    WorkerThread wt(&w);
    loop.AttachWorker(&wt);
    std::vector<TickRecord> rec{TickRecord{}};  // index = tick
    TickRealTime(loop, wt, w, 300, &rec);
    const LoopTelemetry t = loop.Telemetry();
    EXPECT_EQ(t.ticks, 300u);
    EXPECT_EQ(t.worker_results, 29u);  // every request answered by the next tick (requests at 10 .. 290; 300's not)
    EXPECT_EQ(t.worker_late, 0u);
    EXPECT_EQ(fault == WorkerFault::kThrow ? t.worker_exceptions : t.worker_rejected_nonfinite, 27u);
    EXPECT_EQ(t.step.non_finite, 0u);
    for (size_t k = 1; k < rec.size(); ++k) {
      ASSERT_TRUE(Finite(rec[k])) << k;
      ASSERT_DOUBLE_EQ(rec[k].t_s, static_cast<double>(k) * kDt);
    }
    // request 30's answer (the third, bad) is taken on tick 31, so record 31 on holds zero worker forces
    EXPECT_NE(rec[30].wave_forces, Vector4d::Zero());
    EXPECT_FALSE(rec[30].flags & kFlagWorkerRejected);
    EXPECT_EQ(rec[31].wave_forces, Vector4d::Zero());
    EXPECT_TRUE(rec[31].flags & kFlagWorkerRejected);
    EXPECT_TRUE(rec.back().flags & kFlagWorkerRejected);
  }
}

GTEST_TEST(LoopWorkerFaultTest, RealTimeStallOfSecondsIsCountedOnceTheLoopGoesOnThenRecovers) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kRealTime, 0), f.initial, f.input, {});
  FaultWorker w(WorkerFault::kStall, 2);  // answers to requests 10 and 20; the one at 30 stalls
  WorkerThread wt(&w);
  loop.AttachWorker(&wt);
  std::vector<TickRecord> rec{TickRecord{}};
  TickRealTime(loop, wt, w, 600, &rec);  // 6 s of simulated time, the worker stalled from 0.3 s
  LoopTelemetry t = loop.Telemetry();
  EXPECT_EQ(t.ticks, 600u);
  EXPECT_EQ(t.worker_stalls, 1u);     // one request, counted once
  EXPECT_EQ(t.worker_requests, 3u);
  EXPECT_EQ(t.worker_busy_skips, 57u);  // 40 .. 600 were due while it was stalled
  EXPECT_EQ(t.worker_results, 2u);
  for (size_t k = 1; k < rec.size(); ++k) ASSERT_TRUE(Finite(rec[k])) << k;
  // request 30 was due at 34; a stall from 1 s after that: the tick after sim tick 134
  EXPECT_FALSE(rec[134].flags & kFlagWorkerStalled);
  EXPECT_TRUE(rec[135].flags & kFlagWorkerStalled);
  EXPECT_TRUE(rec[600].flags & kFlagWorkerStalled);
  // a stall holds the last good answer (it is not a bad one: just old)
  EXPECT_EQ(rec[600].wave_forces, rec[30].wave_forces);
  EXPECT_NE(rec[600].wave_forces, Vector4d::Zero());
  EXPECT_FALSE(rec[600].flags & kFlagWorkerRejected);

  // released: the answer is taken, late, the stall is over, requests go on
  w.Release();
  while (!wt.ready()) std::this_thread::sleep_for(std::chrono::microseconds(50));
  TickRealTime(loop, wt, w, 100, &rec);
  t = loop.Telemetry();
  EXPECT_FALSE(rec[601].flags & kFlagWorkerStalled);
  EXPECT_TRUE(rec[601].flags & kFlagWorkerLate);
  EXPECT_EQ(t.worker_late, 1u);
  EXPECT_EQ(t.worker_lateness_ticks_max, 600u - 34u);
  EXPECT_EQ(t.worker_stalls, 1u);
  EXPECT_EQ(t.worker_results, 3u + 9u);  // and the requests 610 .. 690 answered on time (700's not yet)
  EXPECT_FALSE(rec.back().flags & (kFlagWorkerLate | kFlagWorkerStalled));
}

GTEST_TEST(LoopWorkerFaultTest, DeterministicStallIsWaitedForButAStopEndsTheWait) {
  // deterministic mode waits for the worker by design (a timeout would make the state depend on its timing); a
  // stop request (SIGINT/SIGTERM in shipsim run) still ends the run, at the tick boundary before the wait, so the
  // history is a prefix of the full run's. Without the stop check in WorkerThread::WaitTake this test hangs.
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kDeterministic, 0), f.initial, f.input, {});
  FaultWorker w(WorkerFault::kStall, 0);
  WorkerThread wt(&w);
  loop.AttachWorker(&wt);
  std::atomic<uint32_t> ticks{0};
  loop.AttachTickNotifier(&ticks);
  std::atomic<bool> stop{false};
  SimulatedClock clock;
  std::thread run([&] { loop.Run(clock, stop); });
  // request at tick 10 is due at 14: the loop waits there, at 14 completed ticks, however long the stall lasts
  while (!(w.stalled.load() && ticks.load() == 14)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  stop.store(true);
  run.join();
  EXPECT_EQ(loop.tick(), 14u);
  EXPECT_EQ(ticks.load(), 14u);
  EXPECT_DOUBLE_EQ(loop.state().t_s, 0.14);
  EXPECT_EQ(loop.Telemetry().worker_results, 0u);
  EXPECT_EQ(loop.Telemetry().worker_stalls, 0u);  // not a stall in deterministic mode: a wait
  w.Release();  // the WorkerThread's destructor waits for the request in flight
}

}  // namespace
}  // namespace shipsim

// Blended coupling (LoopConfig::worker_coupling kBlend, docs/loop.md "Coupling"): the worker's answers replace the
// table model's drift and motions through a weight that moves at 1 / worker_blend_s, the worker's part interpolated
// between its answers, so that the force fed to the step never jumps; a worker that is not ready, rejected, stale or
// stalled fades out to the table and back in when it recovers; deterministic runs do not depend on the worker's
// timing. Real-time ticks are driven by hand on simulated time; no wall-clock threshold decides a pass.
#include <atomic>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "rt_core/loop/loop.h"
#include "rt_core/step.h"
#include "tests/rt_core/synthetic_hydro_db.h"
#include "tests/rt_core/test_ships.h"

namespace shipsim {
namespace {

constexpr double kDt = 0.01;

// A worker for these tests: its drift is a fixed vector times (1 + 0.1 sin(t)), its answers not ready for the
// calls in [not_ready_from, not_ready_to), NaN for the calls in [nan_from, nan_to); Hold() makes Compute wait until
// Release() (a stall decided by the test).
class BlendWorker final : public SeakeepingWorker {
 public:
  static Vector4d Drift(double t) { return Vector4d(-3e5, 2e5, 1e6, -4e7) * (1 + 0.1 * std::sin(t)); }
  void Compute(const WorkerSnapshot& s, WorkerResult* r) override {
    const int call = calls.fetch_add(1);
    if (held.load()) {
      waiting.store(true);
      while (held.load()) held.wait(true);
      waiting.store(false);
    }
    r->wave_forces = Drift(s.t_s);
    r->motions = {0.1, 0.2, 0.3, 0.01, 0.02, 0.003};
    if (call >= not_ready_from && call < not_ready_to) r->status = kWorkerNotReady;
    if (call >= nan_from && call < nan_to) r->wave_forces(0) = std::nan("");
    if (call >= runaway_from && call < runaway_to) r->wave_forces *= std::pow(4.0, call - runaway_from + 1);
  }
  void Hold() { held.store(true); }
  void Release() {
    held.store(false);
    held.notify_all();
  }
  int not_ready_from = 0, not_ready_to = 0, nan_from = 0, nan_to = 0;
  int runaway_from = 0, runaway_to = 0;  // x4 an answer from call runaway_from on: a diverging solver
  std::atomic<int> calls{0};
  std::atomic<bool> held{false}, waiting{false};
};

struct Fixture {
  ShipModel model = testing::Build(testing::Kvlcc2Params());
  ShipState initial;
  StepInput input;
  WaveEnvironment sea;
  // the table: a synthetic database whose drift differs from the worker's
  seakeeping::ReducedOrderSeakeeping rom = *seakeeping::ReducedOrderSeakeeping::Build(testing::SyntheticDb(
      {0, 4, 8}, 15, 0.2, 0.05, 2.5,
      [](double, double b, double w, int d) { return 2e4 * (d + 1) * std::cos(b) * w; },
      [](double, double b, double w, int d) { return std::polar(0.02 * (d + 1), b - w); }));
  Fixture() {
    initial.u_mps = 7.97;
    initial.rps = SelfPropulsionRps(model, initial.u_mps);
    input.rps_order = initial.rps;
    sea.height_m = 3, sea.period_s = 9, sea.direction_rad = 0.4;
  }
  LoopConfig Config(LoopMode mode) const {
    LoopConfig c;
    c.mode = mode;
    c.rate_hz = 100;
    c.speed = 0;
    c.worker_period_ticks = 10;
    c.worker_latency_ticks = 5;
    c.worker_coupling = WorkerCoupling::kBlend;
    c.worker_blend_s = 2.0;
    c.worker_max_age_s = 0.5;
    return c;
  }
};

// Ticks by hand (real time on simulated time stamps); waits for the worker to answer before each tick unless it is
// held, so that every answer arrives on the tick after its request: no timing in the outcome.
void Tick(Loop& loop, WorkerThread& wt, const BlendWorker& w, int n, std::vector<TickRecord>* rec) {
  for (int i = 0; i < n; ++i) {
    while (wt.in_flight() && !wt.ready() && !w.held.load()) std::this_thread::sleep_for(std::chrono::microseconds(20));
    loop.Tick(static_cast<int64_t>(loop.tick()) * loop.period_ns());
    loop.outbox().Update();
    rec->push_back(loop.outbox().front());
  }
}

// The largest tick-to-tick change of the applied wave force, relative to the worker's drift scale, allowed: the
// worker's own change over one interpolation tick plus the blend's (1 / 200 ticks of the table-worker gap) and the
// table's own, with a margin (measured: below 0.5 % of it).
double MaxJump(const std::vector<TickRecord>& rec, size_t from, int component) {
  double m = 0;
  for (size_t k = from + 1; k < rec.size(); ++k)
    m = std::max(m, std::abs(rec[k].wave_forces(component) - rec[k - 1].wave_forces(component)));
  return m;
}

GTEST_TEST(LoopBlendTest, TheWorkerFadesInFromTheTableWithoutStepsOnceItIsReady) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kRealTime), f.initial, f.input, f.sea);
  loop.AttachSeakeeping(&f.rom);
  BlendWorker w;
  w.not_ready_to = 3;  // warming up: its answers to requests 10, 20, 30 are not usable
  WorkerThread wt(&w);
  loop.AttachWorker(&wt);
  std::vector<TickRecord> rec{TickRecord{}};
  Tick(loop, wt, w, 600, &rec);
  // before the first usable answer (request 40, taken at tick 41, before its step): the table alone, flagged
  for (size_t k = 1; k <= 40; ++k) {
    ASSERT_EQ(rec[k].worker_weight, 0.0) << k;
    ASSERT_TRUE(rec[k].flags & kFlagWorkerDegraded) << k;
  }
  // then the weight rises by dt / blend_s per tick to 1 (200 ticks), never flagged again
  EXPECT_NEAR(rec[41].worker_weight, kDt / 2.0, 1e-12);
  EXPECT_NEAR(rec[140].worker_weight, 0.5, 1e-9);
  EXPECT_NEAR(rec[240].worker_weight, 1.0, 1e-9);
  EXPECT_EQ(rec[242].worker_weight, 1.0);
  EXPECT_EQ(rec[600].worker_weight, 1.0);
  for (size_t k = 41; k < rec.size(); ++k) ASSERT_FALSE(rec[k].flags & kFlagWorkerDegraded) << k;
  // at weight 1 the applied force is the worker's, interpolated between its answers: M ticks after an answer was
  // taken it is that answer
  const Vector4d a500 = BlendWorker::Drift(5.0);  // request at tick 500, taken at 501, reached at 511
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(rec[511].wave_forces(j), a500(j), 1e-9 * std::abs(a500(j))) << j;
  // no step anywhere: the per-tick change stays far below the drift's size (a switch would jump by the whole gap)
  for (int j = 0; j < 4; ++j) {
    const double gap = std::abs(BlendWorker::Drift(0.4)(j) - rec[40].wave_forces(j));
    ASSERT_GT(gap, 0.05 * std::abs(BlendWorker::Drift(0.4)(j))) << j;  // the table and the worker differ
    EXPECT_LT(MaxJump(rec, 1, j), 0.02 * gap) << j;
  }
  const LoopTelemetry t = loop.Telemetry();
  EXPECT_EQ(t.worker_degradations, 0u);
  EXPECT_EQ(t.worker_degraded_ticks, 40u);
  EXPECT_EQ(t.worker_weight, 1.0);
  // motions: the worker's at weight 1 (held constant by this worker)
  EXPECT_NEAR(rec[600].wave_motions[2], 0.3, 1e-12);
}

GTEST_TEST(LoopBlendTest, AStaleOrStalledWorkerFadesToTheTableAndBackWhenItRecovers) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kRealTime), f.initial, f.input, f.sea);
  loop.AttachSeakeeping(&f.rom);
  BlendWorker w;
  WorkerThread wt(&w);
  loop.AttachWorker(&wt);
  std::vector<TickRecord> rec{TickRecord{}};
  Tick(loop, wt, w, 399, &rec);  // fully coupled by tick 211
  ASSERT_EQ(rec[399].worker_weight, 1.0);
  // the worker stops answering: the request of tick 400 is held. Its last answer (request 390) is 0.5 s old when
  // tick 441 begins: from tick 442 on the loop fades to the table, flagged, counted once
  w.Hold();
  Tick(loop, wt, w, 401, &rec);
  EXPECT_FALSE(rec[441].flags & kFlagWorkerDegraded);
  EXPECT_TRUE(rec[442].flags & kFlagWorkerDegraded);
  EXPECT_NEAR(rec[442].worker_weight, 1.0 - kDt / 2.0, 1e-12);
  EXPECT_NEAR(rec[641].worker_weight, 0.0, 1e-9);
  EXPECT_EQ(rec[643].worker_weight, 0.0);
  EXPECT_TRUE(rec[800].flags & kFlagWorkerStalled);  // and, 1 s past its due tick, a stall
  EXPECT_EQ(loop.Telemetry().worker_degradations, 1u);
  // the fade: no step
  for (int j = 0; j < 4; ++j) EXPECT_LT(MaxJump(rec, 401, j), 0.02 * std::abs(BlendWorker::Drift(4.0)(j))) << j;
  // recovery: the held answer comes (late), then fresh ones: the weight climbs back
  w.Release();
  while (!wt.ready()) std::this_thread::sleep_for(std::chrono::microseconds(50));
  Tick(loop, wt, w, 400, &rec);
  // the held answer (request 400) is stale on arrival (4 s old): not a recovery; the next, request 810, is fresh
  EXPECT_TRUE(rec[801].flags & kFlagWorkerDegraded);
  EXPECT_FALSE(rec[811].flags & kFlagWorkerDegraded);
  EXPECT_EQ(rec[1200].worker_weight, 1.0);
  for (int j = 0; j < 4; ++j) EXPECT_LT(MaxJump(rec, 1, j), 0.02 * std::abs(BlendWorker::Drift(0)(j))) << j;
  const LoopTelemetry t = loop.Telemetry();
  EXPECT_EQ(t.worker_degradations, 1u);
  EXPECT_EQ(t.worker_degraded_ticks, 10u + (811u - 442u));  // and ticks 1 .. 10, before the first answer
}

GTEST_TEST(LoopBlendTest, ARejectedOrNotReadyAnswerFadesTheWorkerOutNotAStep) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kRealTime), f.initial, f.input, f.sea);
  loop.AttachSeakeeping(&f.rom);
  BlendWorker w;
  w.nan_from = 30, w.nan_to = 35;             // requests 310 .. 350: NaN
  w.not_ready_from = 50, w.not_ready_to = 70;  // requests 510 .. 700: a restart's warm-up
  WorkerThread wt(&w);
  loop.AttachWorker(&wt);
  std::vector<TickRecord> rec{TickRecord{}};
  Tick(loop, wt, w, 1200, &rec);
  const LoopTelemetry t = loop.Telemetry();
  EXPECT_EQ(t.worker_rejected_nonfinite, 5u);
  EXPECT_EQ(t.worker_degradations, 2u);
  EXPECT_TRUE(rec[311].flags & kFlagWorkerRejected);
  EXPECT_TRUE(rec[311].flags & kFlagWorkerDegraded);
  EXPECT_FALSE(rec[361].flags & kFlagWorkerDegraded);  // request 360 good again
  EXPECT_TRUE(rec[511].flags & kFlagWorkerDegraded);
  EXPECT_FALSE(rec[711].flags & kFlagWorkerDegraded);
  for (size_t k = 1; k < rec.size(); ++k)
    for (int j = 0; j < 4; ++j) ASSERT_TRUE(std::isfinite(rec[k].wave_forces(j))) << k;
  for (int j = 0; j < 4; ++j) EXPECT_LT(MaxJump(rec, 1, j), 0.02 * std::abs(BlendWorker::Drift(0)(j))) << j;
}

GTEST_TEST(LoopBlendTest, ARunawayAnswerBeyondTheBoundDropsTheWorkersShareAtOnce) {
  // x4 an answer from request 310: 4^n x 40 MN m in N_W crosses the KVLCC2's 2 W Lpp (about 2e12 N m) at n = 8,
  // request 380; the answers before it are accepted and blended in. The one beyond it is rejected, and the
  // worker's share goes at once: the next record is the table's drift alone, not the runaway fading out over 2 s.
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kRealTime), f.initial, f.input, f.sea);
  loop.AttachSeakeeping(&f.rom);
  BlendWorker w;
  w.runaway_from = 30, w.runaway_to = 1000;
  WorkerThread wt(&w);
  loop.AttachWorker(&wt);
  std::vector<TickRecord> rec{TickRecord{}};
  Tick(loop, wt, w, 500, &rec);
  const LoopTelemetry t = loop.Telemetry();
  const WorkerBounds b = WorkerBounds::For(f.model);
  ASSERT_LT(4e7 * std::pow(4.0, 7) * 1.1, b.moment_nm);
  ASSERT_GT(4e7 * std::pow(4.0, 8) * 0.9, b.moment_nm);
  EXPECT_EQ(t.worker_rejected_implausible, 12u);  // requests 380 .. 490
  EXPECT_FALSE(rec[380].flags & kFlagWorkerRejected);
  EXPECT_GT(rec[380].worker_weight, 0.99);
  EXPECT_TRUE(rec[381].flags & kFlagWorkerRejected);
  EXPECT_EQ(rec[381].worker_weight, 0.0);  // not 1 - 1/200
  // the table's drift alone from then on (the reduced-order model's, unchanged by the worker)
  for (size_t k = 381; k < rec.size(); ++k) {
    ASSERT_EQ(rec[k].worker_weight, 0.0) << k;
    ASSERT_LT(rec[k].wave_forces.cwiseAbs().maxCoeff(), 1e7) << k;
  }
  for (size_t k = 1; k < rec.size(); ++k) ASSERT_TRUE(std::isfinite(rec[k].wave_forces.sum())) << k;
}

// Deterministic mode: the history does not depend on the worker's timing (answers held for random times).
GTEST_TEST(LoopBlendTest, DeterministicBlendedRunsAreBitIdenticalWhateverTheWorkersTiming) {
  auto run = [](double jitter_ms) {
    Fixture f;
    LoopConfig c = f.Config(LoopMode::kDeterministic);
    c.max_ticks = 800;
    Loop loop(f.model, c, f.initial, f.input, f.sea);
    loop.AttachSeakeeping(&f.rom);
    BlendWorker w;
    w.not_ready_to = 4;
    WorkerThread wt(&w, jitter_ms);
    loop.AttachWorker(&wt);
    auto trace = std::make_unique<TraceQueue>();
    loop.AttachTrace(trace.get());
    std::atomic<bool> stop{false};
    SimulatedClock clock;
    loop.Run(clock, stop);
    std::vector<TickRecord> out;
    TickRecord r;
    while (trace->Pop(&r)) out.push_back(r);
    return out;
  };
  const auto a = run(0), b = run(3);
  ASSERT_EQ(a.size(), 801u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].x_m, b[k].x_m) << k;
    ASSERT_EQ(a[k].psi_rad, b[k].psi_rad) << k;
    ASSERT_EQ(a[k].wave_forces, b[k].wave_forces) << k;
    ASSERT_EQ(a[k].worker_weight, b[k].worker_weight) << k;
  }
  EXPECT_GT(a.back().worker_weight, 0.9);
}

// A reset starts the blend over: weight 0, the table alone, until the worker is usable again.
GTEST_TEST(LoopBlendTest, AResetStartsTheBlendOver) {
  Fixture f;
  Loop loop(f.model, f.Config(LoopMode::kRealTime), f.initial, f.input, f.sea);
  loop.AttachSeakeeping(&f.rom);
  BlendWorker w;
  WorkerThread wt(&w);
  loop.AttachWorker(&wt);
  std::vector<TickRecord> rec{TickRecord{}};
  Tick(loop, wt, w, 300, &rec);
  ASSERT_EQ(rec[300].worker_weight, 1.0);
  loop.inbox().Push(Command{CommandKind::kReset, CommandSource::kTest, 0, {}});
  Tick(loop, wt, w, 50, &rec);
  EXPECT_EQ(rec[301].worker_weight, 0.0);
  EXPECT_TRUE(rec[301].flags & kFlagWorkerDegraded);
  EXPECT_GT(rec[350].worker_weight, 0.0);  // request 10 after the reset answered at 11
}

}  // namespace
}  // namespace shipsim

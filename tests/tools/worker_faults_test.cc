// `shipsim run --worker-fault` (tools/session/worker_faults.h): the specs it takes and refuses, and what each fault
// lays over the answers of the worker underneath - on simulated time, answer by answer. The whole simulator with the
// live panel solver under these faults: tests/tools/worker_fault_test.sh.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "tools/session/worker_faults.h"

namespace shipsim::tools {
namespace {

// Answers (t, 2t, 3t, 4t) N, ready from t = 1 s on; counts its calls.
class Inner final : public SeakeepingWorker, public seakeeping::DisturbanceWaveSource {
 public:
  void Compute(const WorkerSnapshot& s, WorkerResult* r) override {
    calls.fetch_add(1);
    r->wave_forces = Vector4d(s.t_s, 2 * s.t_s, 3 * s.t_s, 4 * s.t_s);
    r->status = s.t_s < 1 ? kWorkerNotReady : 0u;
  }
  bool LatestDisturbance(seakeeping::DisturbanceGrid* out) const override {
    out->n = 3;
    return true;
  }
  std::atomic<int> calls{0};  // read by the test thread while a stalled Compute runs on another
};

WorkerSnapshot At(double t) {
  WorkerSnapshot s;
  s.t_s = t;
  return s;
}

WorkerFaultSpec Spec(const char* text) {
  auto f = ParseWorkerFault(text);
  EXPECT_TRUE(f) << text << ": " << (f ? "" : f.error());
  return f ? *f : WorkerFaultSpec{};
}

GTEST_TEST(WorkerFaultSpecTest, KindStartAndDurationInSecondsWithAnOptionalUnit) {
  WorkerFaultSpec f = Spec("throw@30:8");
  EXPECT_EQ(f.kind, InjectedFault::kThrow);
  EXPECT_EQ(f.start_s, 30);
  EXPECT_EQ(f.duration_s, 8);
  f = Spec("nan@12.5s");
  EXPECT_EQ(f.kind, InjectedFault::kNan);
  EXPECT_EQ(f.start_s, 12.5);
  EXPECT_EQ(f.duration_s, std::numeric_limits<double>::infinity());  // the rest of the run
  f = Spec("diverge@0");
  EXPECT_EQ(f.kind, InjectedFault::kDiverge);
  f = Spec("stall@40s:2.5s");
  EXPECT_EQ(f.kind, InjectedFault::kStall);
  EXPECT_EQ(f.duration_s, 2.5);
  EXPECT_EQ(f.text, "stall@40s:2.5s");
}

GTEST_TEST(WorkerFaultSpecTest, BadSpecsAreRefusedNamingWhatIsWrong) {
  const struct {
    const char* text;
    const char* why;
  } bad[] = {{"nan", "no '@START'"},
             {"fire@3", "unknown kind 'fire'"},
             {"nan@", "START '' is not a number"},
             {"nan@3x", "START '3x' is not a number"},
             {"nan@-1", "START '-1' is negative"},
             {"nan@inf", "START 'inf' is not a number"},
             {"throw@3:", "DURATION '' is not a number"},
             {"throw@3:0", "DURATION is zero"},
             {"stall@3", "a stall needs its DURATION"}};
  for (const auto& b : bad) {
    const auto f = ParseWorkerFault(b.text);
    ASSERT_FALSE(f) << b.text;
    EXPECT_NE(f.error().find(std::string("--worker-fault '") + b.text + "'"), std::string::npos) << f.error();
    EXPECT_NE(f.error().find(b.why), std::string::npos) << f.error();
  }
}

GTEST_TEST(FaultInjectingWorkerTest, NanAndRunawayAnswersAreLaidOverTheInnersInTheirWindowOnly) {
  Inner inner;
  FaultInjectingWorker w(&inner, {Spec("nan@2:1"), Spec("diverge@5:0.25")}, &inner);
  WorkerResult r;
  w.Compute(At(0.5), &r);  // before: the inner's answer untouched, its not-ready bit kept
  EXPECT_EQ(r.wave_forces, Vector4d(0.5, 1, 1.5, 2));
  EXPECT_EQ(r.status, kWorkerNotReady);
  w.Compute(At(2.0), &r);  // in [2, 3): NaN in Y_W, marked usable (a solver that believes it)
  EXPECT_TRUE(std::isnan(r.wave_forces(1)));
  EXPECT_EQ(r.wave_forces(0), 2.0);
  EXPECT_EQ(r.status & kWorkerNotReady, 0u);
  w.Compute(At(2.9), &r);
  EXPECT_TRUE(std::isnan(r.wave_forces(1)));
  w.Compute(At(3.0), &r);  // the window is half-open
  EXPECT_EQ(r.wave_forces, Vector4d(3, 6, 9, 12));
  // the runaway: 100 kN x 4^n (N x 100 m) over the inner's answer, n counted from the window's start
  for (int n = 0; n < 3; ++n) {
    const double t = 5.0 + 0.1 * n;
    w.Compute(At(t), &r);
    const double g = 1e5 * std::pow(4.0, n);
    EXPECT_DOUBLE_EQ(r.wave_forces(0), t + g) << n;
    EXPECT_DOUBLE_EQ(r.wave_forces(3), 4 * t + 100 * g) << n;
  }
  w.Compute(At(5.3), &r);
  EXPECT_EQ(r.wave_forces(0), 5.3);
  EXPECT_EQ(w.injected(), (std::vector<long>{2, 3}));
  EXPECT_EQ(inner.calls, 8);  // every snapshot reached the inner worker
  seakeeping::DisturbanceGrid g;
  EXPECT_TRUE(w.LatestDisturbance(&g));  // forwarded: WaveField keeps the live solver's waves
  EXPECT_EQ(g.n, 3);
  const nlohmann::json j = w.Report();
  EXPECT_EQ(j[0]["kind"], "nan");
  EXPECT_EQ(j[0]["injected"], 2);
  EXPECT_EQ(j[1]["spec"], "diverge@5:0.25");
  EXPECT_EQ(j[1]["duration_s"], 0.25);
}

GTEST_TEST(FaultInjectingWorkerTest, AThrowReplacesTheAnswerAndTheInnerNeverSeesTheSnapshot) {
  Inner inner;
  FaultInjectingWorker w(&inner, {Spec("throw@1:1")});
  WorkerResult r;
  w.Compute(At(0.9), &r);
  EXPECT_THROW(w.Compute(At(1.0), &r), std::runtime_error);
  EXPECT_THROW(w.Compute(At(1.5), &r), std::runtime_error);
  w.Compute(At(2.0), &r);
  EXPECT_EQ(inner.calls, 2);  // 0.9 and 2.0: a gap in its history, as a worker that died half-way would leave
  EXPECT_EQ(w.injected()[0], 2);
  seakeeping::DisturbanceGrid g;
  EXPECT_FALSE(w.LatestDisturbance(&g));  // no source given
  EXPECT_TRUE(w.Report()[0]["duration_s"] == 1.0);
}

GTEST_TEST(FaultInjectingWorkerTest, AStallHoldsOneSnapshotAndAStopEndsIt) {
  // a stall of an hour, ended by the stop flag (a SIGTERM) after the test has seen it start
  Inner inner;
  std::atomic<bool> stop{false};
  FaultInjectingWorker w(&inner, {Spec("stall@1:3600")}, nullptr, &stop);
  WorkerResult r;
  w.Compute(At(0.5), &r);
  std::atomic<bool> done{false};
  std::thread t([&] {
    WorkerResult q;
    w.Compute(At(1.0), &q);
    done.store(true);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(done.load());
  EXPECT_EQ(inner.calls, 1);  // held before the inner worker
  stop.store(true);
  t.join();
  EXPECT_EQ(inner.calls, 2);  // then answered as ever
  w.Compute(At(1.1), &r);     // once only
  EXPECT_EQ(w.injected()[0], 1);
}

}  // namespace
}  // namespace shipsim::tools

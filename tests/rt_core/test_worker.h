// A seakeeping worker for tests only (no production stub): its result is a deterministic function of the
// snapshot, and its run time is controllable (fixed delay plus optional random extra).
#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>

#include "rt_core/loop/worker.h"

namespace shipsim::testing {

class TestWorker final : public SeakeepingWorker {
 public:
  explicit TestWorker(double delay_ms = 0, double random_extra_ms = 0, uint64_t seed = 7)
      : delay_ms_(delay_ms), extra_ms_(random_extra_ms), rng_(seed) {}

  // Forces that depend on the snapshot (heading, speed, heel, time), large enough to change the trajectory.
  static Vector4d Forces(const WorkerSnapshot& s) {
    return Vector4d(-2e4 * (1 + std::cos(s.psi_rad)), 5e4 * std::sin(s.psi_rad + 0.1 * s.t_s),
                    2e5 * std::sin(0.05 * s.t_s) - 1e6 * s.phi_rad, 3e6 * std::sin(2 * s.psi_rad) * s.u_mps / 6);
  }

  void Compute(const WorkerSnapshot& s, WorkerResult* r) override {
    double ms = delay_ms_;
    if (extra_ms_ > 0) ms += std::uniform_real_distribution<double>(0, extra_ms_)(rng_);
    if (ms > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(ms));
    r->wave_forces = Forces(s);
    r->motions = {0, 0, 0.01 * s.waves.height_m, 0, 0, 0};
    calls.fetch_add(1, std::memory_order_relaxed);
  }
  // Written on the worker thread, read by the test thread while the worker may still be computing: atomic.
  std::atomic<int> calls{0};

 private:
  double delay_ms_, extra_ms_;
  std::mt19937_64 rng_;
};

}  // namespace shipsim::testing

namespace shipsim::testing {

// A seakeeping worker that misbehaves on purpose (tests only): its first `good_calls` answers are TestWorker's, then
// every answer has the fault. kStall blocks Compute (from call `good_calls` on) until Release(): a stall of any
// length, decided by the test, not by a timer.
enum class WorkerFault { kNanForce, kInfMotion, kDiverge, kImplausibleMotion, kThrow, kStall };

class FaultWorker final : public SeakeepingWorker {
 public:
  FaultWorker(WorkerFault fault, int good_calls) : fault_(fault), good_calls_(good_calls) {}
  ~FaultWorker() override { Release(); }

  void Compute(const WorkerSnapshot& s, WorkerResult* r) override {
    const int call = calls.fetch_add(1, std::memory_order_relaxed);
    r->wave_forces = TestWorker::Forces(s);
    r->motions = {0.1, 0.1, 0.2, 0.01, 0.01, 0.005};
    if (fault_ == WorkerFault::kDiverge) {
      // finite, growing without bound: x4 per answer from 1 MN (a runaway solver); plausible at first
      const double g = 1e6 * std::pow(4.0, call);
      r->wave_forces = Vector4d(g, -g, 0.1 * g, 100 * g);
      return;
    }
    if (call < good_calls_) return;
    switch (fault_) {
      case WorkerFault::kNanForce: r->wave_forces(1) = std::numeric_limits<double>::quiet_NaN(); break;
      case WorkerFault::kInfMotion: r->motions[3] = -std::numeric_limits<double>::infinity(); break;
      case WorkerFault::kImplausibleMotion: r->motions[2] = 1e4; break;  // a heave amplitude of 10 km
      case WorkerFault::kThrow: throw std::runtime_error("the panel solver's LU failed");
      case WorkerFault::kStall: {  // once: after Release() it answers at once
        if (released_.load()) break;
        stalled.store(true);
        while (!released_.load()) released_.wait(false);
        break;
      }
      case WorkerFault::kDiverge: break;
    }
  }
  void Release() {
    released_.store(true);
    released_.notify_all();
  }
  std::atomic<int> calls{0};
  std::atomic<bool> stalled{false};  // a stalled Compute has begun
  bool stalled_now() const { return stalled.load() && !released_.load(); }

 private:
  WorkerFault fault_;
  int good_calls_;
  std::atomic<bool> released_{false};
};

}  // namespace shipsim::testing

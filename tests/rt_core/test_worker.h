// A seakeeping worker for tests only (no production stub): its result is a deterministic function of the
// snapshot, and its run time is controllable (fixed delay plus optional random extra).
#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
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

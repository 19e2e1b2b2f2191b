// The seakeeping worker: every M ticks the loop hands a snapshot of the maneuvering state to a worker thread, which
// runs the expensive computation (the panel solver) and hands back wave forces, first-order motions and
// diagnostics. One request in flight at a time; hand-off by atomics, no locks, no allocation on the loop side.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <random>
#include <thread>

#include "rt_core/kinematics.h"
#include "rt_core/loop/command.h"
#include "rt_core/ship_model.h"

namespace shipsim {

// The ship's kinematics after the step of `tick`, and the sea state then.
struct WorkerSnapshot : Kinematics {
  uint64_t tick = 0;   // the tick after whose step the snapshot was taken
  WaveEnvironment waves;
};

struct WorkerResult {
  uint64_t request_tick = 0;
  Vector4d wave_forces = Vector4d::Zero();  // X_W, Y_W, K_W, N_W, body axes
  std::array<double, 6> motions{};          // first-order motion amplitudes: surge, sway, heave [m], roll, pitch, yaw [rad]
  double compute_time_s = 0;                // worker-side wall time of Compute()
  uint32_t status = 0;                      // worker-defined diagnostics bits; 0 = ok (bit 31: kWorkerThrew)
};

// Set in WorkerResult::status by the WorkerThread (never by a worker) when Compute threw: the exception is caught on
// the worker thread, the result's forces and motions are zeroed, and the loop rejects it
// (LoopTelemetry::worker_exceptions). The loop never sees the exception.
inline constexpr uint32_t kWorkerThrew = 1u << 31;
// Set by a worker whose answer is not usable yet or here (warming up after a start or a restart, calm water, a sea
// it was not built for). With LoopConfig::worker_coupling kBlend the loop then runs on the table model (the
// reduced-order seakeeping) and fades the worker out; the answer is still checked like any other. Ignored by kAdd.
inline constexpr uint32_t kWorkerNotReady = 1u << 30;
// Set by a worker that carries a history (a time-domain solution) when this answer's snapshot started it afresh:
// the first snapshot, a gap, a reset, a new sea, or after a divergence or an exception. Counted by the loop
// (LoopTelemetry::worker_restarts); with kWorkerNotReady while the new solution warms up.
inline constexpr uint32_t kWorkerRestarted = 1u << 29;
// Set by a worker that found its own solution diverging (beyond first order, or non-finite inside) and dropped it:
// the answer's forces and motions are zero, kWorkerNotReady is set, and the next snapshot restarts it. Counted by
// the loop (LoopTelemetry::worker_diverged); what the loop's own checks would reject is never sent.
inline constexpr uint32_t kWorkerDiverged = 1u << 28;

// Implemented by the seakeeping computation. Runs on the worker thread only; may allocate, take its time and throw
// (WorkerThread catches: kWorkerThrew). The loop checks every result before it applies it (Loop, docs/loop.md
// "Faults"): non-finite or physically implausible forces and motions are rejected and counted.
class SeakeepingWorker {
 public:
  virtual ~SeakeepingWorker() = default;
  virtual void Compute(const WorkerSnapshot& snapshot, WorkerResult* result) = 0;
};

// Owns the worker thread. The loop thread calls TrySubmit/TryTake/WaitTake; nothing else is shared.
class WorkerThread {
 public:
  // jitter_max_ms > 0: sleep a uniform random 0..jitter_max_ms before delivering each result (for tests of
  // determinism under worker timing). The random sequence is seeded, but its effect on timing is not
  // reproducible, which is the point.
  explicit WorkerThread(SeakeepingWorker* worker, double jitter_max_ms = 0, uint64_t seed = 1);
  ~WorkerThread();
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;

  // False if a request is still in flight (nothing is queued).
  bool TrySubmit(const WorkerSnapshot& s) noexcept;
  // True and the result if the in-flight request has been answered; never blocks.
  bool TryTake(WorkerResult* out) noexcept;
  // Blocks until the in-flight request is answered (deterministic mode only). False if nothing is in flight, or if
  // `stop` became true while waiting (then the request stays in flight: a worker stalled for good cannot hold the
  // loop past a stop request; nothing is applied, so a stopped deterministic run is a prefix of the full one).
  bool WaitTake(WorkerResult* out, const std::atomic<bool>* stop = nullptr) noexcept;
  bool in_flight() const noexcept { return phase_.load(std::memory_order_acquire) != kIdle; }
  bool ready() const noexcept { return phase_.load(std::memory_order_acquire) == kDone; }

 private:
  enum : int { kIdle = 0, kRequested = 1, kDone = 2, kQuit = 3 };
  void Main();
  SeakeepingWorker* worker_;
  double jitter_max_ms_;
  std::mt19937_64 rng_;
  WorkerSnapshot request_;
  WorkerResult result_;
  std::atomic<int> phase_{kIdle};
  std::thread thread_;
};

}  // namespace shipsim

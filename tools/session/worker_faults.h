// Faults put into the seakeeping worker on purpose (`shipsim run --worker-fault KIND@START[:DURATION]`): a drill for
// what the loop, the consoles and an autopilot under test do when the live panel solver fails, without waiting for it
// to fail by itself. The real worker runs underneath; the fault is laid over its answers at the SeakeepingWorker
// interface (the seam the loop sees), so that the loop's own checks, counters and fallbacks are what is exercised:
//   nan      its answers carry a NaN in Y_W, marked usable (a solver that believes a broken answer): the loop
//            rejects them (worker_rejected_nonfinite) and runs on the table model;
//   diverge  its answers carry a runaway part, x4 per answer from 100 kN (X, Y), 100 kN m (K), 10 MN m (N), marked
//            usable: the loop applies them until they cross the ship's plausibility bound, then rejects them
//            (worker_rejected_implausible);
//   throw    Compute throws instead of answering (the worker never sees the snapshot: its history has a gap, and a
//            gap beyond the live solver's restart_gap_s restarts it): worker_exceptions;
//   stall    the first snapshot at or after START blocks its Compute for DURATION seconds of wall time (a worker
//            descheduled or swapped out), then it answers: real-time mode counts worker_stalls and runs on the table,
//            deterministic mode waits (by design: its results do not depend on timing). A stop request ends it;
//            a stall that outlasts the run holds the process's exit until it ends, as a real stalled Compute would
//            (the WorkerThread waits for the request in flight).
// START and DURATION of nan, diverge and throw are simulated time (the snapshot's t_s): the same faults at the same
// ticks on a rerun, in either mode; DURATION defaults to the rest of the run. The live solver's own faults - a
// solution it finds diverging (worker_diverged), no answer near tau = 1/4 - need no injection: they are its own.
#pragma once

#include <atomic>
#include <expected>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rt_core/loop/worker.h"
#include "rt_core/seakeeping/disturbance_field.h"

namespace shipsim::tools {

enum class InjectedFault { kNan, kDiverge, kThrow, kStall };

struct WorkerFaultSpec {
  InjectedFault kind = InjectedFault::kNan;
  double start_s = 0;
  double duration_s = 0;  // +inf: the rest of the run (not allowed for stall)
  std::string text;       // as given
};

// "nan@30", "throw@30:8", "diverge@120", "stall@40:3" (seconds; a unit "s" may follow each number). Errors name the
// part that is wrong and what is accepted.
std::expected<WorkerFaultSpec, std::string> ParseWorkerFault(std::string_view text);

class FaultInjectingWorker final : public SeakeepingWorker, public seakeeping::DisturbanceWaveSource {
 public:
  // `inner` answers underneath (not owned); `disturbance`, if any, is forwarded (the live solver's WaveField part);
  // `stop` ends a stall early (a SIGTERM: the WorkerThread waits for the request in flight before it quits).
  FaultInjectingWorker(SeakeepingWorker* inner, std::vector<WorkerFaultSpec> faults,
                       const seakeeping::DisturbanceWaveSource* disturbance = nullptr,
                       const std::atomic<bool>* stop = nullptr);

  void Compute(const WorkerSnapshot& snapshot, WorkerResult* result) override;
  bool LatestDisturbance(seakeeping::DisturbanceGrid* out) const override;

  // Answers each fault was laid over (written on the worker thread: read after it has stopped).
  const std::vector<long>& injected() const { return injected_; }
  // {"spec", "kind", "start_s", "duration_s", "injected"} per fault, for the run's JSON.
  nlohmann::json Report() const;

 private:
  SeakeepingWorker* inner_;
  std::vector<WorkerFaultSpec> faults_;
  const seakeeping::DisturbanceWaveSource* disturbance_;
  const std::atomic<bool>* stop_;
  std::vector<long> injected_;
  std::vector<bool> stalled_;
};

}  // namespace shipsim::tools

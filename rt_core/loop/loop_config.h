// How a Loop runs: its rate, mode, pacing, the seakeeping worker's schedule and the order watchdog. Plain data: a
// scenario file's `loop:` section fills it (config/), the command line overrides fields (tools/), the Loop takes it
// as it is.
#pragma once

#include <cstdint>

namespace shipsim {

enum class LoopMode { kRealTime, kDeterministic };

// What the loop does when the rudder orders of a watched producer (an inbox attached with `watchdog = true`, e.g.
// a helm on CAN) stop.
enum class WatchdogPolicy { kHoldLast, kMidships };

// How the worker's wave forces combine with the reduced-order (table) model's (docs/loop.md, "Coupling"):
//  - kAdd: the worker's result, zero-order held between results, is added to the table model's drift (a worker
//    computing something the tables do not have);
//  - kBlend: the worker computes the same thing as the table model (the panel solver's mean drift and first-order
//    motions, live_worker.h), better: the applied value is (1 - w) table + w worker, with the worker's results
//    interpolated linearly between arrivals and the weight w moving at 1 / worker_blend_s towards 1 while the
//    worker's answers are usable and fresh, towards 0 (the table alone) while they are not.
enum class WorkerCoupling { kAdd, kBlend };

struct LoopConfig {
  double rate_hz = 100.0;
  LoopMode mode = LoopMode::kRealTime;
  double speed = 1.0;               // multiple of real time for the pacing; 0 = as fast as possible
  uint64_t max_ticks = 0;           // 0 = until stopped
  int worker_period_ticks = 10;     // M: a request every M ticks
  int worker_latency_ticks = 5;     // L: deterministic application delay, 1 <= L <= M
  WorkerCoupling worker_coupling = WorkerCoupling::kAdd;
  // kBlend: the time the weight takes from 0 to 1 (or back), s of simulated time, > 0
  double worker_blend_s = 10.0;
  // kBlend: an answer whose snapshot is older than this (simulated time) is stale: the loop fades to the table
  double worker_max_age_s = 1.0;
  // rudder-order watchdog over the watched inboxes: 0 = off. Counted from the start of the run, so that a helm
  // that never speaks trips it too.
  double rudder_watchdog_s = 0;
  WatchdogPolicy watchdog_policy = WatchdogPolicy::kHoldLast;
  // Real-time mode: wake this long before each deadline, warm the tick's data and code (a step on a scratch copy
  // of the state, a clock read), then sleep to the deadline itself; 0 = off. The wake latency is still measured
  // after the sleep to the deadline (docs/realtime.md, "Why the loop woke later than cyclictest").
  int64_t prewake_ns = 0;
  // Real-time mode: sleep only to this long before each deadline and busy-wait (Clock::SpinUntilNs) the rest, so
  // that the tick starts at the deadline itself whenever the sleep's wake-up was less late than this; 0 = off,
  // ignored when not shorter than a period. Costs up to spin_ns of CPU per period (docs/realtime.md, "The spin").
  int64_t spin_ns = 0;
};

}  // namespace shipsim

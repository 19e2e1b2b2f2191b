// What the loop publishes: one record per tick (state, orders, waves, flags) and its running telemetry. The
// consumers (CAN node, DDS bridge, trace writer, status line) include this header, not loop.h.
#pragma once

#include <array>
#include <cstdint>

#include "rt_core/kinematics.h"
#include "rt_core/ship_model.h"
#include "rt_core/ship_state.h"
#include "rt_core/waves.h"

namespace shipsim {

// Status flags carried with every tick record.
enum TickFlags : uint32_t {
  kFlagWorkerLate = 1u << 0,        // the last applied worker result was late (real-time mode)
  kFlagNonFinite = 1u << 1,         // the last step was rejected as non-finite
  kFlagRudderWatchdog = 1u << 2,    // no valid rudder order from a watched producer within the watchdog time
  kFlagPaused = 1u << 3,            // an instructor paused the simulation
  kFlagRudderProgram = 1u << 4,     // a scenario maneuver owns the rudder: other producers' rudder orders are
                                    // overridden (and counted, LoopTelemetry::rudder_orders_overridden)
  kFlagWorkerRejected = 1u << 5,    // the last worker result was rejected (threw, non-finite, implausible): the
                                    // worker's share of the wave forces is zero; cleared by the next accepted one
  kFlagWorkerStalled = 1u << 6,     // real-time mode: the request in flight is overdue by kWorkerStallS or more
  kFlagWorkerDegraded = 1u << 7,    // blended coupling: the worker's answers are not usable or not fresh, the loop
                                    // fades to (or runs on) the table model (TickRecord::worker_weight < 1)
};

// One tick's state as published (outbox, trace): the ship's kinematics and the tick's inputs.
struct TickRecord : Kinematics {
  uint64_t tick = 0;                // ticks completed; t_s = tick * dt
  double rudder_order_rad = 0, rps_order = 0;
  // X_W, Y_W, K_W, N_W fed to Step: additive coupling, the reduced-order drift (if attached) + the worker's, as
  // computed after this tick's step for the next one; blended coupling (LoopConfig::worker_coupling), the blend fed
  // to this tick's own step (the next one's depends on the answers the next tick takes)
  Vector4d wave_forces = Vector4d::Zero();
  // first-order wave motions of the reduced-order seakeeping at the body origin, maneuvering body axes (reported,
  // not fed back): surge, sway (+ stbd), heave (+ down) [m], roll (+ stbd down), pitch (+ bow up), yaw (+ bow to
  // stbd) [rad]; zero without a database attached
  std::array<double, 6> wave_motions{};
  WaveEnvironment waves;            // the sea state last set (during a ramp: the new one)
  double wave_ramp = 1;             // the amplitude factor of `waves` (ramping in: 0 -> 1)
  double worker_weight = 0;         // blended coupling: w of (1 - w) table + w worker in wave_forces and motions
  uint32_t flags = 0;
  double wall_utc_s = 0;            // CLOCK_REALTIME when the tick ended: not part of the simulation (end-to-end
                                    // latency measurements); the trace does not contain it
};

struct LoopTelemetry {
  uint64_t ticks = 0;
  uint64_t overruns = 0;              // periods skipped because the loop woke or finished too late
  uint64_t worker_requests = 0, worker_results = 0, worker_late = 0, worker_busy_skips = 0;
  uint64_t commands_applied = 0, script_events_applied = 0;
  uint64_t commands_dropped = 0;      // commands lost because the loop's pending buffer was full
  uint64_t commands_late = 0;         // commands applied after the tick they were stamped for (arrived late)
  uint64_t watchdog_trips = 0;        // times the rudder watchdog fired
  uint64_t rudder_orders_overridden = 0;  // rudder orders (CAN, DDS, script) a scenario maneuver overrode
  uint64_t resets = 0;
  bool paused = false;
  uint64_t trace_dropped = 0;         // real-time mode: trace records lost to a full trace queue
  int64_t tick_compute_ns_p50 = 0, tick_compute_ns_p99 = 0, tick_compute_ns_p999 = 0, tick_compute_ns_max = 0;
  int64_t wake_latency_ns_p50 = 0, wake_latency_ns_p99 = 0, wake_latency_ns_p999 = 0, wake_latency_ns_max = 0;
  int64_t worker_latency_ns_p50 = 0, worker_latency_ns_p99 = 0, worker_latency_ns_max = 0;  // request -> applied
  uint64_t worker_lateness_ticks_max = 0;
  // worker faults (docs/loop.md, "Faults"): results rejected, not applied (the worker's forces go to zero) because
  // they held a NaN or Inf, or a magnitude beyond the ship's plausibility bound (Loop::WorkerBounds), or because
  // Compute threw (caught on the worker thread); requests still unanswered kWorkerStallS of simulated time after
  // their due tick (real-time mode; counted once per request)
  uint64_t worker_rejected_nonfinite = 0, worker_rejected_implausible = 0, worker_exceptions = 0;
  uint64_t worker_stalls = 0;
  // blended coupling (LoopConfig::worker_coupling): times the loop began to fade from the worker to the table,
  // and ticks spent with the worker's answers unusable or stale (fading out or on the table alone)
  uint64_t worker_degradations = 0, worker_degraded_ticks = 0;
  double worker_weight = 0;           // its current weight
  // what the worker said of its own answers (loop/worker.h status bits; counted as they are taken): answers not
  // usable (kWorkerNotReady: warming up, a sea or a speed it has no answer for, a dropped solution), restarts of its
  // solution (kWorkerRestarted), solutions it found diverging and dropped (kWorkerDiverged)
  uint64_t worker_not_ready = 0, worker_restarts = 0, worker_diverged = 0;
  // reduced-order seakeeping: ticks whose forward speed was outside the database's (clamped), sea-state
  // frequencies outside its frequency range (clamped; counted once per sea state set)
  uint64_t seakeeping_speed_clamps = 0, seakeeping_frequency_clamps = 0;
  StepCounters step;
};

}  // namespace shipsim

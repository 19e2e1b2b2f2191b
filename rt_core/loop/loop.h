// The fixed-rate loop: inputs from a lock-free inbox and a timed script, the latest seakeeping result, one RK4
// step, the state to a lock-free outbox, timing telemetry. Two modes share every line but the clock:
//  - real time: absolute deadlines; a missed period is skipped and counted, never caught up in a burst; a worker
//    result is applied on the first tick after it arrives, its lateness counted; a stalled worker never stalls the
//    loop;
//  - deterministic: simulated time; the result requested at tick k is applied at tick k + L exactly, waiting for
//    the worker if needed, so that the state history is bit-identical whatever the worker's timing.
// Everything Tick() calls is allocation-, lock- and exception-free (tests/rt_core/loop_no_alloc_test.cc).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "rt_core/loop/clock.h"
#include "rt_core/loop/command.h"
#include "rt_core/loop/histogram.h"
#include "rt_core/loop/inbox.h"
#include "rt_core/loop/loop_config.h"
#include "rt_core/loop/mailbox.h"
#include "rt_core/loop/records.h"
#include "rt_core/loop/worker.h"
#include "rt_core/rudder_program.h"
#include "rt_core/sea_state.h"
#include "rt_core/seakeeping/reduced_order.h"
#include "rt_core/ship_model.h"
#include "rt_core/ship_state.h"

namespace shipsim {

inline constexpr size_t kTraceCapacity = 1 << 16;
inline constexpr size_t kMaxInboxes = 4;
inline constexpr size_t kPendingCapacity = 512;
// Commands taken ahead of their time occupy at most this many pending slots; the rest of a feed ahead of time (a
// long CAN replay, a script) waits in its own inbox, which holds its producer back, so that nothing is dropped and
// the other half of the slots stays free for commands due now.
inline constexpr size_t kPendingAheadMax = kPendingCapacity / 2;
using TraceQueue = SpscQueue<TickRecord, kTraceCapacity>;
// A request unanswered this long (simulated time) after its due tick k + L is a stall (real-time mode).
inline constexpr double kWorkerStallS = 1.0;
// The plausibility bound of a worker result, in multiples of the ship's weight W = rho g displacement (forces) and
// of W * Lpp (moments); see WorkerBounds.
inline constexpr double kWorkerForceBoundWeights = 2.0;

// What a worker result may hold before the loop calls it absurd and rejects it. A wave force on a ship cannot
// exceed the Froude-Krylov pressure of the wave over its lateral area, rho g (H/2) Lpp T, which relative to the
// weight rho g Cb Lpp B T is H / (2 Cb B): about 1 for the S-175 (Cb 0.57, B 25.4 m) in the 30 m wave the
// instructor validation allows, less for bigger ships (and much less in fact: pressure decays with depth and the
// phases along the hull cancel). So |X|, |Y| <= 2 W and |K|, |N| <= 2 W Lpp never reject a physical answer, and a
// diverging solver (exponential growth) crosses them within a few of its periods. Motions: an amplitude beyond one
// ship length, or an angle beyond 90 degrees (capsized), is no first-order motion.
// The roll moment has a tighter bound of its own in a model with roll: W Lpp is a thousand times the roll moment
// the ship can stand (W GM with the S-175's GM of 1 m), so a diverging K would capsize the MMG long before it
// crossed 2 W Lpp (it did: docs/live_coupling.md). |K| <= W GM sin 30 deg, the steady moment that heels the ship
// 30 degrees on its initial stability - past the angle where an intact ship's righting lever is asked to peak (IMO
// 2008 IS Code, 2.2.3: at least 25 degrees) and far past any mean wave moment (second order in the wave height:
// for the S-175 in the H 3.5 m validation waves about a tenth of it).
inline constexpr double kWorkerRollBoundHeelRad = std::numbers::pi / 6;
struct WorkerBounds {
  double force_n = 0, moment_nm = 0, roll_moment_nm = 0, translation_m = 0, angle_rad = 0;
  static WorkerBounds For(const ShipModel& model) noexcept;
};
enum class WorkerVerdict { kAccepted, kThrew, kNonFinite, kImplausible };
WorkerVerdict CheckWorkerResult(const WorkerResult& r, const WorkerBounds& b) noexcept;

class Loop {
 public:
  Loop(const ShipModel& model, const LoopConfig& config, const ShipState& initial, const StepInput& initial_input,
       const WaveEnvironment& initial_waves);

  // Set-up, before Run(): these may allocate.
  // A further producer (CAN, DDS); at most kMaxInboxes - 1. `watchdog`: its rudder orders feed the rudder-order
  // watchdog (LoopConfig::rudder_watchdog_s), e.g. a helm on a bus that may fall silent. Without a watched inbox
  // the watchdog is off.
  bool AttachInbox(CommandInbox* inbox, bool watchdog = false);
  void SetManeuverProgram(const ManeuverSpec& spec);    // zig-zag or turn driven from the heading each tick
  void AttachWorker(WorkerThread* worker) { worker_ = worker; }
  void AttachTrace(TraceQueue* trace) { trace_ = trace; }
  // The reduced-order seakeeping (rt_core/seakeeping/reduced_order.h) of the ship, built from its database; it must
  // outlive the loop. Attached, every tick adds its mean drift of the current sea state to the wave forces fed to
  // Step (on top of the worker's zero-order-held result) and reports the first-order motions (TickRecord::
  // wave_motions). nullptr (the default) is the loop without a database, bit for bit. A sea state set live (kWaves)
  // ramps in over RampDuration (3 periods; raised cosine, the old sea ramping out); the initial sea (the
  // constructor's, and after a reset) is there from t = 0, unramped. Allocates (the prepared tables).
  void AttachSeakeeping(const seakeeping::ReducedOrderSeakeeping* rom);
  bool AttachOutbox(TripleBuffer<TickRecord>* out);    // a further state consumer (CAN, DDS): one reader each
  bool AttachTelemetryOut(TripleBuffer<LoopTelemetry>* out);  // a further telemetry consumer (DDS)
  // Incremented and notified after every tick, so that a publisher thread can sleep on it (std::atomic::wait)
  // instead of polling: it wakes within microseconds of the tick. The notify is a non-blocking futex wake.
  void AttachTickNotifier(std::atomic<uint32_t>* n) { tick_notifier_ = n; }

  CommandInbox& inbox() { return inbox_; }             // the loop's own: the scenario script, tests
  TripleBuffer<TickRecord>& outbox() { return outbox_; }
  TripleBuffer<LoopTelemetry>& telemetry_out() { return telemetry_out_; }

  // Runs until max_ticks or `stop`; returns at a tick boundary. Real-time mode: `clock` gives the deadlines
  // (MonotonicClock; a SimulatedClock in tests). Deterministic mode: simulated time, `clock` is not used.
  void Run(Clock& clock, const std::atomic<bool>& stop) noexcept;
  // One tick at `now_ns` (exposed for tests).
  void Tick(int64_t now_ns) noexcept;

  const ShipState& state() const { return state_; }
  uint64_t tick() const { return tick_; }          // loop ticks (go on while paused)
  uint64_t sim_ticks() const { return sim_ticks_; }  // simulated steps since the start or the last reset
  double dt_s() const { return dt_s_; }
  int64_t period_ns() const { return period_ns_; }
  LoopTelemetry Telemetry() const noexcept;  // the current figures
  const LoopConfig& config() const { return config_; }
  // The maneuver program (SetManeuverProgram), for its executes after a run; null without one.
  const RudderProgram* program() const { return program_ ? &*program_ : nullptr; }

 private:
  void TakeCommands() noexcept;
  void Apply(const Command& c) noexcept;
  void Reset() noexcept;
  void PublishTelemetry() noexcept;
  void WarmUp(Clock& clock) noexcept;
  void ApplyResult(const WorkerResult& r, int64_t now_ns) noexcept;
  TickRecord Record() const noexcept;
  void SetSea(const WaveEnvironment& w, bool ramp) noexcept;
  void EvaluateSeakeeping() noexcept;
  void UpdateBlend() noexcept;  // kBlend, before the step: the weight and the wave forces fed to it
  double BlendFraction() const noexcept;
  void BlendMotions() noexcept;  // of the interpolation from blend_from_ to blend_to_ at sim_ticks_

  const ShipModel& model_;
  LoopConfig config_;
  double dt_s_;
  int64_t period_ns_;
  ShipState state_;
  StepInput input_;
  WaveEnvironment waves_;
  const ShipState initial_state_;
  const StepInput initial_input_;
  const WaveEnvironment initial_waves_;
  uint64_t tick_ = 0;
  uint64_t sim_ticks_ = 0;
  bool paused_ = false;
  bool discard_pending_ = false;       // a reset happened while a worker request was in flight
  uint64_t resets_ = 0;
  std::optional<ManeuverSpec> program_spec_;

  std::array<CommandInbox*, kMaxInboxes> inboxes_{};
  size_t n_inboxes_ = 0;
  struct PendingCommand {
    TimedCommand timed;
    bool watched = false;  // from an inbox that feeds the watchdog
    uint8_t inbox = 0;     // which inbox: commands of the same time are applied in the inboxes' attach order
  };
  std::array<bool, kMaxInboxes> inbox_watched_{};
  bool has_watched_inbox_ = false;     // the watchdog runs only over watched inboxes
  std::array<PendingCommand, kPendingCapacity> pending_cmds_{};  // taken but not yet due, sorted by t_s
  size_t n_pending_ = 0;
  std::optional<RudderProgram> program_;
  const std::atomic<bool>* stop_ = nullptr;
  std::atomic<uint32_t>* tick_notifier_ = nullptr;
  std::array<TripleBuffer<TickRecord>*, kMaxInboxes> outboxes_{};
  size_t n_outboxes_ = 0;
  std::array<TripleBuffer<LoopTelemetry>*, kMaxInboxes> telemetry_outs_{};
  size_t n_telemetry_outs_ = 0;
  double last_watched_rudder_t_s_ = 0;
  bool watchdog_tripped_ = false;

  WorkerThread* worker_ = nullptr;
  bool pending_ = false;               // a request is in flight
  uint64_t pending_tick_ = 0;
  int64_t pending_sent_ns_ = 0;
  // Deterministic mode with L == M: the answer to request k is due at the start of tick k + L, just after request
  // k + M is to be made; it is taken then (waited for as it would be a moment later) and held here until its tick,
  // so that request k + M is not skipped as busy.
  WorkerResult due_;
  bool have_due_ = false;
  uint64_t due_tick_ = 0;
  int64_t due_sent_ns_ = 0;
  bool last_result_late_ = false;
  bool last_result_rejected_ = false;
  bool stall_counted_ = false;         // the request in flight has been counted as a stall
  bool stalled_ = false;               // ... and is still unanswered
  WorkerBounds bounds_;
  TraceQueue* trace_ = nullptr;

  // reduced-order seakeeping: the sea going out [0] and the current one [1] (both components and prepared tables)
  const seakeeping::ReducedOrderSeakeeping* rom_ = nullptr;
  std::unique_ptr<SeaState> sea_[2];
  seakeeping::PreparedSea prepared_[2];
  double ramp_t0_s_ = 0, ramp_duration_s_ = 0;
  double ramp_ = 1;                    // amplitude factor of sea_[1] this tick
  double out_scale_ = 0;               // amplitude of sea_[0] when its ramp-out began (it goes as out_scale_ (1 - ramp_))
  bool wave_trough_ = false;           // a wave trough passed the body origin in the last step
  Vector4d rom_drift_ = Vector4d::Zero();
  Vector4d worker_forces_ = Vector4d::Zero();  // the worker's last result (zero-order hold)
  std::array<double, 6> wave_motions_{};
  std::array<double, 6> rom_motions_{};  // the reduced-order model's alone
  // blended coupling (LoopConfig::worker_coupling kBlend): the worker's forces and motions interpolated linearly
  // from their value when the last usable result arrived (blend_from_) to that result (blend_to_) over M ticks
  Vector4d blend_from_ = Vector4d::Zero(), blend_to_ = Vector4d::Zero();
  std::array<double, 6> motions_from_{}, motions_to_{};
  uint64_t blend_t0_ticks_ = 0;          // sim tick when the interpolation to blend_to_ began
  uint64_t held_snapshot_tick_ = 0;      // the request tick of blend_to_
  bool worker_usable_ = false;           // the last result was accepted and ready
  bool blend_target_ = false;            // ... and fresh: the weight moves towards 1
  double weight_ = 0;
  uint64_t degradations_ = 0, degraded_ticks_ = 0;
  double trough_phase_prev_ = 0;       // the maneuver program's wave-trough execute: the last midship phase
  double eta_prev_ = 0, eta_prev2_ = 0; // ... irregular: the last two elevations at the body origin
  uint64_t trough_evaluations_ = 0;
  uint64_t speed_clamps_ = 0, frequency_clamps_ = 0;

  CommandInbox inbox_;
  TripleBuffer<TickRecord> outbox_;
  TripleBuffer<LoopTelemetry> telemetry_out_;

  uint64_t overruns_ = 0, worker_requests_ = 0, worker_results_ = 0, worker_late_ = 0, worker_busy_skips_ = 0;
  uint64_t commands_applied_ = 0, script_applied_ = 0, commands_dropped_ = 0, trace_dropped_ = 0, lateness_max_ = 0;
  uint64_t commands_late_ = 0, watchdog_trips_ = 0, rudder_overridden_ = 0;
  uint64_t worker_nonfinite_ = 0, worker_implausible_ = 0, worker_exceptions_ = 0, worker_stalls_ = 0;
  uint64_t worker_not_ready_ = 0, worker_restarts_ = 0, worker_diverged_ = 0;
  LatencyHistogram compute_, wake_, worker_latency_;
  MonotonicClock wall_;                // compute time is always measured on the real clock
};

}  // namespace shipsim

#include "rt_core/loop/loop.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>
#include <ctime>

#include "rt_core/step.h"

namespace shipsim {

Loop::Loop(const ShipModel& model, const LoopConfig& config, const ShipState& initial, const StepInput& initial_input,
           const WaveEnvironment& initial_waves)
    : model_(model),
      config_(config),
      dt_s_(1.0 / config.rate_hz),
      period_ns_(static_cast<int64_t>(std::llround(1e9 / config.rate_hz))),
      state_(initial),
      input_(initial_input),
      waves_(initial_waves),
      initial_state_(initial),
      initial_input_(initial_input),
      initial_waves_(initial_waves) {
  bounds_ = WorkerBounds::For(model);
  inboxes_[n_inboxes_++] = &inbox_;
  config_.worker_period_ticks = std::max(1, config_.worker_period_ticks);
  config_.worker_latency_ticks = std::clamp(config_.worker_latency_ticks, 1, config_.worker_period_ticks);
  // the loader refuses these; a fade shorter than a tick is a switch
  if (!(config_.worker_blend_s >= dt_s_)) config_.worker_blend_s = dt_s_;
  if (!(config_.worker_max_age_s >= 0)) config_.worker_max_age_s = 0;
}

WorkerBounds WorkerBounds::For(const ShipModel& model) noexcept {
  WorkerBounds b;
  b.force_n = kWorkerForceBoundWeights * model.weight_N;
  b.moment_nm = kWorkerForceBoundWeights * model.weight_N * model.lpp_m();
  const double gm_m = model.params.particulars.gm_m;
  b.roll_moment_nm = model.has_roll && gm_m > 0
                         ? std::min(b.moment_nm, model.weight_N * gm_m * std::sin(kWorkerRollBoundHeelRad))
                         : b.moment_nm;
  b.translation_m = model.lpp_m();
  b.angle_rad = std::numbers::pi / 2;
  return b;
}

WorkerVerdict CheckWorkerResult(const WorkerResult& r, const WorkerBounds& b) noexcept {
  if (r.status & kWorkerThrew) return WorkerVerdict::kThrew;
  bool finite = true;
  for (int i = 0; i < 4; ++i) finite = finite && std::isfinite(r.wave_forces(i));
  for (const double m : r.motions) finite = finite && std::isfinite(m);
  if (!finite) return WorkerVerdict::kNonFinite;
  const double f = std::max(std::abs(r.wave_forces(0)), std::abs(r.wave_forces(1)));
  const bool m_out = std::abs(r.wave_forces(2)) > b.roll_moment_nm || std::abs(r.wave_forces(3)) > b.moment_nm;
  double tr = 0, an = 0;
  for (size_t i = 0; i < 3; ++i) tr = std::max(tr, std::abs(r.motions[i]));
  for (size_t i = 3; i < 6; ++i) an = std::max(an, std::abs(r.motions[i]));
  if (f > b.force_n || m_out || tr > b.translation_m || an > b.angle_rad) return WorkerVerdict::kImplausible;
  return WorkerVerdict::kAccepted;
}

bool Loop::AttachInbox(CommandInbox* inbox, bool watchdog) {
  if (n_inboxes_ == kMaxInboxes) return false;
  inbox_watched_[n_inboxes_] = watchdog;
  has_watched_inbox_ = has_watched_inbox_ || watchdog;
  inboxes_[n_inboxes_++] = inbox;
  return true;
}

bool Loop::AttachOutbox(TripleBuffer<TickRecord>* out) {
  if (n_outboxes_ == outboxes_.size()) return false;
  outboxes_[n_outboxes_++] = out;
  return true;
}

void Loop::TakeCommands() noexcept {
  const double now = state_.t_s + 1e-9;
  for (size_t i = 0; i < n_inboxes_; ++i) {
    CommandInbox* in = inboxes_[i];
    if (config_.mode == LoopMode::kDeterministic) {
      // every command due now must have been pushed before we look: wait for the producer's watermark
      while (in->watermark() < now && !(stop_ && stop_->load(std::memory_order_relaxed))) std::this_thread::yield();
    }
    TimedCommand c;
    while (const TimedCommand* next = in->Front()) {
      // a command not yet due stays in its inbox while the slots for commands ahead of time are taken: a feed far
      // ahead (a replayed hour of helm orders) is held back there instead of overflowing the pending buffer
      if (next->t_s > now && n_pending_ >= kPendingAheadMax) break;
      in->Pop(&c);
      if (n_pending_ == kPendingCapacity) {
        ++commands_dropped_;
        continue;
      }
      // insert after every pending command with an earlier time, or the same time from this or an earlier inbox:
      // in time order, then in the inboxes' attach order (whenever each was taken), then in arrival order
      const auto inbox = static_cast<uint8_t>(i);
      size_t k = n_pending_;
      while (k > 0 && (pending_cmds_[k - 1].timed.t_s > c.t_s ||
                       (pending_cmds_[k - 1].timed.t_s == c.t_s && pending_cmds_[k - 1].inbox > inbox))) {
        pending_cmds_[k] = pending_cmds_[k - 1];
        --k;
      }
      pending_cmds_[k] = {c, inbox_watched_[i], inbox};
      ++n_pending_;
    }
  }
  size_t due = 0;
  while (due < n_pending_ && pending_cmds_[due].timed.t_s <= now) {
    const TimedCommand& tc = pending_cmds_[due].timed;
    Apply(tc.command);
    ++commands_applied_;
    if (tc.command.source == CommandSource::kScript) ++script_applied_;
    if (tc.t_s > 0 && tc.t_s < state_.t_s - 0.5 * dt_s_) ++commands_late_;  // was due at an earlier tick
    if (pending_cmds_[due].watched && tc.command.kind == CommandKind::kRudderOrder) {
      last_watched_rudder_t_s_ = state_.t_s;
      watchdog_tripped_ = false;
    }
    ++due;
  }
  // rudder watchdog: the watched producers' orders stopped
  if (has_watched_inbox_ && config_.rudder_watchdog_s > 0 && !watchdog_tripped_ &&
      state_.t_s - last_watched_rudder_t_s_ > config_.rudder_watchdog_s + 1e-9) {
    watchdog_tripped_ = true;
    ++watchdog_trips_;
    if (config_.watchdog_policy == WatchdogPolicy::kMidships) input_.rudder_order_rad = 0;
  }
  if (due > 0) {
    for (size_t k = due; k < n_pending_; ++k) pending_cmds_[k - due] = pending_cmds_[k];
    n_pending_ -= due;
  }
}

void Loop::SetManeuverProgram(const ManeuverSpec& spec) {
  program_spec_ = spec;
  program_.emplace(spec, state_.psi_rad);
}

bool Loop::AttachTelemetryOut(TripleBuffer<LoopTelemetry>* out) {
  if (n_telemetry_outs_ == telemetry_outs_.size()) return false;
  telemetry_outs_[n_telemetry_outs_++] = out;
  return true;
}

void Loop::PublishTelemetry() noexcept {
  const LoopTelemetry t = Telemetry();
  telemetry_out_.Write(t);
  for (size_t i = 0; i < n_telemetry_outs_; ++i) telemetry_outs_[i]->Write(t);
}

void Loop::AttachSeakeeping(const seakeeping::ReducedOrderSeakeeping* rom) {
  rom_ = rom;
  if (!rom_) return;
  for (int i = 0; i < 2; ++i) {
    if (!sea_[i]) sea_[i] = std::make_unique<SeaState>();
    prepared_[i] = seakeeping::PreparedSea(*rom_);
  }
  worker_forces_ = input_.wave_forces;
  SetSea(waves_, false);
}

// The sea state the ship is in from now: [1]. Ramped: the current one becomes [0] and ramps out while [1] ramps
// in (a command during a ramp: the sea ramping out then is dropped, the one ramping in goes out from its current
// amplitude). Allocation-free (BuildSeaState, Prepare).
void Loop::SetSea(const WaveEnvironment& w, bool ramp) noexcept {
  if (!rom_) return;
  const double g = model_.params.env.g_mps2;
  if (ramp) {
    out_scale_ = ramp_;  // what [1] has now
    std::swap(sea_[0], sea_[1]);
    std::swap(prepared_[0], prepared_[1]);
    BuildSeaState(w, g, sea_[1].get());
    rom_->Prepare(*sea_[1], &prepared_[1]);
    ramp_t0_s_ = state_.t_s;
    ramp_duration_s_ = RampDuration(*sea_[0], *sea_[1]);
  } else {
    BuildSeaState(w, g, sea_[1].get());
    rom_->Prepare(*sea_[1], &prepared_[1]);
    BuildSeaState(WaveEnvironment{}, g, sea_[0].get());  // calm
    rom_->Prepare(*sea_[0], &prepared_[0]);
    out_scale_ = 0;
    ramp_t0_s_ = state_.t_s;
    ramp_duration_s_ = 0;
  }
  frequency_clamps_ += prepared_[1].frequency_clamps();
  trough_evaluations_ = 0;
  EvaluateSeakeeping();
}

// The reduced-order seakeeping at the current state: the drift for the next step, the motions for the record.
void Loop::EvaluateSeakeeping() noexcept {
  if (!rom_) {
    if (config_.worker_coupling == WorkerCoupling::kBlend) BlendMotions();
    return;
  }
  ramp_ = RampFactor(state_.t_s, ramp_t0_s_, ramp_duration_s_);
  const seakeeping::SeakeepingOutput in = rom_->Evaluate(*sea_[1], prepared_[1], state_, ramp_);
  Vector4d drift = in.drift;
  seakeeping::Vector6d motions = in.motions;
  if (in.speed_clamped) ++speed_clamps_;
  const double out_scale = out_scale_ * (1 - ramp_);
  if (out_scale > 0 && !sea_[0]->calm()) {
    const seakeeping::SeakeepingOutput o = rom_->Evaluate(*sea_[0], prepared_[0], state_, out_scale);
    drift += o.drift;
    motions += o.motions;
  }
  rom_drift_ = drift;
  for (int i = 0; i < 6; ++i) rom_motions_[static_cast<size_t>(i)] = motions(i);
  if (config_.worker_coupling == WorkerCoupling::kBlend) {
    BlendMotions();
  } else {
    wave_motions_ = rom_motions_;
    input_.wave_forces = worker_forces_ + rom_drift_;
  }
  // the maneuver program's wave-trough execute (as RunManeuver): regular sea, the phase at the body origin crossed
  // pi; irregular, a local minimum of the elevation there below the calm surface (seen one tick late)
  wave_trough_ = false;
  if (sea_[1]->n == 1) {
    const double th = -waves::Phase(sea_[1]->waves[0], state_.x_m, state_.y_m, state_.t_s);
    if (trough_evaluations_ > 0) {
      wave_trough_ = std::floor((th - std::numbers::pi) / waves::kTwoPi) !=
                     std::floor((trough_phase_prev_ - std::numbers::pi) / waves::kTwoPi);
    }
    trough_phase_prev_ = th;
  } else if (sea_[1]->n > 1) {
    const double eta = in.elevation_m;
    if (trough_evaluations_ >= 2) wave_trough_ = eta_prev_ < 0 && eta_prev_ < eta_prev2_ && eta_prev_ <= eta;
    eta_prev2_ = eta_prev_;
    eta_prev_ = eta;
  }
  ++trough_evaluations_;
}

// The record's motions with blended coupling: the same blend as the forces, at the new state's tick.
void Loop::BlendMotions() noexcept {
  const double f = BlendFraction();
  for (size_t i = 0; i < 6; ++i) {
    const double worker = motions_from_[i] + f * (motions_to_[i] - motions_from_[i]);
    wave_motions_[i] = (1 - weight_) * rom_motions_[i] + weight_ * worker;
  }
}

double Loop::BlendFraction() const noexcept {
  const double m = static_cast<double>(config_.worker_period_ticks);
  return std::min(1.0, static_cast<double>(sim_ticks_ - blend_t0_ticks_) / m);
}

// Blended coupling, before the step: the weight moves one tick towards 1 while the worker's last answer is usable
// and fresh, towards 0 otherwise; the step gets (1 - w) table + w worker, the worker's part interpolated between
// its answers, so that neither an arrival nor a fault makes a step in the applied force (but an answer beyond the
// plausibility bound: ApplyResult drops the worker's share at once).
void Loop::UpdateBlend() noexcept {
  const double age_s = static_cast<double>(sim_ticks_ - held_snapshot_tick_) * dt_s_;
  const bool target = worker_ != nullptr && worker_usable_ && !stalled_ && age_s <= config_.worker_max_age_s + 1e-9;
  if (blend_target_ && !target) ++degradations_;
  blend_target_ = target;
  if (!target) ++degraded_ticks_;
  const double rate = dt_s_ / config_.worker_blend_s;
  weight_ = target ? std::min(1.0, weight_ + rate) : std::max(0.0, weight_ - rate);
  const double f = BlendFraction();
  const Vector4d worker = blend_from_ + f * (blend_to_ - blend_from_);
  input_.wave_forces = (1 - weight_) * rom_drift_ + weight_ * worker;
}

void Loop::Reset() noexcept {
  state_ = initial_state_;
  state_.counters = {};
  input_ = initial_input_;
  waves_ = initial_waves_;
  if (rom_) {
    worker_forces_ = input_.wave_forces;
    SetSea(waves_, false);
  }
  sim_ticks_ = 0;
  if (program_spec_) program_->Restart(state_.psi_rad);
  if (pending_) discard_pending_ = true;
  last_watched_rudder_t_s_ = 0;
  watchdog_tripped_ = false;
  last_result_late_ = false;
  last_result_rejected_ = false;
  have_due_ = false;  // an answer about the ship before the reset
  blend_from_ = blend_to_ = Vector4d::Zero();
  motions_from_ = motions_to_ = {};
  blend_t0_ticks_ = held_snapshot_tick_ = 0;
  worker_usable_ = blend_target_ = false;
  weight_ = 0;
  if (config_.worker_coupling == WorkerCoupling::kBlend) {
    wave_motions_ = rom_motions_;
    input_.wave_forces = rom_drift_;
  }
  ++resets_;
}

void Loop::Apply(const Command& c) noexcept {
  switch (c.kind) {
    case CommandKind::kRudderOrder:
      input_.rudder_order_rad = c.value;
      if (program_) ++rudder_overridden_;  // the maneuver program sets the order again this tick
      break;
    case CommandKind::kRpsOrder: input_.rps_order = c.value; break;
    case CommandKind::kWaves:
      waves_ = c.waves;
      SetSea(waves_, true);
      break;
    case CommandKind::kPause: paused_ = true; break;
    case CommandKind::kResume: paused_ = false; break;
    case CommandKind::kReset: Reset(); break;
  }
}

void Loop::ApplyResult(const WorkerResult& r, int64_t now_ns) noexcept {
  pending_ = false;
  stall_counted_ = stalled_ = false;
  if (discard_pending_) {  // requested before a reset: describes a ship that no longer exists
    discard_pending_ = false;
    return;
  }
  ++worker_results_;
  worker_latency_.Record(now_ns - pending_sent_ns_);
  const uint64_t due = r.request_tick + static_cast<uint64_t>(config_.worker_latency_ticks);
  last_result_late_ = sim_ticks_ > due;
  if (last_result_late_) {
    ++worker_late_;
    lateness_max_ = std::max(lateness_max_, sim_ticks_ - due);
  }
  // a bad answer is not applied, and the worker's earlier answer is dropped too: its share of the wave forces is
  // zero until it answers well again (a solver that just failed is suspect, and a diverging one's last accepted
  // answer is already on its way up; zero is calm water for the worker's part, the reduced-order drift stays)
  const WorkerVerdict verdict = CheckWorkerResult(r, bounds_);
  switch (verdict) {
    case WorkerVerdict::kAccepted: break;
    case WorkerVerdict::kThrew: ++worker_exceptions_; break;
    case WorkerVerdict::kNonFinite: ++worker_nonfinite_; break;
    case WorkerVerdict::kImplausible: ++worker_implausible_; break;
  }
  last_result_rejected_ = verdict != WorkerVerdict::kAccepted;
  // what the worker says of its answer (a thrown one carries kWorkerThrew alone: WorkerThread replaces it)
  worker_not_ready_ += (r.status & kWorkerNotReady) != 0;
  worker_restarts_ += (r.status & kWorkerRestarted) != 0;
  worker_diverged_ += (r.status & kWorkerDiverged) != 0;
  if (config_.worker_coupling == WorkerCoupling::kBlend) {
    // a rejected or not-ready answer is not applied; the weight fades the last usable one out (UpdateBlend) -
    // except after an answer beyond the ship's plausibility bound: that is a runaway solver, whose last accepted
    // answer was already on its way up (x4 an answer crosses 2 W from a quarter of it), so its share goes at once,
    // a step down to the table model rather than seconds more of the suspect force
    if (verdict == WorkerVerdict::kImplausible) weight_ = 0;
    worker_usable_ = !last_result_rejected_ && (r.status & kWorkerNotReady) == 0;
    if (!worker_usable_) return;
    // interpolate from where the worker's part is now (or, while it has no weight, from the new answer itself)
    const double f = BlendFraction();
    const bool fresh_start = weight_ == 0;
    for (int i = 0; i < 4; ++i)
      blend_from_(i) = fresh_start ? r.wave_forces(i) : blend_from_(i) + f * (blend_to_(i) - blend_from_(i));
    for (size_t i = 0; i < 6; ++i)
      motions_from_[i] = fresh_start ? r.motions[i] : motions_from_[i] + f * (motions_to_[i] - motions_from_[i]);
    blend_to_ = r.wave_forces;
    motions_to_ = r.motions;
    blend_t0_ticks_ = sim_ticks_;
    held_snapshot_tick_ = r.request_tick;
    return;
  }
  if (last_result_rejected_) {
    if (rom_) {
      worker_forces_ = Vector4d::Zero();
      input_.wave_forces = rom_drift_;
    } else {
      input_.wave_forces = Vector4d::Zero();
    }
    return;
  }
  // zero-order hold of the wave forces between results (with the reduced-order drift on top, if attached)
  if (rom_) {
    worker_forces_ = r.wave_forces;
    input_.wave_forces = worker_forces_ + rom_drift_;
  } else {
    input_.wave_forces = r.wave_forces;
  }
}

TickRecord Loop::Record() const noexcept {
  TickRecord t;
  t.tick = tick_;
  static_cast<Kinematics&>(t) = state_;
  t.rudder_order_rad = input_.rudder_order_rad, t.rps_order = input_.rps_order;
  t.wave_forces = input_.wave_forces;
  t.waves = waves_;
  t.wave_motions = wave_motions_;
  t.wave_ramp = rom_ ? ramp_ : 1.0;
  t.flags = (last_result_late_ ? kFlagWorkerLate : 0u) | (watchdog_tripped_ ? kFlagRudderWatchdog : 0u) |
            (paused_ ? kFlagPaused : 0u) | (program_ ? kFlagRudderProgram : 0u) |
            (last_result_rejected_ ? kFlagWorkerRejected : 0u) | (stalled_ ? kFlagWorkerStalled : 0u);
  if (config_.worker_coupling == WorkerCoupling::kBlend) {
    t.worker_weight = weight_;
    if (!blend_target_) t.flags |= kFlagWorkerDegraded;
  }
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  t.wall_utc_s = static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  return t;
}

void Loop::Tick(int64_t now_ns) noexcept {
  const int64_t t0 = wall_.NowNs();
  // 1. inputs: the due commands of every inbox (script, CAN, DDS, tests), then the maneuver program
  TakeCommands();
  // the wave-trough execute needs waves: without the seakeeping or in calm water the program executes at its time
  if (program_) {
    const bool trough = wave_trough_ || !rom_ || sea_[1]->calm();
    input_.rudder_order_rad = program_->Order(state_.t_s, state_.psi_rad, trough, state_.r_radps);
  }

  StepStatus status = StepStatus::kOk;
  if (!paused_) {
    // 2. the latest seakeeping result (one taken early at the last request, deterministic L == M, first)
    if (have_due_ && sim_ticks_ == due_tick_ + static_cast<uint64_t>(config_.worker_latency_ticks)) {
      const bool in_flight = pending_;
      const int64_t sent = pending_sent_ns_;
      pending_sent_ns_ = due_sent_ns_;
      ApplyResult(due_, now_ns);
      pending_ = in_flight, pending_sent_ns_ = sent;
      have_due_ = false;
    }
    if (worker_ && pending_) {
      WorkerResult r;
      if (config_.mode == LoopMode::kDeterministic) {
        if (discard_pending_ || sim_ticks_ == pending_tick_ + static_cast<uint64_t>(config_.worker_latency_ticks)) {
          // waited for by design, however long (no timeout: a timeout would make the state depend on the
          // worker's timing); only a stop request ends the wait, and then this tick is not run at all, so that a
          // stopped run's history is a prefix of the full run's
          if (worker_->WaitTake(&r, stop_)) {
            ApplyResult(r, now_ns);
          } else if (stop_ && stop_->load(std::memory_order_relaxed) && worker_->in_flight()) {
            return;
          }
        }
      } else if (worker_->TryTake(&r)) {
        ApplyResult(r, now_ns);
      } else if (!stall_counted_ &&
                 static_cast<double>(sim_ticks_) * dt_s_ >=
                     static_cast<double>(pending_tick_ + static_cast<uint64_t>(config_.worker_latency_ticks)) *
                             dt_s_ + kWorkerStallS - 1e-9) {
        // the request is overdue by kWorkerStallS of simulated time: a stall (counted once per request; the loop
        // goes on with the last good result held, and skips the requests due meanwhile: worker_busy_skips)
        ++worker_stalls_;
        stall_counted_ = stalled_ = true;
      }
    }

    if (config_.worker_coupling == WorkerCoupling::kBlend) UpdateBlend();

    // 3. step; simulated time follows the step count (no accumulated round-off)
    status = Step(model_, input_, dt_s_, &state_);
    ++sim_ticks_;
    state_.t_s = static_cast<double>(sim_ticks_) * dt_s_;
    EvaluateSeakeeping();  // at the new state: the next step's drift, this record's motions

    // 4. a new request every M simulated steps
    if (worker_ && sim_ticks_ % static_cast<uint64_t>(config_.worker_period_ticks) == 0) {
      // deterministic, L == M: the answer in flight is due at the next tick's start; take it now and hold it
      if (pending_ && !discard_pending_ && config_.mode == LoopMode::kDeterministic &&
          sim_ticks_ == pending_tick_ + static_cast<uint64_t>(config_.worker_latency_ticks)) {
        if (worker_->WaitTake(&due_, stop_)) {
          have_due_ = true;
          due_tick_ = pending_tick_;
          due_sent_ns_ = pending_sent_ns_;
          pending_ = false;
        }
      }
      WorkerSnapshot s;
      static_cast<Kinematics&>(s) = state_;
      s.tick = sim_ticks_;
      s.waves = waves_;
      if (!pending_ && worker_->TrySubmit(s)) {
        pending_ = true;
        pending_tick_ = sim_ticks_;
        pending_sent_ns_ = now_ns;
        ++worker_requests_;
      } else {
        ++worker_busy_skips_;
      }
    }
  }
  ++tick_;

  // 5. outputs
  TickRecord rec = Record();
  if (status == StepStatus::kNonFinite) rec.flags |= kFlagNonFinite;
  outbox_.Write(rec);
  for (size_t i = 0; i < n_outboxes_; ++i) outboxes_[i]->Write(rec);
  if (trace_ && !trace_->Push(rec)) {
    if (config_.mode == LoopMode::kDeterministic) {
      while (!trace_->Push(rec)) std::this_thread::yield();  // never lose a record of a deterministic run
    } else {
      ++trace_dropped_;
    }
  }
  compute_.Record(wall_.NowNs() - t0);
  if (tick_notifier_) {
    tick_notifier_->fetch_add(1, std::memory_order_release);
    tick_notifier_->notify_all();
  }
  if (tick_ % 100 == 0) PublishTelemetry();
}

// Before the deadline (LoopConfig::prewake_ns): touch what the tick and its time stamp will touch, so that the
// wake at the deadline finds the CPU awake and its caches holding the loop's data. Changes nothing.
void Loop::WarmUp(Clock& clock) noexcept {
  ShipState scratch = state_;
  Step(model_, input_, dt_s_, &scratch);  // the model, the force code, the step's stack
  volatile int64_t sink = clock.NowNs() + static_cast<int64_t>(scratch.u_mps);  // the clock's path (vDSO)
  (void)sink;
}

void Loop::Run(Clock& clock, const std::atomic<bool>& stop) noexcept {
  stop_ = &stop;
  if (tick_ == 0) {  // the initial state opens the trace, as t = 0 opens a maneuver's time series
    const TickRecord first = Record();
    outbox_.Write(first);
    for (size_t i = 0; i < n_outboxes_; ++i) outboxes_[i]->Write(first);
    if (trace_) trace_->Push(first);
  }
  const bool paced = config_.speed > 0;
  const int64_t wall_period = paced ? static_cast<int64_t>(std::llround(period_ns_ / config_.speed)) : 0;
  if (config_.mode == LoopMode::kDeterministic) {
    // simulated time: tick k happens at k * period, whatever `clock` says; pacing (if any) only spaces the ticks
    // in wall time
    int64_t next_wall = wall_.NowNs();
    while (!stop.load(std::memory_order_relaxed) && (config_.max_ticks == 0 || tick_ < config_.max_ticks)) {
      if (paced) {
        next_wall += wall_period;
        wall_.SleepUntilNs(next_wall);
      }
      Tick(static_cast<int64_t>(tick_) * period_ns_);
    }
  } else {
    int64_t deadline = clock.NowNs();
    while (!stop.load(std::memory_order_relaxed) && (config_.max_ticks == 0 || tick_ < config_.max_ticks)) {
      if (paced) {
        deadline += wall_period;
        if (config_.prewake_ns > 0 && config_.prewake_ns < wall_period) {
          clock.SleepUntilNs(deadline - config_.prewake_ns);
          WarmUp(clock);
        }
        if (config_.spin_ns > 0 && config_.spin_ns < wall_period) {
          clock.SleepUntilNs(deadline - config_.spin_ns);  // at once if the pre-wake's warm-up ran past it
          clock.SpinUntilNs(deadline);
        } else {
          clock.SleepUntilNs(deadline);
        }
      }
      const int64_t now = clock.NowNs();
      if (paced) {
        const int64_t late = now - deadline;
        wake_.Record(late);
        if (late >= wall_period) {
          // overrun: skip the missed periods (count them), keep the phase; never burst to catch up
          const int64_t missed = late / wall_period;
          overruns_ += static_cast<uint64_t>(missed);
          deadline += missed * wall_period;
        }
      } else {
        deadline = now;
      }
      Tick(now);
    }
  }
  PublishTelemetry();
}

LoopTelemetry Loop::Telemetry() const noexcept {
  LoopTelemetry t;
  t.ticks = tick_;
  t.overruns = overruns_;
  t.worker_requests = worker_requests_, t.worker_results = worker_results_, t.worker_late = worker_late_;
  t.worker_busy_skips = worker_busy_skips_;
  t.commands_applied = commands_applied_, t.script_events_applied = script_applied_;
  t.commands_dropped = commands_dropped_;
  t.commands_late = commands_late_;
  t.watchdog_trips = watchdog_trips_;
  t.rudder_orders_overridden = rudder_overridden_;
  t.resets = resets_;
  t.paused = paused_;
  t.trace_dropped = trace_dropped_;
  t.tick_compute_ns_p50 = compute_.QuantileNs(0.5), t.tick_compute_ns_p99 = compute_.QuantileNs(0.99);
  t.tick_compute_ns_p999 = compute_.QuantileNs(0.999), t.tick_compute_ns_max = compute_.max_ns();
  t.wake_latency_ns_p50 = wake_.QuantileNs(0.5), t.wake_latency_ns_p99 = wake_.QuantileNs(0.99);
  t.wake_latency_ns_p999 = wake_.QuantileNs(0.999), t.wake_latency_ns_max = wake_.max_ns();
  t.worker_latency_ns_p50 = worker_latency_.QuantileNs(0.5), t.worker_latency_ns_p99 = worker_latency_.QuantileNs(0.99);
  t.worker_latency_ns_max = worker_latency_.max_ns();
  t.worker_lateness_ticks_max = lateness_max_;
  t.worker_rejected_nonfinite = worker_nonfinite_, t.worker_rejected_implausible = worker_implausible_;
  t.worker_exceptions = worker_exceptions_, t.worker_stalls = worker_stalls_;
  t.worker_degradations = degradations_, t.worker_degraded_ticks = degraded_ticks_, t.worker_weight = weight_;
  t.worker_not_ready = worker_not_ready_, t.worker_restarts = worker_restarts_, t.worker_diverged = worker_diverged_;
  t.seakeeping_speed_clamps = speed_clamps_;
  t.seakeeping_frequency_clamps = frequency_clamps_;
  t.step = state_.counters;
  return t;
}

}  // namespace shipsim

#include "bridge/dds_bridge.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <memory>
#include <vector>

#include "bridge/dds_common.h"
#include "bridge/validation.h"
#include "rt_core/geodesy.h"
#include "rt_core/kinematics.h"
#include "rt_core/sea_state.h"
#include "shipsim_msgs.h"

namespace shipsim::bridge {

using namespace detail;

namespace {
constexpr size_t kMaxRejections = 16;
constexpr int kMaxWaveGrid = 64;  // 64 x 64 = 4096, the IDL's bound
// how often the publisher thread takes the ShipInfo reader that looks for another writer of our ship id
constexpr auto kShipIdCheckPeriod = std::chrono::milliseconds(100);
constexpr size_t kMaxClashWriters = 64;  // distinct writers remembered; counting goes on beyond (WatchShipId)

char* C(const std::string& s) { return const_cast<char*>(s.c_str()); }  // the C types take char*; never written

bool SameSea(const WaveEnvironment& a, const WaveEnvironment& b) {
  return a.height_m == b.height_m && a.period_s == b.period_s && a.direction_rad == b.direction_rad &&
         a.spectrum == b.spectrum && a.gamma == b.gamma && a.spreading_s == b.spreading_s &&
         a.n_frequencies == b.n_frequencies && a.n_directions == b.n_directions && a.seed == b.seed;
}
}  // namespace

struct DdsBridge::Impl {
  DdsConfig cfg;
  StaticInfo info;
  LoopMode mode = LoopMode::kRealTime;
  double rate_hz = 0;
  CommandInbox* inbox = nullptr;
  TripleBuffer<TickRecord>* state = nullptr;
  TripleBuffer<LoopTelemetry>* telemetry = nullptr;
  CommandLimitsDds limits;

  DomainParticipant dp;
  dds_entity_t topics[5] = {};
  dds_entity_t w_state = 0, w_info = 0, w_status = 0, w_wave = 0, r_cmd = 0;
  // ShipInfo reader of the ship-id check (0: none, ship_id_check_error says why) and our ShipInfo writer's handle
  dds_entity_t r_info = 0;
  dds_instance_handle_t own_info_handle = 0;
  std::string ship_id_check_error;  // set by Init only

  std::thread thread;
  std::atomic<bool> stop{false};
  std::atomic<uint32_t> ticks{0};     // the loop's tick notifier (Loop::AttachTickNotifier)
  std::atomic<bool> use_ticks{false};
  TripleBuffer<CanSummary> can;
  CanSummary can_latest;

  // counters: written by the publisher thread only, read by counters()
  std::atomic<uint64_t> n_state{0}, n_status{0}, n_wave{0}, n_accepted{0}, n_rejected{0}, n_ignored{0},
      n_inbox_full{0}, n_write_errors{0}, n_clashes{0}, n_wave_disturbance{0};

  // publisher-thread state
  TickRecord rec;
  bool have_rec = false;
  LoopTelemetry tel;
  double next_state_due = 0;
  double last_state_t = -1;
  std::chrono::steady_clock::time_point next_status, next_wave, next_paused_state, next_id_check;
  std::vector<dds_instance_handle_t> clash_writers;  // the other writers of our ship id seen so far
  struct Rejection {
    double sim_time_s;
    std::string reason;
  };
  std::vector<Rejection> rejections;  // the last kMaxRejections, oldest first
  std::vector<float> wave_buf;
  std::unique_ptr<SeaState> sea = std::make_unique<SeaState>();  // the wave field's sea (large: on the heap)
  bool sea_valid = false;
  const seakeeping::DisturbanceWaveSource* disturbance_source = nullptr;  // set before Start
  seakeeping::DisturbanceGrid disturbance;

  ~Impl() {
    Stop();
    LeaveDomain(&dp);  // deletes topics, writers, readers
  }
  void Stop() {
    stop.store(true);
    ticks.fetch_add(1);  // wake a publisher sleeping on the tick notifier
    ticks.notify_all();
    if (thread.joinable()) thread.join();
  }

  std::expected<void, std::string> Init();
  void Run();
  void Cycle();
  bool TakeLatest();
  void PublishState(const TickRecord& r);
  void PublishStatus();
  void PublishWaveField();
  void TakeCommands();
  void WatchShipId();
  void Reject(const std::string& reason);
  void Write(dds_entity_t w, const void* sample, std::atomic<uint64_t>* ok);
};

std::expected<void, std::string> DdsBridge::Impl::Init() {
  if (!inbox || !state || !telemetry) return std::unexpected(std::string("DdsBridge: inbox, state and telemetry needed"));
  if (cfg.ship_id.empty()) return std::unexpected(std::string("DdsBridge: empty ship_id"));
  if (!(cfg.state_rate_hz > 0) || !(cfg.status_rate_hz > 0) || !(cfg.wavefield_rate_hz >= 0))
    return std::unexpected(std::string("DdsBridge: state and status rates must be > 0, the wave field rate >= 0"));
  if (cfg.wavefield_n < 1 || cfg.wavefield_n > kMaxWaveGrid || !(cfg.wavefield_spacing_m > 0))
    return std::unexpected("DdsBridge: wavefield_n must be 1.." + std::to_string(kMaxWaveGrid) +
                           " and wavefield_spacing_m > 0");
  if (!(info.g_mps2 > 0) || !std::isfinite(info.g_mps2))
    return std::unexpected("DdsBridge: gravity g = " + std::to_string(info.g_mps2) +
                           " m/s^2: StaticInfo::g_mps2 must be the ship file's (> 0)");
  limits = {cfg.ship_id, info.max_rudder_rad, info.max_rps, info.g_mps2};

  auto joined = JoinDomain(cfg);
  if (!joined) return std::unexpected(joined.error());
  dp = *joined;

  const TopicKind kinds[] = {TopicKind::kShipState, TopicKind::kShipInfo, TopicKind::kSimStatus,
                             TopicKind::kWaveField, TopicKind::kInstructorCommand};
  for (int i = 0; i < 5; ++i) {
    topics[i] = dds_create_topic(dp.participant, Descriptor(kinds[i]), DdsTopicName(kinds[i]), nullptr, nullptr);
    if (topics[i] < 0)
      return std::unexpected(DdsError(std::string("dds_create_topic(") + DdsTopicName(kinds[i]) + ")", topics[i]));
  }
  auto make_writer = [&](int i, dds_entity_t* out) -> std::expected<void, std::string> {
    dds_qos_t* q = WriterQos(kinds[i], cfg.state_rate_hz);
    *out = dds_create_writer(dp.participant, topics[i], q, nullptr);
    dds_delete_qos(q);
    if (*out < 0)
      return std::unexpected(DdsError(std::string("dds_create_writer(") + DdsTopicName(kinds[i]) + ")", *out));
    return {};
  };
  for (auto [i, w] : {std::pair{0, &w_state}, {1, &w_info}, {2, &w_status}, {3, &w_wave}})
    if (auto r = make_writer(i, w); !r) return r;
  if (const dds_return_t rc = dds_get_instance_handle(w_info, &own_info_handle); rc < 0)
    return std::unexpected(DdsError(std::string("dds_get_instance_handle(") + kTopicShipInfo + " writer)", rc));
  dds_qos_t* q = ReaderQos(TopicKind::kInstructorCommand);
  r_cmd = dds_create_reader(dp.participant, topics[4], q, nullptr);
  dds_delete_qos(q);
  if (r_cmd < 0) return std::unexpected(DdsError(std::string("dds_create_reader(") + kTopicInstructorCommand + ")", r_cmd));
  // Another simulator with our ship id: its samples would merge with ours under one key on every console, and
  // nothing in DDS refuses a second writer of a key. ShipInfo shows it: every simulator writes it once, transient
  // local, so this reader also gets the ShipInfo of one started before us, and one started later gets ours. Created
  // before our own write, which it therefore receives too (told apart by the writer's handle). Not fatal when it
  // cannot be created (a Security grant without subscribe rights on ship_info): the bridge runs without the check.
  q = ShipIdWatchQos();
  r_info = dds_create_reader(dp.participant, topics[1], q, nullptr);
  dds_delete_qos(q);
  if (r_info < 0) {
    ship_id_check_error = DdsError(std::string("dds_create_reader(") + kTopicShipInfo + ")", r_info);
    r_info = 0;
  }

  shipsim_msgs_msg_dds__ShipInfo_ s{};
  s.ship_id = C(cfg.ship_id);
  s.name = C(info.name);
  s.scenario = C(info.scenario);
  s.hull_model = C(info.hull_model);
  s.ship_file = C(info.ship_file);
  s.lpp_m = info.lpp_m, s.breadth_m = info.breadth_m, s.draft_m = info.draft_m;
  s.displacement_m3 = info.displacement_m3, s.mass_kg = info.mass_kg, s.gm_m = info.gm_m;
  s.max_rudder_rad = info.max_rudder_rad, s.max_rudder_rate_radps = info.max_rudder_rate_radps;
  s.max_rps = info.max_rps, s.origin_lat_deg = info.origin_lat_deg, s.origin_lon_deg = info.origin_lon_deg;
  if (const dds_return_t rc = dds_write(w_info, &s); rc < 0)
    return std::unexpected(DdsError(std::string("dds_write(") + kTopicShipInfo + ")", rc));

  can.Write(CanSummary{});
  const int n = cfg.wavefield_n;
  wave_buf.resize(static_cast<size_t>(n) * static_cast<size_t>(n));
  return {};
}

void DdsBridge::Impl::Write(dds_entity_t w, const void* sample, std::atomic<uint64_t>* ok) {
  if (dds_write(w, sample) < 0)
    n_write_errors.fetch_add(1, std::memory_order_relaxed);
  else
    ok->fetch_add(1, std::memory_order_relaxed);
}

void DdsBridge::Impl::Run() {
  const auto now = std::chrono::steady_clock::now();
  next_status = now;  // a first status at once
  next_wave = now;
  next_paused_state = now;
  next_id_check = now;
  while (!stop.load(std::memory_order_relaxed)) {
    if (use_ticks.load(std::memory_order_relaxed)) {
      // wake with every tick of the loop: the state goes out within microseconds of its tick
      const uint32_t seen = ticks.load(std::memory_order_acquire);
      // Stop() sets `stop` before it bumps `ticks`: if `seen` already includes Stop()'s bump, `stop` is visible
      // here, and waiting on `seen` would sleep until a tick that never comes (the loop has ended)
      if (stop.load(std::memory_order_relaxed)) break;
      Cycle();
      ticks.wait(seen, std::memory_order_acquire);
    } else {
      Cycle();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  // a last SimStatus with the run's final counters (the loop publishes its telemetry once more when it ends, and
  // the bridge is stopped after the loop): a console keeps the figures the run ended with, faults included
  TakeLatest();
  PublishStatus();
  dds_wait_for_acks(w_status, DDS_MSECS(500));  // reliable: delivered before the writer is deleted
}

// The newest CAN summary, telemetry and state record the loop and the session have published; true if the state is new.
bool DdsBridge::Impl::TakeLatest() {
  if (can.Update()) can_latest = can.front();
  if (telemetry->Update()) tel = telemetry->front();
  const bool fresh = state->Update();
  if (fresh) rec = state->front();
  return fresh;
}

void DdsBridge::Impl::Cycle() {
  const auto now = std::chrono::steady_clock::now();
  const bool fresh = TakeLatest();
  TakeCommands();  // after the state: a rejection carries the current simulation time
  if (r_info > 0 && now >= next_id_check) {
    WatchShipId();
    next_id_check = now + kShipIdCheckPeriod;
  }

  if (fresh) {
    const double period = 1.0 / cfg.state_rate_hz, eps = 1e-9;
    if (!have_rec || rec.t_s < last_state_t) next_state_due = rec.t_s;  // first record, or a reset: at once
    have_rec = true;
    if (rec.t_s + eps >= next_state_due) {
      PublishState(rec);
      last_state_t = rec.t_s;
      next_paused_state = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(period));
      // the next point of the absolute 1/rate grid: at most one sample per grid interval; after a gap (a stall of
      // this thread, a replay) publishing resumes on the grid, without a burst
      next_state_due = (std::floor((rec.t_s + eps) / period) + 1) * period;
    }
  }
  // paused: simulated time stands still, so the grid above publishes nothing; keep the consoles (and the deadline
  // QoS) fed at the state rate in wall time with the frozen state, paused flag set
  if (have_rec && (rec.flags & kFlagPaused) && now >= next_paused_state) {
    PublishState(rec);
    next_paused_state = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(1.0 / cfg.state_rate_hz));
  }
  if (now >= next_status) {
    PublishStatus();
    next_status += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / cfg.status_rate_hz));
    if (next_status <= now) next_status = now;
  }
  if (cfg.wavefield_rate_hz > 0 && have_rec && now >= next_wave) {
    PublishWaveField();
    next_wave += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / cfg.wavefield_rate_hz));
    if (next_wave <= now) next_wave = now;
  }
}

void DdsBridge::Impl::PublishState(const TickRecord& r) {
  shipsim_msgs_msg_dds__ShipState_ s{};
  s.ship_id = C(cfg.ship_id);
  s.tick = r.tick;
  s.sim_time_s = r.t_s;
  s.utc_time_s = r.wall_utc_s > 0 ? r.wall_utc_s : WallUtcS();  // the tick's wall time (end-to-end latency)
  s.x_m = r.x_m, s.y_m = r.y_m;
  const GeodeticPoint p = LocalToGeodetic({info.origin_lat_deg, info.origin_lon_deg}, r.x_m, r.y_m);
  s.lat_deg = p.lat_deg, s.lon_deg = p.lon_deg;
  s.heading_rad = WrapTwoPi(r.psi_rad);
  const GroundTrack g = GroundTrackFrom(r.u_mps, r.v_mps, r.psi_rad, r.phi_rad);  // as the CAN node's 129026
  s.cog_rad = g.cog_rad;
  s.sog_mps = g.sog_mps;
  s.u_mps = r.u_mps, s.v_mps = r.v_mps, s.r_radps = r.r_radps;
  s.roll_rad = r.phi_rad;
  s.roll_rate_radps = r.p_radps;
  s.pitch_rad = s.heave_m = s.pitch_rate_radps = s.heave_rate_mps = 0;  // 4-DOF: no pitch or heave
  s.rudder_ordered_rad = r.rudder_order_rad, s.rudder_actual_rad = r.rudder_rad;
  s.rps_ordered = r.rps_order, s.rps_actual = r.rps;
  s.wave_x_n = r.wave_forces[0], s.wave_y_n = r.wave_forces[1];
  s.wave_k_nm = r.wave_forces[2], s.wave_n_nm = r.wave_forces[3];
  s.wave_surge_m = r.wave_motions[0], s.wave_sway_m = r.wave_motions[1], s.wave_heave_m = r.wave_motions[2];
  s.wave_roll_rad = r.wave_motions[3], s.wave_pitch_rad = r.wave_motions[4], s.wave_yaw_rad = r.wave_motions[5];
  uint32_t f = 0;
  if (r.flags & kFlagRudderWatchdog) f |= 1u << 0;
  if (r.flags & kFlagWorkerLate) f |= 1u << 1;
  if (r.flags & kFlagPaused) f |= 1u << 2;
  if (r.flags & kFlagNonFinite) f |= 1u << 3;
  if (r.flags & kFlagRudderProgram) f |= 1u << 4;
  if (r.flags & kFlagWorkerRejected) f |= 1u << 5;
  if (r.flags & kFlagWorkerStalled) f |= 1u << 6;
  if (r.flags & kFlagWorkerDegraded) f |= 1u << 7;
  s.status_flags = f;
  Write(w_state, &s, &n_state);
}

void DdsBridge::Impl::PublishStatus() {
  shipsim_msgs_msg_dds__SimStatus_ s{};
  s.ship_id = C(cfg.ship_id);
  s.mode = const_cast<char*>(mode == LoopMode::kRealTime ? "real_time" : "deterministic");
  s.paused = tel.paused;
  s.rate_hz = rate_hz;
  s.sim_time_s = rec.t_s;
  s.ticks = tel.ticks, s.overruns = tel.overruns;
  s.tick_compute_us_p50 = 1e-3 * static_cast<double>(tel.tick_compute_ns_p50);
  s.tick_compute_us_p99 = 1e-3 * static_cast<double>(tel.tick_compute_ns_p99);
  s.wake_latency_us_p99 = 1e-3 * static_cast<double>(tel.wake_latency_ns_p99);
  s.wake_latency_us_max = 1e-3 * static_cast<double>(tel.wake_latency_ns_max);
  s.worker_results = tel.worker_results, s.worker_late = tel.worker_late;
  s.worker_latency_us_p99 = 1e-3 * static_cast<double>(tel.worker_latency_ns_p99);
  s.can_rx_frames = can_latest.rx_frames, s.can_tx_frames = can_latest.tx_frames;
  s.can_commands_accepted = can_latest.commands_accepted, s.can_rejected = can_latest.rejected;
  s.can_error_frames = can_latest.error_frames, s.can_bus_off = can_latest.bus_off;
  s.can_error_passive = can_latest.error_passive, s.can_error_warning = can_latest.error_warning;
  s.can_restarted = can_latest.restarted, s.can_tx_timeout = can_latest.tx_timeout;
  s.can_interface_down = can_latest.interface_down, s.can_reopened = can_latest.reopened;
  s.can_rx_kernel_dropped = can_latest.rx_kernel_dropped, s.can_rx_backlogged = can_latest.rx_backlogged;
  s.can_inbox_full = can_latest.inbox_full, s.can_tx_queue_full = can_latest.tx_queue_full;
  shipsim_msgs_msg_dds__CanRejectCount_ reasons[std::tuple_size_v<decltype(can_latest.rejected_by_reason)>];
  const size_t n_reasons = std::min(can_latest.n_reasons, std::size(reasons));
  for (size_t i = 0; i < n_reasons; ++i) {
    reasons[i] = {const_cast<char*>(can_latest.rejected_by_reason[i].name), can_latest.rejected_by_reason[i].count};
  }
  s.can_rejected_by_reason._maximum = s.can_rejected_by_reason._length = static_cast<uint32_t>(n_reasons);
  s.can_rejected_by_reason._buffer = n_reasons == 0 ? nullptr : reasons;
  s.can_rejected_by_reason._release = false;
  shipsim_msgs_msg_dds__CanPgnCount_ pgns[std::tuple_size_v<decltype(can_latest.source_rejected)>];
  const size_t n_pgns = std::min(can_latest.n_source_pgns, std::size(pgns));
  for (size_t i = 0; i < n_pgns; ++i) {
    pgns[i] = {can_latest.source_rejected[i].pgn, can_latest.source_rejected[i].count};
  }
  s.can_source_rejected._maximum = s.can_source_rejected._length = static_cast<uint32_t>(n_pgns);
  s.can_source_rejected._buffer = n_pgns == 0 ? nullptr : pgns;
  s.can_source_rejected._release = false;
  s.dds_commands_accepted = n_accepted.load(std::memory_order_relaxed);
  s.dds_commands_rejected = n_rejected.load(std::memory_order_relaxed);
  s.dds_commands_ignored = n_ignored.load(std::memory_order_relaxed);
  s.ship_id_clashes = n_clashes.load(std::memory_order_relaxed);
  s.rudder_watchdog_trips = tel.watchdog_trips, s.rudder_orders_overridden = tel.rudder_orders_overridden;
  s.worker_rejected_nonfinite = tel.worker_rejected_nonfinite;
  s.worker_rejected_implausible = tel.worker_rejected_implausible;
  s.worker_exceptions = tel.worker_exceptions, s.worker_stalls = tel.worker_stalls;
  s.worker_degradations = tel.worker_degradations, s.worker_degraded_ticks = tel.worker_degraded_ticks;
  s.worker_weight = tel.worker_weight;
  s.worker_not_ready = tel.worker_not_ready, s.worker_restarts = tel.worker_restarts;
  s.worker_diverged = tel.worker_diverged;
  shipsim_msgs_msg_dds__RejectedCommand_ rej[kMaxRejections];
  for (size_t i = 0; i < rejections.size(); ++i)
    rej[i] = {rejections[i].sim_time_s, const_cast<char*>("dds"), C(rejections[i].reason)};
  s.recent_rejections._maximum = s.recent_rejections._length = static_cast<uint32_t>(rejections.size());
  s.recent_rejections._buffer = rejections.empty() ? nullptr : rej;
  s.recent_rejections._release = false;
  Write(w_status, &s, &n_status);
}

void DdsBridge::Impl::PublishWaveField() {
  const int n = cfg.wavefield_n;
  const double d = cfg.wavefield_spacing_m, half = 0.5 * (n - 1);
  // the live solver's disturbance on the same grid, if there is a fresh one: then its time and centre
  const bool with_disturbance = disturbance_source && disturbance_source->LatestDisturbance(&disturbance) &&
                                disturbance.n == n && std::abs(disturbance.spacing_m - d) <= 1e-9 * d &&
                                disturbance.elevation_m.size() == static_cast<size_t>(n) * n &&
                                std::abs(rec.t_s - disturbance.t_s) <= kDisturbanceMaxAgeS;
  const double t = with_disturbance ? disturbance.t_s : rec.t_s;
  const double cx = with_disturbance ? disturbance.center_x_m : rec.x_m;
  const double cy = with_disturbance ? disturbance.center_y_m : rec.y_m;
  // the sea state's components from rt_core/sea_state.h, the tick's own code: rebuilt when the sea changes
  if (!sea_valid || !SameSea(sea->env, rec.waves)) {
    BuildSeaState(rec.waves, info.g_mps2, sea.get());  // calm water: no components, zeros
    sea_valid = true;
  }
  const double scale = rec.wave_ramp;  // a new sea ramping in
  for (int i = 0; i < n; ++i) {
    const double x = cx + (i - half) * d;
    for (int j = 0; j < n; ++j) {
      const double y = cy + (j - half) * d;
      const size_t k = static_cast<size_t>(i * n + j);
      wave_buf[k] = static_cast<float>(SeaElevation(*sea, x, y, t, scale) +
                                       (with_disturbance ? disturbance.elevation_m[k] : 0.0f));
    }
  }
  shipsim_msgs_msg_dds__WaveField_ s{};
  s.ship_id = C(cfg.ship_id);
  s.sim_time_s = t;
  s.center_x_m = cx, s.center_y_m = cy, s.spacing_m = d;
  s.nx = s.ny = static_cast<uint16_t>(n);
  s.elevation_m._maximum = s.elevation_m._length = static_cast<uint32_t>(wave_buf.size());
  s.elevation_m._buffer = wave_buf.data();
  s.elevation_m._release = false;
  const WaveEnvironment& e = rec.waves;
  s.spectrum = static_cast<uint16_t>(e.spectrum);
  s.height_m = e.height_m, s.period_s = e.period_s, s.direction_rad = e.direction_rad;
  s.gamma = e.gamma, s.spreading_s = e.spreading_s;
  s.n_frequencies = e.n_frequencies, s.n_directions = e.n_directions;
  s.seed = e.seed;
  s.ramp = rec.wave_ramp;
  s.disturbance = with_disturbance ? 1 : 0;
  if (with_disturbance) n_wave_disturbance.fetch_add(1, std::memory_order_relaxed);
  Write(w_wave, &s, &n_wave);
}

void DdsBridge::Impl::Reject(const std::string& reason) {
  n_rejected.fetch_add(1, std::memory_order_relaxed);
  if (rejections.size() == kMaxRejections) rejections.erase(rejections.begin());
  rejections.push_back({rec.t_s, reason});  // 0 before the first record
}

void DdsBridge::Impl::TakeCommands() {
  constexpr size_t kMax = 16;
  void* samples[kMax] = {};
  dds_sample_info_t infos[kMax];
  for (;;) {
    const dds_return_t n = dds_take(r_cmd, samples, infos, kMax, kMax);  // loaned samples
    if (n <= 0) break;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;  // disposal / unregistration notices
      const auto* c = static_cast<const shipsim_msgs_msg_dds__InstructorCommand_*>(samples[i]);
      InstructorFields f;
      f.ship_id = c->ship_id ? c->ship_id : "";
      f.action = static_cast<int64_t>(c->action);
      f.wave_height_m = c->wave_height_m, f.wave_period_s = c->wave_period_s;
      f.wave_direction_rad = c->wave_direction_rad, f.rudder_rad = c->rudder_rad, f.rps = c->rps;
      f.wave_spectrum = c->wave_spectrum, f.wave_gamma = c->wave_gamma, f.wave_spreading_s = c->wave_spreading_s;
      f.wave_components = c->wave_components, f.wave_directions = c->wave_directions, f.wave_seed = c->wave_seed;
      if (ForAnotherShip(f, limits)) {  // another simulator's command on the shared topic
        n_ignored.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      auto cmd = ValidateInstructorCommand(f, limits);
      if (!cmd) {
        Reject(cmd.error());
      } else if (!inbox->Push(*cmd)) {  // t_s = 0: the next tick
        n_inbox_full.fetch_add(1, std::memory_order_relaxed);
        Reject(std::string(ActionName(f.action)) + ": inbox full");
      } else {
        n_accepted.fetch_add(1, std::memory_order_relaxed);
      }
    }
    dds_return_loan(r_cmd, samples, n);
    if (static_cast<size_t>(n) < kMax) break;
  }
}

void DdsBridge::Impl::WatchShipId() {
  constexpr size_t kMax = 16;
  void* samples[kMax] = {};
  dds_sample_info_t infos[kMax];
  for (;;) {
    const dds_return_t n = dds_take(r_info, samples, infos, kMax, kMax);  // loaned samples
    if (n <= 0) break;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;  // a writer gone (unregistration, disposal): it was counted when seen
      const auto* s = static_cast<const shipsim_msgs_msg_dds__ShipInfo_*>(samples[i]);
      if (!s->ship_id || cfg.ship_id != s->ship_id) continue;  // another ship of the exercise
      const dds_instance_handle_t w = infos[i].publication_handle;
      if (w == own_info_handle) continue;  // our own ShipInfo
      if (std::find(clash_writers.begin(), clash_writers.end(), w) != clash_writers.end()) continue;
      // beyond kMaxClashWriters distinct writers (a simulator restarted dozens of times under our id) the list
      // stops growing: a writer not in it is counted at each of its samples, i.e. once, as ShipInfo is written
      // once per writer (a reconnection's redelivery aside); the count stays >= 1 all the same
      if (clash_writers.size() < kMaxClashWriters) clash_writers.push_back(w);
      n_clashes.fetch_add(1, std::memory_order_relaxed);
    }
    dds_return_loan(r_info, samples, n);
    if (static_cast<size_t>(n) < kMax) break;
  }
}

std::expected<std::unique_ptr<DdsBridge>, std::string> DdsBridge::Create(const DdsConfig& cfg, const StaticInfo& info,
                                                                         LoopMode mode, double rate_hz,
                                                                         CommandInbox* inbox,
                                                                         TripleBuffer<TickRecord>* state,
                                                                         TripleBuffer<LoopTelemetry>* telemetry) {
  std::unique_ptr<DdsBridge> b(new DdsBridge());
  b->impl_ = std::make_unique<Impl>();
  Impl& m = *b->impl_;
  m.cfg = cfg, m.info = info, m.mode = mode, m.rate_hz = rate_hz;
  m.inbox = inbox, m.state = state, m.telemetry = telemetry;
  if (auto r = m.Init(); !r) return std::unexpected(r.error());
  return b;
}

DdsBridge::~DdsBridge() = default;

void DdsBridge::Start() {
  if (impl_->thread.joinable()) return;
  impl_->stop.store(false);
  impl_->thread = std::thread([m = impl_.get()] { m->Run(); });
}

void DdsBridge::Stop() { impl_->Stop(); }

std::atomic<uint32_t>* DdsBridge::TickNotifier() {
  impl_->use_ticks.store(true);
  return &impl_->ticks;
}

void DdsBridge::SetCanSummary(const CanSummary& c) { impl_->can.Write(c); }

void DdsBridge::AttachDisturbance(const seakeeping::DisturbanceWaveSource* source) {
  impl_->disturbance_source = source;
}

DdsCounters DdsBridge::counters() {
  const Impl& m = *impl_;
  DdsCounters c;
  c.state_published = m.n_state.load(std::memory_order_relaxed);
  c.status_published = m.n_status.load(std::memory_order_relaxed);
  c.wavefield_published = m.n_wave.load(std::memory_order_relaxed);
  c.wavefield_with_disturbance = m.n_wave_disturbance.load(std::memory_order_relaxed);
  c.commands_accepted = m.n_accepted.load(std::memory_order_relaxed);
  c.commands_rejected = m.n_rejected.load(std::memory_order_relaxed);
  c.commands_ignored = m.n_ignored.load(std::memory_order_relaxed);
  c.inbox_full = m.n_inbox_full.load(std::memory_order_relaxed);
  c.write_errors = m.n_write_errors.load(std::memory_order_relaxed);
  c.ship_id_clashes = m.n_clashes.load(std::memory_order_relaxed);
  return c;
}

const std::string& DdsBridge::ship_id_check_error() const { return impl_->ship_id_check_error; }

}  // namespace shipsim::bridge

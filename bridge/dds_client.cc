#include "bridge/dds_client.h"

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>

#include "bridge/dds_bridge.h"
#include "bridge/dds_common.h"
#include "shipsim_msgs.h"

namespace shipsim::bridge {

using namespace detail;
using nlohmann::json;

namespace {
TopicKind Kind(Topic t) {
  switch (t) {
    case Topic::kShipState: return TopicKind::kShipState;
    case Topic::kShipInfo: return TopicKind::kShipInfo;
    case Topic::kSimStatus: return TopicKind::kSimStatus;
    case Topic::kWaveField: return TopicKind::kWaveField;
  }
  return TopicKind::kShipState;
}
std::string Str(const char* s) { return s ? s : ""; }

json ToJson(const shipsim_msgs_msg_dds__ShipState_& s) {
  return json{{"ship_id", Str(s.ship_id)},
              {"tick", s.tick},
              {"sim_time_s", s.sim_time_s},
              {"utc_time_s", s.utc_time_s},
              {"x_m", s.x_m},
              {"y_m", s.y_m},
              {"lat_deg", s.lat_deg},
              {"lon_deg", s.lon_deg},
              {"heading_rad", s.heading_rad},
              {"cog_rad", s.cog_rad},
              {"sog_mps", s.sog_mps},
              {"u_mps", s.u_mps},
              {"v_mps", s.v_mps},
              {"r_radps", s.r_radps},
              {"roll_rad", s.roll_rad},
              {"pitch_rad", s.pitch_rad},
              {"heave_m", s.heave_m},
              {"roll_rate_radps", s.roll_rate_radps},
              {"pitch_rate_radps", s.pitch_rate_radps},
              {"heave_rate_mps", s.heave_rate_mps},
              {"rudder_ordered_rad", s.rudder_ordered_rad},
              {"rudder_actual_rad", s.rudder_actual_rad},
              {"rps_ordered", s.rps_ordered},
              {"rps_actual", s.rps_actual},
              {"wave_x_n", s.wave_x_n},
              {"wave_y_n", s.wave_y_n},
              {"wave_k_nm", s.wave_k_nm},
              {"wave_n_nm", s.wave_n_nm},
              {"status_flags", s.status_flags},
              {"wave_surge_m", s.wave_surge_m},
              {"wave_sway_m", s.wave_sway_m},
              {"wave_heave_m", s.wave_heave_m},
              {"wave_roll_rad", s.wave_roll_rad},
              {"wave_pitch_rad", s.wave_pitch_rad},
              {"wave_yaw_rad", s.wave_yaw_rad}};
}

json ToJson(const shipsim_msgs_msg_dds__ShipInfo_& s) {
  return json{{"ship_id", Str(s.ship_id)},
              {"name", Str(s.name)},
              {"scenario", Str(s.scenario)},
              {"hull_model", Str(s.hull_model)},
              {"ship_file", Str(s.ship_file)},
              {"lpp_m", s.lpp_m},
              {"breadth_m", s.breadth_m},
              {"draft_m", s.draft_m},
              {"displacement_m3", s.displacement_m3},
              {"mass_kg", s.mass_kg},
              {"gm_m", s.gm_m},
              {"max_rudder_rad", s.max_rudder_rad},
              {"max_rudder_rate_radps", s.max_rudder_rate_radps},
              {"max_rps", s.max_rps},
              {"origin_lat_deg", s.origin_lat_deg},
              {"origin_lon_deg", s.origin_lon_deg}};
}

json ToJson(const shipsim_msgs_msg_dds__SimStatus_& s) {
  json rej = json::array();
  for (uint32_t i = 0; i < s.recent_rejections._length; ++i) {
    const auto& r = s.recent_rejections._buffer[i];
    rej.push_back({{"sim_time_s", r.sim_time_s}, {"source", Str(r.source)}, {"reason", Str(r.reason)}});
  }
  json can_reasons = json::object();  // {"wrong_length": n, ...}, as the telemetry JSON's can.rejected
  for (uint32_t i = 0; i < s.can_rejected_by_reason._length; ++i) {
    const auto& r = s.can_rejected_by_reason._buffer[i];
    can_reasons[Str(r.reason)] = r.count;
  }
  json can_sources = json::object();  // {"127245": n, ...}, as the telemetry JSON's can.source_rejected
  for (uint32_t i = 0; i < s.can_source_rejected._length; ++i) {
    const auto& r = s.can_source_rejected._buffer[i];
    can_sources[std::to_string(r.pgn)] = r.count;
  }
  return json{{"ship_id", Str(s.ship_id)},
              {"mode", Str(s.mode)},
              {"paused", s.paused},
              {"rate_hz", s.rate_hz},
              {"sim_time_s", s.sim_time_s},
              {"ticks", s.ticks},
              {"overruns", s.overruns},
              {"tick_compute_us_p50", s.tick_compute_us_p50},
              {"tick_compute_us_p99", s.tick_compute_us_p99},
              {"wake_latency_us_p99", s.wake_latency_us_p99},
              {"wake_latency_us_max", s.wake_latency_us_max},
              {"worker_results", s.worker_results},
              {"worker_late", s.worker_late},
              {"worker_latency_us_p99", s.worker_latency_us_p99},
              {"can_rx_frames", s.can_rx_frames},
              {"can_tx_frames", s.can_tx_frames},
              {"can_commands_accepted", s.can_commands_accepted},
              {"can_rejected", s.can_rejected},
              {"can_error_frames", s.can_error_frames},
              {"can_bus_off", s.can_bus_off},
              {"can_error_passive", s.can_error_passive},
              {"can_error_warning", s.can_error_warning},
              {"can_restarted", s.can_restarted},
              {"can_tx_timeout", s.can_tx_timeout},
              {"can_interface_down", s.can_interface_down},
              {"can_reopened", s.can_reopened},
              {"can_rx_kernel_dropped", s.can_rx_kernel_dropped},
              {"can_rx_backlogged", s.can_rx_backlogged},
              {"can_inbox_full", s.can_inbox_full},
              {"can_tx_queue_full", s.can_tx_queue_full},
              {"can_rejected_by_reason", can_reasons},
              {"can_source_rejected", can_sources},
              {"dds_commands_accepted", s.dds_commands_accepted},
              {"dds_commands_rejected", s.dds_commands_rejected},
              {"dds_commands_ignored", s.dds_commands_ignored},
              {"rudder_watchdog_trips", s.rudder_watchdog_trips},
              {"rudder_orders_overridden", s.rudder_orders_overridden},
              {"worker_rejected_nonfinite", s.worker_rejected_nonfinite},
              {"worker_rejected_implausible", s.worker_rejected_implausible},
              {"worker_exceptions", s.worker_exceptions},
              {"worker_stalls", s.worker_stalls},
              {"worker_degradations", s.worker_degradations},
              {"worker_degraded_ticks", s.worker_degraded_ticks},
              {"worker_weight", s.worker_weight},
              {"worker_not_ready", s.worker_not_ready},
              {"worker_restarts", s.worker_restarts},
              {"worker_diverged", s.worker_diverged},
              {"ship_id_clashes", s.ship_id_clashes},
              {"recent_rejections", rej}};
}

json ToJson(const shipsim_msgs_msg_dds__WaveField_& s) {
  json e = json::array();
  for (uint32_t i = 0; i < s.elevation_m._length; ++i) e.push_back(s.elevation_m._buffer[i]);
  return json{{"ship_id", Str(s.ship_id)}, {"sim_time_s", s.sim_time_s}, {"center_x_m", s.center_x_m},
              {"center_y_m", s.center_y_m}, {"spacing_m", s.spacing_m},   {"nx", s.nx},
              {"ny", s.ny},                 {"elevation_m", e},
              {"spectrum", s.spectrum},     {"height_m", s.height_m},     {"period_s", s.period_s},
              {"direction_rad", s.direction_rad}, {"gamma", s.gamma},     {"spreading_s", s.spreading_s},
              {"n_frequencies", s.n_frequencies}, {"n_directions", s.n_directions}, {"seed", s.seed},
              {"ramp", s.ramp}, {"disturbance", s.disturbance}};
}

json ToJson(TopicKind k, const void* p) {
  switch (k) {
    case TopicKind::kShipState: return ToJson(*static_cast<const shipsim_msgs_msg_dds__ShipState_*>(p));
    case TopicKind::kShipInfo: return ToJson(*static_cast<const shipsim_msgs_msg_dds__ShipInfo_*>(p));
    case TopicKind::kSimStatus: return ToJson(*static_cast<const shipsim_msgs_msg_dds__SimStatus_*>(p));
    case TopicKind::kWaveField: return ToJson(*static_cast<const shipsim_msgs_msg_dds__WaveField_*>(p));
    case TopicKind::kInstructorCommand: break;
  }
  return json::object();
}
}  // namespace

const char* TopicName(Topic t) { return DdsTopicName(Kind(t)); }

std::expected<Topic, std::string> ParseTopic(const std::string& s) {
  static constexpr struct {
    Topic t;
    const char* snake;
    const char* camel;
  } kTopics[] = {{Topic::kShipState, "ship_state", "ShipState"},
                 {Topic::kShipInfo, "ship_info", "ShipInfo"},
                 {Topic::kSimStatus, "sim_status", "SimStatus"},
                 {Topic::kWaveField, "wave_field", "WaveField"}};
  for (const auto& e : kTopics)
    if (s == e.snake || s == e.camel || s == TopicName(e.t)) return e.t;
  return std::unexpected("unknown topic '" + s + "' (ship_state, ship_info, sim_status, wave_field)");
}

struct DdsClient::Impl {
  DomainParticipant dp;
  struct Sub {
    Topic topic;
    dds_entity_t reader = 0;
  };
  std::vector<Sub> subs;
  dds_entity_t waitset = 0;
  dds_entity_t cmd_topic = 0, cmd_writer = 0;
  uint32_t sequence = 0;

  ~Impl() { LeaveDomain(&dp); }
};

std::expected<std::unique_ptr<DdsClient>, std::string> DdsClient::Create(const DdsConfig& cfg,
                                                                         const std::vector<Topic>& topics) {
  std::unique_ptr<DdsClient> c(new DdsClient());
  c->impl_ = std::make_unique<Impl>();
  Impl& m = *c->impl_;
  auto joined = JoinDomain(cfg);
  if (!joined) return std::unexpected(joined.error());
  m.dp = *joined;
  m.waitset = dds_create_waitset(m.dp.participant);
  if (m.waitset < 0) return std::unexpected(DdsError("dds_create_waitset", m.waitset));
  for (Topic t : topics) {
    bool dup = false;
    for (const auto& s : m.subs) dup = dup || s.topic == t;
    if (dup) continue;
    const TopicKind k = Kind(t);
    const dds_entity_t topic = dds_create_topic(m.dp.participant, Descriptor(k), DdsTopicName(k), nullptr, nullptr);
    if (topic < 0) return std::unexpected(DdsError(std::string("dds_create_topic(") + DdsTopicName(k) + ")", topic));
    dds_qos_t* q = ReaderQos(k);
    const dds_entity_t r = dds_create_reader(m.dp.participant, topic, q, nullptr);
    dds_delete_qos(q);
    if (r < 0) return std::unexpected(DdsError(std::string("dds_create_reader(") + DdsTopicName(k) + ")", r));
    const dds_entity_t rc = dds_create_readcondition(r, DDS_ANY_STATE);
    if (rc < 0) return std::unexpected(DdsError("dds_create_readcondition", rc));
    if (const dds_return_t a = dds_waitset_attach(m.waitset, rc, r); a < 0)
      return std::unexpected(DdsError("dds_waitset_attach", a));
    m.subs.push_back({t, r});
  }
  m.cmd_topic = dds_create_topic(m.dp.participant, Descriptor(TopicKind::kInstructorCommand),
                                 kTopicInstructorCommand, nullptr, nullptr);
  if (m.cmd_topic < 0)
    return std::unexpected(DdsError(std::string("dds_create_topic(") + kTopicInstructorCommand + ")", m.cmd_topic));
  dds_qos_t* q = WriterQos(TopicKind::kInstructorCommand, 0);
  m.cmd_writer = dds_create_writer(m.dp.participant, m.cmd_topic, q, nullptr);
  dds_delete_qos(q);
  if (m.cmd_writer < 0)
    return std::unexpected(DdsError(std::string("dds_create_writer(") + kTopicInstructorCommand + ")", m.cmd_writer));
  if (const dds_return_t rc = dds_set_status_mask(m.cmd_writer, DDS_PUBLICATION_MATCHED_STATUS); rc < 0)
    return std::unexpected(DdsError("dds_set_status_mask", rc));
  return c;
}

DdsClient::~DdsClient() = default;

std::vector<Sample> DdsClient::Poll(int timeout_ms) {
  std::vector<Sample> out;
  if (impl_->subs.empty()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(std::max(timeout_ms, 0)));
    return out;
  }
  if (dds_waitset_wait(impl_->waitset, nullptr, 0, DDS_MSECS(std::max(timeout_ms, 0))) < 0) return out;
  constexpr size_t kMax = 32;
  for (const auto& s : impl_->subs) {
    for (;;) {
      void* samples[kMax] = {};
      dds_sample_info_t infos[kMax];
      const dds_return_t n = dds_take(s.reader, samples, infos, kMax, kMax);
      if (n <= 0) break;
      const double now = WallUtcS();
      for (int i = 0; i < n; ++i)
        if (infos[i].valid_data) out.push_back({s.topic, ToJson(Kind(s.topic), samples[i]), now});
      dds_return_loan(s.reader, samples, n);
      if (static_cast<size_t>(n) < kMax) break;
    }
  }
  return out;
}

std::expected<void, std::string> DdsClient::Send(const InstructorRequest& r) {
  shipsim_msgs_msg_dds__InstructorCommand_ c{};
  c.ship_id = const_cast<char*>(r.ship_id.c_str());
  c.sequence_number = ++impl_->sequence;
  c.action = static_cast<shipsim_msgs_msg_dds__InstructorAction_>(static_cast<int>(r.action));
  c.wave_height_m = r.wave_height_m, c.wave_period_s = r.wave_period_s, c.wave_direction_rad = r.wave_direction_rad;
  c.rudder_rad = r.rudder_rad, c.rps = r.rps;
  // as given (the simulator validates): out-of-range integers are clamped into the IDL's types, not wrapped
  auto u16 = [](int v) { return static_cast<uint16_t>(std::clamp(v, 0, 65535)); };
  c.wave_spectrum = u16(r.wave_spectrum);
  c.wave_gamma = r.wave_gamma, c.wave_spreading_s = r.wave_spreading_s;
  c.wave_components = u16(r.wave_components), c.wave_directions = u16(r.wave_directions);
  c.wave_seed = r.wave_seed;
  if (const dds_return_t rc = dds_write(impl_->cmd_writer, &c); rc < 0)
    return std::unexpected(DdsError(std::string("dds_write(") + kTopicInstructorCommand + ")", rc));
  return {};
}

bool DdsClient::WaitForSimulator(int timeout_ms) {
  dds_publication_matched_status_t st{};
  if (dds_get_publication_matched_status(impl_->cmd_writer, &st) == DDS_RETCODE_OK && st.current_count > 0)
    return true;
  const dds_entity_t ws = dds_create_waitset(impl_->dp.participant);
  if (ws < 0) return false;
  const dds_time_t deadline = dds_time() + DDS_MSECS(std::max(timeout_ms, 0));
  bool matched = false;
  if (dds_waitset_attach(ws, impl_->cmd_writer, impl_->cmd_writer) == DDS_RETCODE_OK) {
    while (!matched) {
      if (dds_get_publication_matched_status(impl_->cmd_writer, &st) == DDS_RETCODE_OK && st.current_count > 0) {
        matched = true;
        break;
      }
      if (dds_waitset_wait_until(ws, nullptr, 0, deadline) <= 0 &&
          dds_time() >= deadline) {  // timeout (or error): one last look below
        matched = dds_get_publication_matched_status(impl_->cmd_writer, &st) == DDS_RETCODE_OK &&
                  st.current_count > 0;
        break;
      }
    }
  }
  dds_delete(ws);
  return matched;
}

}  // namespace shipsim::bridge

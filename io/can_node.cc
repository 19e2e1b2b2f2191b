#include "io/can_node.h"

#include <linux/can/error.h>
#include <poll.h>
#include <time.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "io/candump_log.h"
#include "rt_core/det_math.h"
#include "rt_core/geodesy.h"
#include "rt_core/kinematics.h"

namespace shipsim::io {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

int64_t MonoNs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Common decode path for live frames and replayed ones: DecodeCommandFrame (PGN and source checked before any
// fast-packet reassembly, so that a spoofed sender cannot occupy the assembler's streams), counted by reason and,
// for a rejected source, per PGN.
std::optional<DecodedCommand> Decode(const can_frame& f, const CanConfig& cfg, const CommandLimits& limits,
                                     FastPacketAssembler* assembler, CanCounters* c) {
  RejectReason why = RejectReason::kNone;
  const std::optional<DecodedCommand> cmd = DecodeCommandFrame(f, assembler, cfg, limits, &why);
  if (cmd) {
    ++c->commands_accepted;
    return cmd;
  }
  if (why == RejectReason::kNone) return std::nullopt;  // a fast packet still incomplete
  ++c->rejected[static_cast<size_t>(why)];
  if (why == RejectReason::kSourceNotAccepted) {
    const int i = CommandPgnIndex(ParseCanId(f.can_id)->pgn);  // the PGN is a command PGN: checked before the source
    if (i >= 0) ++c->source_rejected[static_cast<size_t>(i)];
  }
  return std::nullopt;
}

Command ToCommand(const DecodedCommand& d) {
  Command c;
  c.kind = d.kind == DecodedCommand::Kind::kRudderOrder ? CommandKind::kRudderOrder : CommandKind::kRpsOrder;
  c.source = CommandSource::kCan;
  c.value = d.value;
  return c;
}

}  // namespace

SensorValues SensorValuesFromRecord(const TickRecord& r, const CanConfig& cfg) {
  SensorValues v;
  v.rudder_angle_rad = r.rudder_rad;
  v.rudder_order_rad = r.rudder_order_rad;
  v.rudder_order_valid = true;
  v.engine_rpm = std::abs(r.rps) * 60.0;
  v.heading_rad = WrapTwoPi(r.psi_rad);
  v.rate_of_turn_radps = r.r_radps * dmath::Cos(r.phi_rad);  // psi_dot
  v.yaw_rad = std::remainder(r.psi_rad, kTwoPi);
  v.pitch_rad = 0;  // 4-DOF maneuvering: no pitch yet
  v.roll_rad = r.phi_rad;
  const GeodeticPoint p = LocalToGeodetic({cfg.origin_lat_deg, cfg.origin_lon_deg}, r.x_m, r.y_m);
  v.lat_deg = p.lat_deg;
  v.lon_deg = p.lon_deg;
  const GroundTrack g = GroundTrackFrom(r.u_mps, r.v_mps, r.psi_rad, r.phi_rad);
  v.cog_rad = g.cog_rad;
  v.sog_mps = g.sog_mps;
  v.stw_mps = std::sqrt(r.u_mps * r.u_mps + r.v_mps * r.v_mps);  // calm water, no current: STW = SOG
  return v;
}

CanNode::CanNode(const CanConfig& cfg, const CommandLimits& limits, std::unique_ptr<CanTransport> transport,
                 CommandInbox* inbox, TripleBuffer<TickRecord>* state, double dt_s, std::FILE* log)
    : cfg_(cfg), limits_(limits), transport_(std::move(transport)), inbox_(inbox), state_(state), dt_s_(dt_s),
      log_(log) {
  published_.Write(c_);
}

CanNode::~CanNode() { Stop(); }

void CanNode::Start() {
  stop_.store(false);
  thread_ = std::thread([this] {
    while (!stop_.load(std::memory_order_relaxed)) Poll(2);
  });
}

void CanNode::Stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

CanCounters CanNode::counters() {
  published_.Update();
  return published_.front();
}

void CanNode::Log(double t_s, const can_frame& f) {
  if (log_) std::fprintf(log_, "%s\n", FormatLogLine(t_s, transport_->name(), f).c_str());
}

void CanNode::Send(const can_frame& f, double t_s) {
  switch (transport_->Send(f)) {
    case IoStatus::kOk:
      ++c_.tx_frames;
      Log(t_s, f);
      break;
    case IoStatus::kWouldBlock: ++c_.tx_queue_full; break;
    case IoStatus::kDown:
      if (!down_) ++c_.interface_down;
      down_ = true;
      break;
    case IoStatus::kError: ++c_.tx_queue_full; break;
  }
}

void CanNode::HandleError(const can_frame& f) {
  ++c_.error_frames;
  if (f.can_id & CAN_ERR_BUSOFF) ++c_.bus_off;
  if (f.can_id & CAN_ERR_RESTARTED) ++c_.restarted;
  if (f.can_id & CAN_ERR_TX_TIMEOUT) ++c_.tx_timeout;
  if (f.can_id & CAN_ERR_CRTL) {
    const uint8_t d1 = f.data[1];
    if (d1 & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) ++c_.error_passive;
    if (d1 & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) ++c_.error_warning;
  }
}

void CanNode::HandleFrame(const can_frame& f, const RxInfo& info) {
  ++c_.rx_frames;
  c_.rx_kernel_dropped = info.dropped;
  if (f.can_id & CAN_ERR_FLAG) {
    HandleError(f);
    return;
  }
  // a command takes effect at the start of the tick after the one now being computed; the log records that time,
  // so that a replay applies it at the same tick
  const double t_apply = last_t_s_ + dt_s_;
  Log(t_apply, f);
  const auto cmd = Decode(f, cfg_, limits_, &assembler_, &c_);
  if (!cmd) return;
  if (!inbox_->Push(TimedCommand{t_apply, ToCommand(*cmd)})) ++c_.inbox_full;
}

void CanNode::SendOutputs() {
  const TickRecord& r = state_->front();
  const SensorValues base = SensorValuesFromRecord(r, cfg_);
  bool sid_used = false;
  for (size_t i = 0; i < cfg_.outputs.size() && i < next_due_s_.size(); ++i) {
    const OutputRate& o = cfg_.outputs[i];
    if (o.interval_s <= 0 || r.t_s + 1e-9 < next_due_s_[i]) continue;
    // next due time on the interval grid; a gap (paused, replay) does not cause a burst
    next_due_s_[i] += o.interval_s;
    if (next_due_s_[i] <= r.t_s) next_due_s_[i] = r.t_s + o.interval_s;
    SensorValues v = base;
    v.sid = sid_;
    sid_used = true;
    can_frame f{};
    if (EncodeSensorFrame(o.pgn, v, cfg_, o.priority, &f)) Send(f, r.t_s);
  }
  if (sid_used) sid_ = static_cast<uint8_t>((sid_ + 1) % 253);
}

void CanNode::Poll(int timeout_ms) {
  if (down_) {
    const int64_t now = MonoNs();
    if (now - last_reopen_ns_ > 1'000'000'000) {  // try to recover once a second
      last_reopen_ns_ = now;
      if (transport_->Reopen()) {
        down_ = false;
        ++c_.reopened;
      }
    }
  }
  if (!down_) {
    pollfd p{transport_->fd(), POLLIN, 0};
    const int n = poll(&p, 1, timeout_ms);
    state_->Update();
    last_t_s_ = state_->front().t_s;
    if (n > 0 && (p.revents & (POLLERR | POLLHUP | POLLNVAL))) {
      if (!down_) ++c_.interface_down;
      down_ = true;
    }
    can_frame f;
    RxInfo info;
    int taken = 0;
    for (; taken < kRxBurst; ++taken) {  // bounded, so outputs still go out under a flood
      const IoStatus s = transport_->Receive(&f, &info);
      if (s == IoStatus::kOk) {
        HandleFrame(f, info);
        continue;
      }
      if (s == IoStatus::kDown) {
        if (!down_) ++c_.interface_down;
        down_ = true;
      }
      break;
    }
    if (taken == kRxBurst) ++c_.rx_backlogged;
    SendOutputs();
  } else {
    struct timespec ts{0, timeout_ms * 1'000'000L};
    nanosleep(&ts, nullptr);
  }
  if (log_) std::fflush(log_);
  published_.Write(c_);
}

std::expected<ReplayCommands, std::string> LoadReplay(const std::string& path, const CanConfig& cfg,
                                                      const CommandLimits& limits) {
  std::ifstream in(path);
  if (!in) return std::unexpected(path + ": cannot open the CAN log");
  ReplayCommands out;
  FastPacketAssembler assembler;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    auto l = ParseLogLine(line);
    if (!l) return std::unexpected(path + ":" + std::to_string(n) + ": " + l.error());
    const auto id = ParseCanId(l->frame.can_id);
    if (id && id->source == cfg.source_address) continue;  // our own output
    ++out.counters.rx_frames;
    if (l->frame.can_id & CAN_ERR_FLAG) continue;
    if (const auto cmd = Decode(l->frame, cfg, limits, &assembler, &out.counters)) {
      out.commands.push_back({l->t_s, ToCommand(*cmd)});
    }
  }
  return out;
}

}  // namespace shipsim::io

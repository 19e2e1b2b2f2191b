#include "tools/session/can_attachment.h"

#include <cerrno>
#include <cstring>

#include "tools/session/run_session.h"

namespace shipsim::tools {

std::expected<std::unique_ptr<CanAttachment>, std::string> CanAttachment::Attach(const config::Scenario& sc,
                                                                                 const ShipModel& model,
                                                                                 const RunOptions& opt, Loop& loop) {
  if (opt.can_log_file.empty() && opt.can_interface.empty() && opt.can_replay_file.empty()) return nullptr;
  io::CanConfig cfg = sc.can.value_or(io::CanConfig{});
  cfg.interface = opt.can_interface.empty() ? "can0" : opt.can_interface;
  const io::CommandLimits limits{model.params.steering.max_angle_rad, model.params.engine.max_rps};
  std::unique_ptr<CanAttachment> a(new CanAttachment);
  if (!opt.can_log_file.empty()) {
    a->log_.reset(std::fopen(opt.can_log_file.c_str(), "w"));
    if (!a->log_) return std::unexpected("--can-log " + opt.can_log_file + ": " + std::strerror(errno));
  }
  if (!opt.can_interface.empty()) {
    auto t = io::SocketCanTransport::Open(opt.can_interface, io::CommandFilters());
    if (!t) return std::unexpected("--can " + opt.can_interface + ": " + t.error());
    loop.AttachInbox(&a->inbox_, /*watchdog=*/true);
    loop.AttachOutbox(&a->state_);
    a->node_ = std::make_unique<io::CanNode>(cfg, limits, std::move(*t), &a->inbox_, &a->state_, loop.dt_s(),
                                             a->log_.get());
  }
  if (!opt.can_replay_file.empty()) {
    auto rp = io::LoadReplay(opt.can_replay_file, cfg, limits);
    if (!rp) return std::unexpected(rp.error());
    a->replay_counters_ = rp->counters;
    loop.AttachInbox(&a->replay_inbox_, /*watchdog=*/true);
    a->replay_feed_.emplace(&a->replay_inbox_, std::move(rp->commands));
    a->replay_feed_->Feed();
  }
  return a;
}

void CanAttachment::Start() {
  if (node_) node_->Start();
}

void CanAttachment::Feed() {
  if (replay_feed_) replay_feed_->Feed();
}

void CanAttachment::Stop() {
  if (node_) node_->Stop();
}

std::optional<io::CanCounters> CanAttachment::counters() {
  if (replay_counters_) return replay_counters_;
  if (node_) return node_->counters();
  return std::nullopt;
}

bridge::CanSummary CanSummaryOf(const io::CanCounters& c) {
  bridge::CanSummary s;
  s.rx_frames = c.rx_frames, s.tx_frames = c.tx_frames;
  s.commands_accepted = c.commands_accepted, s.rejected = c.rejected_total();
  s.error_frames = c.error_frames, s.bus_off = c.bus_off, s.error_passive = c.error_passive;
  s.error_warning = c.error_warning, s.restarted = c.restarted, s.tx_timeout = c.tx_timeout;
  s.interface_down = c.interface_down, s.reopened = c.reopened;
  s.rx_kernel_dropped = c.rx_kernel_dropped, s.rx_backlogged = c.rx_backlogged;
  s.inbox_full = c.inbox_full, s.tx_queue_full = c.tx_queue_full;
  for (size_t i = 1; i < c.rejected.size() && s.n_reasons < s.rejected_by_reason.size(); ++i) {
    s.rejected_by_reason[s.n_reasons++] = {io::RejectReasonName(static_cast<io::RejectReason>(i)), c.rejected[i]};
  }
  for (size_t i = 0; i < io::kCommandPgns.size() && i < s.source_rejected.size(); ++i) {
    s.source_rejected[i] = {io::kCommandPgns[i], c.source_rejected[i]};
    s.n_source_pgns = i + 1;
  }
  return s;
}

bridge::CanSummary CanAttachment::Summary() {
  return CanSummaryOf(node_ ? node_->counters() : replay_counters_.value_or(io::CanCounters{}));
}

std::optional<bridge::CanSummary> CanAttachment::ReplaySummary() const {
  if (!replay_counters_) return std::nullopt;
  return CanSummaryOf(*replay_counters_);
}

void CanAttachment::AddTelemetry(nlohmann::json* j) {
  if (node_) (*j)["can"] = CanCountersJson(node_->counters());
  if (replay_counters_) (*j)["can_replay"] = CanCountersJson(*replay_counters_);
}

nlohmann::json CanCountersJson(const io::CanCounters& c) {
  nlohmann::json rejected = nlohmann::json::object();
  for (size_t i = 1; i < c.rejected.size(); ++i) {
    rejected[io::RejectReasonName(static_cast<io::RejectReason>(i))] = c.rejected[i];
  }
  // per command PGN, keyed by its number: frames dropped because their source is not allowed for that PGN
  nlohmann::json source_rejected = nlohmann::json::object();
  for (size_t i = 0; i < io::kCommandPgns.size(); ++i) {
    source_rejected[std::to_string(io::kCommandPgns[i])] = c.source_rejected[i];
  }
  return {{"rx_frames", c.rx_frames},         {"tx_frames", c.tx_frames},
          {"tx_queue_full", c.tx_queue_full}, {"rx_kernel_dropped", c.rx_kernel_dropped},
          {"error_frames", c.error_frames},   {"bus_off", c.bus_off},
          {"error_passive", c.error_passive}, {"error_warning", c.error_warning},
          {"restarted", c.restarted},         {"tx_timeout", c.tx_timeout},
          {"interface_down", c.interface_down}, {"reopened", c.reopened},
          {"commands_accepted", c.commands_accepted}, {"inbox_full", c.inbox_full},
          {"rx_backlogged", c.rx_backlogged},
          {"rejected_total", c.rejected_total()}, {"rejected", rejected},
          {"source_rejected", source_rejected}};
}

}  // namespace shipsim::tools

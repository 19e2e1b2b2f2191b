#include "tools/session/dds_attachment.h"

#include <fmt/format.h>

#include "tools/common/dds_common.h"
#include "tools/session/run_session.h"

namespace shipsim::tools {

DdsAttachment::DdsAttachment(bridge::DdsConfig cfg, const config::Scenario& sc, const ShipModel& model,
                             const LoopConfig& lc, Loop& loop)
    : cfg_(std::move(cfg)) {
  if (!cfg_.enabled) return;
  if (cfg_.config_file.empty()) cfg_.config_file = DefaultDdsConfigFile();
  auto b = bridge::DdsBridge::Create(cfg_, StaticInfoFor(sc, model), lc.mode, lc.rate_hz, &inbox_, &state_,
                                     &telemetry_);
  if (!b) {
    error_ = b.error();
  } else if (!loop.AttachInbox(&inbox_) || !loop.AttachOutbox(&state_) || !loop.AttachTelemetryOut(&telemetry_)) {
    error_ = "the loop has no free inbox/outbox left for it";
  } else {
    bridge_ = std::move(*b);
    loop.AttachTickNotifier(bridge_->TickNotifier());  // the publisher sleeps until each tick instead of polling
  }
  if (!bridge_) {
    RunWarning(fmt::format("DDS bridge not started ({}); running without DDS (domain {}, config {})", error_,
                           cfg_.domain_id, cfg_.config_file.empty() ? "Cyclone default" : cfg_.config_file));
  } else if (const std::string& e = bridge_->ship_id_check_error(); !e.empty()) {
    RunWarning(fmt::format("DDS: cannot check that no other simulator publishes ship id '{}' ({}); running without "
                           "that check",
                           cfg_.ship_id, e));
  }
}

std::optional<std::string> DdsAttachment::ShipIdWarning() {
  if (!bridge_) return std::nullopt;
  const uint64_t n = bridge_->counters().ship_id_clashes;
  if (n <= clashes_warned_) return std::nullopt;
  clashes_warned_ = n;
  return fmt::format("DDS: another simulator publishes ship id '{}' on domain {} ({} other writer{}): its state "
                     "and ours merge on the bridge consoles and both take its commands; give each process its own "
                     "--ship-id (dds.ship_id in the scenario)",
                     cfg_.ship_id, cfg_.domain_id, n, n == 1 ? "" : "s");
}

void DdsAttachment::AttachDisturbance(const seakeeping::DisturbanceWaveSource* source) {
  if (bridge_) bridge_->AttachDisturbance(source);
}

void DdsAttachment::Start() {
  if (bridge_) bridge_->Start();
}

void DdsAttachment::Stop() {
  if (bridge_) bridge_->Stop();
}

void DdsAttachment::SetCanSummary(const bridge::CanSummary& c) {
  if (bridge_) bridge_->SetCanSummary(c);
}

std::optional<bridge::DdsCounters> DdsAttachment::counters() {
  if (!bridge_) return std::nullopt;
  return bridge_->counters();
}

void DdsAttachment::AddTelemetry(nlohmann::json* j) {
  if (bridge_) {
    nlohmann::json d = DdsCountersJson(bridge_->counters());
    d["enabled"] = true;
    d["domain_id"] = cfg_.domain_id;
    d["ship_id"] = cfg_.ship_id;
    d["config_file"] = cfg_.config_file;  // the settings in force: the scenario's dds: section under the flags
    d["state_rate_hz"] = cfg_.state_rate_hz;
    if (const std::string& e = bridge_->ship_id_check_error(); !e.empty()) d["ship_id_check_error"] = e;
    (*j)["dds"] = d;
  } else if (cfg_.enabled) {
    (*j)["dds"] = {{"enabled", false}, {"error", error_}};
  }
}

}  // namespace shipsim::tools

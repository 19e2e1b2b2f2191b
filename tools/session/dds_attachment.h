// The DDS bridge of a run: its own inbox, state outbox and telemetry outbox on the loop, and the loop's tick
// notifier. A bridge that cannot be created (no usable interface, a bad XML file) is a warning, not an error: the
// attachment is then inactive and the simulator runs on without DDS.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "bridge/dds_bridge.h"
#include "bridge/dds_config.h"
#include "config/config.h"
#include "rt_core/loop/loop.h"

namespace shipsim::tools {

class DdsAttachment {
 public:
  // `cfg.enabled` false: nothing happens. An empty `cfg.config_file` takes DefaultDdsConfigFile().
  DdsAttachment(bridge::DdsConfig cfg, const config::Scenario& sc, const ShipModel& model, const LoopConfig& lc,
                Loop& loop);

  bool active() const { return bridge_ != nullptr; }
  void Start();  // the publisher threads, before the loop's
  void Stop();   // after the loop has ended
  void SetCanSummary(const bridge::CanSummary& c);
  // Before Start: WaveField adds this source's waves (bridge::DdsBridge::AttachDisturbance).
  void AttachDisturbance(const seakeeping::DisturbanceWaveSource* source);
  std::optional<bridge::DdsCounters> counters();
  const std::string& error() const { return error_; }  // why the bridge was not started, when asked for
  // Another simulator publishing our ship id (DdsCounters::ship_id_clashes): the warning to print when the count of
  // such writers has risen since the last call (so once for one other simulator), naming the id; nothing otherwise.
  // The run goes on: it is the operator's mistake, not the simulator's. Main thread, any time.
  std::optional<std::string> ShipIdWarning();
  // "dds" into the telemetry JSON: the counters and settings, or {enabled: false, error} when it could not start
  void AddTelemetry(nlohmann::json* j);

 private:
  bridge::DdsConfig cfg_;
  CommandInbox inbox_;
  TripleBuffer<TickRecord> state_;
  TripleBuffer<LoopTelemetry> telemetry_;
  std::unique_ptr<bridge::DdsBridge> bridge_;
  std::string error_;
  uint64_t clashes_warned_ = 0;
};

}  // namespace shipsim::tools

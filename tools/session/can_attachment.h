// The CAN side of a run: a live node on a SocketCAN interface (--can; orders in, sensor PGNs out, optionally logged
// with --can-log) and/or a recorded log's inbound frames replayed through their own inbox (--can-replay). Both feed
// watched inboxes (the rudder watchdog covers them).
#pragma once

#include <cstdio>
#include <expected>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "bridge/dds_bridge.h"
#include "config/config.h"
#include "io/can_node.h"
#include "rt_core/loop/loop.h"
#include "tools/session/command_feeder.h"

namespace shipsim::tools {

struct RunOptions;

class CanAttachment {
 public:
  // Opens the log, the interface and the replay and attaches them to `loop`; null when the options ask for none.
  // Errors (a log or an interface that cannot be opened, an unreadable replay) name the option.
  static std::expected<std::unique_ptr<CanAttachment>, std::string> Attach(const config::Scenario& sc,
                                                                           const ShipModel& model,
                                                                           const RunOptions& opt, Loop& loop);

  void Start();  // the node's threads, before the loop's
  void Feed();   // the replay, from the main thread while the loop runs
  void Stop();   // after the loop has ended

  // the live node's counters, else the replay's
  std::optional<io::CanCounters> counters();
  bool live() const { return node_ != nullptr; }
  bridge::CanSummary Summary();  // the live node's, else the replay's
  std::optional<bridge::CanSummary> ReplaySummary() const;
  // "can" (live node) and "can_replay" (replay) into the telemetry JSON
  void AddTelemetry(nlohmann::json* j);

 private:
  CanAttachment() = default;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> log_{nullptr, &std::fclose};
  CommandInbox inbox_, replay_inbox_;
  TripleBuffer<TickRecord> state_;
  std::unique_ptr<io::CanNode> node_;
  std::optional<CommandFeeder> replay_feed_;
  std::optional<io::CanCounters> replay_counters_;
};

nlohmann::json CanCountersJson(const io::CanCounters& c);
// The counters as SimStatus carries them (the bridge never sees io's types).
bridge::CanSummary CanSummaryOf(const io::CanCounters& c);

}  // namespace shipsim::tools

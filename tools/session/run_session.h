// A run of the fixed-rate loop on a scenario (`shipsim run`, tools/commands/run_command.h), in real-time or
// deterministic mode. RunSession composes the loop with its attachments, each set up and torn down on its own:
// CAN (live node or replay, can_attachment.h), the DDS bridge (dds_attachment.h), the trace (trace_writer.h), the
// telemetry file (telemetry_file.h) and the status line (status_line.h).
#pragma once

#include <atomic>
#include <expected>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bridge/dds_bridge.h"
#include "bridge/dds_config.h"
#include "config/config.h"
#include "io/can_node.h"
#include "rt_core/loop/loop.h"
#include "rt_core/loop/worker.h"

namespace shipsim::tools {

inline bridge::DdsConfig DdsDisabled() {
  bridge::DdsConfig c;
  c.enabled = false;
  return c;
}

struct RunOptions {
  std::string scenario_file;
  bool deterministic = false;
  double speed = 1.0;                 // x real time; 0 = as fast as possible ("--speed max")
  std::optional<double> duration_s;   // overrides the scenario's
  std::optional<double> rate_hz;      // overrides the scenario's (dt = 1/rate)
  std::string trace_file, telemetry_file;
  double worker_jitter_ms = 0;
  std::vector<std::string> worker_faults;  // RunMain only: --worker-fault KIND@START[:DURATION] (worker_faults.h)
  int rt_priority = 0;                // SCHED_FIFO priority, 0 = normal scheduling
  bool mlock = false;
  int cpu = -1;                       // pin the loop thread to this CPU, -1 = no pinning
  // real time: wake this long before each deadline to warm up (0 = off, the default; docs/realtime.md)
  double prewake_us = 0;
  double spin_us = 0;
  bool status = true;                 // live status line when stderr is a terminal
  std::string waves;                  // --waves: the sea from the start instead of the scenario's (shipsim run)
  bool no_panel = false;              // --no-panel: the table model alone in a scenario with seakeeping.panel
  bool no_panel_cache = false;        // --no-panel-cache: build the panel system, do not read or keep it
  std::string can_interface;          // --can IFACE: SocketCAN node on this interface
  std::string can_log_file;           // --can-log FILE: all CAN traffic, candump -l format, simulation time
  std::string can_replay_file;        // --can-replay FILE: feed a recorded log's inbound frames (deterministic)
  // DDS bridge. Off for library callers (tests) unless they ask; `shipsim run` turns it on unless
  // --no-dds. An empty config_file takes tools::DefaultDdsConfigFile() (config/dds/loopback.xml of the tree).
  bridge::DdsConfig dds = DdsDisabled();
  // RunMain only: which DDS settings the command line gave. The others come from the scenario's `dds:` section
  // when it has one (its `enabled` included), else from `dds`.
  struct DdsGiven {
    bool domain_id = false, config_file = false, ship_id = false, state_rate_hz = false, no_dds = false;
  } dds_given;
};

struct RunResult {
  LoopTelemetry telemetry;
  TickRecord final_record;
  bool stopped_by_signal = false;
  std::optional<io::CanCounters> can;  // when a CAN node or a replay ran
  std::optional<bridge::DdsCounters> dds;  // when the DDS bridge ran
  std::string dds_error;                   // why the bridge could not be started (DDS asked for, run went on)
};

// Runs a loaded scenario. `worker` (may be null: calm water needs none) is driven on its own thread; `stop` ends
// the run at a tick boundary. Writes the trace and telemetry files named in `opt`.
// Errors (a CAN interface that cannot be opened, an unreadable replay log) are returned as text. A DDS bridge that
// cannot be created is not an error: a warning names the cause and the run goes on without DDS.
std::expected<RunResult, std::string> RunSession(const config::Scenario& scenario, const ShipModel& model,
                                                 const RunOptions& opt, SeakeepingWorker* worker,
                                                 const std::atomic<bool>& stop);

nlohmann::json TelemetryJson(const LoopTelemetry& t, const LoopConfig& c);
nlohmann::json FinalStateJson(const TickRecord& r);
nlohmann::json CanCountersJson(const io::CanCounters& c);  // can_attachment.cc

// "shipsim run: warning: MSG" on stderr: what a run goes on without (refused real-time options, no DDS).
void RunWarning(const std::string& msg);

}  // namespace shipsim::tools

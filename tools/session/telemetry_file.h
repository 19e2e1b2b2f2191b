// The run's --telemetry: JSON rewritten atomically every second while the loop runs (readable by a monitor) and a
// final one at exit with the final state. What goes in beside the loop's own telemetry (CAN, DDS) comes from
// `compose`.
#pragma once

#include <chrono>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "rt_core/loop/loop.h"

namespace shipsim::tools {

class TelemetryFile {
 public:
  using Compose = std::function<nlohmann::json(const LoopTelemetry&)>;
  // `path` empty: writes nothing
  TelemetryFile(std::string path, Compose compose);
  void Update(Loop& loop, std::chrono::steady_clock::time_point now);  // main thread, while the loop runs
  void Final(const LoopTelemetry& t, const TickRecord& final_record, bool stopped_by_signal);

 private:
  std::string path_;
  Compose compose_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace shipsim::tools

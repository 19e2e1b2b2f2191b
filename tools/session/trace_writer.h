// The run's --trace: the state at every tick as CSV (`tick` and the maneuver CSV's columns), taken from the loop's
// trace queue on the main thread; values as shortest round-trip decimals, so that a trace is as exact as the state.
// The file is flushed at least every kTraceFlushInterval (and the header at once), so that a run killed without a
// chance to clean up (SIGKILL, a crash) leaves every row written until then but the last interval's, and at most
// a torn last line: the stream's buffer only ever reaches the file as a prefix of what was written.
#pragma once

#include <chrono>
#include <expected>
#include <fstream>
#include <memory>
#include <string>

#include "rt_core/loop/loop.h"

namespace shipsim::tools {

inline constexpr std::chrono::milliseconds kTraceFlushInterval{200};

class TraceWriter {
 public:
  // Opens the file, writes the header and attaches the queue to `loop`; the error names the file.
  static std::expected<std::unique_ptr<TraceWriter>, std::string> Attach(const std::string& path, Loop& loop);
  // Writes what the queue holds, and flushes if kTraceFlushInterval has passed since the last flush (`final`: at
  // once). Call it while the loop runs and once, final, after it ended.
  void Drain(bool final = false);

 private:
  explicit TraceWriter(std::ofstream file) : file_(std::move(file)) {}
  std::ofstream file_;
  std::chrono::steady_clock::time_point last_flush_ = std::chrono::steady_clock::now();
  TraceQueue queue_;
};

std::string TraceHeader();
std::string TraceLine(const TickRecord& r);

}  // namespace shipsim::tools

// The run's --trace: the state at every tick as CSV (`tick` and the maneuver CSV's columns), taken from the loop's
// trace queue on the main thread; values as shortest round-trip decimals, so that a trace is as exact as the state.
// The file is flushed at least every kTraceFlushInterval (and the header at once), so that a run killed without a
// chance to clean up (SIGKILL, a crash) leaves every row written until then but the last interval's, and at most
// a torn last line: the stream's buffer only ever reaches the file as a prefix of what was written.
// In waves (a seakeeping database or a worker attached) the rows go on with the wave forces fed to the step
// (wave_x_n, wave_y_n, wave_k_nm, wave_n_nm: maneuvering axes, about the body origin), the panel solver's weight in
// them (worker_weight: 0 the table model, 1 the panel solver; docs/live_coupling.md) and the record's flags
// (rt_core/loop/records.h TickFlags, decimal).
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
  static std::expected<std::unique_ptr<TraceWriter>, std::string> Attach(const std::string& path, Loop& loop,
                                                                       bool wave_columns = false);
  // Writes what the queue holds, and flushes if kTraceFlushInterval has passed since the last flush (`final`: at
  // once). Call it while the loop runs and once, final, after it ended.
  void Drain(bool final = false);

 private:
  TraceWriter(std::ofstream file, bool wave_columns) : file_(std::move(file)), wave_columns_(wave_columns) {}
  std::ofstream file_;
  bool wave_columns_ = false;
  std::chrono::steady_clock::time_point last_flush_ = std::chrono::steady_clock::now();
  TraceQueue queue_;
};

std::string TraceHeader(bool wave_columns = false);
std::string TraceLine(const TickRecord& r, bool wave_columns = false);

}  // namespace shipsim::tools

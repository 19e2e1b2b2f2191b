// The run's --trace: the state at every tick as CSV (`tick` and the maneuver CSV's columns), taken from the loop's
// trace queue on the main thread; values as shortest round-trip decimals, so that a trace is as exact as the state.
#pragma once

#include <expected>
#include <fstream>
#include <memory>
#include <string>

#include "rt_core/loop/loop.h"

namespace shipsim::tools {

class TraceWriter {
 public:
  // Opens the file, writes the header and attaches the queue to `loop`; the error names the file.
  static std::expected<std::unique_ptr<TraceWriter>, std::string> Attach(const std::string& path, Loop& loop);
  void Drain();  // writes what the queue holds; call it while the loop runs and once after it ended

 private:
  explicit TraceWriter(std::ofstream file) : file_(std::move(file)) {}
  std::ofstream file_;
  TraceQueue queue_;
};

std::string TraceHeader();
std::string TraceLine(const TickRecord& r);

}  // namespace shipsim::tools

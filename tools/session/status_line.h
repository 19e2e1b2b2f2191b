// The run's live status line on stderr, when it is a terminal (and not --no-status): sim time, heading, speed,
// rudder, rps, tick p99, overruns and, while a scenario maneuver owns the rudder (kFlagRudderProgram), "PROGRAM"
// with the count of other producers' rudder orders it overrode. Redrawn in place four times a second; a newline
// at the end.
#pragma once

#include <chrono>
#include <string>

#include "rt_core/loop/loop.h"

namespace shipsim::tools {

class StatusLine {
 public:
  explicit StatusLine(bool wanted);  // shown if wanted and stderr is a terminal
  ~StatusLine() { End(); }
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;
  void Update(Loop& loop, std::chrono::steady_clock::time_point now);  // main thread, while the loop runs
  void End();  // ends the line (once)
  void Break();  // a newline if the line is shown, so that a message printed next has a line of its own

 private:
  bool shown_;
  bool drawn_ = false;  // the current line holds a status text (not ended yet)
  std::chrono::steady_clock::time_point last_;
};

std::string StatusText(const TickRecord& r, const LoopTelemetry& t);

}  // namespace shipsim::tools

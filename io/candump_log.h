// can-utils' candump log format (`candump -l`): "(SECONDS.MICROS) IFACE ID#DATA", 3 hex digits for a standard
// id, 8 for an extended one, "#R" for RTR. shipsim's logs use simulation time for SECONDS (docs/can.md).
#pragma once

#include <linux/can.h>

#include <expected>
#include <string>
#include <string_view>

namespace shipsim::io {

struct LogLine {
  double t_s = 0;
  std::string interface;
  can_frame frame{};
};

// Timestamps are 0 <= t < 1e10 s (candump's ten digits of seconds); ParseLogLine rejects others.
inline constexpr double kMaxLogTimeS = 1e10;

std::string FormatLogLine(double t_s, std::string_view interface, const can_frame& frame);
// Parses one line; the message says what is wrong (a time outside [0, kMaxLogTimeS) is an error).
std::expected<LogLine, std::string> ParseLogLine(std::string_view line);

}  // namespace shipsim::io

// `shipsim autopilot --can IFACE --course DEG [--gains FILE]`: the reference autopilot on the bus (docs/autopilot.md).
// Reads the simulator's heading (127250) and rate of turn (127251), steers the set course by the shared heading PID
// (rt_core/heading_pid.h, gains from a file under config/autopilot/) with rudder angle orders (127245), optionally
// changes course on a schedule (--course-change DEG --at S), and writes a report (--report FILE, JSON).
#pragma once

#include <string>
#include <vector>

#include "tools/commands/command.h"

namespace shipsim::tools {

struct AutopilotOptions {
  std::string interface;
  double course_deg = 0;                 // the set course, [0, 360)
  std::string gains_file;                // empty: config/autopilot/s175.yaml beside the executable's tree
  std::vector<double> change_deg, at_s;  // course changes (+ starboard) and their times, pairwise
  double duration_s = 0;                 // 0: until a signal
  double settle_s = 60;                  // the report's steady windows start this long after a course is set
  double speed = 1;                      // the simulator's time scale (shipsim run --speed N): our clock runs N x
  double wait_s = 10;                    // give up when no heading arrives for this long (wall time)
  std::string report_file;
  std::string scenario_file;             // optional: the CAN settings (simulator's address, instances) from it
  int source = 0x23;                     // our source address
};

// The schedule's and the options' consistency; an error message naming the flag, or empty.
std::string CheckAutopilotOptions(const AutopilotOptions& o);
// The default gains file: config/autopilot/s175.yaml of the tree holding the executable (<repo>/build/bin/shipsim
// or <root>/bin/shipsim, as in the VM image); empty when it is not there.
std::string DefaultAutopilotGainsFile();

int AutopilotMain(const AutopilotOptions& opt);
CommandHandler AddAutopilotCommand(CLI::App* parent);

}  // namespace shipsim::tools

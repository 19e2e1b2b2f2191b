// `shipsim instructor ACTION [VALUES]`: send one instructor command over DDS and exit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/commands/command.h"

namespace shipsim::tools {

struct InstructorOptions {
  std::string action;               // pause, resume, reset, waves, rudder, telegraph
  // waves H_M T_S DIR_DEG | waves jonswap|pm HS_M TP_S DIR_DEG [gamma G] [spreading S] [directions M]
  // [components N] [seed K] | rudder DEG | telegraph RPM
  std::vector<std::string> args;
  std::string ship_id = "ship1";
  uint32_t domain_id = 0;
  std::string config_file;
  double timeout_s = 5;             // wait this long for the simulator's command reader to match
};
// Sends one InstructorCommand (values as given: the bridge validates). Exit 0 sent, 2 bad arguments, 1 DDS error,
// 3 no simulator matched within the timeout.
int InstructorMain(const InstructorOptions& opt);
CommandHandler AddInstructorCommand(CLI::App* parent);

}  // namespace shipsim::tools

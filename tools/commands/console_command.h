// `shipsim console`: a live conning display on the DDS topics with keyboard instructor commands.
#pragma once

#include <cstdint>
#include <string>

#include "tools/commands/command.h"

namespace shipsim::tools {

struct ConsoleOptions {
  std::string ship_id = "ship1";
  uint32_t domain_id = 0;
  std::string config_file;
  double duration_s = 0;            // 0: until q or a signal
};
// The conning display (ANSI escapes on a terminal, keyboard instructor commands); without a terminal one text
// snapshot per second on stdout.
int ConsoleMain(const ConsoleOptions& opt);
CommandHandler AddConsoleCommand(CLI::App* parent);

}  // namespace shipsim::tools

// `shipsim check-config FILE...`: validate ship and scenario files. Exit 0 all valid, 2 otherwise; every error on
// stderr as FILE:LINE: KEY: message.
#pragma once

#include <string>
#include <vector>

#include "tools/commands/command.h"

namespace shipsim::tools {

int CheckConfigMain(const std::vector<std::string>& files);
CommandHandler AddCheckConfigCommand(CLI::App* parent);

}  // namespace shipsim::tools

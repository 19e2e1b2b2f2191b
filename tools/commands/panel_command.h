// `shipsim panel mesh|radiation|convergence`: the panel method's group of subcommands (meshes and hydrostatics,
// radiation added mass and damping, convergence studies), registered like the top-level ones.
#pragma once

#include "tools/commands/command.h"

namespace shipsim::tools {

CommandHandler AddPanelCommand(CLI::App* parent);

}  // namespace shipsim::tools

// `shipsim run SCENARIO`: the fixed-rate loop on a scenario (tools/session/run_session.h), in real-time or
// deterministic mode, with trace, telemetry, a live status line and clean shutdown on SIGINT/SIGTERM.
#pragma once

#include "tools/commands/command.h"
#include "tools/session/run_session.h"

namespace shipsim::tools {

// Installs the SIGINT/SIGTERM handlers; prints the final state as one JSON line. Exit 0 (also when stopped by a
// signal), 2 bad input, 1 the run could not start (CAN, trace file).
int RunMain(const RunOptions& opt);
CommandHandler AddRunCommand(CLI::App* parent);

}  // namespace shipsim::tools

// shipsim: the one executable. Subcommands wire config, rt_core, io and bridge; `shipsim SUBCOMMAND --help`.
// Each subcommand lives in tools/commands/<name>_command.{h,cc} and registers through Add<Name>Command
// (tools/commands/command.h); this file is the table of them and the dispatch.
#include <CLI/CLI.hpp>

#include "tools/commands/check_config_command.h"
#include "tools/commands/console_command.h"
#include "tools/commands/dds_echo_command.h"
#include "tools/commands/autopilot_command.h"
#include "tools/commands/helm_command.h"
#include "tools/commands/hydro_command.h"
#include "tools/commands/instructor_command.h"
#include "tools/commands/maneuver_command.h"
#include "tools/commands/panel_command.h"
#include "tools/commands/run_command.h"
#include "tools/commands/station_command.h"

int main(int argc, char** argv) {
  namespace t = shipsim::tools;
  CLI::App app{"shipsim: real-time ship-handling simulator backend (MMG 4-DOF maneuvering + seakeeping)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "shipsim 0.1.0");
  // in this order in --help
  const t::CommandHandler command = t::AddCommandTable(
      &app, {t::AddManeuverCommand, t::AddCheckConfigCommand, t::AddRunCommand, t::AddDdsEchoCommand,
             t::AddInstructorCommand, t::AddConsoleCommand, t::AddStationCommand, t::AddHelmCommand, t::AddAutopilotCommand, t::AddPanelCommand, t::AddHydroCommand});
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // bad command line: exit 2, as for bad config
  }
  return command.run();
}

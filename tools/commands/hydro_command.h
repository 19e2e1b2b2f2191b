// `shipsim hydro import-veres|info|check`: the hydrodynamic database files (config/hydro_db_file.h,
// docs/hydro_database.md).
//   import-veres --re1 F [--re2 F] [--re8 F] -o OUT.nc [--source TEXT]: converts a ShipX/VERES run into shipsim's
//       NetCDF-4 database (the conventions of rt_core/seakeeping/hydro_db.h) and checks it reads back;
//   info FILE.nc: axes, what is present, provenance;
//   check FILE.nc...: validates; every error on stderr as FILE:0: VARIABLE: message.
// Exit 0 ok, 2 bad input (a file that does not read or validate), 1 a file that could not be written.
#pragma once

#include <string>
#include <vector>

#include "rt_core/seakeeping/hydro_db.h"
#include "tools/commands/command.h"

namespace shipsim::tools {

struct HydroImportVeresOptions {
  std::string re1, re2, re8, out;
  std::string source;  // appended to the database's provenance (where the VERES files come from)
};

int HydroImportVeresMain(const HydroImportVeresOptions& opt);
int HydroInfoMain(const std::string& file);
int HydroCheckMain(const std::vector<std::string>& files);

// What `info` prints: a few lines for people.
std::string HydroInfoText(const seakeeping::HydroDatabase& db);

CommandHandler AddHydroCommand(CLI::App* parent);

}  // namespace shipsim::tools

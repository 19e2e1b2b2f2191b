#include "tools/common/load_seakeeping.h"

#include <utility>

#include "config/hydro_db_file.h"

namespace shipsim::tools {

std::expected<LoadedSeakeeping, std::string> LoadSeakeeping(const config::Scenario& sc) {
  LoadedSeakeeping out;
  if (sc.hydro_database.empty()) return out;
  out.database = sc.hydro_database;
  auto db = config::LoadHydroDatabase(sc.hydro_database);
  if (!db) {
    std::string msg;
    for (const auto& d : db.error()) {
      if (!msg.empty()) msg.push_back('\n');
      msg.append(config::Format(d));
    }
    return std::unexpected(msg);
  }
  out.provenance = db->provenance;
  auto rom = seakeeping::ReducedOrderSeakeeping::Build(*db);
  if (!rom) return std::unexpected(sc.hydro_database + ": " + rom.error());
  out.has_drift = rom->has_drift();
  out.has_rao = rom->has_rao();
  out.rom = std::make_unique<seakeeping::ReducedOrderSeakeeping>(std::move(*rom));
  return out;
}

}  // namespace shipsim::tools

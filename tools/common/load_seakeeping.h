// Shared by `shipsim maneuver` and `shipsim run`: a scenario's hydrodynamic database (`seakeeping.database`,
// config/hydro_db_file.h) loaded and the reduced-order seakeeping (rt_core/seakeeping/reduced_order.h) built from
// it. Set-up only (I/O, heap).
#pragma once

#include <expected>
#include <memory>
#include <string>

#include "config/config.h"
#include "rt_core/seakeeping/reduced_order.h"

namespace shipsim::tools {

struct LoadedSeakeeping {
  std::string database;    // the file; empty: the scenario names none
  std::string provenance;  // the database's own account of where its numbers come from
  bool has_drift = false, has_rao = false;
  std::unique_ptr<seakeeping::ReducedOrderSeakeeping> rom;  // null without a database
};

// The scenario's database and its reduced-order model; an empty LoadedSeakeeping when the scenario names none.
// Errors (the file's diagnostics, each "FILE:0: VARIABLE: message", or why the model cannot be built) are
// returned as one text, one line per problem.
std::expected<LoadedSeakeeping, std::string> LoadSeakeeping(const config::Scenario& scenario);

}  // namespace shipsim::tools

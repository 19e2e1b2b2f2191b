// Shared by the subcommands: load a scenario and build its ship model, printing every diagnostic to stderr.
#pragma once

#include <optional>
#include <string>

#include "config/config.h"
#include "rt_core/ship_model.h"

namespace shipsim::tools {

struct LoadedScenario {
  config::Scenario scenario;
  ShipModel model;
};

// nullopt after printing "FILE:LINE: KEY: message" lines (or the model's consistency error) to stderr.
// `ship_override`: the scenario on another ship file (config::LoadScenarioFile).
std::optional<LoadedScenario> LoadScenarioAndShip(const std::string& path, const std::string& ship_override = {});

}  // namespace shipsim::tools

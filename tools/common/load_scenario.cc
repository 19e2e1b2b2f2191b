#include "tools/common/load_scenario.h"

#include <cstdio>

namespace shipsim::tools {

std::optional<LoadedScenario> LoadScenarioAndShip(const std::string& path, const std::string& ship_override) {
  auto sc = config::LoadScenarioFile(path, ship_override);
  if (!sc) {
    for (const auto& d : sc.error()) std::fprintf(stderr, "%s\n", config::Format(d).c_str());
    return std::nullopt;
  }
  auto model = BuildShipModel(sc->ship);
  if (!model) {
    std::fprintf(stderr, "%s: %s\n", sc->ship_file.c_str(), model.error().c_str());
    return std::nullopt;
  }
  return LoadedScenario{std::move(*sc), std::move(*model)};
}

}  // namespace shipsim::tools

// Reading a ship file (top-level `ship:`), for config/config.h's loaders and the scenario file that names one.
#pragma once

#include <expected>
#include <optional>
#include <string>

#include "config/config.h"
#include "config/yaml_section.h"

namespace shipsim::config::detail {

// `steering.max_angle`'s rule; a scenario's `maneuver.rudder_angle` keeps it too.
inline constexpr Bound kRudderLimit{0, 90 * kDeg, true, false, "must be in (0, 90] deg"};

// The ship file `path`, with every error in it; `hull_geometry` (if given) receives its `hull_geometry:` section.
std::expected<ShipParams, Diagnostics> LoadShip(const std::string& path,
                                                std::optional<HullGeometrySpec>* hull_geometry = nullptr);

}  // namespace shipsim::config::detail

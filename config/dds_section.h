// A scenario's `dds:` section: the DDS bridge settings of `shipsim run` (bridge::DdsConfig).
#pragma once

#include <optional>
#include <string>

#include "bridge/dds_config.h"
#include "config/yaml_section.h"

namespace shipsim::config::detail {

// `dds:` (optional): the bridge's domain, Cyclone XML (relative to `scenario_file`), ship id and rates.
void ReadDds(Reporter& rep, const Entry& entry, const std::string& scenario_file,
             std::optional<bridge::DdsConfig>* out);

}  // namespace shipsim::config::detail

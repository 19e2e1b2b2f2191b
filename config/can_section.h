// A scenario's `can:` section: the NMEA 2000 node of `shipsim run` (io::CanConfig).
#pragma once

#include <optional>

#include "config/yaml_section.h"
#include "io/can_config.h"

namespace shipsim::config::detail {

// `can:` (optional): the NMEA 2000 node. Every key is optional and defaults to io::CanConfig's value; the interface
// name is not part of the file (it comes from the command line). *out is set only when the section has no error.
void ReadCan(Reporter& rep, const Entry& entry, std::optional<io::CanConfig>* out);

}  // namespace shipsim::config::detail

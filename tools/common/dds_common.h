// What the DDS subcommands share: `shipsim run`'s bridge settings and the console side (`dds-echo`, `instructor`,
// `console`, on bridge/dds_client.h): the default XML, the common options, ShipInfo's content, counters as JSON.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "bridge/dds_bridge.h"
#include "bridge/dds_client.h"
#include "bridge/dds_config.h"
#include "config/config.h"
#include "rt_core/ship_model.h"

namespace CLI {
class App;
}

namespace shipsim::tools {

// Exit code of dds-echo / instructor / console when the simulator or its data never showed up in time.
inline constexpr int kExitDdsTimeout = 3;

// The Cyclone DDS XML used when --dds-config is not given: config/dds/loopback.xml of the source tree, found
// relative to the executable (build/bin/shipsim -> ../../config/dds/loopback.xml), else under the source directory
// the binary was built from (SHIPSIM_SOURCE_DIR), else "" (the bridge's own default).
std::string DefaultDdsConfigFile();

// A DdsConfig from the common command-line options; an empty `config_file` takes DefaultDdsConfigFile().
bridge::DdsConfig MakeDdsConfig(uint32_t domain_id, const std::string& config_file, const std::string& ship_id);

// ShipInfo's content: names, particulars, steering and engine limits, the geodetic origin of the scenario's
// `can:` section (0/0 without one).
bridge::StaticInfo StaticInfoFor(const config::Scenario& sc, const ShipModel& model);

nlohmann::json DdsCountersJson(const bridge::DdsCounters& c);

// "ship_state", "ship_info", "sim_status", "wave_field": the names the subcommands print and accept.
const char* TopicShortName(bridge::Topic t);

// --dds-domain and --dds-config of the console-side subcommands.
void AddDdsClientOptions(CLI::App* c, uint32_t* domain_id, std::string* config_file);

}  // namespace shipsim::tools

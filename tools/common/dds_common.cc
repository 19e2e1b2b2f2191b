#include "tools/common/dds_common.h"

#include <filesystem>

#include <CLI/CLI.hpp>

namespace shipsim::tools {
namespace {

constexpr const char* kLoopbackXml = "config/dds/loopback.xml";

}  // namespace

std::string DefaultDdsConfigFile() {
  namespace fs = std::filesystem;
  std::error_code ec;
  // build/bin/shipsim -> <repo>/config/dds/loopback.xml
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path p = exe.parent_path().parent_path().parent_path() / kLoopbackXml;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
#ifdef SHIPSIM_SOURCE_DIR
  const fs::path src = fs::path(SHIPSIM_SOURCE_DIR) / kLoopbackXml;
  if (fs::is_regular_file(src, ec)) return src.string();
#endif
  return "";
}

bridge::DdsConfig MakeDdsConfig(uint32_t domain_id, const std::string& config_file, const std::string& ship_id) {
  bridge::DdsConfig c;
  c.domain_id = domain_id;
  c.config_file = config_file.empty() ? DefaultDdsConfigFile() : config_file;
  c.ship_id = ship_id;
  return c;
}

bridge::StaticInfo StaticInfoFor(const config::Scenario& sc, const ShipModel& model) {
  const ShipParams& p = model.params;
  bridge::StaticInfo i;
  i.name = p.name;
  i.scenario = sc.name;
  i.hull_model = HullModelName(p.hull);
  i.ship_file = sc.ship_file;
  i.lpp_m = p.particulars.lpp_m;
  i.breadth_m = p.particulars.breadth_m;
  i.draft_m = p.particulars.draft_m;
  i.displacement_m3 = p.particulars.displacement_m3;
  i.mass_kg = p.particulars.mass_kg;
  i.gm_m = p.particulars.gm_m;
  i.max_rudder_rad = p.steering.max_angle_rad;
  i.max_rudder_rate_radps = p.steering.max_rate_radps;
  i.max_rps = p.engine.max_rps;
  i.g_mps2 = p.env.g_mps2;
  if (sc.can) {
    i.origin_lat_deg = sc.can->origin_lat_deg;
    i.origin_lon_deg = sc.can->origin_lon_deg;
  }
  return i;
}

nlohmann::json DdsCountersJson(const bridge::DdsCounters& c) {
  return {{"state_published", c.state_published},
          {"status_published", c.status_published},
          {"wavefield_published", c.wavefield_published},
          {"wavefield_with_disturbance", c.wavefield_with_disturbance},
          {"commands_accepted", c.commands_accepted},
          {"commands_rejected", c.commands_rejected},
          {"commands_ignored", c.commands_ignored},
          {"ship_id_clashes", c.ship_id_clashes},
          {"inbox_full", c.inbox_full},
          {"write_errors", c.write_errors}};
}

const char* TopicShortName(bridge::Topic t) {
  switch (t) {
    case bridge::Topic::kShipState: return "ship_state";
    case bridge::Topic::kShipInfo: return "ship_info";
    case bridge::Topic::kSimStatus: return "sim_status";
    case bridge::Topic::kWaveField: return "wave_field";
  }
  return "?";
}

void AddDdsClientOptions(CLI::App* c, uint32_t* domain_id, std::string* config_file) {
  c->add_option("--dds-domain", *domain_id, "DDS domain id")->check(CLI::Range(0, 229))->capture_default_str();
  c->add_option("--dds-config", *config_file, "Cyclone DDS XML (default: as for run)")->check(CLI::ExistingFile);
}

}  // namespace shipsim::tools

// A scenario's `dds:` section: domain, Cyclone DDS configuration file, ship id and publishing rates of the bridge.
// The format is in docs/config.md.
#include "config/dds_section.h"

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

#include "bridge/dds_config.h"
#include "config/units.h"
#include "config/yaml_section.h"

namespace shipsim::config {

using namespace detail;

namespace {

namespace fs = std::filesystem;

constexpr Bound kDdsDomain{0, 229, false, false,
                           "must be in [0, 229] (Cyclone's security documents cannot name domains above 230)"};
constexpr Bound kPublishRate{0, 1000, true, false, "must be > 0 and <= 1000 Hz"};
constexpr Bound kLowRate{0, 10, false, false, "must be in [0, 10] Hz (0: off)"};
constexpr Bound kGridPoints{3, 64, false, false, "must be in [3, 64]"};

}  // namespace

namespace detail {

void ReadDds(Reporter& rep, const Entry& entry, const std::string& scenario_file,
             std::optional<bridge::DdsConfig>* out) {
  Section s(rep, entry);
  if (!s.valid()) return;
  bridge::DdsConfig d;
  if (s.Has("enabled")) s.Bool("enabled", &d.enabled);
  int domain = static_cast<int>(d.domain_id);
  if (s.OptionalInteger("domain", &domain, kDdsDomain)) d.domain_id = static_cast<uint32_t>(domain);
  if (s.Has("config")) {
    std::string file;
    if (s.String("config", &file)) {
      fs::path p(file);
      if (p.is_relative()) p = fs::path(scenario_file).parent_path() / p;
      std::error_code ec;
      if (!fs::is_regular_file(p, ec)) {
        const auto e = s.Find("config");
        rep.Error(e->line, e->path, fmt::format("no such Cyclone DDS configuration file: {}", p.string()));
      } else {
        d.config_file = p.lexically_normal().string();
      }
    }
  }
  if (s.Has("ship_id")) {
    std::string id;
    if (s.String("ship_id", &id)) {
      if (id.empty() || id.size() > 64) {
        const auto e = s.Find("ship_id");
        rep.Error(e->line, e->path, "must be 1 to 64 characters");
      } else {
        d.ship_id = id;
      }
    }
  }
  s.OptionalQuantity("state_rate", Dim::kFrequency, &d.state_rate_hz, kPublishRate);
  s.OptionalQuantity("status_rate", Dim::kFrequency, &d.status_rate_hz, kPublishRate);
  s.OptionalQuantity("wavefield_rate", Dim::kFrequency, &d.wavefield_rate_hz, kLowRate);
  s.OptionalInteger("wavefield_points", &d.wavefield_n, kGridPoints);
  s.OptionalQuantity("wavefield_spacing", Dim::kLength, &d.wavefield_spacing_m, kPositive);
  s.Finish();
  *out = d;
}

}  // namespace detail

}  // namespace shipsim::config

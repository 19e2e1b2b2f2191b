// A scenario's `can:` section: addresses, instances, codes, the rudder watchdog, the geodetic origin and the
// output intervals of the NMEA 2000 node. The format is in docs/config.md.
#include "config/can_section.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <optional>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/units.h"
#include "config/yaml_section.h"
#include "io/can_config.h"

namespace shipsim::config {

using namespace detail;

namespace {

constexpr Bound kCanAddress{0, 251, false, false,
                            "must be in [0, 251] (252-253 are reserved, 254 is the null and 255 the global address)"};
constexpr Bound kCanInstance{0, 252, false, false,
                             "must be in [0, 252] (253-255 are the reserved, error and not-available values)"};
constexpr Bound kManufacturerCode{0, 2047, false, false, "must be in [0, 2047] (an 11-bit code)"};
constexpr Bound kIndustryCode{0, 7, false, false, "must be in [0, 7] (a 3-bit code)"};
constexpr Bound kLatitude{-90 * kDeg, 90 * kDeg, false, false, "must be in [-90, 90] deg"};
constexpr Bound kLongitude{-180 * kDeg, 180 * kDeg, false, false, "must be in [-180, 180] deg"};
constexpr Bound kOutputInterval{0.01, 60, false, false, "must be 0 s (output off) or in [0.01 s, 60 s]"};

constexpr std::string_view kWatchdogPolicies[] = {"hold_last", "midships"};
// `can.rates` keys -> the PGN of their OutputRate in io::CanConfig::outputs.
constexpr std::pair<std::string_view, uint32_t> kCanRates[] = {
    {"rudder", io::kPgnRudder},           {"engine", io::kPgnEngineRapid}, {"heading", io::kPgnVesselHeading},
    {"rate_of_turn", io::kPgnRateOfTurn}, {"attitude", io::kPgnAttitude},  {"position", io::kPgnPositionRapid},
    {"cog_sog", io::kPgnCogSogRapid},     {"speed", io::kPgnSpeed},
};

// `can.accepted_sources`: a non-empty sequence of distinct source addresses, none of them our own `own` (checked
// only when `own_ok`: can.source_address is valid or absent).
void ReadAcceptedSources(Reporter& rep, const Entry& raw, bool own_ok, bool own_given, uint8_t own,
                         std::vector<uint8_t>* out) {
  const auto e = Unwrap(rep, raw);
  if (!e) return;
  if (!e->value.IsSequence()) {
    rep.Error(e->line, e->path,
              fmt::format("expected a sequence of source addresses such as [0x23, 0x24], got {}", KindOf(e->value)));
    return;
  }
  if (e->value.size() == 0) {
    rep.Error(e->line, e->path, "must name at least one source address whose commands are obeyed");
    return;
  }
  std::vector<uint8_t> sources;
  bool ok = true;
  for (size_t i = 0; i < e->value.size(); ++i) {
    const YAML::Node item = e->value[i];
    const Entry it{e->key, LineOf(item) > 0 ? LineOf(item) : e->line, item, fmt::format("{}[{}]", e->path, i)};
    const auto v = ReadCodeNode(rep, it, kCanAddress);
    if (!v) {
      ok = false;
      continue;
    }
    const auto address = static_cast<uint8_t>(*v);
    if (std::ranges::find(sources, address) != sources.end()) {
      rep.Error(it.line, it.path, fmt::format("duplicate source address {} ({:#04x})", address, address));
      ok = false;
      continue;
    }
    if (own_ok && address == own) {
      rep.Error(it.line, it.path,
                fmt::format("{} ({:#04x}) is the simulator's own address (can.source_address{}); a command source "
                            "must be another node",
                            address, address, own_given ? "" : ", by default"));
      ok = false;
    }
    sources.push_back(address);
  }
  if (ok) *out = std::move(sources);
}

// `can.allow_sources`: a map from a command PGN's number (127245, 127237, 65305) to the sources obeyed for it, each
// list as accepted_sources (non-empty, distinct, not our own address).
void ReadAllowSources(Reporter& rep, const Entry& raw, bool own_ok, bool own_given, uint8_t own,
                      std::vector<io::PgnSources>* out) {
  const Entry* e = &raw;  // a map itself: no per-value {value, source} form here
  if (!e->value.IsMap()) {
    rep.Error(e->line, e->path,
              fmt::format("expected a map from a PGN number to its source addresses such as {{127245: [0x23]}}, "
                          "got {}",
                          KindOf(e->value)));
    return;
  }
  std::vector<io::PgnSources> lists;
  bool ok = true;
  for (auto it = e->value.begin(); it != e->value.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
    const int line = LineOf(it->first) > 0 ? LineOf(it->first) : e->line;
    const std::string path = JoinPath(e->path, key);
    uint32_t pgn = 0;
    const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), pgn);
    if (key.empty() || ec != std::errc() || end != key.data() + key.size()) {
      rep.Error(line, path,
                fmt::format("expected a PGN number (127245 rudder, 127237 heading/track control, 65305 telegraph) "
                            "as the key, got {}",
                            it->first.IsScalar() ? "'" + key + "'" : KindOf(it->first)));
      ok = false;
      continue;
    }
    if (io::CommandPgnIndex(pgn) < 0) {
      rep.Error(line, path,
                fmt::format("PGN {} is not one shipsim obeys (127245 rudder, 127237 heading/track control, 65305 "
                            "telegraph); the PGNs it sends need no allow-list",
                            pgn));
      ok = false;
      continue;
    }
    if (std::ranges::find(lists, pgn, &io::PgnSources::pgn) != lists.end()) {
      rep.Error(line, path, fmt::format("PGN {} is given twice", pgn));
      ok = false;
      continue;
    }
    io::PgnSources p{pgn, {}};
    const size_t before = rep.count();
    ReadAcceptedSources(rep, Entry{key, line, it->second, path}, own_ok, own_given, own, &p.sources);
    if (rep.count() != before) {
      ok = false;
      continue;
    }
    lists.push_back(std::move(p));
  }
  if (ok) *out = std::move(lists);
}

// An output interval of `can.rates`: 0 s (off), or a time in [0.01 s, 60 s].
std::optional<double> ReadOutputInterval(Reporter& rep, const Entry& raw) {
  const auto e = Unwrap(rep, raw);
  if (!e) return std::nullopt;
  const auto v = ReadQuantity(rep, *e, Dim::kTime, kAny);
  if (!v) return std::nullopt;
  if (*v == 0) return 0.0;
  if (!CheckBound(rep, *e, *v, kOutputInterval)) return std::nullopt;
  return v;
}


}  // namespace

namespace detail {

void ReadCan(Reporter& rep, const Entry& entry, std::optional<io::CanConfig>* out) {
  Section s(rep, entry);
  if (!s.valid()) return;
  io::CanConfig can;
  // An optional code into a field of CanConfig's own integer type; true when absent or valid.
  const auto code = [&s](std::string_view key, const Bound& b, auto* field) {
    int v = *field;
    if (!s.OptionalCode(key, &v, b)) return false;
    *field = static_cast<std::remove_pointer_t<decltype(field)>>(v);
    return true;
  };
  const bool own_ok = code("source_address", kCanAddress, &can.source_address);
  if (const auto e = s.Find("accepted_sources")) {
    ReadAcceptedSources(rep, *e, own_ok, s.Has("source_address"), can.source_address, &can.accepted_sources);
  } else if (own_ok && std::ranges::find(can.accepted_sources, can.source_address) != can.accepted_sources.end()) {
    const auto a = s.Find("source_address");
    rep.Error(a->line, a->path,
              fmt::format("{} ({:#04x}) is in the default accepted_sources; give accepted_sources without it",
                          can.source_address, can.source_address));
  }
  if (const auto e = s.Find("allow_sources")) {
    ReadAllowSources(rep, *e, own_ok, s.Has("source_address"), can.source_address, &can.allow_sources);
  }
  code("rudder_instance", kCanInstance, &can.rudder_instance);
  code("engine_instance", kCanInstance, &can.engine_instance);
  code("manufacturer_code", kManufacturerCode, &can.manufacturer_code);
  code("industry_code", kIndustryCode, &can.industry_code);
  if (const auto e = s.Find("watchdog")) {
    Section w(rep, *e);
    if (w.valid()) {
      w.Quantity("timeout", Dim::kTime, &can.watchdog_timeout_s, kPositive);
      if (const auto p = w.Enum("policy", kWatchdogPolicies)) {
        can.watchdog_policy =
            *p == 0 ? WatchdogPolicy::kHoldLast : WatchdogPolicy::kMidships;
      }
      w.Finish();
    }
  }
  if (const auto e = s.Find("origin")) {
    Section o(rep, *e);
    if (o.valid()) {
      double rad = 0;
      if (o.Quantity("lat", Dim::kAngle, &rad, kLatitude)) can.origin_lat_deg = rad / kDeg;
      if (o.Quantity("lon", Dim::kAngle, &rad, kLongitude)) can.origin_lon_deg = rad / kDeg;
      o.Finish();
    }
  }
  if (const auto e = s.Find("rates")) {
    Section r(rep, *e);
    if (r.valid()) {
      // `source` is optional here: the defaults follow canboat's NMEA 2000 default intervals
      if (const auto src = r.Find("source")) ReadStringNode(rep, *src);
      for (const auto& [key, pgn] : kCanRates) {
        const auto k = r.Find(key);
        if (!k) continue;
        const auto interval = ReadOutputInterval(rep, *k);
        const auto o = std::ranges::find(can.outputs, pgn, &io::OutputRate::pgn);
        if (interval && o != can.outputs.end()) o->interval_s = *interval;
      }
      r.Finish();
    }
  }
  s.Finish();
  *out = std::move(can);
}

}  // namespace detail

}  // namespace shipsim::config

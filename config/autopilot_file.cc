// The reference autopilot's gains file (`shipsim autopilot --gains FILE`): config/config.h, docs/autopilot.md.
#include <string>

#include "config/config.h"
#include "config/yaml_section.h"

namespace shipsim::config {
namespace {

using detail::Bound;
using detail::Dim;
using detail::kNonNegative;
using detail::kPositive;
using detail::Reporter;
using detail::Section;

constexpr double kDegToRad = 0.017453292519943295;
constexpr Bound kGainKp{0, 100, true, false, "must be > 0 and <= 100 (rad of rudder per rad of heading error)"};
constexpr Bound kRudderLimit{0, 90 * kDegToRad, true, false, "must be > 0 deg and <= 90 deg"};

void ReadAutopilotDocument(Reporter& rep, const YAML::Node& root, AutopilotGains* g) {
  Section top(rep, root, "", 0);
  if (!top.valid()) return;
  if (const auto e = top.Require("autopilot", "the gains file's one section")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.String("name", &g->name);
      if (const auto src = s.Require("source", "where the gains come from")) {
        if (const auto v = detail::ReadStringNode(rep, *src)) g->source = *v;
      }
      s.Number("kp", &g->kp, kGainKp);
      s.Quantity("ki", Dim::kInverseTime, &g->ki_per_s, kNonNegative);
      s.Quantity("kd", Dim::kTime, &g->kd_s, kNonNegative);
      s.Quantity("max_rudder", Dim::kAngle, &g->max_rudder_rad, kRudderLimit);
      s.Quantity("max_rate", Dim::kAngularRate, &g->max_rate_radps, kPositive);
      s.Finish();
    }
  }
  top.Finish();
}

}  // namespace

HeadingPidGains AutopilotGains::pid() const {
  // the shared law's standard form: ki = kp / ti
  return {.kp = kp, .ti_s = ki_per_s > 0 ? kp / ki_per_s : 0.0, .kd_s = kd_s, .max_rudder_rad = max_rudder_rad,
          .max_rate_radps = max_rate_radps};
}

std::expected<AutopilotGains, Diagnostics> LoadAutopilotGainsFile(const std::string& path) {
  return detail::Guarded(path, [&]() -> std::expected<AutopilotGains, Diagnostics> {
    Reporter rep(path);
    AutopilotGains g;
    g.file = path;
    if (const auto root = detail::ParseFile(rep, path)) ReadAutopilotDocument(rep, *root, &g);
    if (!rep.ok()) return std::unexpected(rep.Take());
    return g;
  });
}

}  // namespace shipsim::config

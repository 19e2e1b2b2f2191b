#include "tools/common/instructor_args.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kDefaultSpreadDirections = 16;  // `waves jonswap ... spreading S` without `directions`

// A number as given (the whole argument); nullopt if it is not one.
std::optional<double> Number(const std::string& s) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// `waves jonswap|pm HS TP FROM [gamma G] [spreading S] [directions M] [components N] [seed K]` into `req`; the
// error names the offending argument.
std::optional<std::string> ParseIrregularWaves(const std::vector<std::string>& a, bridge::InstructorRequest* req) {
  req->wave_spectrum = a[0] == "jonswap" ? 1 : 2;
  if (a.size() < 4) return fmt::format("waves {}: expected HS_M TP_S FROM_DEG after '{}'", a[0], a[0]);
  double v[3];
  for (int i = 0; i < 3; ++i) {
    const auto n = Number(a[1 + i]);
    if (!n) return fmt::format("waves {}: '{}' is not a number", a[0], a[1 + i]);
    v[i] = *n;
  }
  req->wave_height_m = v[0], req->wave_period_s = v[1], req->wave_direction_rad = v[2] * kDeg;
  for (size_t i = 4; i < a.size(); i += 2) {
    const std::string& key = a[i];
    if (i + 1 >= a.size()) return fmt::format("waves {}: '{}' needs a value", a[0], key);
    const auto n = Number(a[i + 1]);
    if (!n) return fmt::format("waves {}: {} '{}' is not a number", a[0], key, a[i + 1]);
    if (key == "gamma") {
      if (req->wave_spectrum != 1) return fmt::format("waves pm: gamma applies to jonswap only (Pierson-Moskowitz: 1)");
      req->wave_gamma = *n;
    } else if (key == "spreading") {
      req->wave_spreading_s = *n;
    } else if (key == "directions" || key == "components" || key == "seed") {
      if (*n != std::floor(*n) || *n < 0 || *n > 1e15)
        return fmt::format("waves {}: {} must be a whole number >= 0", a[0], key);
      if (key == "directions") req->wave_directions = static_cast<int>(std::min(*n, 1e9));
      if (key == "components") req->wave_components = static_cast<int>(std::min(*n, 1e9));
      if (key == "seed") req->wave_seed = static_cast<uint64_t>(*n);
    } else {
      return fmt::format("waves {}: unknown key '{}' (gamma, spreading, directions, components, seed)", a[0], key);
    }
  }
  bool dirs_given = false;
  for (size_t i = 4; i < a.size(); i += 2) dirs_given = dirs_given || a[i] == "directions";
  if (req->wave_spreading_s > 0 && !dirs_given) req->wave_directions = kDefaultSpreadDirections;
  return std::nullopt;
}

}  // namespace

bool IsInstructorAction(const std::string& a) {
  return a == "pause" || a == "resume" || a == "reset" || a == "waves" || a == "rudder" || a == "telegraph";
}

std::expected<bridge::InstructorRequest, std::string> ParseInstructorArgs(const std::string& action,
                                                                          const std::vector<std::string>& args,
                                                                          const std::string& ship_id) {
  using A = bridge::InstructorRequest::Action;
  bridge::InstructorRequest req;
  req.ship_id = ship_id;
  size_t want = 0;
  if (action == "pause") {
    req.action = A::kPause;
  } else if (action == "resume") {
    req.action = A::kResume;
  } else if (action == "reset") {
    req.action = A::kReset;
  } else if (action == "waves") {
    req.action = A::kSetWaves, want = 3;
  } else if (action == "rudder") {
    req.action = A::kSetRudder, want = 1;
  } else if (action == "telegraph") {
    req.action = A::kSetTelegraph, want = 1;
  } else {
    return std::unexpected(
        fmt::format("unknown action '{}' (pause, resume, reset, waves, rudder, telegraph)", action));
  }
  if (req.action == A::kSetWaves && !args.empty() && (args[0] == "jonswap" || args[0] == "pm")) {
    if (const auto err = ParseIrregularWaves(args, &req)) return std::unexpected(*err);
    return req;
  }
  if (args.size() != want) {
    static const char* kUsage[] = {"", "rudder DEG | telegraph RPM", "",
                                   "waves H_M T_S DIR_DEG, or waves jonswap|pm HS_M TP_S DIR_DEG [gamma G] "
                                   "[spreading S] [directions M] [components N] [seed K]"};
    return std::unexpected(fmt::format("{}: expected {} value(s), got {} ({})", action, want, args.size(),
                                       want == 0 ? "no values" : kUsage[want]));
  }
  double v[3] = {0, 0, 0};
  for (size_t i = 0; i < args.size(); ++i) {
    const auto n = Number(args[i]);
    if (!n) return std::unexpected(fmt::format("{}: '{}' is not a number", action, args[i]));
    v[i] = *n;
  }
  // values go out as given: validating them is the simulator's job (and tests send malformed ones on purpose)
  if (req.action == A::kSetWaves) {
    req.wave_height_m = v[0];
    req.wave_period_s = v[1];
    req.wave_direction_rad = v[2] * kDeg;
  }
  if (req.action == A::kSetRudder) req.rudder_rad = v[0] * kDeg;
  if (req.action == A::kSetTelegraph) req.rps = v[0] / 60.0;
  return req;
}

std::string DescribeInstructorRequest(const bridge::InstructorRequest& r) {
  using A = bridge::InstructorRequest::Action;
  switch (r.action) {
    case A::kPause: return "pause";
    case A::kResume: return "resume";
    case A::kReset: return "reset";
    case A::kSetWaves:
      if (r.wave_spectrum == 0) {
        return fmt::format("waves H {} m, T {} s, from {:.10g} deg", r.wave_height_m, r.wave_period_s,
                           r.wave_direction_rad / kDeg);
      }
      return fmt::format("waves {} Hs {} m, Tp {} s, from {:.10g} deg, gamma {}, spreading {}, {} directions, {} "
                         "components, seed {}",
                         r.wave_spectrum == 1 ? "JONSWAP" : "Pierson-Moskowitz", r.wave_height_m, r.wave_period_s,
                         r.wave_direction_rad / kDeg, r.wave_spectrum == 1 ? r.wave_gamma : 1.0, r.wave_spreading_s,
                         r.wave_directions, r.wave_components == 0 ? std::string("default")
                                                                   : std::to_string(r.wave_components),
                         r.wave_seed);
    case A::kSetRudder: return fmt::format("rudder {:.10g} deg", r.rudder_rad / kDeg);
    case A::kSetTelegraph: return fmt::format("telegraph {:.10g} rpm", r.rps * 60);
  }
  return "?";
}

}  // namespace shipsim::tools

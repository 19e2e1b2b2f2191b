#include "tools/commands/instructor_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bridge/dds_client.h"
#include "tools/common/dds_common.h"
#include "tools/common/stop_signal.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kDefaultSpreadDirections = 16;  // `waves jonswap ... spreading S` without `directions`
using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string Describe(const bridge::InstructorRequest& r) {
  using A = bridge::InstructorRequest::Action;
  switch (r.action) {
    case A::kPause: return "pause";
    case A::kResume: return "resume";
    case A::kReset: return "reset";
    case A::kSetWaves:
      if (r.wave_spectrum == 0) {
        return fmt::format("waves H {} m, T {} s, from {} deg", r.wave_height_m, r.wave_period_s,
                           r.wave_direction_rad / kDeg);
      }
      return fmt::format("waves {} Hs {} m, Tp {} s, from {} deg, gamma {}, spreading {}, {} directions, {} "
                         "components, seed {}",
                         r.wave_spectrum == 1 ? "JONSWAP" : "Pierson-Moskowitz", r.wave_height_m, r.wave_period_s,
                         r.wave_direction_rad / kDeg, r.wave_spectrum == 1 ? r.wave_gamma : 1.0, r.wave_spreading_s,
                         r.wave_directions, r.wave_components == 0 ? std::string("default")
                                                                   : std::to_string(r.wave_components),
                         r.wave_seed);
    case A::kSetRudder: return fmt::format("rudder {} deg", r.rudder_rad / kDeg);
    case A::kSetTelegraph: return fmt::format("telegraph {} rpm", r.rps * 60);
  }
  return "?";
}

// A number as given on the command line (the whole argument); nullopt if it is not one.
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
// error names the offending argument. Values go out as given (the simulator validates ranges).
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

uint64_t DdsCommandsHandled(const nlohmann::json& status) {
  return status.value("dds_commands_accepted", uint64_t{0}) + status.value("dds_commands_rejected", uint64_t{0});
}

}  // namespace

int InstructorMain(const InstructorOptions& opt) {
  using A = bridge::InstructorRequest::Action;
  bridge::InstructorRequest req;
  req.ship_id = opt.ship_id;
  size_t want = 0;
  if (opt.action == "pause") {
    req.action = A::kPause;
  } else if (opt.action == "resume") {
    req.action = A::kResume;
  } else if (opt.action == "reset") {
    req.action = A::kReset;
  } else if (opt.action == "waves") {
    req.action = A::kSetWaves, want = 3;
  } else if (opt.action == "rudder") {
    req.action = A::kSetRudder, want = 1;
  } else if (opt.action == "telegraph") {
    req.action = A::kSetTelegraph, want = 1;
  } else {
    std::fprintf(stderr, "shipsim instructor: unknown action '%s' (pause, resume, reset, waves, rudder, telegraph)\n",
                 opt.action.c_str());
    return 2;
  }
  const bool irregular =
      req.action == A::kSetWaves && !opt.args.empty() && (opt.args[0] == "jonswap" || opt.args[0] == "pm");
  if (irregular) {
    if (const auto err = ParseIrregularWaves(opt.args, &req)) {
      std::fprintf(stderr, "shipsim instructor: %s\n", err->c_str());
      return 2;
    }
  } else {
    if (opt.args.size() != want) {
      static const char* kUsage[] = {"", "rudder DEG | telegraph RPM", "",
                                     "waves H_M T_S DIR_DEG, or waves jonswap|pm HS_M TP_S DIR_DEG [gamma G] "
                                     "[spreading S] [directions M] [components N] [seed K]"};
      std::fprintf(stderr, "shipsim instructor %s: expected %zu value(s), got %zu (%s)\n", opt.action.c_str(), want,
                   opt.args.size(), want == 0 ? "no values" : kUsage[want]);
      return 2;
    }
    std::vector<double> v;
    for (const auto& a : opt.args) {
      const auto n = Number(a);
      if (!n) {
        std::fprintf(stderr, "shipsim instructor %s: '%s' is not a number\n", opt.action.c_str(), a.c_str());
        return 2;
      }
      v.push_back(*n);
    }
    // values go out as given: validating them is the bridge's job (and tests send malformed ones on purpose)
    if (req.action == A::kSetWaves) {
      req.wave_height_m = v[0];
      req.wave_period_s = v[1];
      req.wave_direction_rad = v[2] * kDeg;
    }
    if (req.action == A::kSetRudder) req.rudder_rad = v[0] * kDeg;
    if (req.action == A::kSetTelegraph) req.rps = v[0] / 60.0;
  }

  auto client = bridge::DdsClient::Create(MakeDdsConfig(opt.domain_id, opt.config_file, opt.ship_id),
                                          {bridge::Topic::kSimStatus});
  if (!client) {
    std::fprintf(stderr, "shipsim instructor: %s\n", client.error().c_str());
    return 1;
  }
  bridge::DdsClient& c = **client;
  InstallStopHandlers();
  const auto t0 = Clock::now();
  std::optional<nlohmann::json> status;  // the latest SimStatus of our ship
  auto take_status = [&](int timeout_ms) {
    for (auto& s : c.Poll(timeout_ms)) {
      if (s.topic == bridge::Topic::kSimStatus && s.data.value("ship_id", std::string()) == opt.ship_id) {
        status = std::move(s.data);
      }
    }
  };
  bool matched = false;
  while (!StopFlag().load() && !(matched = c.WaitForSimulator(100))) {
    if (SecondsSince(t0) >= opt.timeout_s) break;
  }
  if (!matched) {
    std::fprintf(stderr, "shipsim instructor: no simulator matched within %g s (domain %u); nothing sent\n",
                 opt.timeout_s, opt.domain_id);
    return kExitDdsTimeout;
  }
  // Our writer has matched the simulator's reader; give the simulator's side of discovery a moment to match our
  // writer too, or a volatile reader could miss the sample.
  take_status(250);
  const bool have_before = status.has_value();
  const uint64_t before = have_before ? DdsCommandsHandled(*status) : 0;
  if (auto r = c.Send(req); !r) {
    std::fprintf(stderr, "shipsim instructor: sending %s failed: %s\n", Describe(req).c_str(), r.error().c_str());
    return 1;
  }
  std::fprintf(stderr, "shipsim instructor: sent %s to %s\n", Describe(req).c_str(), opt.ship_id.c_str());
  // With a SimStatus from before the command, wait (briefly: SimStatus comes at 1 Hz) for the one that counts it;
  // without, only long enough for the reliable writer to see the sample acknowledged.
  const auto sent = Clock::now();
  const double wait_s = have_before ? 2.5 : 0.3;
  while (!StopFlag().load() && SecondsSince(sent) < wait_s) {
    take_status(50);
    if (have_before && status && DdsCommandsHandled(*status) > before) break;
  }
  if (have_before && status && DdsCommandsHandled(*status) > before) {
    const auto& rej = (*status)["recent_rejections"];
    std::string last = rej.is_array() && !rej.empty() ? rej.back().value("reason", std::string()) : std::string();
    std::fprintf(stderr, "shipsim instructor: simulator has handled it (DDS commands accepted %llu, rejected %llu%s)\n",
                 static_cast<unsigned long long>(status->value("dds_commands_accepted", uint64_t{0})),
                 static_cast<unsigned long long>(status->value("dds_commands_rejected", uint64_t{0})),
                 last.empty() ? "" : fmt::format("; latest rejection: {}", last).c_str());
  }
  return 0;
}

CommandHandler AddInstructorCommand(CLI::App* parent) {
  auto [c, opt] = NewCommand<InstructorOptions>(parent,
      "instructor", "Send one instructor command over DDS and exit: pause, resume, reset, waves H_M T_S DIR_DEG, "
                    "waves jonswap|pm HS_M TP_S DIR_DEG [gamma G] [spreading S] [directions M] [components N] "
                    "[seed K], rudder DEG, telegraph RPM. Values go out as given (the simulator validates them); "
                    "exit 3 if no simulator matched within --timeout");
  c->add_option("ACTION", opt->action, "pause | resume | reset | waves | rudder | telegraph")
      ->required()
      ->check(CLI::IsMember({"pause", "resume", "reset", "waves", "rudder", "telegraph"}));
  c->add_option("VALUES", opt->args, "waves: H [m] T [s] FROM [deg], or jonswap|pm HS [m] TP [s] FROM [deg] and "
                                     "key value pairs; rudder: deg (+ starboard); telegraph: rpm (+ ahead)");
  c->add_option("--ship-id", opt->ship_id, "the ship to command")->capture_default_str();
  c->add_option("--timeout", opt->timeout_s, "wait up to S seconds for the simulator")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  AddDdsClientOptions(c, &opt->domain_id, &opt->config_file);
  return {c, [opt] { return InstructorMain(*opt); }};
}

}  // namespace shipsim::tools

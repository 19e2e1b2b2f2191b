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
#include "tools/common/instructor_args.h"
#include "tools/common/stop_signal.h"

namespace shipsim::tools {
namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

uint64_t DdsCommandsHandled(const nlohmann::json& status) {
  return status.value("dds_commands_accepted", uint64_t{0}) + status.value("dds_commands_rejected", uint64_t{0});
}

}  // namespace

int InstructorMain(const InstructorOptions& opt) {
  auto parsed = ParseInstructorArgs(opt.action, opt.args, opt.ship_id);
  if (!parsed) {
    std::fprintf(stderr, "shipsim instructor: %s\n", parsed.error().c_str());
    return 2;
  }
  const bridge::InstructorRequest& req = *parsed;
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
    std::fprintf(stderr, "shipsim instructor: sending %s failed: %s\n", DescribeInstructorRequest(req).c_str(), r.error().c_str());
    return 1;
  }
  std::fprintf(stderr, "shipsim instructor: sent %s to %s\n", DescribeInstructorRequest(req).c_str(), opt.ship_id.c_str());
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

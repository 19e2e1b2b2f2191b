#include "tools/commands/dds_echo_command.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bridge/dds_client.h"
#include "tools/common/dds_common.h"
#include "tools/common/stop_signal.h"

namespace shipsim::tools {
namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

int DdsEchoMain(const DdsEchoOptions& opt) {
  std::vector<bridge::Topic> topics;
  for (const auto& s : opt.topics) {
    auto t = bridge::ParseTopic(s);
    if (!t) {
      std::fprintf(stderr, "shipsim dds-echo: %s\n", t.error().c_str());
      return 2;
    }
    topics.push_back(*t);
  }
  if (topics.empty()) {
    topics = {bridge::Topic::kShipState, bridge::Topic::kShipInfo, bridge::Topic::kSimStatus,
              bridge::Topic::kWaveField};
  }
  auto client = bridge::DdsClient::Create(MakeDdsConfig(opt.domain_id, opt.config_file, "ship1"), topics);
  if (!client) {
    std::fprintf(stderr, "shipsim dds-echo: %s\n", client.error().c_str());
    return 1;
  }
  InstallStopHandlers();
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const auto t0 = Clock::now();
  long received = 0;
  while (!StopFlag().load()) {
    for (const auto& s : (*client)->Poll(100)) {
      const nlohmann::json line = {{"topic", TopicShortName(s.topic)}, {"data", s.data}};
      std::fputs(line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str(), stdout);
      std::fputc('\n', stdout);
      if (std::ferror(stdout)) return 0;  // the reader went away
      ++received;
      if (opt.count > 0 && received >= opt.count) return 0;
    }
    if (received == 0 && opt.timeout_s > 0 && SecondsSince(t0) >= opt.timeout_s) {
      std::fprintf(stderr, "shipsim dds-echo: no sample within %g s (domain %u)\n", opt.timeout_s, opt.domain_id);
      return kExitDdsTimeout;
    }
  }
  return 0;
}

CommandHandler AddDdsEchoCommand(CLI::App* parent) {
  auto [c, opt] = NewCommand<DdsEchoOptions>(parent,
      "dds-echo", "Subscribe to shipsim's DDS topics and print every sample as one JSON line "
                  "{\"topic\": ..., \"data\": {...}} on stdout (line-buffered)");
  c->add_option("TOPIC", opt->topics, "ship_state, ship_info, sim_status, wave_field (default: all)");
  c->add_option("--count", opt->count, "exit 0 after N samples")->check(CLI::PositiveNumber);
  c->add_option("--timeout", opt->timeout_s, "exit 3 if no sample arrived within S seconds")
      ->check(CLI::PositiveNumber);
  AddDdsClientOptions(c, &opt->domain_id, &opt->config_file);
  return {c, [opt] { return DdsEchoMain(*opt); }};
}

}  // namespace shipsim::tools

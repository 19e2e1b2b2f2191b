#include "tools/commands/station_command.h"

#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bridge/dds_client.h"
#include "tools/common/dds_common.h"
#include "tools/common/instructor_args.h"
#include "tools/common/stop_signal.h"
#include "tools/station/web_server.h"

namespace shipsim::tools {
namespace {

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;
constexpr double kTrackInterval_s = 1.0;  // sim time between the track points a new page is given
constexpr size_t kMaxTrackPoints = 20000;  // per ship (5.5 h at one a second); older points are dropped

// 128 random bits as 32 hex digits, for --allow-remote's token.
std::string NewToken() {
  std::random_device rd;  // libstdc++ on Linux: getrandom(2) / RDRAND
  std::string t;
  for (int i = 0; i < 4; ++i) t += fmt::format("{:08x}", static_cast<uint32_t>(rd()));
  return t;
}

struct ShipView {
  std::optional<json> info, state, status, waves;
  uint64_t sent_tick = UINT64_MAX;  // the ShipState tick last relayed to the pages
  std::vector<std::array<double, 3>> track;  // [sim_time_s, x_m, y_m]
};

std::string Message(const char* type, const json& data) { return json{{"type", type}, {"data", data}}.dump(); }

// One instructor order from a page: {"type": "command", "id": N, "ship_id": S, "action": A, "args": [..]};
// args are strings as typed (or numbers), parsed exactly as `shipsim instructor ACTION ARGS` parses its own.
json HandleCommand(const json& m, bridge::DdsClient& c, const std::map<std::string, ShipView>& ships,
                   uint64_t client) {
  json res = {{"type", "command_result"}, {"id", m.contains("id") ? m["id"] : json()}, {"ok", false}};
  auto fail = [&](std::string e) {
    res["error"] = std::move(e);
    std::fprintf(stderr, "shipsim station: page %llu: command refused: %s\n", static_cast<unsigned long long>(client),
                 res["error"].get<std::string>().c_str());
    return res;
  };
  if (!m.contains("ship_id") || !m["ship_id"].is_string() || m["ship_id"].get<std::string>().empty())
    return fail("command: 'ship_id' must be a non-empty string");
  if (!m.contains("action") || !m["action"].is_string()) return fail("command: 'action' must be a string");
  const std::string ship_id = m["ship_id"], action = m["action"];
  res["ship_id"] = ship_id;
  res["action"] = action;
  std::vector<std::string> args;
  if (m.contains("args")) {
    if (!m["args"].is_array()) return fail("command: 'args' must be an array of strings or numbers");
    for (const auto& a : m["args"]) {
      if (a.is_string()) {
        args.push_back(a.get<std::string>());
      } else if (a.is_number()) {
        args.push_back(a.dump());  // JSON's own shortest round-trip text
      } else {
        return fail(fmt::format("command {}: argument {} is neither a string nor a number", action, a.dump()));
      }
    }
  }
  auto req = ParseInstructorArgs(action, args, ship_id);
  if (!req) return fail(req.error());
  if (!ships.contains(ship_id)) return fail(fmt::format("{}: no ship '{}' heard on this domain", action, ship_id));
  if (!c.WaitForSimulator(0)) return fail(fmt::format("{}: no simulator matched; nothing sent", action));
  if (auto s = c.Send(*req); !s) return fail(fmt::format("{}: send failed: {}", action, s.error()));
  res["ok"] = true;
  res["sent"] = DescribeInstructorRequest(*req);
  std::fprintf(stderr, "shipsim station: page %llu: sent %s to %s\n", static_cast<unsigned long long>(client),
               res["sent"].get<std::string>().c_str(), ship_id.c_str());
  return res;
}

}  // namespace

int StationMain(const StationOptions& opt) {
  auto listen = station::ParseListen(opt.listen);
  if (!listen) {
    std::fprintf(stderr, "shipsim station: %s\n", listen.error().c_str());
    return 2;
  }
  const bool loopback = station::IsLoopbackAddress(listen->first);
  if (!loopback && !opt.allow_remote) {
    std::fprintf(stderr,
                 "shipsim station: --listen %s is not a loopback address: anyone who can reach it could pause the "
                 "exercise; add --allow-remote to serve it (with a token printed at start that the page must "
                 "present)\n",
                 opt.listen.c_str());
    return 2;
  }
  station::WebServerOptions wopt;
  wopt.address = listen->first;
  wopt.port = listen->second;
  if (!loopback) wopt.token = NewToken();

  auto client = bridge::DdsClient::Create(MakeDdsConfig(opt.domain_id, opt.config_file, "station"),
                                          {bridge::Topic::kShipState, bridge::Topic::kShipInfo,
                                           bridge::Topic::kSimStatus, bridge::Topic::kWaveField});
  if (!client) {
    std::fprintf(stderr, "shipsim station: %s\n", client.error().c_str());
    return 1;
  }
  bridge::DdsClient& c = **client;

  std::map<std::string, ShipView> ships;
  std::unique_ptr<station::WebServer> server;
  bool matched = false;
  auto link = [&] {
    return json{{"type", "link"},
                {"simulator_matched", matched},
                {"dds_domain", opt.domain_id},
                {"display_rate_hz", opt.display_rate_hz},
                {"pages", server ? server->clients() : 0}}
        .dump();
  };
  station::WebServerCallbacks cb;
  cb.on_open = [&](uint64_t id) {
    // a new page (or a reloaded one) gets everything known so far: it needs nothing from the simulator
    server->Send(id, link());
    for (const auto& [ship_id, v] : ships) {
      if (v.info) server->Send(id, Message("ship_info", *v.info));
      json pts = json::array();
      for (const auto& p : v.track) pts.push_back({p[0], p[1], p[2]});
      server->Send(id, json{{"type", "track"}, {"ship_id", ship_id}, {"points", pts}}.dump());
      if (v.state) server->Send(id, Message("ship_state", *v.state));
      if (v.status) server->Send(id, Message("sim_status", *v.status));
      if (v.waves) server->Send(id, Message("wave_field", *v.waves));
    }
    std::fprintf(stderr, "shipsim station: page %llu connected (%zu open)\n", static_cast<unsigned long long>(id),
                 server->clients());
  };
  cb.on_message = [&](uint64_t id, std::string_view text) {
    json m = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (m.is_discarded() || !m.is_object() || !m.contains("type") || !m["type"].is_string()) {
      server->Send(id, json{{"type", "error"}, {"error", "message is not a JSON object with a string 'type'"}}.dump());
      return;
    }
    if (m["type"] == "command") {
      server->Send(id, HandleCommand(m, c, ships, id).dump());
    } else {
      server->Send(id, json{{"type", "error"},
                            {"error", fmt::format("unknown message type '{}' (command)", m["type"].get<std::string>())}}
                           .dump());
    }
  };
  cb.on_close = [&](uint64_t id) {
    std::fprintf(stderr, "shipsim station: page %llu gone (%zu open)\n", static_cast<unsigned long long>(id),
                 server->clients());
  };
  auto started = station::WebServer::Start(wopt, std::move(cb));
  if (!started) {
    std::fprintf(stderr, "shipsim station: %s\n", started.error().c_str());
    return 1;
  }
  server = std::move(*started);
  InstallStopHandlers({SIGHUP});

  const std::string host = listen->first.find(':') != std::string::npos ? "[" + listen->first + "]" : listen->first;
  const std::string url = fmt::format("http://{}:{}/", host, server->port());
  if (wopt.token.empty()) {
    std::printf("shipsim station: serving %s (loopback only; domain %u)\n", url.c_str(), opt.domain_id);
  } else {
    std::printf("shipsim station: serving %s beyond loopback (domain %u)\n", url.c_str(), opt.domain_id);
    std::printf("shipsim station: token %s\n", wopt.token.c_str());
    std::printf("shipsim station: open %s?token=%s (with this station's address in place of %s)\n", url.c_str(),
                wopt.token.c_str(), host.c_str());
  }
  std::fflush(stdout);

  const auto start = Clock::now();
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / opt.display_rate_hz));
  auto next_display = start, next_link = start;
  while (!StopFlag().load()) {
    const auto now = Clock::now();
    if (opt.duration_s > 0 && std::chrono::duration<double>(now - start).count() >= opt.duration_s) break;
    for (auto& s : c.Poll(10)) {
      const std::string ship_id = s.data.value("ship_id", std::string());
      if (ship_id.empty()) continue;
      ShipView& v = ships[ship_id];
      switch (s.topic) {
        case bridge::Topic::kShipState: {
          const double t = s.data.value("sim_time_s", 0.0);
          if (!v.track.empty() && t < v.track.back()[0]) v.track.clear();  // a reset: the track starts again
          if (v.track.empty() || t >= v.track.back()[0] + kTrackInterval_s) {
            if (v.track.size() >= kMaxTrackPoints) {
              v.track.erase(v.track.begin(), v.track.begin() + kMaxTrackPoints / 10);
            }
            v.track.push_back({t, s.data.value("x_m", 0.0), s.data.value("y_m", 0.0)});
          }
          v.state = std::move(s.data);
          break;
        }
        case bridge::Topic::kShipInfo:
          v.info = std::move(s.data);
          server->Broadcast(Message("ship_info", *v.info));
          break;
        case bridge::Topic::kSimStatus:
          v.status = std::move(s.data);
          server->Broadcast(Message("sim_status", *v.status));
          break;
        case bridge::Topic::kWaveField:
          v.waves = std::move(s.data);
          server->Broadcast(Message("wave_field", *v.waves));
          break;
      }
    }
    if (Clock::now() >= next_display) {
      for (auto& [id, v] : ships) {
        if (!v.state) continue;
        const uint64_t tick = v.state->value("tick", uint64_t{0});
        if (tick == v.sent_tick) continue;
        v.sent_tick = tick;
        server->Broadcast(Message("ship_state", *v.state));
      }
      next_display += period;
      if (next_display < Clock::now()) next_display = Clock::now() + period;  // late: no burst to catch up
    }
    if (Clock::now() >= next_link) {
      matched = c.WaitForSimulator(0);
      server->Broadcast(link());
      next_link += std::chrono::seconds(1);
    }
    server->Poll();
  }
  const auto& k = server->counters();
  std::fprintf(stderr,
               "shipsim station: stopped; HTTP requests %llu (unauthorized %llu), pages opened %llu, closed %llu, "
               "messages in %llu, out %llu, dropped %llu\n",
               static_cast<unsigned long long>(k.http_requests), static_cast<unsigned long long>(k.http_unauthorized),
               static_cast<unsigned long long>(k.ws_opened), static_cast<unsigned long long>(k.ws_closed),
               static_cast<unsigned long long>(k.ws_messages_in), static_cast<unsigned long long>(k.ws_messages_out),
               static_cast<unsigned long long>(k.ws_dropped));
  return 0;
}

CommandHandler AddStationCommand(CLI::App* parent) {
  auto [c, opt] = NewCommand<StationOptions>(parent,
      "station", "The instructor station in the browser: serves a chart of every ship with its track and wave "
                 "field, conning panels and instructor controls over HTTP and WebSocket, on DDS like `console` "
                 "(docs/station.md). Loopback only unless --allow-remote, which then needs the token printed at "
                 "start");
  c->add_option("--listen", opt->listen, "ADDR:PORT to serve on ([ADDR]:PORT for IPv6; port 0: any free one)")
      ->capture_default_str();
  c->add_flag("--allow-remote", opt->allow_remote,
              "allow a --listen address beyond loopback; every request then needs ?token=<the token printed at "
              "start>");
  c->add_option("--display-rate", opt->display_rate_hz, "ShipState updates to the pages per second")
      ->check(CLI::Range(0.5, 50.0))
      ->capture_default_str();
  c->add_option("--duration", opt->duration_s, "exit after S seconds (default: until SIGINT/SIGTERM)")
      ->check(CLI::PositiveNumber);
  AddDdsClientOptions(c, &opt->domain_id, &opt->config_file);
  return {c, [opt] { return StationMain(*opt); }};
}

}  // namespace shipsim::tools

// `shipsim station`: the instructor station in the browser (docs/station.md). A DDS participant like `console`
// plus an HTTP and WebSocket server (tools/station/web_server.h) that serves the page and relays: ShipState at a
// display rate, ShipInfo, SimStatus and WaveField as they come, to every page; instructor orders from a page to
// the simulators through the same parsing as `shipsim instructor` and the simulator's own validation.
#pragma once

#include <cstdint>
#include <string>

#include "tools/commands/command.h"

namespace shipsim::tools {

struct StationOptions {
  std::string listen = "127.0.0.1:8080";  // ADDR:PORT ([ADDR]:PORT for IPv6); port 0 picks a free one
  bool allow_remote = false;              // required for a non-loopback ADDR, which then requires a token
  uint32_t domain_id = 0;
  std::string config_file;
  double display_rate_hz = 10;            // ShipState to the pages (the bridge publishes at 50 Hz)
  double duration_s = 0;                  // exit after this long; 0 = until SIGINT/SIGTERM
};
// Exit 0 on a signal or after --duration, 2 bad options (e.g. a non-loopback --listen without --allow-remote),
// 1 the DDS participant or the listening socket failed.
int StationMain(const StationOptions& opt);
CommandHandler AddStationCommand(CLI::App* parent);

}  // namespace shipsim::tools

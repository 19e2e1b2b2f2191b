// `shipsim helm --can IFACE`: a helm on the bus. Sends rudder and telegraph orders (from arguments, or from the
// keyboard), repeats them so that the simulator's watchdog stays fed, and prints the feedback it reads back.
#pragma once

#include <optional>
#include <string>

#include "tools/commands/command.h"

namespace shipsim::tools {

struct HelmOptions {
  std::string interface;
  std::optional<double> rudder_deg;      // + starboard
  std::optional<double> telegraph_rpm;   // shaft speed order, + ahead
  int source = 0x23;                     // our source address
  double repeat_hz = 10;                 // order repetition rate
  double duration_s = 0;                 // 0: until 'q' or a signal (keyboard) / one burst (arguments)
  std::string scenario_file;             // optional: take the CAN settings (manufacturer code...) from it
};

int HelmMain(const HelmOptions& opt);
CommandHandler AddHelmCommand(CLI::App* parent);

}  // namespace shipsim::tools

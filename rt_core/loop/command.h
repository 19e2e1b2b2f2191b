// Commands that reach the loop through its inbox: from a scenario's timed script, CAN, DDS or a test.
// Plain data, fixed size.
#pragma once

#include <cstdint>

#include "rt_core/waves.h"

namespace shipsim {


// kPause/kResume/kReset come from an instructor: pause freezes simulated time (the loop keeps ticking, taking
// commands and publishing), reset returns the ship, its orders and the waves to the scenario start at t = 0.
enum class CommandKind : uint8_t { kRudderOrder, kRpsOrder, kWaves, kPause, kResume, kReset };

enum class CommandSource : uint8_t { kScript, kManeuver, kCan, kDds, kTest };

struct Command {
  CommandKind kind = CommandKind::kRudderOrder;
  CommandSource source = CommandSource::kScript;
  double value = 0;           // rudder order [rad] (+ starboard) or propeller-rate order [rev/s]
  WaveEnvironment waves;      // for kWaves
};

// A command with the simulation time at which it takes effect (applied on the first tick with t >= t_s).
struct TimedCommand {
  double t_s = 0;
  Command command;
};

}  // namespace shipsim

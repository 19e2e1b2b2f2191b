// Validation of instructor commands from DDS, as strict as CAN input (docs/dds.md "Validation"). Pure functions,
// no DDS: the bridge calls them on every InstructorCommand sample, tests call them directly (e.g. with action
// values a DDS writer refuses to serialise).
#pragma once

#include <cstdint>
#include <expected>
#include <string>

#include "rt_core/loop/command.h"

namespace shipsim::bridge {

// The fields of an InstructorCommand_ sample, decoupled from the generated C type.
struct InstructorFields {
  std::string ship_id;
  int64_t action = 0;  // InstructorAction_: PAUSE 0, RESUME 1, RESET 2, SET_WAVES 3, SET_RUDDER 4, SET_TELEGRAPH 5
  double wave_height_m = 0, wave_period_s = 0, wave_direction_rad = 0;
  double rudder_rad = 0;
  double rps = 0;
  // SET_WAVES of an irregular sea: spectrum 0 regular (the other fields below ignored), 1 JONSWAP, 2
  // Pierson-Moskowitz (wave_height_m = Hs, wave_period_s = Tp)
  int64_t wave_spectrum = 0;
  double wave_gamma = 3.3, wave_spreading_s = 0;
  int64_t wave_components = 0, wave_directions = 1;
  uint64_t wave_seed = 1;
};

struct CommandLimitsDds {
  std::string ship_id;         // the only ship id accepted
  double max_rudder_rad = 0;   // |rudder| <= max_rudder_rad + kRudderTolerance / 2
  double max_rps = 0;          // |rps| <= max_rps
  double g_mps2 = 0;           // the ship file's gravity, for the wavelength of SET_WAVES's steepness check
};

inline constexpr double kRudderTolerance = 1e-6;  // rad; half of it is allowed beyond the limit
inline constexpr double kMaxWaveHeightM = 30, kMinWavePeriodS = 1, kMaxWavePeriodS = 30;
inline constexpr double kMaxSteepness = 1.0 / 7.0;  // H / lambda, the breaking limit (irregular: Hs / lambda_p)
inline constexpr double kMinGamma = 1, kMaxGamma = 20, kMaxSpreading = 1000;  // as a scenario's initial.waves

const char* ActionName(int64_t action);  // "PAUSE" ... "SET_TELEGRAPH", "action?" out of range

// True when the command names another ship (a non-empty ship_id that is not lim.ship_id). The instructor command
// topic is shared by every simulator of an exercise, so such a command is meant for another simulator: the bridge
// counts it as ignored ("not for this ship"), not as a rejection, and does not validate it further. An empty
// ship_id names no ship and is rejected by ValidateInstructorCommand.
bool ForAnotherShip(const InstructorFields& f, const CommandLimitsDds& lim);

// The Command for the loop (source kDds), or the reason for the rejection (e.g. "SET_WAVES: period 0.5 s below
// 1 s"). SET_WAVES directions are normalised to [0, 2 pi). An irregular SET_WAVES is checked field by field
// (spectrum 0..2, gamma in [1, 20] for JONSWAP, spreading in [0, 1000], components and directions within
// rt_core/sea_state.h's capacity, more than one direction only with spreading > 0).
std::expected<Command, std::string> ValidateInstructorCommand(const InstructorFields& f, const CommandLimitsDds& lim);

}  // namespace shipsim::bridge

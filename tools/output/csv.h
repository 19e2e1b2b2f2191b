// CSV output: the state columns the maneuver CSV, the run trace and the run's final-state JSON share, and opening a
// file with its header.
#pragma once

#include <array>
#include <cstddef>
#include <expected>
#include <fstream>
#include <string>

#include "rt_core/kinematics.h"

namespace shipsim::tools {

// The ship's state as the outputs write it (angles and rates in degrees): the names and the values in one order.
// The first 11 are the maneuvering state; the last 6 (appended, so that readers of the first 11 keep working) are
// the first-order wave motions of the reduced-order seakeeping at the body origin, maneuvering body axes: surge,
// sway (+ starboard), heave (+ down) in m, roll (+ starboard down), pitch (+ bow up), yaw (+ bow to starboard) in
// degrees; zero without a hydrodynamic database (TickRecord::wave_motions, ManeuverWaveSample::motions).
inline constexpr size_t kStateColumns = 17;
inline constexpr size_t kKinematicsColumns = 11;
inline constexpr std::array<const char*, kStateColumns> kStateColumnNames = {
    "t_s",          "x_m",          "y_m",          "psi_deg",       "u_mps",          "v_mps",
    "r_degps",      "p_degps",      "phi_deg",      "rudder_deg",    "n_rps",          "wave_surge_m",
    "wave_sway_m",  "wave_heave_m", "wave_roll_deg", "wave_pitch_deg", "wave_yaw_deg"};
std::array<double, kStateColumns> StateColumnValues(const Kinematics& k,
                                                    const std::array<double, 6>& wave_motions = {});
// The maneuver CSV's header, kStateColumnNames joined by commas; a run trace has `tick` before them.
std::string StateCsvHeader();

// Opens `path` for writing and writes `header` and a newline; the error names the file.
std::expected<std::ofstream, std::string> OpenCsv(const std::string& path, const std::string& header);

}  // namespace shipsim::tools

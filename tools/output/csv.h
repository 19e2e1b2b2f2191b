// CSV output: the state columns the maneuver CSV, the run trace and the run's final-state JSON share, and opening a
// file with its header.
#pragma once

#include <array>
#include <expected>
#include <fstream>
#include <string>

#include "rt_core/kinematics.h"

namespace shipsim::tools {

// The ship's state as the outputs write it (angles and rates in degrees): the names and the values in one order.
inline constexpr std::array<const char*, 11> kStateColumnNames = {
    "t_s", "x_m", "y_m", "psi_deg", "u_mps", "v_mps", "r_degps", "p_degps", "phi_deg", "rudder_deg", "n_rps"};
std::array<double, 11> StateColumnValues(const Kinematics& k);
// The maneuver CSV's header, kStateColumnNames joined by commas; a run trace has `tick` before them.
std::string StateCsvHeader();

// Opens `path` for writing and writes `header` and a newline; the error names the file.
std::expected<std::ofstream, std::string> OpenCsv(const std::string& path, const std::string& header);

}  // namespace shipsim::tools

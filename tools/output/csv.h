// CSV output: the state columns the maneuver CSV and the run trace share, and opening a file with its header.
#pragma once

#include <expected>
#include <fstream>
#include <string>

namespace shipsim::tools {

// The maneuver CSV's columns; a run trace has `tick` before them.
inline constexpr const char* kStateCsvColumns = "t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,p_degps,phi_deg,rudder_deg,n_rps";

// Opens `path` for writing and writes `header` and a newline; the error names the file.
std::expected<std::ofstream, std::string> OpenCsv(const std::string& path, const std::string& header);

}  // namespace shipsim::tools

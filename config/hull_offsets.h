// Hull offset files -> panel::HullOffsets (the panel mesher's input; rt_core does no I/O, so reading lives here).
#pragma once

#include <expected>
#include <string>

#include "config/config.h"
#include "rt_core/panel/hull_offsets.h"

namespace shipsim::config {

// Reads a ShipX .mgf hull geometry file: the ship's name; blank lines; Lpp [m]; then, to the end of the file, per
// section its ID, x [m] from Lpp/2 POSITIVE AFT, the number of points, and one line "y z" per point (half-breadth
// and height above base [m], from the top down to the centreline). There is no line with the number of sections:
// the IDs count down by one to 1, so the first ID is that number (24 in the S-175 file), and a file that ends
// before section 1 is reported as cut short. Blank lines between values and CRLF line ends are allowed. x is
// converted to the mesh frame (+ forward): Section::x_m = -x_file; Section::id is the ID.
// Errors name the file, the line and what is wrong (value errors are all collected; reading stops at the first line
// that does not have the expected shape, since what follows it can no longer be placed).
std::expected<panel::HullOffsets, Diagnostics> LoadShipxMgf(const std::string& path);

}  // namespace shipsim::config

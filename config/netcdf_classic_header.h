// The classic NetCDF header check that LoadHydroDatabase (hydro_db_file.h) runs before nc_open.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace shipsim::config {

// A classic NetCDF file's header ("CDF" 1, 2 or 5), checked before nc_open: libnetcdf 4.9.0 allocates what the
// header's counts say before it finds the file too short for them (a corrupt variable's rank of 1.1e9 asked for
// 8.9 GB; found by tests/fuzz/hydro_db_fuzz.cc). Every list's count is bounded by the bytes left in the header,
// a rank by NC_MAX_VAR_DIMS, a name by NC_MAX_NAME. Empty when the header is consistent; else what is wrong and
// at which byte.
// `head` is the file's first bytes (the whole header). A file that does not start with "CDF" gives nullopt.
std::optional<std::string> CheckNetcdfClassicHeader(const std::vector<unsigned char>& head);

}  // namespace shipsim::config

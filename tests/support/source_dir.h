#pragma once

#include <string>
#include <string_view>

// The checkout the tests, benchmarks and fuzz targets were configured from, for the files they read (config/,
// tests/testdata/). Its path is compiled into one object only (source_dir.cc, the library shipsim_source_dir): every
// other object's compile line and preprocessed text are then the same in every clone, and ccache shares them between
// a CI run's fresh checkout and the one before (tools/build). Before, each test that read a file recompiled in every
// clone: 41 objects, two minutes of each CI pass's build.
namespace shipsim_test {

// The checkout's absolute path, no trailing '/': a string literal (safe in static initialisers, allocation-free).
const char* SourceDir();

// SourceDir() + "/" + relative, e.g. SourcePath("config/ships/s175.yaml").
std::string SourcePath(std::string_view relative);

}  // namespace shipsim_test

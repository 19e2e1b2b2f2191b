#include "tests/support/source_dir.h"

#ifndef SHIPSIM_SOURCE_DIR
#error "SHIPSIM_SOURCE_DIR must name the repository (CMakeLists.txt: shipsim_source_dir)"
#endif

namespace shipsim_test {

const char* SourceDir() { return SHIPSIM_SOURCE_DIR; }

std::string SourcePath(std::string_view relative) {
  std::string path = SHIPSIM_SOURCE_DIR;
  path += '/';
  path += relative;
  return path;
}

}  // namespace shipsim_test

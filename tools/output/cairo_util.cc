#include "tools/output/cairo_util.h"

#include <cstdlib>
#include <mutex>

#include <fontconfig/fontconfig.h>

namespace shipsim::tools {

void ReleaseFontCachesAtExit() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::atexit([] {
      cairo_debug_reset_static_data();
      FcFini();
    });
  });
}

}  // namespace shipsim::tools

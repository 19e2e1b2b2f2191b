// What the cairo renderers (plot.cc, png_render.cc) share: owning pointers for surfaces and contexts, and the
// release of the font caches at exit.
#pragma once

#include <memory>

#include <cairo.h>

namespace shipsim::tools {

struct CairoSurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct CairoContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using CairoSurface = std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter>;
using CairoContext = std::unique_ptr<cairo_t, CairoContextDeleter>;

// cairo's text API keeps fonts in process-wide caches that fontconfig only frees in FcFini; this releases them at
// exit, so that LeakSanitizer (the ASan pass of CI) sees no leak. Call it before drawing text; by exit no cairo
// object may be alive.
void ReleaseFontCachesAtExit();

}  // namespace shipsim::tools

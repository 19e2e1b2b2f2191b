// PNG renderings of panel meshes (rt_core/panel/mesh.h) with cairo: an orthographic oblique view from a given
// azimuth and elevation, panels drawn back to front (painter's algorithm), flat-shaded by normal . light, optionally
// coloured by a per-panel scalar with a colour bar; a free surface translucent or as a wireframe; title, axes and
// a length scale.
//
// Within a layer panels are sorted by the depth of their centroids; layers are drawn farthest first by the mean
// depth of their panels, which is right for a body under its free surface seen from above or from below.
#pragma once

#include <array>
#include <expected>
#include <optional>
#include <string>
#include <vector>

#include "rt_core/panel/mesh.h"

namespace shipsim::tools {

struct RenderLayer {
  enum class Style {
    kShaded,       // opaque, flat-shaded; a panel seen from behind (inside an open body) darker
    kTranslucent,  // shaded fill at `opacity`, edges
    kWireframe,    // edges only
  };
  const panel::Mesh* mesh = nullptr;
  Style style = Style::kShaded;
  std::array<double, 3> rgb = {0.78, 0.50, 0.32};  // base colour, 0..1
  double opacity = 0.3;                            // kTranslucent fill
  bool edges = true;                               // panel edges (kShaded, kTranslucent)
  std::vector<double> scalar;                      // per panel: colour map instead of rgb; empty: none
  std::vector<std::array<double, 3>> panel_rgb;    // per panel colours instead of rgb (scalar wins); empty: none
};

struct RenderOptions {
  int width_px = 1200, height_px = 750;
  std::string title, subtitle;
  // direction from the scene to the viewer: azimuth from +x towards +y (-60: ahead and to starboard), elevation
  // above the calm waterplane (negative: from below)
  double azimuth_deg = -60, elevation_deg = 25;
  std::string scalar_label;                        // colour bar caption
  std::optional<std::array<double, 2>> scalar_range;  // default: min and max over the layers' scalars
  bool axes = true, scale_bar = true;
  // the view is fitted to these layers (indices; empty: all), plus `fit_margin` of their extent around; what lies
  // outside is clipped
  std::vector<int> fit_layers;
  double fit_margin = 0.0;
};

// Renders and writes the PNG; errors (no panels, a scalar or colour list of the wrong size, bad image size or fit
// layer, cairo's failure to write) name the layer or the file.
std::expected<void, std::string> RenderPng(const std::string& path, const std::vector<RenderLayer>& layers,
                                           const RenderOptions& options);

// The colour map used for scalars (perceptually uniform, viridis-like): t in [0, 1] -> RGB in [0, 1].
std::array<double, 3> ColourMap(double t);

}  // namespace shipsim::tools

// Charts of results (maneuver trajectories and time histories, radiation coefficients, convergence studies): panels
// stacked vertically, each with a title, axes with a grid, line series with a legend, filled outlines (a ship drawn
// at intervals along its track) and notes. One drawing code path on cairo, written to an SVG surface or a PNG image
// surface: the same plot either way.
#pragma once

#include <expected>
#include <string>
#include <vector>

namespace shipsim::tools {

struct PlotSeries {
  std::vector<double> x, y;
  std::string label;   // in the legend; empty: not listed
  std::string color;   // "#rgb" or "#rrggbb"
  bool dashed = false;
};

struct PlotOutline {  // a closed polygon in data coordinates
  std::vector<double> x, y;
};

struct PlotPanel {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotOutline> outlines;
  std::vector<std::string> notes;  // text lines in the top-left corner
  bool equal_aspect = false;       // same scale on both axes (trajectories)
};

enum class PlotFormat {
  kAuto,  // from the path's extension: `.png` PNG, anything else SVG
  kSvg,
  kPng,
};

// The image size of the panels at `width_px` (the height follows from the panels and their aspect ratios).
struct PlotSize {
  int width_px = 0, height_px = 0;
};
PlotSize MeasurePlot(const std::vector<PlotPanel>& panels, int width_px = 900);

// Draws the panels and writes the file (an SVG's units are px: its viewBox is 0 0 width height). Errors (no
// panels, a bad colour, a file that cannot be written) name the file.
std::expected<void, std::string> WritePlot(const std::string& path, const std::vector<PlotPanel>& panels,
                                           PlotFormat format = PlotFormat::kAuto, int width_px = 900);

}  // namespace shipsim::tools

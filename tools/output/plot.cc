#include "tools/output/plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include "tools/output/cairo_util.h"

namespace shipsim::tools {
namespace {

constexpr double kMarginL = 70, kMarginR = 20, kMarginT = 40, kMarginB = 50;

// A "nice" tick step for a range (1, 2 or 5 times a power of ten).
double TickStep(double range, int target_ticks) {
  const double raw = range / std::max(1, target_ticks);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

// Where a panel goes: its data ranges (padded, equal-aspect adjusted) and its plot area in px.
struct PanelLayout {
  double x0, x1, y0, y1;
  double top, plot_w, plot_h;
  double sx(double x) const { return kMarginL + (x - x0) / (x1 - x0) * plot_w; }
  double sy(double y) const { return top + plot_h - (y - y0) / (y1 - y0) * plot_h; }
};

std::vector<PanelLayout> Layout(const std::vector<PlotPanel>& panels, int width_px, double* height) {
  std::vector<PanelLayout> out;
  double y_offset = 0;
  for (const PlotPanel& p : panels) {
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    auto extend = [&](const std::vector<double>& xs, const std::vector<double>& ys) {
      for (size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
        if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) continue;
        x0 = std::min(x0, xs[i]), x1 = std::max(x1, xs[i]), y0 = std::min(y0, ys[i]), y1 = std::max(y1, ys[i]);
      }
    };
    for (const auto& s : p.series) extend(s.x, s.y);
    for (const auto& o : p.outlines) extend(o.x, o.y);
    if (!(x1 > x0)) x0 = (std::isfinite(x0) ? x0 : 0) - 1, x1 = x0 + 2;
    if (!(y1 > y0)) y0 = (std::isfinite(y0) ? y0 : 0) - 1, y1 = y0 + 2;
    const double px = 0.05 * (x1 - x0), py = 0.05 * (y1 - y0);
    x0 -= px, x1 += px, y0 -= py, y1 += py;
    const double plot_w = width_px - kMarginL - kMarginR;
    double plot_h = 0.55 * plot_w;
    if (p.equal_aspect) {
      plot_h = plot_w * (y1 - y0) / (x1 - x0);
      if (plot_h > 1.2 * plot_w) {  // too tall: widen the x range instead
        plot_h = 1.2 * plot_w;
        const double need = (y1 - y0) * plot_w / plot_h, c = 0.5 * (x0 + x1);
        x0 = c - 0.5 * need, x1 = c + 0.5 * need;
      } else if (plot_h < 0.3 * plot_w) {
        plot_h = 0.3 * plot_w;
        const double need = (x1 - x0) * plot_h / plot_w, c = 0.5 * (y0 + y1);
        y0 = c - 0.5 * need, y1 = c + 0.5 * need;
      }
    }
    const double top = y_offset + kMarginT;
    out.push_back({x0, x1, y0, y1, top, plot_w, plot_h});
    y_offset = top + plot_h + kMarginB;
  }
  *height = std::ceil(y_offset);
  return out;
}

std::optional<std::array<double, 3>> ParseColour(const std::string& c) {
  auto hex = [](char h) -> int {
    if (h >= '0' && h <= '9') return h - '0';
    if (h >= 'a' && h <= 'f') return h - 'a' + 10;
    if (h >= 'A' && h <= 'F') return h - 'A' + 10;
    return -1;
  };
  if (c.empty() || c[0] != '#' || (c.size() != 4 && c.size() != 7)) return std::nullopt;
  const size_t digits = c.size() == 4 ? 1 : 2;
  std::array<double, 3> rgb{};
  for (size_t k = 0; k < 3; ++k) {
    int v = 0;
    for (size_t d = 0; d < digits; ++d) {
      const int h = hex(c[1 + k * digits + d]);
      if (h < 0) return std::nullopt;
      v = v * 16 + h;
    }
    rgb[k] = digits == 1 ? v / 15.0 : v / 255.0;
  }
  return rgb;
}

enum class Anchor { kStart, kMiddle, kEnd };

void Text(cairo_t* cr, double x, double y, const std::string& s, double size, Anchor anchor, bool bold = false,
          bool mono = false) {
  cairo_select_font_face(cr, mono ? "DejaVu Sans Mono" : "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  double dx = 0;
  if (anchor != Anchor::kStart) {
    cairo_text_extents_t te;
    cairo_text_extents(cr, s.c_str(), &te);
    dx = anchor == Anchor::kMiddle ? -0.5 * te.x_advance : -te.x_advance;
  }
  cairo_move_to(cr, x + dx, y);
  cairo_show_text(cr, s.c_str());
}

// The advance width of `s` as Text() draws it.
double TextWidth(cairo_t* cr, const std::string& s, double size, bool bold = false) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t te;
  cairo_text_extents(cr, s.c_str(), &te);
  return te.x_advance;
}

void Line(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

void SetColour(cairo_t* cr, const std::array<double, 3>& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c[0], c[1], c[2], alpha);
}

void SetDash(cairo_t* cr, bool dashed) {
  static constexpr double kDash[] = {6, 4};
  cairo_set_dash(cr, kDash, dashed ? 2 : 0, 0);
}

std::string TickLabel(double t) { return fmt::format("{:g}", std::abs(t) < 1e-12 ? 0.0 : t); }

// The colours are checked before anything is drawn.
void Draw(cairo_t* cr, const std::vector<PlotPanel>& panels, const std::vector<PanelLayout>& layout, int width_px,
          double height_px, const std::vector<std::vector<std::array<double, 3>>>& colours) {
  const auto kBackground = *ParseColour("#fafafa"), kFrame = *ParseColour("#444"), kGrid = *ParseColour("#ddd"),
             kHullFill = *ParseColour("#9ab"), kHullEdge = *ParseColour("#234"), kInk = *ParseColour("#000");
  SetColour(cr, kBackground);
  cairo_rectangle(cr, 0, 0, width_px, height_px);
  cairo_fill(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (size_t k = 0; k < panels.size(); ++k) {
    const PlotPanel& p = panels[k];
    const PanelLayout& l = layout[k];
    SetColour(cr, kInk);
    {  // the title at 15 px, smaller (down to 9 px) if it would run off the figure
      double size = 15;
      const double room = width_px - kMarginL - 8;
      while (size > 9 && TextWidth(cr, p.title, size, true) > room) size -= 0.5;
      Text(cr, kMarginL, l.top - 14, p.title, size, Anchor::kStart, /*bold=*/true);
    }
    cairo_rectangle(cr, kMarginL, l.top, l.plot_w, l.plot_h);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    SetColour(cr, kFrame);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
    // grid and ticks
    const double xs = TickStep(l.x1 - l.x0, 10), ys = TickStep(l.y1 - l.y0, p.equal_aspect ? 10 : 6);
    for (double t = std::ceil(l.x0 / xs) * xs; t <= l.x1; t += xs) {
      SetColour(cr, kGrid);
      Line(cr, l.sx(t), l.top, l.sx(t), l.top + l.plot_h);
      SetColour(cr, kInk);
      Text(cr, l.sx(t), l.top + l.plot_h + 15, TickLabel(t), 11, Anchor::kMiddle);
    }
    for (double t = std::ceil(l.y0 / ys) * ys; t <= l.y1; t += ys) {
      SetColour(cr, kGrid);
      Line(cr, kMarginL, l.sy(t), kMarginL + l.plot_w, l.sy(t));
      SetColour(cr, kInk);
      Text(cr, kMarginL - 5, l.sy(t) + 4, TickLabel(t), 11, Anchor::kEnd);
    }
    Text(cr, kMarginL + l.plot_w / 2, l.top + l.plot_h + 35, p.x_label, 12, Anchor::kMiddle);
    cairo_save(cr);
    cairo_translate(cr, kMarginL - 45, l.top + l.plot_h / 2);
    cairo_rotate(cr, -M_PI / 2);
    Text(cr, 0, 0, p.y_label, 12, Anchor::kMiddle);
    cairo_restore(cr);

    // outlines and series, clipped to the plot area
    cairo_save(cr);
    cairo_rectangle(cr, kMarginL, l.top, l.plot_w, l.plot_h);
    cairo_clip(cr);
    for (const auto& o : p.outlines) {
      for (size_t i = 0; i < o.x.size() && i < o.y.size(); ++i) {
        i == 0 ? cairo_move_to(cr, l.sx(o.x[i]), l.sy(o.y[i])) : cairo_line_to(cr, l.sx(o.x[i]), l.sy(o.y[i]));
      }
      cairo_close_path(cr);
      SetColour(cr, kHullFill, 0.6);
      cairo_fill_preserve(cr);
      SetColour(cr, kHullEdge);
      cairo_set_line_width(cr, 0.8);
      cairo_stroke(cr);
    }
    for (size_t si = 0; si < p.series.size(); ++si) {
      const PlotSeries& s = p.series[si];
      const size_t n = std::min(s.x.size(), s.y.size());
      const size_t stride = std::max<size_t>(1, n / 4000);  // keep the SVG small
      bool pen_down = false;
      for (size_t i = 0; i < n; i += stride) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          pen_down = false;
          continue;
        }
        pen_down ? cairo_line_to(cr, l.sx(s.x[i]), l.sy(s.y[i])) : cairo_move_to(cr, l.sx(s.x[i]), l.sy(s.y[i]));
        pen_down = true;
      }
      SetColour(cr, colours[k][si]);
      cairo_set_line_width(cr, 1.6);
      SetDash(cr, s.dashed);
      cairo_stroke(cr);
      SetDash(cr, false);
    }
    cairo_restore(cr);

    // legend and notes
    double ly = l.top + 18;
    double longest = 0;  // the legend's text column: wide enough for the longest label as drawn
    for (const PlotSeries& s : p.series) longest = std::max(longest, TextWidth(cr, s.label, 12));
    const double text_w = std::max(155.0, longest + 8);
    for (size_t si = 0; si < p.series.size(); ++si) {
      const PlotSeries& s = p.series[si];
      if (s.label.empty()) continue;
      SetColour(cr, colours[k][si]);
      cairo_set_line_width(cr, 2);
      SetDash(cr, s.dashed);
      Line(cr, kMarginL + l.plot_w - text_w - 35, ly, kMarginL + l.plot_w - text_w - 10, ly);
      SetDash(cr, false);
      SetColour(cr, kInk);
      Text(cr, kMarginL + l.plot_w - text_w - 5, ly + 4, s.label, 12, Anchor::kStart);
      ly += 16;
    }
    double ny = l.top + 18;
    for (const auto& n : p.notes) {
      Text(cr, kMarginL + 10, ny, n, 12, Anchor::kStart, false, /*mono=*/true);
      ny += 15;
    }
  }
}

}  // namespace

PlotSize MeasurePlot(const std::vector<PlotPanel>& panels, int width_px) {
  double h = 0;
  Layout(panels, width_px, &h);
  return {width_px, static_cast<int>(h)};
}

std::expected<void, std::string> WritePlot(const std::string& path, const std::vector<PlotPanel>& panels,
                                           PlotFormat format, int width_px) {
  if (panels.empty()) return std::unexpected(path + ": nothing to plot (no panels)");
  if (width_px < 200 || width_px > 10000) {
    return std::unexpected(fmt::format("{}: plot width {} px out of range (200 to 10000)", path, width_px));
  }
  std::vector<std::vector<std::array<double, 3>>> colours;
  for (const auto& p : panels) {
    colours.emplace_back();
    for (const auto& s : p.series) {
      const auto c = ParseColour(s.color);
      if (!c) return std::unexpected(fmt::format("{}: series \"{}\": colour \"{}\" is not #rgb or #rrggbb", path,
                                                 s.label, s.color));
      colours.back().push_back(*c);
    }
  }
  if (format == PlotFormat::kAuto) {
    format = path.size() >= 4 && path.compare(path.size() - 4, 4, ".png") == 0 ? PlotFormat::kPng : PlotFormat::kSvg;
  }
  double height = 0;
  const std::vector<PanelLayout> layout = Layout(panels, width_px, &height);
  CairoSurface surface(format == PlotFormat::kSvg
                           ? cairo_svg_surface_create(path.c_str(), width_px, height)
                           : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, static_cast<int>(height)));
  if (format == PlotFormat::kSvg) cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
  auto failed = [&](cairo_status_t st) {
    return std::unexpected(fmt::format("{}: cannot write the plot: {}", path, cairo_status_to_string(st)));
  };
  if (const cairo_status_t st = cairo_surface_status(surface.get()); st != CAIRO_STATUS_SUCCESS) return failed(st);
  ReleaseFontCachesAtExit();
  {
    CairoContext ctx(cairo_create(surface.get()));
    Draw(ctx.get(), panels, layout, width_px, height, colours);
    if (const cairo_status_t st = cairo_status(ctx.get()); st != CAIRO_STATUS_SUCCESS) return failed(st);
  }
  if (format == PlotFormat::kPng) {
    if (const cairo_status_t st = cairo_surface_write_to_png(surface.get(), path.c_str()); st != CAIRO_STATUS_SUCCESS) {
      return failed(st);
    }
  }
  cairo_surface_finish(surface.get());  // the SVG surface writes its file here
  if (const cairo_status_t st = cairo_surface_status(surface.get()); st != CAIRO_STATUS_SUCCESS) return failed(st);
  return {};
}

}  // namespace shipsim::tools

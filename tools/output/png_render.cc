#include "tools/output/png_render.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <cairo.h>
#include <fmt/format.h>

#include "tools/output/cairo_util.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Camera {
  Eigen::Vector3d to_viewer, right, up, light;
};

Camera MakeCamera(double azimuth_deg, double elevation_deg) {
  Camera c;
  const double az = azimuth_deg * kDeg, el = elevation_deg * kDeg;
  c.to_viewer = Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Eigen::Vector3d forward = -c.to_viewer;
  Eigen::Vector3d r = forward.cross(Eigen::Vector3d::UnitZ());
  if (r.norm() < 1e-9) r = Eigen::Vector3d(-std::sin(az), std::cos(az), 0);  // straight down or up
  c.right = r.normalized();
  c.up = c.right.cross(forward).normalized();
  // light from near the viewer, a little from the upper left
  c.light = (c.to_viewer - 0.35 * c.right + 0.35 * c.up).normalized();
  return c;
}

struct Item {
  const RenderLayer* layer;
  int panel;
  double depth;
};

std::string Number(double v) {
  if (v == 0) return "0";
  const double a = std::abs(v);
  if (a >= 1e5 || a < 1e-3) return fmt::format("{:.3g}", v);
  return fmt::format("{:.4g}", v);
}

double NiceLength(double target) {
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * p <= target) return m * p;
  }
  return p;
}

}  // namespace

std::array<double, 3> ColourMap(double t) {
  static constexpr double kViridis[11][3] = {
      {0.267004, 0.004874, 0.329415}, {0.282623, 0.140926, 0.457517}, {0.253935, 0.265254, 0.529983},
      {0.206756, 0.371758, 0.553117}, {0.163625, 0.471133, 0.558148}, {0.127568, 0.566949, 0.550556},
      {0.134692, 0.658636, 0.517649}, {0.266941, 0.748751, 0.440573}, {0.477504, 0.821444, 0.318195},
      {0.741388, 0.873449, 0.149561}, {0.993248, 0.906157, 0.143936}};
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0) * 10.0;
  const int i = std::min(9, static_cast<int>(t));
  const double f = t - i;
  std::array<double, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = kViridis[i][k] + f * (kViridis[i + 1][k] - kViridis[i][k]);
  return c;
}

std::expected<void, std::string> RenderPng(const std::string& path, const std::vector<RenderLayer>& layers,
                                           const RenderOptions& opt) {
  if (opt.width_px < 200 || opt.height_px < 150 || opt.width_px > 10000 || opt.height_px > 10000) {
    return std::unexpected(fmt::format("{}: image size {} x {} px out of range (200 x 150 to 10000 x 10000)", path,
                                       opt.width_px, opt.height_px));
  }
  if (!std::isfinite(opt.azimuth_deg) || !std::isfinite(opt.elevation_deg) || std::abs(opt.elevation_deg) > 90) {
    return std::unexpected(fmt::format("{}: view azimuth {} deg, elevation {} deg: elevation must be in [-90, 90]",
                                       path, opt.azimuth_deg, opt.elevation_deg));
  }
  double smin = std::numeric_limits<double>::infinity(), smax = -smin;
  bool any_scalar = false;
  int total = 0;
  for (size_t k = 0; k < layers.size(); ++k) {
    const RenderLayer& l = layers[k];
    if (l.mesh == nullptr) return std::unexpected(fmt::format("{}: layer {} has no mesh", path, k));
    total += l.mesh->size();
    for (size_t i = 0; i < l.mesh->panels.size(); ++i) {
      for (int v : l.mesh->panels[i].v) {
        if (v < 0 || v >= static_cast<int>(l.mesh->vertices.size())) {
          return std::unexpected(fmt::format("{}: layer {} ({}): panel {} refers to vertex {} of {}", path, k,
                                             l.mesh->name, i, v, l.mesh->vertices.size()));
        }
      }
    }
    if (!l.panel_rgb.empty() && l.panel_rgb.size() != l.mesh->panels.size()) {
      return std::unexpected(fmt::format("{}: layer {} ({}): {} panel colours for {} panels", path, k, l.mesh->name,
                                         l.panel_rgb.size(), l.mesh->panels.size()));
    }
    if (l.scalar.empty()) continue;
    if (l.scalar.size() != l.mesh->panels.size()) {
      return std::unexpected(fmt::format("{}: layer {} ({}): {} scalar values for {} panels", path, k, l.mesh->name,
                                         l.scalar.size(), l.mesh->panels.size()));
    }
    any_scalar = true;
    for (double v : l.scalar) {
      if (!std::isfinite(v)) continue;
      smin = std::min(smin, v);
      smax = std::max(smax, v);
    }
  }
  if (total == 0) return std::unexpected(path + ": nothing to draw (no panels)");
  if (opt.scalar_range) {
    smin = (*opt.scalar_range)[0];
    smax = (*opt.scalar_range)[1];
  }
  if (any_scalar && !(smin <= smax)) smin = smax = 0;
  const double srange = smax > smin ? smax - smin : 1.0;

  const Camera cam = MakeCamera(opt.azimuth_deg, opt.elevation_deg);
  // fit the projected vertices into the drawing area (margins: title above, colour bar right)
  for (int k : opt.fit_layers) {
    if (k < 0 || k >= static_cast<int>(layers.size())) {
      return std::unexpected(fmt::format("{}: fit layer {} of {} layers", path, k, layers.size()));
    }
  }
  if (!(std::isfinite(opt.fit_margin) && opt.fit_margin >= 0)) {
    return std::unexpected(fmt::format("{}: fit margin {}", path, opt.fit_margin));
  }
  double umin = std::numeric_limits<double>::infinity(), umax = -umin, vmin = umin, vmax = -umin;
  for (size_t k = 0; k < layers.size(); ++k) {
    const RenderLayer& l = layers[k];
    if (!opt.fit_layers.empty() &&
        std::find(opt.fit_layers.begin(), opt.fit_layers.end(), static_cast<int>(k)) == opt.fit_layers.end()) {
      continue;
    }
    for (const auto& p : l.mesh->panels) {
      for (int v : p.v) {
        const Eigen::Vector3d& x = l.mesh->vertices[static_cast<size_t>(v)];
        umin = std::min(umin, x.dot(cam.right));
        umax = std::max(umax, x.dot(cam.right));
        vmin = std::min(vmin, x.dot(cam.up));
        vmax = std::max(vmax, x.dot(cam.up));
      }
    }
  }
  const double W = opt.width_px, H = opt.height_px, em = std::max(11.0, H / 48.0);
  const double left = 0.04 * W, right = W - (any_scalar ? 0.16 * W : 0.04 * W);
  const double top = (opt.subtitle.empty() ? 3.2 : 4.6) * em, bottom = H - 3.5 * em;
  if (!(umin <= umax)) umin = umax = vmin = vmax = 0;  // the fitted layers are empty
  const double mu = opt.fit_margin * (umax - umin), mv = opt.fit_margin * (vmax - vmin);
  umin -= mu, umax += mu, vmin -= mv, vmax += mv;
  const double du = std::max(umax - umin, 1e-9), dv = std::max(vmax - vmin, 1e-9);
  const double scale = std::min((right - left) / du, (bottom - top) / dv);
  const double cx = 0.5 * (left + right) - scale * 0.5 * (umin + umax);
  const double cy = 0.5 * (top + bottom) + scale * 0.5 * (vmin + vmax);
  auto project = [&](const Eigen::Vector3d& x) {
    return std::array<double, 2>{cx + scale * x.dot(cam.right), cy - scale * x.dot(cam.up)};
  };

  CairoSurface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, opt.width_px, opt.height_px));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    return std::unexpected(
        fmt::format("{}: cairo: {}", path, cairo_status_to_string(cairo_surface_status(surface.get()))));
  }
  CairoContext ctx(cairo_create(surface.get()));
  cairo_t* cr = ctx.get();
  ReleaseFontCachesAtExit();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const double line_w = std::max(0.5, W / 2400.0);

  // the meshes are clipped to the area below the title (and left of the colour bar)
  cairo_save(cr);
  cairo_rectangle(cr, 0, top - 0.8 * em, any_scalar ? right + 0.02 * W : W, H - top + 0.8 * em);
  cairo_clip(cr);
  // layers farthest first, panels within a layer back to front
  std::vector<std::pair<double, const RenderLayer*>> order;
  for (const auto& l : layers) {
    double mean = 0;
    for (const auto& p : l.mesh->panels) mean += p.centroid.dot(cam.to_viewer);
    order.push_back({l.mesh->panels.empty() ? 0.0 : mean / l.mesh->size(), &l});
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Item> items;
  for (const auto& [mean, l] : order) {
    items.clear();
    for (int i = 0; i < l->mesh->size(); ++i) {
      items.push_back({l, i, l->mesh->panels[static_cast<size_t>(i)].centroid.dot(cam.to_viewer)});
    }
    std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.depth < b.depth; });
    for (const Item& it : items) {
      const panel::Panel& p = l->mesh->panels[static_cast<size_t>(it.panel)];
      cairo_new_path(cr);
      int last = -1;
      for (int v : p.v) {
        if (v == last) continue;
        const auto s = project(l->mesh->vertices[static_cast<size_t>(v)]);
        if (last < 0) {
          cairo_move_to(cr, s[0], s[1]);
        } else {
          cairo_line_to(cr, s[0], s[1]);
        }
        last = v;
      }
      cairo_close_path(cr);
      const bool front = p.normal.dot(cam.to_viewer) >= 0;
      const Eigen::Vector3d n = front ? p.normal : Eigen::Vector3d(-p.normal);
      const double shade = 0.45 + 0.55 * std::max(0.0, n.dot(cam.light));
      std::array<double, 3> base = l->rgb;
      if (!l->panel_rgb.empty()) base = l->panel_rgb[static_cast<size_t>(it.panel)];
      if (!l->scalar.empty()) base = ColourMap((l->scalar[static_cast<size_t>(it.panel)] - smin) / srange);
      const double dim = front ? 1.0 : 0.6;
      if (l->style != RenderLayer::Style::kWireframe) {
        const double a = l->style == RenderLayer::Style::kShaded ? 1.0 : std::clamp(l->opacity, 0.0, 1.0);
        cairo_set_source_rgba(cr, base[0] * shade * dim, base[1] * shade * dim, base[2] * shade * dim, a);
        cairo_fill_preserve(cr);
        // edges; without them a hairline of the fill colour closes the seams between neighbouring panels
        if (l->edges) cairo_set_source_rgba(cr, 0.1, 0.1, 0.12, l->style == RenderLayer::Style::kShaded ? 0.45 : 0.25);
        cairo_set_line_width(cr, line_w);
        cairo_stroke(cr);
      } else {
        cairo_set_source_rgba(cr, base[0] * 0.8, base[1] * 0.8, base[2] * 0.8, 0.7);
        cairo_set_line_width(cr, line_w);
        cairo_stroke(cr);
      }
    }
  }

  cairo_restore(cr);

  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_font_size(cr, 1.5 * em);
  cairo_move_to(cr, 0.04 * W, 1.9 * em);
  cairo_show_text(cr, opt.title.c_str());
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  if (!opt.subtitle.empty()) {
    cairo_set_font_size(cr, 1.0 * em);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_move_to(cr, 0.04 * W, 3.3 * em);
    cairo_show_text(cr, opt.subtitle.c_str());
  }

  if (opt.axes) {  // x, y, z of the mesh frame at the lower left
    const double ox = 0.04 * W + 3 * em, oy = H - 3 * em, len = 2.2 * em;
    const std::array<std::pair<Eigen::Vector3d, const char*>, 3> ax = {
        {{Eigen::Vector3d::UnitX(), "x"}, {Eigen::Vector3d::UnitY(), "y"}, {Eigen::Vector3d::UnitZ(), "z"}}};
    const double colours[3][3] = {{0.75, 0.1, 0.1}, {0.1, 0.55, 0.1}, {0.1, 0.2, 0.8}};
    cairo_set_font_size(cr, 0.9 * em);
    for (int k = 0; k < 3; ++k) {
      const double ex = ox + len * ax[static_cast<size_t>(k)].first.dot(cam.right);
      const double ey = oy - len * ax[static_cast<size_t>(k)].first.dot(cam.up);
      cairo_set_source_rgb(cr, colours[k][0], colours[k][1], colours[k][2]);
      cairo_set_line_width(cr, 2 * line_w + 0.5);
      cairo_move_to(cr, ox, oy);
      cairo_line_to(cr, ex, ey);
      cairo_stroke(cr);
      cairo_move_to(cr, ex + 0.2 * em, ey + 0.3 * em);
      cairo_show_text(cr, ax[static_cast<size_t>(k)].second);
    }
  }
  if (opt.scale_bar) {  // screen-horizontal lengths are true lengths (orthographic view)
    const double metres = NiceLength(0.2 * (right - left) / scale);
    const double px = metres * scale, x1 = right, x0 = x1 - px, y = H - 1.6 * em;
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_set_line_width(cr, 2 * line_w + 0.5);
    cairo_move_to(cr, x0, y - 0.4 * em);
    cairo_line_to(cr, x0, y);
    cairo_line_to(cr, x1, y);
    cairo_line_to(cr, x1, y - 0.4 * em);
    cairo_stroke(cr);
    cairo_set_font_size(cr, 0.9 * em);
    const std::string label = Number(metres) + " m";
    cairo_text_extents_t te;
    cairo_text_extents(cr, label.c_str(), &te);
    cairo_move_to(cr, 0.5 * (x0 + x1) - 0.5 * te.x_advance, y - 0.6 * em);
    cairo_show_text(cr, label.c_str());
  }
  if (any_scalar) {  // colour bar at the right
    const double bx = W - 0.12 * W, bw = 1.2 * em, by0 = top + 1.5 * em, by1 = bottom - 1.0 * em;
    const int steps = 64;
    for (int i = 0; i < steps; ++i) {
      const auto c = ColourMap((i + 0.5) / steps);
      cairo_set_source_rgb(cr, c[0], c[1], c[2]);
      const double ya = by1 - (by1 - by0) * (i + 1) / steps, yb = by1 - (by1 - by0) * i / steps;
      cairo_rectangle(cr, bx, ya, bw, yb - ya + 0.5);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_set_line_width(cr, line_w);
    cairo_rectangle(cr, bx, by0, bw, by1 - by0);
    cairo_stroke(cr);
    cairo_set_font_size(cr, 0.9 * em);
    for (int i = 0; i <= 4; ++i) {
      const double y = by1 - (by1 - by0) * i / 4.0;
      cairo_move_to(cr, bx + bw, y);
      cairo_line_to(cr, bx + bw + 0.4 * em, y);
      cairo_stroke(cr);
      cairo_move_to(cr, bx + bw + 0.6 * em, y + 0.35 * em);
      cairo_show_text(cr, Number(smin + (smax - smin) * i / 4.0).c_str());
    }
    cairo_move_to(cr, bx - 0.5 * em, by0 - 0.8 * em);
    cairo_show_text(cr, opt.scalar_label.c_str());
  }

  cairo_surface_flush(surface.get());
  const cairo_status_t st = cairo_surface_write_to_png(surface.get(), path.c_str());
  if (st != CAIRO_STATUS_SUCCESS) return std::unexpected(fmt::format("{}: cannot write the PNG: {}", path,
                                                                     cairo_status_to_string(st)));
  return {};
}

}  // namespace shipsim::tools

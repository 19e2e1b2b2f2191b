#include "tools/commands/panel_mesh_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "config/config.h"
#include "config/hull_offsets.h"
#include "rt_core/panel/analytic_hydrostatics.h"
#include "tools/output/png_render.h"
#include "tools/output/vtk_writer.h"

namespace shipsim::tools {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kMaxCount = 2000;  // panels along one direction

std::unexpected<PanelMeshError> Bad(std::string msg) { return std::unexpected(PanelMeshError{2, std::move(msg)}); }

std::unexpected<PanelMeshError> Bad(const config::Diagnostics& diags) {
  std::string msg;
  for (const auto& d : diags) {
    if (!msg.empty()) msg += '\n';
    msg += config::Format(d);
  }
  return std::unexpected(PanelMeshError{2, msg, true});
}

const std::vector<std::string> kBodies = {"hemisphere", "box", "wigley", "cylinder"};

// Which bodies take an option (the option's name on the command line).
struct Applies {
  const char* flag;
  bool given;
  std::vector<std::string> kinds;
};

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i == 0 ? "" : i + 1 == v.size() ? " and " : ", ") + v[i];
  return s;
}

int Count(const std::optional<int>& explicit_n, double from_density, int min_n) {
  if (explicit_n) return *explicit_n;
  return std::max(min_n, static_cast<int>(std::lround(from_density)));
}

std::optional<std::string> CheckLength(const char* flag, const std::optional<double>& v) {
  if (v && !(std::isfinite(*v) && *v > 0)) return fmt::format("{}: expected a positive length [m], got {}", flag, *v);
  return std::nullopt;
}

using panel::WigleyHalfBreadth;

// An analytic body's exact hydrostatics as the `reference` object, GM for the centre of gravity at KG above the keel.
nlohmann::json ReferenceJson(const panel::AnalyticHydrostatics& e, const std::string& source, double draft_m,
                             double kg_m) {
  nlohmann::json j = {{"source", source},
                      {"volume_m3", e.volume_m3},
                      {"waterplane_area_m2", e.waterplane_area_m2},
                      {"centre_of_buoyancy_z_m", e.centre_of_buoyancy_z_m}};
  if (e.bm_t_m) {
    j["bm_t_m"] = *e.bm_t_m;
    j["gm_t_m"] = panel::MetacentricHeight(draft_m, e.centre_of_buoyancy_z_m, *e.bm_t_m, kg_m);
  }
  if (e.bm_l_m) {
    j["bm_l_m"] = *e.bm_l_m;
    j["gm_l_m"] = panel::MetacentricHeight(draft_m, e.centre_of_buoyancy_z_m, *e.bm_l_m, kg_m);
  }
  return j;
}

// The offsets of a ship file's `hull_geometry:` section.
std::expected<panel::HullOffsets, PanelMeshError> LoadHull(const std::string& ship_file) {
  auto geometry = config::LoadHullGeometry(ship_file);
  if (!geometry) return Bad(geometry.error());
  if (!*geometry) {
    return Bad(ship_file + ": the ship file has no `hull_geometry:` section (an offsets file), so it cannot be "
                           "meshed");
  }
  auto offsets = config::LoadShipxMgf((*geometry)->offsets_file);
  if (!offsets) return Bad(offsets.error());
  return *offsets;
}

nlohmann::json Vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

}  // namespace

std::expected<PanelMeshResult, PanelMeshError> BuildPanelMesh(const PanelMeshOptions& opt,
                                                              const std::function<void(const std::string&)>& progress) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  PanelMeshResult r;
  const bool analytic = std::find(kBodies.begin(), kBodies.end(), opt.body) != kBodies.end();
  if (!analytic) {
    std::error_code ec;
    if (opt.body.empty()) return Bad("no body given: expected hemisphere, box, wigley, cylinder or a ship file");
    if (!std::filesystem::is_regular_file(opt.body, ec)) {
      const bool looks_like_file = opt.body.find('/') != std::string::npos || opt.body.ends_with(".yaml") ||
                                   opt.body.ends_with(".yml") || std::filesystem::exists(opt.body, ec);
      if (std::filesystem::is_directory(opt.body, ec)) return Bad(opt.body + ": a directory, not a ship file");
      if (looks_like_file) return Bad(opt.body + ": no such ship file");
      return Bad(fmt::format("unknown body '{}': expected hemisphere, box, wigley, cylinder or a ship file",
                             opt.body));
    }
  }
  r.kind = analytic ? opt.body : "ship";

  // options that do not apply to this body are errors, not silently ignored
  const std::vector<Applies> applies = {
      {"--n-azimuth", opt.n_azimuth.has_value(), {"hemisphere", "cylinder"}},
      {"--n-polar", opt.n_polar.has_value(), {"hemisphere"}},
      {"--n-vertical", opt.n_vertical.has_value(), {"cylinder"}},
      {"--n-radial", opt.n_radial.has_value(), {"cylinder"}},
      {"--n-length", opt.n_length.has_value(), {"box", "wigley", "ship"}},
      {"--n-girth", opt.n_girth.has_value(), {"ship"}},
      {"--n-end", opt.n_end.has_value(), {"ship"}},
      {"--n-beam", opt.n_beam.has_value(), {"box"}},
      {"--n-depth", opt.n_depth.has_value(), {"box", "wigley"}},
      {"--radius", opt.radius_m.has_value(), {"hemisphere", "cylinder"}},
      {"--draft-over-radius", opt.draft_over_radius.has_value(), {"cylinder"}},
      {"--length", opt.length_m.has_value(), {"box", "wigley"}},
      {"--beam", opt.beam_m.has_value(), {"box", "wigley"}},
      {"--draft", opt.draft_m.has_value(), {"box", "wigley"}},
      {"--wigley-c", opt.wigley_c.has_value(), {"wigley"}},
  };
  for (const auto& a : applies) {
    if (a.given && std::find(a.kinds.begin(), a.kinds.end(), r.kind) == a.kinds.end()) {
      return Bad(fmt::format("{} does not apply to {} (only to {})", a.flag,
                             analytic ? opt.body : "a ship file (" + opt.body + ")", Join(a.kinds)));
    }
  }
  for (const auto& [flag, v] : {std::pair{"--panels", opt.panels}, {"--n-azimuth", opt.n_azimuth},
                                {"--n-polar", opt.n_polar}, {"--n-vertical", opt.n_vertical},
                                {"--n-radial", opt.n_radial}, {"--n-length", opt.n_length}, {"--n-girth", opt.n_girth},
                                {"--n-end", opt.n_end}, {"--n-beam", opt.n_beam}, {"--n-depth", opt.n_depth}}) {
    if (v && (*v < 1 || *v > kMaxCount)) {
      return Bad(fmt::format("{}: expected 1 to {} panels, got {}", flag, kMaxCount, *v));
    }
  }
  for (const auto& [flag, v] : {std::pair{"--radius", opt.radius_m}, {"--draft-over-radius", opt.draft_over_radius},
                                {"--length", opt.length_m}, {"--beam", opt.beam_m}, {"--draft", opt.draft_m},
                                {"--fs-distance", opt.fs_distance_m}, {"--fs-panel", opt.fs_panel_m}}) {
    if (auto e = CheckLength(flag, v)) return Bad(*e);
  }
  if (opt.shortest_wavelength_m) {
    if (!(std::isfinite(*opt.shortest_wavelength_m) && *opt.shortest_wavelength_m > 0))
      return Bad(fmt::format("--shortest-wavelength: expected a positive length [m], got {}",
                             *opt.shortest_wavelength_m));
    if (opt.fs_panel_m) return Bad("--shortest-wavelength and --fs-panel both set the free-surface panel size: give one");
    if (!(opt.panels_per_wavelength >= 4))
      return Bad(fmt::format("--panels-per-wavelength: expected at least 4, got {}", opt.panels_per_wavelength));
  }
  if (opt.beach_width_m && !(std::isfinite(*opt.beach_width_m) && *opt.beach_width_m >= 0)) {
    return Bad(fmt::format("--beach-width: expected a length >= 0 [m], got {}", *opt.beach_width_m));
  }
  if (opt.kg_m && !std::isfinite(*opt.kg_m)) return Bad(fmt::format("--kg: expected a height [m], got {}", *opt.kg_m));
  if (opt.rho_kgpm3 && !(std::isfinite(*opt.rho_kgpm3) && *opt.rho_kgpm3 > 0)) {
    return Bad(fmt::format("--rho: expected a positive density [kg/m^3], got {}", *opt.rho_kgpm3));
  }
  if (opt.g_mps2 && !(std::isfinite(*opt.g_mps2) && *opt.g_mps2 > 0)) {
    return Bad(fmt::format("--g: expected a positive acceleration [m/s^2], got {}", *opt.g_mps2));
  }
  if (!(std::isfinite(opt.fs_growth) && opt.fs_growth >= 1 && opt.fs_growth <= 3)) {
    return Bad(fmt::format("--fs-growth: expected a ratio in [1, 3], got {}", opt.fs_growth));
  }
  if (opt.view_deg.size() != 2 || !std::isfinite(opt.view_deg[0]) || !std::isfinite(opt.view_deg[1]) ||
      std::abs(opt.view_deg[1]) > 90) {
    return Bad("--view: expected AZIMUTH,ELEVATION in degrees, elevation in [-90, 90]");
  }

  // ---- the body ----
  double lc = 1;  // characteristic length: diameter or length
  nlohmann::json& par = r.parameters;
  r.rho_kgpm3 = 1025;
  r.g_mps2 = 9.81;
  std::optional<double> kg_file;
  std::optional<panel::AnalyticHydrostatics> exact;  // analytic bodies: the smooth body's hydrostatics
  std::string exact_source = "exact, for the smooth body";
  try {
    if (r.kind == "hemisphere") {
      const double a = opt.radius_m.value_or(1.0);
      const int n = opt.panels.value_or(32);
      const int naz = Count(opt.n_azimuth, n, 3), npol = Count(opt.n_polar, n / 4.0, 2);
      r.name = "hemisphere";
      r.draft_m = a;
      lc = 2 * a;
      par = {{"radius_m", a}, {"n_azimuth", naz}, {"n_polar", npol}};
      say(fmt::format("meshing a hemisphere, radius {} m: {} x {} panels", a, naz, npol));
      r.title = fmt::format("hemisphere, radius {} m", a);
      r.body = panel::MakeHemisphere(a, naz, npol);
      exact = panel::HemisphereHydrostatics(a);
    } else if (r.kind == "cylinder") {
      const double a = opt.radius_m.value_or(1.0), t = a * opt.draft_over_radius.value_or(1.0);
      const int n = opt.panels.value_or(32);
      const double dl = 2 * kPi * a / n;
      const int naz = Count(opt.n_azimuth, n, 3), nv = Count(opt.n_vertical, t / dl, 1),
                nr = Count(opt.n_radial, a / dl, 1);
      r.name = "cylinder";
      r.draft_m = t;
      lc = 2 * a;
      par = {{"radius_m", a}, {"draft_m", t}, {"draft_over_radius", t / a}, {"n_azimuth", naz},
             {"n_vertical", nv}, {"n_bottom_radial", nr}};
      say(fmt::format("meshing a truncated vertical cylinder, radius {} m, draft {} m: {} x {} side, {} bottom rings",
                      a, t, naz, nv, nr));
      r.title = fmt::format("truncated vertical cylinder, radius {} m, draft {} m", a, t);
      r.body = panel::MakeVerticalCylinder(a, t, naz, nv, nr);
      exact = panel::VerticalCylinderHydrostatics(a, t);
    } else if (r.kind == "box") {
      const double l = opt.length_m.value_or(2.0), b = opt.beam_m.value_or(1.0), t = opt.draft_m.value_or(0.5);
      const int n = opt.panels.value_or(20);
      const int nx = Count(opt.n_length, n, 1), ny = Count(opt.n_beam, n * b / l, 1),
                nz = Count(opt.n_depth, n * t / l, 1);
      r.name = "box";
      r.draft_m = t;
      lc = l;
      par = {{"length_m", l}, {"beam_m", b}, {"draft_m", t}, {"n_length", nx}, {"n_beam", ny}, {"n_depth", nz}};
      say(fmt::format("meshing a box {} x {} x {} m: {} x {} x {} panels", l, b, t, nx, ny, nz));
      r.title = fmt::format("box, {} x {} m, draft {} m", l, b, t);
      r.body = panel::MakeBox(l, b, t, nx, ny, nz);
      exact = panel::BoxHydrostatics(l, b, t);
    } else if (r.kind == "wigley") {
      panel::WigleyForm f;
      if (opt.length_m) f.length_m = *opt.length_m;
      if (opt.beam_m) f.beam_m = *opt.beam_m;
      if (opt.draft_m) f.draft_m = *opt.draft_m;
      if (opt.wigley_c) {
        if (opt.wigley_c->size() != 3 ||
            !std::all_of(opt.wigley_c->begin(), opt.wigley_c->end(), [](double c) { return std::isfinite(c); })) {
          return Bad("--wigley-c: expected three numbers c1,c2,c3");
        }
        f.c1 = (*opt.wigley_c)[0];
        f.c2 = (*opt.wigley_c)[1];
        f.c3 = (*opt.wigley_c)[2];
      }
      for (int i = 0; i <= 100; ++i) {
        for (int k = 0; k <= 100; ++k) {
          const double xi = -1 + 0.02 * i, zeta = -0.01 * k;
          if (WigleyHalfBreadth(f, xi, zeta) < -1e-12 * f.beam_m) {
            return Bad(fmt::format("--wigley-c {},{},{}: the half-breadth is negative at x/L = {:.2f}, z/T = {:.2f}",
                                   f.c1, f.c2, f.c3, xi / 2, zeta));
          }
        }
      }
      const int n = opt.panels.value_or(40);
      const int nl = Count(opt.n_length, n, 2);
      const int nd = Count(opt.n_depth, 2.0 * n * (f.draft_m + 0.5 * f.beam_m) / f.length_m, 4);
      r.name = "wigley";
      r.draft_m = f.draft_m;
      lc = f.length_m;
      par = {{"length_m", f.length_m}, {"beam_m", f.beam_m}, {"draft_m", f.draft_m}, {"c", {f.c1, f.c2, f.c3}},
             {"n_length", nl}, {"n_depth", nd}};
      say(fmt::format("meshing a modified Wigley hull L {} m, B {} m, T {} m, c = ({}, {}, {}): {} x {} panels",
                      f.length_m, f.beam_m, f.draft_m, f.c1, f.c2, f.c3, nl, nd));
      r.title = fmt::format("modified Wigley hull, L {} m, B {} m, T {} m, c = ({}, {}, {})", f.length_m, f.beam_m,
                            f.draft_m, f.c1, f.c2, f.c3);
      r.body = panel::MakeWigley(f, nl, nd);
      exact = panel::WigleyHydrostatics(f, 400);
      exact_source = "the modified Wigley formula integrated numerically (400 x 400 midpoint rule)";
    } else {
      say("reading " + opt.body);
      auto ship = config::LoadShipFile(opt.body);
      if (!ship) return Bad(ship.error());
      auto offsets = LoadHull(opt.body);
      if (!offsets) return std::unexpected(offsets.error());
      const Particulars& p = ship->particulars;
      r.name = std::filesystem::path(opt.body).stem().string();
      r.draft_m = p.draft_m;
      r.rho_kgpm3 = ship->env.rho_kgpm3;
      r.g_mps2 = ship->env.g_mps2;
      kg_file = p.draft_m - p.z_g_m;
      lc = p.lpp_m;
      const int n = opt.panels.value_or(60);
      // girth panels half as long as the panels along: the sections curve more than the waterline (at 60 x 15 a side
      // the S-175's volume is 0.3 % under ShipX's, at 60 x 8 0.7 %)
      const int nl = Count(opt.n_length, n, 4);
      const int ng = Count(opt.n_girth, 2.0 * n * (p.draft_m + 0.5 * p.breadth_m) / p.lpp_m, 4);
      par = {{"ship", ship->name}, {"ship_file", opt.body}, {"offsets", offsets->name}, {"lpp_m", p.lpp_m},
             {"draft_m", p.draft_m}, {"sections", offsets->sections.size()}, {"n_length", nl}, {"n_girth", ng},
             {"n_end", opt.n_end.value_or(1)}};
      r.reference = {{"source", "ship file particulars"},
                     {"displacement_m3", p.displacement_m3},
                     {"gm_m", p.gm_m},
                     {"kg_m", *kg_file},
                     {"lpp_m", p.lpp_m},
                     {"breadth_m", p.breadth_m}};
      say(fmt::format("meshing {} (T {} m) from {} sections: {} x {} panels a side", ship->name, p.draft_m,
                      offsets->sections.size(), nl, ng));
      r.title = ship->name;
      r.body = panel::MakeShipHull(*offsets, p.draft_m, nl, ng, opt.n_end.value_or(1));
      if (r.body.name.empty()) r.body.name = ship->name;
    }
  } catch (const std::exception& e) {
    return Bad(fmt::format("{}: cannot mesh: {}", opt.body, e.what()));
  }
  if (r.body.name.empty()) r.body.name = r.name;
  if (r.title.empty()) r.title = r.name;
  if (r.body.panels.empty()) return Bad(opt.body + ": the mesh has no panels");
  if (opt.rho_kgpm3) r.rho_kgpm3 = *opt.rho_kgpm3;
  if (opt.g_mps2) r.g_mps2 = *opt.g_mps2;
  r.kg_m = opt.kg_m.value_or(kg_file.value_or(r.draft_m));
  r.z_g_m = r.kg_m - r.draft_m;

  // ---- quality and hydrostatics ----
  say(fmt::format("body: {} panels; checking quality", r.body.size()));
  r.quality = panel::CheckQuality(r.body);
  say("hydrostatics");
  r.hydrostatics = panel::ComputeHydrostatics(r.body, r.rho_kgpm3, r.g_mps2, r.z_g_m);
  if (exact) r.reference = ReferenceJson(*exact, exact_source, r.draft_m, r.kg_m);

  // ---- free surface ----
  if (!opt.no_free_surface) {
    r.fs_spec.outer_distance_m = opt.fs_distance_m.value_or(1.5 * lc);
    r.fs_spec.beach_width_m = opt.beach_width_m.value_or(r.fs_spec.outer_distance_m / 3);
    r.fs_spec.max_panel_m = opt.fs_panel_m.value_or(lc / 8);
    if (opt.shortest_wavelength_m) r.fs_spec.max_panel_m = *opt.shortest_wavelength_m / opt.panels_per_wavelength;
    r.fs_spec.growth = opt.fs_growth;
    if (r.fs_spec.beach_width_m >= r.fs_spec.outer_distance_m) {
      return Bad(fmt::format("--beach-width {} m: must be less than the free surface's extent (--fs-distance) {} m",
                             r.fs_spec.beach_width_m, r.fs_spec.outer_distance_m));
    }
    if (r.fs_spec.max_panel_m > r.fs_spec.outer_distance_m) {
      return Bad(fmt::format("--fs-panel {} m: larger than the free surface's extent (--fs-distance) {} m",
                             r.fs_spec.max_panel_m, r.fs_spec.outer_distance_m));
    }
    say(fmt::format("meshing the free surface: out to {} m from the waterline, beach {} m, panels up to {} m",
                    r.fs_spec.outer_distance_m, r.fs_spec.beach_width_m, r.fs_spec.max_panel_m));
    try {
      r.free_surface = panel::MakeFreeSurface(r.body, r.fs_spec);
    } catch (const std::exception& e) {
      return Bad(fmt::format("{}: cannot mesh the free surface: {}", opt.body, e.what()));
    }
    if (r.free_surface.name.empty()) r.free_surface.name = r.name + " free surface";
    say(fmt::format("free surface: {} panels", r.free_surface.size()));
  }
  return r;
}

// The body's characteristic length for ka: radius of the round bodies, half-beam of the others.
double CharacteristicLength(const PanelMeshResult& r) {
  const auto& p = r.parameters;
  if (r.kind == "hemisphere" || r.kind == "cylinder") return p.at("radius_m").get<double>();
  double ymax = 0;
  for (const auto& v : r.body.vertices) ymax = std::max(ymax, std::abs(v.y()));
  return ymax;
}

// The length of the Froude number: a ship's Lpp, the waterline's length of the other bodies.
double FroudeLength(const PanelMeshResult& r) {
  if (r.reference.is_object() && r.reference.contains("lpp_m")) return r.reference["lpp_m"].get<double>();
  double lo = 0, hi = 0;
  bool any = false;
  for (const auto& v : r.body.vertices)
    if (std::abs(v.z()) < 1e-9) {
      lo = any ? std::min(lo, v.x()) : v.x();
      hi = any ? std::max(hi, v.x()) : v.x();
      any = true;
    }
  return hi - lo;
}

std::expected<PanelMeshResult, int> BuildPanelBody(const PanelMeshOptions& opt,
                                                   const std::function<void(const std::string&)>& say) {
  auto built = BuildPanelMesh(opt, say);
  if (!built) {
    const auto& e = built.error();
    if (e.diagnostics) std::fprintf(stderr, "%s\n", e.message.c_str());
    else say(e.message);
    return std::unexpected(e.exit_code);
  }
  for (const auto& p : built->quality.problems) say("warning: mesh quality: " + p);
  return std::move(*built);
}

nlohmann::json PanelMeshJson(const PanelMeshResult& r, const nlohmann::json& files) {
  using nlohmann::json;
  const panel::Hydrostatics& h = r.hydrostatics;
  json j;
  j["body"] = r.name;
  j["kind"] = r.kind;
  j["title"] = r.title;
  j["parameters"] = r.parameters;
  j["rho_kgpm3"] = r.rho_kgpm3;
  j["g_mps2"] = r.g_mps2;
  j["draft_m"] = r.draft_m;
  j["kg_m"] = r.kg_m;
  j["z_g_m"] = r.z_g_m;
  j["hydrostatics"] = {{"volume_m3", h.volume_m3},
                       {"displacement_kg", r.rho_kgpm3 * h.volume_m3},
                       {"centre_of_buoyancy_m", Vec(h.centre_of_buoyancy_m)},
                       {"waterplane_area_m2", h.waterplane_area_m2},
                       {"lcf_m", h.lcf_m},
                       {"bm_t_m", h.bm_t_m},
                       {"bm_l_m", h.bm_l_m},
                       {"gm_t_m", h.gm_t_m},
                       {"gm_l_m", h.gm_l_m},
                       {"c33_n_per_m", h.c33},
                       {"c35_n", h.c35},
                       {"c44_n_m_per_rad", h.c44},
                       {"c55_n_m_per_rad", h.c55}};
  j["reference"] = r.reference;
  int triangles = 0;
  for (const auto& p : r.body.panels) triangles += p.v[3] == p.v[2] ? 1 : 0;
  j["panels"] = {{"body", r.body.size()},
                 {"body_triangles", triangles},
                 {"body_vertices", r.body.vertices.size()},
                 {"body_rows", r.body.rows},
                 {"body_cols", r.body.cols},
                 {"free_surface", r.free_surface.size()},
                 {"free_surface_rows", r.free_surface.rows},
                 {"free_surface_cols", r.free_surface.cols},
                 {"total", r.body.size() + r.free_surface.size()}};
  const panel::MeshQuality& q = r.quality;
  j["quality"] = {{"max_aspect_ratio", q.max_aspect_ratio},
                  {"min_area_m2", q.min_area_m2},
                  {"max_area_m2", q.max_area_m2},
                  {"max_non_planarity", q.max_non_planarity},
                  {"inward_normals", q.inward_normals},
                  {"closed_waterline", q.closed_waterline},
                  {"problems", q.problems}};
  if (r.free_surface.size() > 0) {
    double amin = std::numeric_limits<double>::infinity(), amax = 0, dmax = 0;
    int beach = 0;
    for (const auto& p : r.free_surface.panels) {
      amin = std::min(amin, p.area_m2);
      amax = std::max(amax, p.area_m2);
      dmax = std::max(dmax, p.diameter_m);
      beach += p.beach_weight > 0 ? 1 : 0;
    }
    j["free_surface"] = {{"outer_distance_m", r.fs_spec.outer_distance_m},
                         {"beach_width_m", r.fs_spec.beach_width_m},
                         {"max_panel_m", r.fs_spec.max_panel_m},
                         {"growth", r.fs_spec.growth},
                         {"min_area_m2", amin},
                         {"max_area_m2", amax},
                         {"max_diameter_m", dmax},
                         {"beach_panels", beach}};
  } else {
    j["free_surface"] = nullptr;
  }
  j["files"] = files;
  return j;
}

int PanelMeshMain(const PanelMeshOptions& opt) {
  auto progress = [](const std::string& s) { std::fprintf(stderr, "shipsim panel mesh: %s\n", s.c_str()); };
  auto built = BuildPanelMesh(opt, progress);
  if (!built) {
    const auto& e = built.error();
    if (e.diagnostics) {
      std::fprintf(stderr, "%s\n", e.message.c_str());
    } else {
      std::fprintf(stderr, "shipsim panel mesh: %s\n", e.message.c_str());
    }
    return e.exit_code;
  }
  const PanelMeshResult& r = *built;
  for (const auto& p : r.quality.problems) progress("warning: mesh quality: " + p);

  std::error_code ec;
  std::filesystem::create_directories(opt.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "shipsim panel mesh: cannot create %s: %s\n", opt.out_dir.c_str(), ec.message().c_str());
    return 1;
  }
  const std::string stem = (std::filesystem::path(opt.out_dir) / r.name).string();
  const bool legacy = opt.vtk_format == "legacy";
  const std::string ext = legacy ? ".vtk" : ".vtp";
  const VtkFormat format = legacy ? VtkFormat::kLegacy : VtkFormat::kXml;
  nlohmann::json files;
  files["body_vtk"] = stem + "_body" + ext;
  files["free_surface_vtk"] = r.free_surface.size() > 0 ? nlohmann::json(stem + "_fs" + ext) : nlohmann::json(nullptr);
  files["png"] = stem + "_mesh.png";
  files["hydrostatics_json"] = stem + "_hydrostatics.json";

  auto fail = [](const std::string& msg) {
    std::fprintf(stderr, "shipsim panel mesh: %s\n", msg.c_str());
    return 1;
  };
  progress("writing " + files["body_vtk"].get<std::string>());
  if (auto w = WriteVtk(files["body_vtk"], {VtkPart{&r.body, GeometryFields(r.body)}}, format, r.body.name); !w) {
    return fail(w.error());
  }
  if (r.free_surface.size() > 0) {
    progress("writing " + files["free_surface_vtk"].get<std::string>());
    if (auto w = WriteVtk(files["free_surface_vtk"], {VtkPart{&r.free_surface, GeometryFields(r.free_surface)}},
                          format, r.free_surface.name);
        !w) {
      return fail(w.error());
    }
  }

  progress("rendering " + files["png"].get<std::string>());
  RenderLayer body, fs;
  body.mesh = &r.body;
  fs.mesh = &r.free_surface;
  fs.style = RenderLayer::Style::kTranslucent;
  fs.rgb = {0.35, 0.60, 0.85};
  fs.opacity = 0.22;
  RenderOptions ro;
  ro.width_px = opt.png_width;
  ro.height_px = opt.png_height;
  ro.azimuth_deg = opt.view_deg[0];
  ro.elevation_deg = opt.view_deg[1];
  ro.title = r.title;
  if (opt.png_fit == "body") {
    ro.fit_layers = {0};
    ro.fit_margin = 0.15;
  }
  ro.subtitle = fmt::format("body {} panels{}; V {:.6g} m\u00b3, A_wp {:.6g} m\u00b2, GM_T {:.4g} m (KG {:.4g} m)",
                            r.body.size(),
                            r.free_surface.size() > 0 ? fmt::format(", free surface {} panels", r.free_surface.size())
                                                      : std::string(),
                            r.hydrostatics.volume_m3, r.hydrostatics.waterplane_area_m2, r.hydrostatics.gm_t_m,
                            r.kg_m);
  // the numerical beach tinted sand
  for (const auto& p : r.free_surface.panels) {
    const double w = p.beach_weight;
    fs.panel_rgb.push_back({0.35 + w * (0.85 - 0.35), 0.60 + w * (0.70 - 0.60), 0.85 + w * (0.45 - 0.85)});
  }
  if (opt.color_by == "area" || opt.color_by == "diameter") {
    for (const auto& p : r.body.panels) body.scalar.push_back(opt.color_by == "area" ? p.area_m2 : p.diameter_m);
    ro.scalar_label = opt.color_by == "area" ? "body panel area [m\u00b2]" : "body panel diameter [m]";
  } else if (opt.color_by == "beach_weight" && r.free_surface.size() > 0) {
    for (const auto& p : r.free_surface.panels) fs.scalar.push_back(p.beach_weight);
    fs.opacity = 0.4;
    ro.scalar_label = "beach weight";
    ro.scalar_range = std::array<double, 2>{0.0, 1.0};
  }
  std::vector<RenderLayer> layers{body};
  if (r.free_surface.size() > 0) layers.push_back(fs);
  if (auto w = RenderPng(files["png"], layers, ro); !w) return fail(w.error());

  const nlohmann::json j = PanelMeshJson(r, files);
  progress("writing " + files["hydrostatics_json"].get<std::string>());
  {
    std::ofstream f(files["hydrostatics_json"].get<std::string>());
    f << j.dump(2) << "\n";
    f.close();
    if (!f) return fail(files["hydrostatics_json"].get<std::string>() + ": cannot write the file");
  }

  if (opt.json) {
    std::printf("%s\n", j.dump().c_str());
    return 0;
  }
  const panel::Hydrostatics& h = r.hydrostatics;
  std::string s = fmt::format("{}: body {} panels, free surface {} panels\n", r.title, r.body.size(),
                              r.free_surface.size());
  auto line = [&](const char* what, double v, const char* unit, const char* ref_key) {
    s += fmt::format("  {:<22}{:>14.6g} {}", what, v, unit);
    if (r.reference.is_object() && r.reference.contains(ref_key)) {
      const double e = r.reference[ref_key].get<double>();
      s += fmt::format("   (reference {:.6g}{})", e,
                       e != 0 ? fmt::format(", {:+.2f} %", 100 * (v - e) / std::abs(e)) : std::string());
    }
    s += "\n";
  };
  line("volume", h.volume_m3, "m^3", r.kind == "ship" ? "displacement_m3" : "volume_m3");
  line("centre of buoyancy x", h.centre_of_buoyancy_m.x(), "m", "");
  line("centre of buoyancy z", h.centre_of_buoyancy_m.z(), "m", "centre_of_buoyancy_z_m");
  line("waterplane area", h.waterplane_area_m2, "m^2", "waterplane_area_m2");
  line("LCF", h.lcf_m, "m", "");
  line("BM_T", h.bm_t_m, "m", "bm_t_m");
  line("BM_L", h.bm_l_m, "m", "bm_l_m");
  line("GM_T", h.gm_t_m, "m", r.kind == "ship" ? "gm_m" : "gm_t_m");
  line("GM_L", h.gm_l_m, "m", "gm_l_m");
  line("C33", h.c33, "N/m", "");
  line("C35", h.c35, "N", "");
  line("C44", h.c44, "N m/rad", "");
  line("C55", h.c55, "N m/rad", "");
  s += fmt::format("  quality: aspect ratio <= {:.3g}, non-planarity <= {:.3g}, {} inward normals, waterline {}\n",
                   r.quality.max_aspect_ratio, r.quality.max_non_planarity, r.quality.inward_normals,
                   r.quality.closed_waterline ? "closed" : "NOT closed");
  s += fmt::format("wrote {}, {}{}, {}\n", files["body_vtk"].get<std::string>(),
                   r.free_surface.size() > 0 ? files["free_surface_vtk"].get<std::string>() + ", " : "",
                   files["png"].get<std::string>(), files["hydrostatics_json"].get<std::string>());
  std::printf("%s", s.c_str());
  return 0;
}

void AddPanelBodyOptions(CLI::App* c, PanelMeshOptions* opt) {
  c->add_option("BODY", opt->body,
                "hemisphere | box | wigley | cylinder (vertical, truncated) | a ship file with hull_geometry:")
      ->required();
  auto* g = "panel density (default: from --panels)";
  c->add_option("--panels", opt->panels,
                "panels along the characteristic direction: around (hemisphere, cylinder; 32), along (box 20, wigley "
                "40, ship 60); the others follow: panels near square, for the wigley and ship sections half as long")
      ->group(g);
  c->add_option("--n-azimuth", opt->n_azimuth, "panels around (hemisphere, cylinder)")->group(g);
  c->add_option("--n-polar", opt->n_polar, "panels from the waterline to the pole (hemisphere)")->group(g);
  c->add_option("--n-vertical", opt->n_vertical, "panels down the side (cylinder)")->group(g);
  c->add_option("--n-radial", opt->n_radial, "bottom rings (cylinder)")->group(g);
  c->add_option("--n-length", opt->n_length, "panels along the length (box, wigley, ship)")->group(g);
  c->add_option("--n-girth", opt->n_girth, "panels per side from the waterline to the keel (ship)")->group(g);
  c->add_option("--n-end", opt->n_end,
                "panels across a bluff end: a transom, or a section cut at the FP like the S-175's bulb (ship; 1)")
      ->group(g);
  c->add_option("--n-beam", opt->n_beam, "panels across (box)")->group(g);
  c->add_option("--n-depth", opt->n_depth, "panels down (box, wigley)")->group(g);
  auto* d = "body (analytic bodies; a ship file has its own)";
  c->add_option("--radius", opt->radius_m, "radius [m] (hemisphere, cylinder; 1)")->group(d);
  c->add_option("--draft-over-radius", opt->draft_over_radius, "draft / radius (cylinder; 1)")->group(d);
  c->add_option("--length", opt->length_m, "length [m] (box 2, wigley 3)")->group(d);
  c->add_option("--beam", opt->beam_m, "beam [m] (box 1, wigley 0.3)")->group(d);
  c->add_option("--draft", opt->draft_m, "draft [m] (box 0.5, wigley 0.1875)")->group(d);
  c->add_option("--wigley-c", opt->wigley_c, "modified Wigley form c1,c2,c3 (0.2,0,1: Wigley I; 0,0,0: classical)")
      ->delimiter(',')
      ->expected(3)
      ->group(d);
  c->add_option("--kg", opt->kg_m, "KG, centre of gravity above the keel [m] (default: the ship file's; an analytic "
                                   "body's at the waterline)")
      ->group(d);
  c->add_option("--rho", opt->rho_kgpm3, "water density [kg/m^3] (default: the ship file's, else 1025)")->group(d);
  c->add_option("--g", opt->g_mps2, "gravity [m/s^2] (default: the ship file's, else 9.81)")->group(d);
}

CommandHandler AddPanelMeshCommand(CLI::App* panel) {
  auto [c, opt] = NewCommand<PanelMeshOptions>(panel,
      "mesh", "Panel meshes of a body's mean wetted surface and of the free surface around it, their quality and the "
              "body's hydrostatics (volume, centre of buoyancy, waterplane, BM, GM, restoring C33/C35/C44/C55); "
              "writes DIR/<name>_body.vtp, <name>_fs.vtp (ParaView), <name>_mesh.png and <name>_hydrostatics.json. "
              "Progress on stderr");
  AddPanelBodyOptions(c, opt.get());
  c->add_option("--out", opt->out_dir, "output directory")->capture_default_str();
  c->add_flag("--json", opt->json, "print one JSON object (SI, suffix-named keys) on stdout instead of text");
  c->add_option("--vtk-format", opt->vtk_format, "xml (.vtp) or legacy (.vtk, ASCII)")
      ->check(CLI::IsMember({"xml", "legacy"}))
      ->capture_default_str();
  auto* f = "free surface (L: length, or diameter of a hemisphere or cylinder)";
  c->add_option("--fs-distance", opt->fs_distance_m, "extent from the waterline to the outer edge [m] (1.5 L)")
      ->group(f);
  c->add_option("--fs-panel", opt->fs_panel_m, "panel size far from the body [m] (L/8)")->group(f);
  c->add_option("--shortest-wavelength", opt->shortest_wavelength_m,
                "size the free-surface panels from the shortest wavelength to resolve [m]: its length / "
                "--panels-per-wavelength (instead of --fs-panel)")
      ->group(f);
  c->add_option("--panels-per-wavelength", opt->panels_per_wavelength, "with --shortest-wavelength")
      ->capture_default_str()
      ->group(f);
  c->add_option("--beach-width", opt->beach_width_m,
                "outer ring that is the numerical beach [m] (a third of the extent)")
      ->group(f);
  c->add_option("--fs-growth", opt->fs_growth, "ratio of neighbouring ring widths near the body")
      ->capture_default_str()
      ->group(f);
  c->add_flag("--no-free-surface", opt->no_free_surface, "body only")->group(f);
  auto* p = "PNG rendering";
  c->add_option("--color-by", opt->color_by, "none | area | diameter (body panels) | beach_weight (free surface)")
      ->check(CLI::IsMember({"none", "area", "diameter", "beach_weight"}))
      ->capture_default_str()
      ->group(p);
  c->add_option("--view", opt->view_deg, "AZIMUTH,ELEVATION [deg]: from +x towards +y, above the waterplane")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str()
      ->group(p);
  c->add_option("--png-fit", opt->png_fit, "all: fit the view to both meshes; body: to the body, the free surface "
                                           "clipped")
      ->check(CLI::IsMember({"all", "body"}))
      ->capture_default_str()
      ->group(p);
  c->add_option("--png-width", opt->png_width, "image width [px]")
      ->check(CLI::Range(200, 10000))
      ->capture_default_str()
      ->group(p);
  c->add_option("--png-height", opt->png_height, "image height [px]")
      ->check(CLI::Range(150, 10000))
      ->capture_default_str()
      ->group(p);
  return {c, [opt] { return PanelMeshMain(*opt); }};
}

}  // namespace shipsim::tools

// Meshes of the analytic bodies (see body_meshes.h).
#include "rt_core/panel/body_meshes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rt_core/det_math.h"
#include "rt_core/panel/mesh_internal.h"

namespace shipsim::panel {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

using Eigen::Vector2d;
using Eigen::Vector3d;
using mesh_detail::BuildTwoSidedHull;
using mesh_detail::MeshBuilder;

Mesh MakeHemisphere(double radius_m, int n_azimuth, int n_polar) {
  if (!(radius_m > 0) || n_azimuth < 3 || n_polar < 1) {
    throw std::invalid_argument("MakeHemisphere: needs radius > 0, n_azimuth >= 3, n_polar >= 1");
  }
  MeshBuilder b("hemisphere");
  std::vector<std::vector<int>> ring(n_polar);
  for (int i = 0; i < n_polar; ++i) {  // polar angle from the waterline down; ring 0 on z = 0
    const double th = 0.5 * kPi * i / n_polar;
    for (int j = 0; j < n_azimuth; ++j) {
      const double ph = 2 * kPi * j / n_azimuth;
      ring[i].push_back(b.Vertex({radius_m * dmath::Cos(th) * dmath::Cos(ph), radius_m * dmath::Cos(th) * dmath::Sin(ph),
                                  i == 0 ? 0.0 : -radius_m * dmath::Sin(th)}));
    }
  }
  const int pole = b.Vertex({0, 0, -radius_m});
  for (int i = 0; i < n_polar; ++i) {
    for (int j = 0; j < n_azimuth; ++j) {
      const int jn = (j + 1) % n_azimuth;
      if (i + 1 < n_polar) {
        b.Add(ring[i + 1][j], ring[i + 1][jn], ring[i][jn], ring[i][j]);
      } else {
        b.Add(pole, pole, ring[i][jn], ring[i][j]);
      }
    }
  }
  return b.Finish(n_polar, n_azimuth, true, b.dropped() == 0);
}

Mesh MakeBox(double length_m, double beam_m, double draft_m, int nx, int ny, int nz) {
  if (!(length_m > 0) || !(beam_m > 0) || !(draft_m > 0) || nx < 1 || ny < 1 || nz < 1) {
    throw std::invalid_argument("MakeBox: needs positive dimensions and at least one panel each way");
  }
  auto xi = [&](int i) { return -0.5 * length_m + length_m * i / nx; };
  auto yi = [&](int i) { return -0.5 * beam_m + beam_m * i / ny; };
  // The waterline counter-clockwise from above, from the starboard stern corner.
  std::vector<Vector2d> loop;
  for (int i = 0; i < nx; ++i) loop.emplace_back(xi(i), yi(0));
  for (int i = 0; i < ny; ++i) loop.emplace_back(xi(nx), yi(i));
  for (int i = nx; i > 0; --i) loop.emplace_back(xi(i), yi(ny));
  for (int i = ny; i > 0; --i) loop.emplace_back(xi(0), yi(i));
  const int cols = static_cast<int>(loop.size());
  MeshBuilder b("box");
  std::vector<std::vector<int>> g(nz + 1);
  for (int k = 0; k <= nz; ++k) {
    for (const auto& p : loop) g[k].push_back(b.Vertex({p.x(), p.y(), k == 0 ? 0.0 : -draft_m * k / nz}));
  }
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < cols; ++j) {
      const int jn = (j + 1) % cols;
      b.Add(g[k + 1][j], g[k + 1][jn], g[k][jn], g[k][j]);
    }
  }
  const bool grid_complete = b.dropped() == 0;
  for (int i = 0; i < nx; ++i) {  // bottom, normal -z: counter-clockwise seen from below
    for (int l = 0; l < ny; ++l) {
      b.Add(b.Vertex({xi(i), yi(l), -draft_m}), b.Vertex({xi(i), yi(l + 1), -draft_m}),
            b.Vertex({xi(i + 1), yi(l + 1), -draft_m}), b.Vertex({xi(i + 1), yi(l), -draft_m}));
    }
  }
  return b.Finish(nz, cols, true, grid_complete);
}

Mesh MakeVerticalCylinder(double radius_m, double draft_m, int n_azimuth, int n_vertical, int n_bottom_radial,
                          double vertical_growth) {
  if (!(radius_m > 0) || !(draft_m > 0) || n_azimuth < 3 || n_vertical < 1 || n_bottom_radial < 1 ||
      !(vertical_growth >= 1.0) || !std::isfinite(vertical_growth)) {
    throw std::invalid_argument(
        "MakeVerticalCylinder: needs radius, draft > 0, n_azimuth >= 3, n_vertical >= 1, n_bottom_radial >= 1, "
        "vertical_growth >= 1");
  }
  // depth of vertex row k: panel heights h, h q, h q^2, ... from the waterline down (q = vertical_growth)
  auto depth = [&](int k) {
    if (vertical_growth == 1.0) return draft_m * k / n_vertical;
    const double q = vertical_growth;
    return draft_m * (dmath::IntPow(q, k) - 1.0) / (dmath::IntPow(q, n_vertical) - 1.0);
  };
  auto at = [&](double r, int j, double z) {
    const double ph = 2 * kPi * j / n_azimuth;
    return Vector3d(r * dmath::Cos(ph), r * dmath::Sin(ph), z);
  };
  MeshBuilder b("vertical cylinder");
  std::vector<std::vector<int>> g(n_vertical + 1);
  for (int k = 0; k <= n_vertical; ++k) {
    for (int j = 0; j < n_azimuth; ++j) {
      g[k].push_back(b.Vertex(at(radius_m, j, k == 0 ? 0.0 : k == n_vertical ? -draft_m : -depth(k))));
    }
  }
  for (int k = 0; k < n_vertical; ++k) {
    for (int j = 0; j < n_azimuth; ++j) {
      const int jn = (j + 1) % n_azimuth;
      b.Add(g[k + 1][j], g[k + 1][jn], g[k][jn], g[k][j]);
    }
  }
  const bool grid_complete = b.dropped() == 0;
  for (int m = 0; m < n_bottom_radial; ++m) {  // outer ring first; the last ring closes on the centre (triangles)
    const double ro = radius_m * (n_bottom_radial - m) / n_bottom_radial;
    const double ri = radius_m * (n_bottom_radial - m - 1) / n_bottom_radial;
    for (int j = 0; j < n_azimuth; ++j) {
      const int jn = (j + 1) % n_azimuth;
      b.Add(b.Vertex(at(ro, j, -draft_m)), b.Vertex(at(ri, j, -draft_m)), b.Vertex(at(ri, jn, -draft_m)),
            b.Vertex(at(ro, jn, -draft_m)));
    }
  }
  return b.Finish(n_vertical, n_azimuth, true, grid_complete);
}

double WigleyHalfBreadth(const WigleyForm& f, double xi, double zeta) {
  const double xi2 = xi * xi, ze2 = zeta * zeta;
  return 0.5 * f.beam_m *
         ((1 - ze2) * (1 - xi2) * (1 + f.c1 * xi2 + f.c2 * xi2 * xi2) +
          f.c3 * ze2 * (1 - dmath::IntPow(ze2, 4)) * dmath::IntPow(1 - xi2, 4));
}

Mesh MakeWigley(const WigleyForm& f, int n_length, int n_depth) {
  if (!(f.length_m > 0) || !(f.beam_m > 0) || !(f.draft_m > 0) || n_length < 2 || n_depth < 1) {
    throw std::invalid_argument("MakeWigley: needs positive dimensions, n_length >= 2, n_depth >= 1");
  }
  std::vector<double> xs;
  std::vector<std::vector<Vector2d>> sec;
  for (int k = 0; k <= n_length; ++k) {
    const double x = -0.5 * f.length_m + f.length_m * k / n_length;
    const double xi = 2 * x / f.length_m;
    xs.push_back(x);
    std::vector<Vector2d> s;
    for (int i = 0; i <= n_depth; ++i) {
      const double z = i == 0 ? 0.0 : -f.draft_m * i / n_depth;
      double y = WigleyHalfBreadth(f, xi, z / f.draft_m);
      if (k == 0 || k == n_length || i == n_depth) y = 0;  // exactly on the centreline: both sides share the seam
      s.emplace_back(std::max(y, 0.0), z);
    }
    sec.push_back(std::move(s));
  }
  return BuildTwoSidedHull("wigley", xs, sec);
}

}  // namespace shipsim::panel

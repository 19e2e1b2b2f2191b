// The free-surface O-grid (rt_core/panel/free_surface_mesh.h) around the hemisphere, a box, a Wigley hull and the
// S-175: ring 0 on the body's waterline, the tiled area, the outer ellipse, ring widths and beach weights; the
// columns off a slender waterline's ends (normal_run_m, min_columns); the free surface stretched downstream for
// forward speed; bad specifications.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "config/hull_offsets.h"
#include "rt_core/panel/mesh.h"
#include "tests/config/test_util.h"
#include "tests/support/source_dir.h"

namespace shipsim::panel {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81;

double TotalArea(const Mesh& m) {
  double a = 0;
  for (const auto& p : m.panels) a += p.area_m2;
  return a;
}

HullOffsets S175Offsets() {
  const auto r = config::LoadShipxMgf(shipsim_test::SourcePath("config/hulls/s175_shipx_geometry.mgf"));
  EXPECT_TRUE(r.has_value()) << (r ? "" : config::testing::Dump(r.error()));
  return r.value_or(HullOffsets{});
}

// ---- free surface --------------------------------------------------------------------------------------------------

double PolygonArea(const std::vector<Vector3d>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& w = p[(i + 1) % p.size()];
    a += 0.5 * (u.x() * w.y() - w.x() * u.y());
  }
  return a;
}

// Shared waterline, exact tiling of the annulus, area close to the ellipse's, ring widths, normals, beach.
void CheckFreeSurface(const Mesh& body, const FreeSurfaceSpec& spec, double ellipse_tol) {
  const Mesh fs = MakeFreeSurface(body, spec);
  const std::vector<int> loop = WaterlineLoop(body);
  const int nc = static_cast<int>(loop.size());
  ASSERT_EQ(fs.cols, nc);
  ASSERT_TRUE(fs.periodic_cols);
  ASSERT_EQ(fs.size(), fs.rows * fs.cols);
  ASSERT_EQ(static_cast<int>(fs.vertices.size()), (fs.rows + 1) * nc);
  for (int j = 0; j < nc; ++j) EXPECT_EQ(fs.vertices[j], body.vertices[loop[j]]) << j;
  std::vector<Vector3d> inner(fs.vertices.begin(), fs.vertices.begin() + nc);
  std::vector<Vector3d> outer(fs.vertices.end() - nc, fs.vertices.end());
  const double tiled = PolygonArea(outer) - PolygonArea(inner);
  EXPECT_NEAR(TotalArea(fs), tiled, 1e-9 * tiled);
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& v : inner) {
    xmin = std::min(xmin, v.x()), xmax = std::max(xmax, v.x()), ymin = std::min(ymin, v.y()),
    ymax = std::max(ymax, v.y());
  }
  const double ellipse =
      kPi * (0.5 * (xmax - xmin) + spec.outer_distance_m) * (0.5 * (ymax - ymin) + spec.outer_distance_m);
  const double aw = ComputeHydrostatics(body, kRho, kG, 0).waterplane_area_m2;
  EXPECT_NEAR(TotalArea(fs), ellipse - aw, ellipse_tol * (ellipse - aw));
  for (const auto& p : fs.panels) {
    EXPECT_GT(p.normal.z(), 0.999999);
    EXPECT_GT(p.area_m2, 0);
  }
  double first_ring = 0;
  for (int j = 0; j < nc; ++j) {
    double previous_weight = 0;
    for (int r = 0; r < fs.rows; ++r) {
      const double width = (fs.vertices[(r + 1) * nc + j] - fs.vertices[r * nc + j]).norm();
      EXPECT_LE(width, spec.max_panel_m * (1 + 1e-9)) << "ring " << r << " column " << j;
      if (r == 0) first_ring = std::max(first_ring, width);
      const double w = fs.panels[r * nc + j].beach_weight;
      EXPECT_GE(w, previous_weight - 1e-12);  // rises outward
      EXPECT_LE(w, 1.0);
      previous_weight = w;
    }
    EXPECT_GT(fs.panels[(fs.rows - 1) * nc + j].beach_weight, 0.9);  // the outermost ring
    EXPECT_EQ(fs.panels[j].beach_weight, 0.0);                       // next to the body
  }
  // the first ring is about the waterline panel size
  const double edge = [&] {
    double s = 0;
    for (int j = 0; j < nc; ++j) s += (inner[(j + 1) % nc] - inner[j]).norm();
    return s / nc;
  }();
  EXPECT_LE(first_ring, std::min(edge, spec.max_panel_m) * 1.5);
  // Inside the beach (remaining distance beyond its width) the weight is exactly 0: the panels of the inner half.
  for (int r = 0; r < fs.rows / 2 && spec.beach_width_m < 0.5 * spec.outer_distance_m; ++r) {
    for (int j = 0; j < nc; ++j) EXPECT_EQ(fs.panels[r * nc + j].beach_weight, 0.0);
  }
}

TEST(FreeSurface, AroundTheHemisphere) {
  const Mesh body = MakeHemisphere(1.0, 64, 8);
  CheckFreeSurface(body, FreeSurfaceSpec{.outer_distance_m = 8, .beach_width_m = 3, .max_panel_m = 0.5, .growth = 1.15},
                   5e-3);
}

TEST(FreeSurface, AroundTheBoxAndTheWigley) {
  CheckFreeSurface(MakeBox(4, 2, 1, 8, 4, 2),
                   FreeSurfaceSpec{.outer_distance_m = 6, .beach_width_m = 2, .max_panel_m = 0.6, .growth = 1.2}, 0.02);
  CheckFreeSurface(MakeWigley(WigleyForm{}, 40, 6),
                   FreeSurfaceSpec{.outer_distance_m = 4, .beach_width_m = 1, .max_panel_m = 0.25, .growth = 1.15},
                   0.02);
}

TEST(FreeSurface, AroundTheS175) {
  const Mesh body = MakeShipHull(S175Offsets(), 9.5, 60, 12);
  const FreeSurfaceSpec spec{.outer_distance_m = 175, .beach_width_m = 50, .max_panel_m = 8, .growth = 1.15};
  CheckFreeSurface(body, spec, 0.01);
  const Mesh fs = MakeFreeSurface(body, spec);
  std::printf("S-175 free surface: %d rings x %d columns = %d panels\n", fs.rows, fs.cols, fs.size());
}

// The free surface stretched downstream for forward speed (downstream_extension_m, downstream_column_density) on the
// S-175: the outer edge reaches the extension further aft and exactly as far ahead and abeam as without it; the
// beach keeps its width along every column (weight 0 up to the beach's inner edge, 1 at the outer ring on both
// sides); the columns on the aft side are twice as many, ring 0 is still the body's waterline in order; a negative
// extension is the mirror image (astern); the defaults give the symmetric O-grid to the bit.
TEST(FreeSurface, StretchedDownstreamForForwardSpeed) {
  const Mesh body = MakeShipHull(S175Offsets(), 9.5, 40, 8);
  const FreeSurfaceSpec base{.outer_distance_m = 240, .beach_width_m = 120, .max_panel_m = 6, .growth = 1.15};
  FreeSurfaceSpec stretched = base;
  stretched.downstream_extension_m = 120;
  stretched.downstream_column_density = 2;
  const Mesh a = MakeFreeSurface(body, base), b = MakeFreeSurface(body, stretched);
  FreeSurfaceSpec same = base;
  same.downstream_column_density = 1;
  same.downstream_extension_m = 0;
  const Mesh c = MakeFreeSurface(body, same);
  ASSERT_EQ(c.vertices.size(), a.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) ASSERT_EQ(c.vertices[i], a.vertices[i]) << i;
  auto extent = [](const Mesh& m) {
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const auto& v : m.vertices) lo = lo.cwiseMin(v.head<2>()), hi = hi.cwiseMax(v.head<2>());
    return std::pair{lo, hi};
  };
  const auto [alo, ahi] = extent(a);
  const auto [blo, bhi] = extent(b);
  std::printf("stretched downstream: %d x %d = %d panels (symmetric %d x %d = %d); x from %.1f to %.1f m (%.1f to "
              "%.1f)\n", b.rows, b.cols, b.size(), a.rows, a.cols, a.size(), blo.x(), bhi.x(), alo.x(), ahi.x());
  // the outer ring on the egg: the aft half's x semi-axis longer by the extension, the rest the symmetric ellipse's
  Eigen::Vector2d wlo(1e300, 1e300), whi(-1e300, -1e300);
  for (int j = 0; j < a.cols; ++j) {
    wlo = wlo.cwiseMin(a.vertices[j].head<2>());
    whi = whi.cwiseMax(a.vertices[j].head<2>());
  }
  const Eigen::Vector2d centre = 0.5 * (wlo + whi), half = 0.5 * (whi - wlo);
  const double ea = half.x() + 240, eb = half.y() + 240;
  auto on_egg = [&](const Mesh& m, double aft_extension, double fore_extension) {
    double worst = 0;
    for (int j = 0; j < m.cols; ++j) {
      const Eigen::Vector2d q = m.vertices[m.rows * m.cols + j].head<2>() - centre;
      const double ex = ea + (q.x() < 0 ? aft_extension : fore_extension);
      worst = std::max(worst, std::abs(std::hypot(q.x() / ex, q.y() / eb) - 1));
    }
    return worst;
  };
  EXPECT_LT(on_egg(a, 0, 0), 1e-9);
  EXPECT_LT(on_egg(b, 120, 0), 1e-9);
  EXPECT_LT(blo.x(), alo.x() - 119);         // further aft (to the nearest column)
  EXPECT_NEAR(bhi.x(), ahi.x(), 0.1);        // as far ahead
  EXPECT_NEAR(bhi.y(), ahi.y(), 0.1);        // as far abeam
  EXPECT_NEAR(blo.y(), alo.y(), 0.1);
  // ring 0: the body's waterline vertices in order, with the added points between them
  const std::vector<int> loop = WaterlineLoop(body);
  std::size_t next = 0;
  for (int j = 0; j < b.cols && next < loop.size(); ++j)
    if (b.vertices[j] == body.vertices[loop[next]]) ++next;
  EXPECT_EQ(next, loop.size());
  // twice the columns on the aft side (the waterline's aft half), as many forward
  const double xc = 0.5 * (alo.x() + ahi.x());
  auto columns = [&](const Mesh& m, bool aft) {
    int n = 0;
    for (int j = 0; j < m.cols; ++j) n += (m.vertices[m.rows * m.cols + j].x() < xc) == aft;
    return n;
  };
  EXPECT_NEAR(columns(b, true), 2 * columns(a, true), 2);
  EXPECT_NEAR(columns(b, false), columns(a, false), 2);
  // the beach: 0 on the panels well inside it, 1 on the outer ring, on both sides
  for (int j = 0; j < b.cols; ++j) {
    EXPECT_GT(b.panels[(b.rows - 1) * b.cols + j].beach_weight, 0.9) << j;
    EXPECT_EQ(b.panels[j].beach_weight, 0.0) << j;
  }
  for (const auto& p : b.panels) EXPECT_GT(p.normal.z(), 0.999);  // no fold
  // astern: the mirror image
  FreeSurfaceSpec astern = stretched;
  astern.downstream_extension_m = -120;
  EXPECT_LT(on_egg(MakeFreeSurface(body, astern), 0, 120), 1e-9);
  EXPECT_THROW(MakeFreeSurface(body, FreeSurfaceSpec{.outer_distance_m = 5, .max_panel_m = 1,
                                                     .downstream_column_density = 0}),
               std::invalid_argument);
}

// The columns off a slender waterline's ends (the S-175 at lambda / L = 1, lambda = 175 m, the free surface 3
// wavelengths out): the largest centroid spacing along the ring a wavelength out, in points per wavelength, with the
// columns turning after the half-breadth (the default) and after a third of the domain (normal_run_m huge: the
// Hermite tangent is the whole chord); min_columns keeps ring 0 on the body's waterline (every body waterline
// vertex in order, the added points on its edges) and no two columns further apart than 2 pi / min_columns in
// elliptic angle. On a circle the columns are radii whatever normal_run_m.
double RingPointsPerWavelength(const Mesh& fs, double distance_m, double lambda_m) {
  int best = -1;
  double best_err = 1e300;
  for (int r = 0; r < fs.rows; ++r) {
    double d = 0;
    for (int j = 0; j < fs.cols; ++j) d += fs.panels[r * fs.cols + j].centroid.head<2>().norm();
    if (std::abs(d / fs.cols - distance_m) < best_err) best = r, best_err = std::abs(d / fs.cols - distance_m);
  }
  double spacing = 0;
  for (int j = 0; j < fs.cols; ++j)
    spacing = std::max(spacing, (fs.panels[best * fs.cols + (j + 1) % fs.cols].centroid -
                                 fs.panels[best * fs.cols + j].centroid).norm());
  return lambda_m / spacing;
}

TEST(FreeSurface, ColumnsOffTheShipsEnds) {
  const Mesh body = MakeShipHull(S175Offsets(), 9.5, 40, 8);
  const double lambda = 175;
  FreeSurfaceSpec spec{.outer_distance_m = 3 * lambda, .beach_width_m = 1.5 * lambda, .max_panel_m = lambda / 20};
  const Mesh fs = MakeFreeSurface(body, spec);
  spec.normal_run_m = 1e9;
  const Mesh chord = MakeFreeSurface(body, spec);
  const double ppw = RingPointsPerWavelength(fs, 87.5 + lambda, lambda);
  const double ppw_chord = RingPointsPerWavelength(chord, 87.5 + lambda, lambda);
  std::printf("S-175 a wavelength out: %.1f points per wavelength (columns turning after the half-breadth), %.1f "
              "(after a third of the domain)\n", ppw, ppw_chord);
  EXPECT_GT(ppw, 5.0);
  EXPECT_LT(ppw_chord, 3.0);

  spec.normal_run_m = 0;
  spec.min_columns = 96;
  const Mesh more = MakeFreeSurface(body, spec);
  const std::vector<int> loop = WaterlineLoop(body);
  ASSERT_GT(more.cols, static_cast<int>(loop.size()));
  ASSERT_EQ(more.size(), more.rows * more.cols);
  // ring 0: the body's waterline vertices in order, the others on the edge between the two around them
  std::vector<int> at;  // ring-0 index of each body waterline vertex
  for (int j = 0; j < more.cols; ++j)
    for (size_t b = 0; b < loop.size(); ++b)
      if (more.vertices[j] == body.vertices[loop[b]]) at.push_back(j);
  ASSERT_EQ(at.size(), loop.size());
  for (size_t b = 0; b < loop.size(); ++b) {
    const int j0 = at[b], j1 = b + 1 < loop.size() ? at[b + 1] : at[0] + more.cols;
    ASSERT_LT(j0, j1) << "body vertex " << b << " out of order";
    const Vector3d a = body.vertices[loop[b]], c = body.vertices[loop[(b + 1) % loop.size()]];
    for (int j = j0 + 1; j < j1; ++j) {
      const Vector3d& q = more.vertices[j % more.cols];
      EXPECT_LT((q - a).cross(c - a).norm(), 1e-9 * (c - a).squaredNorm()) << "added point " << j;
      EXPECT_EQ(q.z(), 0.0);
    }
  }
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (int j = 0; j < more.cols; ++j) {
    xmin = std::min(xmin, more.vertices[j].x()), xmax = std::max(xmax, more.vertices[j].x());
    ymin = std::min(ymin, more.vertices[j].y()), ymax = std::max(ymax, more.vertices[j].y());
  }
  double max_gap = 0;
  for (int j = 0; j < more.cols; ++j) {
    auto angle = [&](int i) {
      const Vector3d& v = more.vertices[i % more.cols];
      return std::atan2((v.y() - 0.5 * (ymin + ymax)) / (0.5 * (ymax - ymin)),
                        (v.x() - 0.5 * (xmin + xmax)) / (0.5 * (xmax - xmin)));
    };
    double gap = angle(j + 1) - angle(j);
    if (gap <= 0) gap += 2 * kPi;
    max_gap = std::max(max_gap, gap);
  }
  std::printf("S-175 with min_columns 96: %d columns (the body's %zu), largest elliptic-angle gap %.4f rad\n",
              more.cols, loop.size(), max_gap);
  EXPECT_LE(max_gap, 2 * kPi / 96 * (1 + 1e-6));
  for (const auto& p : more.panels) EXPECT_GT(p.area_m2, 0);

  // a circle: the same grid either way
  const Mesh hemi = MakeHemisphere(1.0, 24, 6);
  FreeSurfaceSpec hs{.outer_distance_m = 8, .beach_width_m = 3, .max_panel_m = 0.4};
  const Mesh h0 = MakeFreeSurface(hemi, hs);
  hs.normal_run_m = 1e9;
  const Mesh h1 = MakeFreeSurface(hemi, hs);
  ASSERT_EQ(h0.vertices.size(), h1.vertices.size());
  for (size_t i = 0; i < h0.vertices.size(); ++i) EXPECT_LT((h0.vertices[i] - h1.vertices[i]).norm(), 1e-9) << i;
}

TEST(FreeSurface, BadInputThrows) {
  const Mesh body = MakeHemisphere(1.0, 16, 4);
  EXPECT_THROW(MakeFreeSurface(body, FreeSurfaceSpec{}), std::invalid_argument);
  Mesh holed = body;
  holed.panels.erase(holed.panels.begin());
  EXPECT_THROW(MakeFreeSurface(holed, FreeSurfaceSpec{.outer_distance_m = 5, .beach_width_m = 1, .max_panel_m = 1}),
               std::invalid_argument);
  EXPECT_THROW(MakeFreeSurface(body, FreeSurfaceSpec{.outer_distance_m = 5, .max_panel_m = 1, .min_columns = -1}),
               std::invalid_argument);
  EXPECT_THROW(MakeFreeSurface(body, FreeSurfaceSpec{.outer_distance_m = 5, .max_panel_m = 1, .normal_run_m = -1}),
               std::invalid_argument);
}

}  // namespace
}  // namespace shipsim::panel

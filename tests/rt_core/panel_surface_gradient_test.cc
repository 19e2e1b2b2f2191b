// Tangential gradients and waterline extrapolation of panel-centroid fields (rt_core/panel/surface_gradient.h),
// against fields whose gradient is known in closed form:
// - fields linear in x, y, z: the fit contains every linear function, so the tangential gradient (I - n n^T) g is
//   exact to rounding on any mesh, curved or creased;
// - the harmonic fields e^{kz} cos(kx) and e^{kz} sin(ky) (deep-water wave potentials' shape), whose exact tangential
//   gradient at panel i's centroid is (I - n_i n_i^T) grad f(c_i): rms and max error over the mesh, and the
//   convergence order under halving of the panel size, on the hemisphere, a deep graded cylinder, the Wigley I
//   hull and the S-175 hull (config/hulls/s175_shipx_geometry.mgf); and the waterline values, extrapolated from
//   the body column below each waterline edge, against f at the edge midpoint on z = 0.
// The measured numbers are printed (docs/seakeeping.md "Gradients on the body and the waterline" quotes them).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <vector>

#include "config/hull_offsets.h"
#include "rt_core/panel/free_surface_mesh.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/surface_gradient.h"
#include "tests/rt_core/counting_allocator.h"
#include "tests/support/source_dir.h"

namespace shipsim::panel {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

struct Field {
  std::function<double(const Vector3d&)> f;
  std::function<Vector3d(const Vector3d&)> grad;
};

// e^{kz} cos(kx) and e^{kz} sin(ky): harmonic, amplitude 1 and gradient amplitude k at z = 0.
std::vector<Field> WaveFields(double k) {
  return {
      {[k](const Vector3d& p) { return std::exp(k * p.z()) * std::cos(k * p.x()); },
       [k](const Vector3d& p) {
         const double e = std::exp(k * p.z());
         return Vector3d(-k * e * std::sin(k * p.x()), 0, k * e * std::cos(k * p.x()));
       }},
      {[k](const Vector3d& p) { return std::exp(k * p.z()) * std::sin(k * p.y()); },
       [k](const Vector3d& p) {
         const double e = std::exp(k * p.z());
         return Vector3d(0, k * e * std::cos(k * p.y()), k * e * std::sin(k * p.y()));
       }},
  };
}

Eigen::VectorXd Sample(const Mesh& m, const Field& fd) {
  Eigen::VectorXd f(m.size());
  for (int i = 0; i < m.size(); ++i) f[i] = fd.f(m.panels[i].centroid);
  return f;
}

struct Error {
  double rms = 0, max = 0;
};

// Tangential-gradient error over both fields, relative to the gradient amplitude k.
Error GradientError(const Mesh& m, double k, const SurfaceGradientOptions& o = {}) {
  auto g = SurfaceGradient::Build(m, o);
  EXPECT_TRUE(g.has_value()) << (g ? "" : g.error());
  if (!g) return {1e9, 1e9};
  Error e;
  int count = 0;
  Eigen::Matrix3Xd grad(3, m.size());
  for (const Field& fd : WaveFields(k)) {
    g->Tangential(Sample(m, fd), grad);
    for (int i = 0; i < m.size(); ++i) {
      const Vector3d& n = m.panels[i].normal;
      const Vector3d ge = fd.grad(m.panels[i].centroid);
      const double err = (grad.col(i) - (ge - ge.dot(n) * n)).norm() / k;
      e.rms += err * err;
      e.max = std::max(e.max, err);
      ++count;
    }
  }
  e.rms = std::sqrt(e.rms / count);
  return e;
}

// Waterline extrapolation error over both fields, relative to the field amplitude 1.
Error WaterlineError(const Mesh& m, double k, int order) {
  auto w = WaterlineOperator::Build(m, order);
  EXPECT_TRUE(w.has_value()) << (w ? "" : w.error());
  if (!w) return {1e9, 1e9};
  Error e;
  int count = 0;
  Eigen::VectorXd at(w->size());
  for (const Field& fd : WaveFields(k)) {
    w->Extrapolate(Sample(m, fd), at);
    for (int j = 0; j < w->size(); ++j) {
      const double err = std::abs(at[j] - fd.f(w->edges()[j].midpoint));
      e.rms += err * err;
      e.max = std::max(e.max, err);
      ++count;
    }
  }
  e.rms = std::sqrt(e.rms / count);
  return e;
}

double Rate(double coarse, double fine) { return std::log2(coarse / fine); }

struct Study {
  const char* name;
  double k;
  std::vector<Mesh> meshes;  // each halving the panel size of the one before
  double typical_panel_m;    // on the coarsest mesh, for the printed panels per wavelength
};

// Prints and checks the convergence of the quadratic fit and of the order-2 waterline extrapolation (error ratio per
// halving at least the given ones); the plane fit and the order-1 extrapolation are printed for comparison.
void Converge(const Study& s, double min_ratio_quadratic, double min_ratio_waterline2) {
  std::printf("%s, k = %.4g /m, %.1f panels per wavelength on the coarsest mesh\n", s.name, s.k,
              2 * kPi / s.k / s.typical_panel_m);
  SurfaceGradientOptions plane;
  plane.quadratic = false;
  std::vector<Error> quad, lin, wl1, wl2;
  for (const Mesh& m : s.meshes) {
    quad.push_back(GradientError(m, s.k));
    lin.push_back(GradientError(m, s.k, plane));
    wl1.push_back(WaterlineError(m, s.k, 1));
    wl2.push_back(WaterlineError(m, s.k, 2));
    std::printf("  N %5d: gradient quadratic rms %.3e max %.3e | plane rms %.3e max %.3e | waterline order 2 rms %.3e "
                "max %.3e | order 1 rms %.3e\n",
                m.size(), quad.back().rms, quad.back().max, lin.back().rms, lin.back().max, wl2.back().rms,
                wl2.back().max, wl1.back().rms);
  }
  for (size_t l = 1; l < s.meshes.size(); ++l) {
    std::printf("  halving %zu: order quadratic rms %.2f max %.2f, plane rms %.2f, waterline 2 %.2f, 1 %.2f\n", l,
                Rate(quad[l - 1].rms, quad[l].rms), Rate(quad[l - 1].max, quad[l].max),
                Rate(lin[l - 1].rms, lin[l].rms), Rate(wl2[l - 1].rms, wl2[l].rms), Rate(wl1[l - 1].rms, wl1[l].rms));
    EXPECT_GE(quad[l - 1].rms / quad[l].rms, min_ratio_quadratic) << s.name << " quadratic fit, halving " << l;
    EXPECT_GE(wl2[l - 1].rms / wl2[l].rms, min_ratio_waterline2) << s.name << " waterline order 2, halving " << l;
  }
  EXPECT_LT(quad.back().rms, lin.back().rms) << s.name;
}

Mesh Hemisphere(int n) { return MakeHemisphere(1.0, n, n / 4); }

// Deep cylinder R = 1, T = 3, side panels graded by q from the waterline; refinement halves every panel
// (q -> sqrt(q), twice the rows) so the meshes are nested.
Mesh Cylinder(int level) {
  const int f = 1 << level;
  return MakeVerticalCylinder(1.0, 3.0, 16 * f, 6 * f, 3 * f, std::pow(1.3, 1.0 / f));
}

Mesh Wigley(int level) {
  const int f = 1 << level;
  return MakeWigley(WigleyForm{}, 20 * f, 4 * f);
}

const HullOffsets& S175Offsets() {
  static const HullOffsets o = [] {
    auto offsets = config::LoadShipxMgf(shipsim_test::SourcePath("config/hulls/s175_shipx_geometry.mgf"));
    EXPECT_TRUE(offsets.has_value());
    return *offsets;
  }();
  return o;
}

Mesh S175(int n_length, int n_girth) { return MakeShipHull(S175Offsets(), 9.5, n_length, n_girth); }

TEST(SurfaceGradient, LinearFieldsAreExactOnEveryMesh) {
  const std::vector<Mesh> meshes = {Hemisphere(16),
                                    MakeVerticalCylinder(1.0, 3.0, 16, 6, 3, 1.3),
                                    MakeBox(2.0, 1.0, 0.5, 6, 3, 2),
                                    Wigley(0),
                                    S175(40, 8)};
  for (const Mesh& m : meshes) {
    double scale = 0;
    for (const auto& p : m.panels) scale = std::max(scale, p.centroid.norm());
    const Vector3d g(1.1, -0.7, 0.5);
    for (bool quadratic : {true, false}) {
      SurfaceGradientOptions o;
      o.quadratic = quadratic;
      auto sg = SurfaceGradient::Build(m, o);
      ASSERT_TRUE(sg.has_value()) << sg.error();
      ASSERT_EQ(sg->size(), m.size());
      Eigen::VectorXd f(m.size());
      for (int i = 0; i < m.size(); ++i) f[i] = 0.3 * scale + g.dot(m.panels[i].centroid);
      Eigen::Matrix3Xd grad(3, m.size());
      sg->Tangential(f, grad);
      double worst = 0;
      for (int i = 0; i < m.size(); ++i) {
        const Vector3d& n = m.panels[i].normal;
        worst = std::max(worst, (grad.col(i) - (g - g.dot(n) * n)).norm() / g.norm());
      }
      std::printf("%s (%d panels), %s fit: linear field, max relative gradient error %.2e\n", m.name.c_str(),
                  m.size(), quadratic ? "quadratic" : "plane", worst);
      EXPECT_LT(worst, 1e-9) << m.name;
      // constants have zero gradient: the rows of each operator sum to zero
      Eigen::VectorXd one = Eigen::VectorXd::Ones(m.size());
      EXPECT_LT((sg->dx() * one).cwiseAbs().maxCoeff() * scale, 1e-9);
      EXPECT_LT((sg->dz() * one).cwiseAbs().maxCoeff() * scale, 1e-9);
    }
  }
}

TEST(SurfaceGradient, S175EndPatchesShareTheGridVertices) {
  // MeshBuilder welds vertices: each panel after the grid (the end patches) shares vertices with grid panels, and
  // the end patches' panels join the neighbourhoods only through the gradient's crease rule, not through seams.
  const Mesh m = S175(40, 8);
  const int grid = m.rows * m.cols;
  ASSERT_GT(grid, 0);
  ASSERT_GT(m.size(), grid) << "the S-175 table is expected to end in a patch";
  std::vector<char> on_grid(m.vertices.size(), 0);
  for (int i = 0; i < grid; ++i) {
    for (int v : m.panels[i].v) on_grid[v] = 1;
  }
  for (int i = grid; i < m.size(); ++i) {
    int shared = 0;
    for (int v : m.panels[i].v) shared += on_grid[v];
    EXPECT_GE(shared, 2) << "end patch panel " << i;
  }
  // no two vertices coincide
  for (size_t a = 0; a < m.vertices.size(); ++a) {
    for (size_t b = a + 1; b < m.vertices.size(); ++b) {
      ASSERT_GT((m.vertices[a] - m.vertices[b]).norm(), 1e-6) << a << " " << b;
    }
  }
}

TEST(SurfaceGradient, HemisphereConverges) {
  Converge({"hemisphere a = 1 m", 3.0, {Hemisphere(16), Hemisphere(32), Hemisphere(64)}, 2 * kPi / 16}, 2.5, 3.5);
}

TEST(SurfaceGradient, DeepCylinderConverges) {
  Converge({"cylinder R = 1 m, T = 3 m, graded 1.3", 2.0, {Cylinder(0), Cylinder(1), Cylinder(2)}, 2 * kPi / 16},
           3.5, 3.5);
}

TEST(SurfaceGradient, WigleyConverges) {
  Converge({"Wigley I L = 3 m", 10.0, {Wigley(0), Wigley(1), Wigley(2)}, 3.0 / 20}, 3.3, 3.5);
}

TEST(SurfaceGradient, S175Converges) {
  // lambda = L/4; the hull between the stations is ruled and the girth is cut in chords, so the surface's normal
  // jumps slightly at every station: the rate is lower than on the analytic bodies.
  Converge({"S-175", 2 * kPi / 43.75, {S175(20, 4), S175(40, 8), S175(80, 16)}, 175.0 / 20}, 1.8, 3.5);
}

TEST(SurfaceGradient, SmallCreaseAngleFallsBackWithoutBlowingUp) {
  // At 20 degrees the S-175's neighbourhoods are cut into strips one or two panels wide; the fit then falls back
  // (across creases, then a plane) instead of amplifying: before the fallback on amplification this case gave
  // an rms error of 1.4 (140 % of the gradient).
  SurfaceGradientOptions o;
  o.crease_angle_deg = 20;
  const Error e = GradientError(S175(40, 8), 2 * kPi / 43.75, o);
  std::printf("S-175 40 x 8 with crease angle 20 deg: rms %.3e max %.3e\n", e.rms, e.max);
  EXPECT_LT(e.rms, 0.25);
}

TEST(WaterlineOperator, EdgesFollowTheLoopAndTheGridColumns) {
  const Mesh m = Hemisphere(16);
  auto w = WaterlineOperator::Build(m, 2);
  ASSERT_TRUE(w.has_value()) << w.error();
  const std::vector<int> loop = WaterlineLoop(m);
  ASSERT_EQ(w->size(), static_cast<int>(loop.size()));
  double length = 0;
  for (int j = 0; j < w->size(); ++j) {
    const WaterlineEdge& e = w->edges()[j];
    const Vector3d mid = 0.5 * (m.vertices[loop[j]] + m.vertices[loop[(j + 1) % loop.size()]]);
    EXPECT_LT((e.midpoint - mid).norm(), 1e-12);
    ASSERT_GE(e.panel, 0);
    ASSERT_LT(e.panel, m.cols);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(e.panels[k], e.panel + k * m.cols);
    EXPECT_NEAR(e.weights[0] + e.weights[1] + e.weights[2], 1.0, 1e-12);
    // wall-sided at the equator: the normal is horizontal, unit and radial
    EXPECT_NEAR(e.normal.head<2>().norm(), 1.0, 1e-12);
    EXPECT_NEAR(e.normal.z(), 0.0, 2e-2);
    EXPECT_GT(e.normal.head<2>().dot(e.midpoint.head<2>().normalized()), 0.999);
    length += e.length_m;
  }
  EXPECT_NEAR(length, 2 * 16 * std::sin(kPi / 16), 1e-12);  // the inscribed polygon's perimeter
  // the S-175's end patch is a column too, and every edge gets a normal pointing outwards
  const Mesh s = S175(40, 8);
  auto ws = WaterlineOperator::Build(s, 2);
  ASSERT_TRUE(ws.has_value()) << ws.error();
  int patch_edges = 0;
  for (const WaterlineEdge& e : ws->edges()) {
    EXPECT_GE(e.panels[2], 0);
    patch_edges += e.panel >= s.rows * s.cols;
    EXPECT_GT(e.normal.dot(s.panels[e.panel].normal), 0.9);
  }
  std::printf("S-175: %d waterline edges, %d on an end patch\n", ws->size(), patch_edges);
}

TEST(SurfaceGradient, TangentialAndExtrapolateDoNotAllocate) {
  const Mesh m = Wigley(0);
  auto g = SurfaceGradient::Build(m);
  auto w = WaterlineOperator::Build(m);
  ASSERT_TRUE(g.has_value() && w.has_value());
  const Eigen::VectorXd f = Sample(m, WaveFields(10.0)[0]);
  Eigen::Matrix3Xd grad(3, m.size());
  Eigen::VectorXd at(w->size());
  {
    testing::AllocationCounter counter;
    g->Tangential(f, grad);
    w->Extrapolate(f, at);
    EXPECT_EQ(counter.count(), 0);
  }
  EXPECT_TRUE(grad.allFinite());
  EXPECT_TRUE(at.allFinite());
}

TEST(SurfaceGradient, Errors) {
  EXPECT_FALSE(SurfaceGradient::Build(Mesh{}).has_value());
  // a single panel has no neighbours
  Mesh one = MakeBox(1, 1, 1, 1, 1, 1);
  one.panels.resize(1);
  one.rows = one.cols = 0;
  auto g1 = SurfaceGradient::Build(one);
  ASSERT_FALSE(g1.has_value());
  EXPECT_NE(g1.error().find("panel 0"), std::string::npos) << g1.error();
  // a fully submerged body has no waterline
  Mesh deep = Hemisphere(16);
  for (auto& v : deep.vertices) v.z() -= 2.0;
  ComputePanelGeometry(deep);
  auto w = WaterlineOperator::Build(deep);
  ASSERT_FALSE(w.has_value());
  EXPECT_NE(w.error().find("waterline"), std::string::npos) << w.error();
  EXPECT_FALSE(WaterlineOperator::Build(Hemisphere(16), 3).has_value());
  SurfaceGradientOptions bad;
  bad.crease_angle_deg = 0;
  EXPECT_FALSE(SurfaceGradient::Build(Hemisphere(16), bad).has_value());
  // order 1: two panels of the column, weights summing to 1
  auto w1 = WaterlineOperator::Build(Hemisphere(16), 1);
  ASSERT_TRUE(w1.has_value());
  for (const WaterlineEdge& e : w1->edges()) {
    EXPECT_EQ(e.panels[2], -1);
    EXPECT_NEAR(e.weights[0] + e.weights[1], 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace shipsim::panel

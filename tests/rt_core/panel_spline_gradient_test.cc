// SplineGradient (rt_core/panel/spline_gradient.h): exactness on the fields the spline represents, second-order
// convergence of the gradient of analytic waves on uniform, stretched and O-grids, no allocation in Apply, errors,
// move semantics. Prints the measured orders, errors and the cost of Apply (information, not pass/fail).
#include <SuiteSparse_config.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

#include "rt_core/panel/spline_gradient.h"

// The counting operator new/delete are malloc/free underneath; GCC 12 flags that pairing once it inlines them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#include "tests/rt_core/counting_allocator.h"
#pragma GCC diagnostic pop

// ---- allocation counting beyond operator new ---------------------------------------------------------------------
// SuiteSparse allocates through SuiteSparse_config's function pointers: count those (works under ASan too). In a
// build without ASan, also interpose glibc's malloc/calloc/realloc, which sees every C allocation of any library
// (UMFPACK, OpenBLAS, libstdc++). Only allocations on a thread that armed the counter are counted.
namespace {
std::atomic<long> g_suitesparse_allocations{0};
std::atomic<long> g_malloc_allocations{0};
void CountSuiteSparse() {
  if (shipsim::testing::t_count_allocations) g_suitesparse_allocations.fetch_add(1);
}
void* CountingSsMalloc(size_t n) { return CountSuiteSparse(), std::malloc(n); }
void* CountingSsCalloc(size_t n, size_t size) { return CountSuiteSparse(), std::calloc(n, size); }
void* CountingSsRealloc(void* p, size_t n) { return CountSuiteSparse(), std::realloc(p, n); }
const bool g_hooks_installed = [] {
  SuiteSparse_config.malloc_func = CountingSsMalloc;
  SuiteSparse_config.calloc_func = CountingSsCalloc;
  SuiteSparse_config.realloc_func = CountingSsRealloc;
  SuiteSparse_config.free_func = std::free;
  return true;
}();
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define SHIPSIM_INTERPOSE_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SHIPSIM_INTERPOSE_MALLOC 0
#endif
#endif
#if !defined(SHIPSIM_INTERPOSE_MALLOC) && defined(__GLIBC__)
#define SHIPSIM_INTERPOSE_MALLOC 1
#elif !defined(SHIPSIM_INTERPOSE_MALLOC)
#define SHIPSIM_INTERPOSE_MALLOC 0
#endif

#if SHIPSIM_INTERPOSE_MALLOC
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* malloc(size_t n) noexcept {
  if (shipsim::testing::t_count_allocations) g_malloc_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) noexcept {
  if (shipsim::testing::t_count_allocations) g_malloc_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) noexcept {
  if (shipsim::testing::t_count_allocations) g_malloc_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
}
#endif

namespace shipsim::panel {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// ---- test grids (built here, independent of rt_core/panel/mesh.cc) -----------------------------------------------
using Mapping = std::function<Vector2d(double sigma, double tau)>;  // (sigma, tau) in [0, 1]^2 -> (x, y)

// rows x cols flat quads on z = 0, vertex (i, j) at map(i / rows, j / cols); the area centroid of each quad.
Mesh MakeGrid(int rows, int cols, bool periodic, const Mapping& map) {
  Mesh m;
  m.name = "test grid";
  m.rows = rows;
  m.cols = cols;
  m.periodic_cols = periodic;
  const int vcols = periodic ? cols : cols + 1;
  for (int i = 0; i <= rows; ++i) {
    for (int j = 0; j < vcols; ++j) {
      const Vector2d p = map(static_cast<double>(i) / rows, static_cast<double>(j) / cols);
      m.vertices.emplace_back(p.x(), p.y(), 0.0);
    }
  }
  auto vid = [&](int i, int j) { return i * vcols + (periodic ? j % cols : j); };
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      Panel p;
      p.v = {vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)};
      const Vector3d& a = m.vertices[p.v[0]];
      const Vector3d& b = m.vertices[p.v[1]];
      const Vector3d& c = m.vertices[p.v[2]];
      const Vector3d& d = m.vertices[p.v[3]];
      const double a1 = 0.5 * (b - a).cross(c - a).z(), a2 = 0.5 * (c - a).cross(d - a).z();
      p.centroid = (a1 * (a + b + c) + a2 * (a + c + d)) / (3 * (a1 + a2));
      p.area_m2 = std::abs(a1 + a2);
      p.normal = Vector3d::UnitZ();
      p.diameter_m = std::max((c - a).norm(), (d - b).norm());
      m.panels.push_back(p);
    }
  }
  return m;
}

// the largest panel edge
double MaxEdge(const Mesh& m) {
  double h = 0;
  for (const Panel& p : m.panels) {
    for (int e = 0; e < 4; ++e) h = std::max(h, (m.vertices[p.v[(e + 1) % 4]] - m.vertices[p.v[e]]).norm());
  }
  return h;
}

// ---- analytic fields ------------------------------------------------------------------------------------------------
struct Field {
  const char* name;
  std::function<double(double, double)> f;
  std::function<Vector2d(double, double)> grad;
};

// sin(kx x) cos(ky y): two plane waves of wave number k, at +-30 degrees to x
Field PlaneWaves(double k) {
  const double kx = k * std::cos(kPi / 6), ky = k * std::sin(kPi / 6);
  return {"sin(kx x) cos(ky y)", [=](double x, double y) { return std::sin(kx * x) * std::cos(ky * y); },
          [=](double x, double y) {
            return Vector2d(kx * std::cos(kx * x) * std::cos(ky * y), -ky * std::sin(kx * x) * std::sin(ky * y));
          }};
}

// cos(k r) / sqrt(r), r from (xc, yc): a decaying radial wave
Field RadialWave(double k, double xc, double yc) {
  return {"cos(kr)/sqrt(r)",
          [=](double x, double y) {
            const double r = std::hypot(x - xc, y - yc);
            return std::cos(k * r) / std::sqrt(r);
          },
          [=](double x, double y) {
            const double r = std::hypot(x - xc, y - yc);
            const double dfdr = -k * std::sin(k * r) / std::sqrt(r) - 0.5 * std::cos(k * r) / (r * std::sqrt(r));
            return Vector2d(dfdr * (x - xc) / r, dfdr * (y - yc) / r);
          }};
}

struct GradientError {
  double max_rel = 0;       // max |grad - exact| / max |exact|
  double rms_rel = 0;       // rms |grad - exact| / max |exact|
  double boundary_rel = 0;  // max over the panels along a non-periodic end, / max |exact|
  double interior_rel = 0;  // max over the others, / max |exact|
};

GradientError MeasureGradient(SplineGradient& g, const Mesh& mesh, const Field& field) {
  const int n = mesh.size();
  std::vector<double> f(n), gx(n), gy(n);
  for (int p = 0; p < n; ++p) f[p] = field.f(mesh.panels[p].centroid.x(), mesh.panels[p].centroid.y());
  EXPECT_TRUE(g.Apply(f.data(), gx.data(), gy.data()));
  double err_max = 0, err_sq = 0, ref = 0, err_boundary = 0, err_interior = 0;
  for (int p = 0; p < n; ++p) {
    const Vector2d exact = field.grad(mesh.panels[p].centroid.x(), mesh.panels[p].centroid.y());
    const double e = (Vector2d(gx[p], gy[p]) - exact).norm();
    const int i = p / mesh.cols, j = p % mesh.cols;
    const bool boundary = i == 0 || i == mesh.rows - 1 || (!mesh.periodic_cols && (j == 0 || j == mesh.cols - 1));
    (boundary ? err_boundary : err_interior) = std::max(boundary ? err_boundary : err_interior, e);
    err_max = std::max(err_max, e);
    err_sq += e * e;
    ref = std::max(ref, exact.norm());
  }
  return {err_max / ref, std::sqrt(err_sq / n) / ref, err_boundary / ref, err_interior / ref};
}

// least-squares slope of log(error) against log(h)
double ObservedOrder(const std::vector<double>& h, const std::vector<double>& e) {
  const int n = static_cast<int>(h.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < n; ++i) {
    const double x = std::log(h[i]), y = std::log(e[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// ---- the three grid families, parameterised by panels per wavelength (lambda = 2 pi / k) ----------------------------
struct GridCase {
  const char* name;
  std::function<Mesh(int ppw)> make;
  double lambda;
  std::vector<Field> fields;
};

constexpr double kLambda = 1.0;  // rectangular grids
constexpr double kK = 2 * kPi / kLambda;

Mesh UniformGrid(int ppw) {  // [0, 3] x [0, 2]
  return MakeGrid(3 * ppw, 2 * ppw, false, [](double s, double t) { return Vector2d(3 * s, 2 * t); });
}

// [0, 3] x [0, 2], exponential stretching along x (end panels 4.5 : 1), a sinusoidal one along y (1.6 : 0.4) and
// a shear x += 0.3 y: not orthogonal, not affine.
Vector2d StretchedMap(double s, double t) {
  constexpr double beta = 1.5;
  const double x = 3 * std::expm1(beta * s) / std::expm1(beta);
  const double y = 2 * (t + 0.1 * std::sin(2 * kPi * t));
  return {x + 0.3 * y, y};
}
Mesh StretchedGrid(int ppw) {
  // largest panel: dx/ds = 3 beta e^beta / (e^beta - 1) = 5.8 at s = 1, dy/dt = 2 (1 + 0.2 pi) = 3.3
  return MakeGrid(static_cast<int>(std::ceil(5.8 * ppw)), static_cast<int>(std::ceil(3.3 * ppw)), false, StretchedMap);
}

// The O-grid annulus a <= r <= R around the origin: rings growing geometrically (the outermost 4 times as wide as
// the innermost; per ring q^(1/rows)), periodic in the angle.
constexpr double kA = 1.0, kR = 3.0, kRingRatio = 4.0;
constexpr double kLambdaPolar = 2.0;
constexpr double kKPolar = 2 * kPi / kLambdaPolar;
Vector2d AnnulusMap(double s, double t) {
  const double r = kA + (kR - kA) * (std::pow(kRingRatio, s) - 1) / (kRingRatio - 1);
  return {r * std::cos(2 * kPi * t), r * std::sin(2 * kPi * t)};
}
Mesh Annulus(int rows, int cols) { return MakeGrid(rows, cols, true, AnnulusMap); }
Mesh AnnulusPpw(int ppw) {
  // largest ring: (R - a) ln(q) q / (q - 1) = 3.70; outer circumference 2 pi R = 18.85 (in lambda 2: / 2)
  const double widest = (kR - kA) * std::log(kRingRatio) * kRingRatio / (kRingRatio - 1);
  return Annulus(static_cast<int>(std::ceil(widest / kLambdaPolar * ppw)),
                 static_cast<int>(std::ceil(2 * kPi * kR / kLambdaPolar * ppw)));
}

std::vector<GridCase> Cases() {
  return {
      {"uniform rectangle", UniformGrid, kLambda, {PlaneWaves(kK), RadialWave(kK, -1.0, -0.5)}},
      {"stretched sheared grid", StretchedGrid, kLambda, {PlaneWaves(kK), RadialWave(kK, -1.0, -0.5)}},
      {"polar O-grid annulus", AnnulusPpw, kLambdaPolar, {PlaneWaves(kKPolar), RadialWave(kKPolar, 0.0, 0.0)}},
  };
}

// ---- tests ----------------------------------------------------------------------------------------------------------

GTEST_TEST(SplineGradientTest, ReproducesBiquadraticPolynomialsExactly) {
  // axis-aligned uniform grid: x = 0.2 + 0.5 s, y = -1 + 0.3 t, so x^a y^b (a, b <= 2) is bi-quadratic in (s, t)
  const Mesh mesh = MakeGrid(7, 9, false, [](double s, double t) { return Vector2d(0.2 + 3.5 * s, -1 + 2.7 * t); });
  auto g = SplineGradient::Build(mesh);
  ASSERT_TRUE(g.has_value()) << g.error();
  const int n = mesh.size();
  std::vector<double> f(n), gx(n), gy(n);
  auto poly = [](double x, double y) { return 1 + 2 * x - 3 * y + 0.5 * x * x - x * y + 0.7 * y * y + x * x * y * y; };
  auto grad = [](double x, double y) { return Vector2d(2 + x - y + 2 * x * y * y, -3 - x + 1.4 * y + 2 * x * x * y); };
  for (int p = 0; p < n; ++p) f[p] = poly(mesh.panels[p].centroid.x(), mesh.panels[p].centroid.y());
  ASSERT_TRUE(g->Apply(f.data(), gx.data(), gy.data()));
  for (int p = 0; p < n; ++p) {
    const Vector2d e = grad(mesh.panels[p].centroid.x(), mesh.panels[p].centroid.y());
    EXPECT_NEAR(gx[p], e.x(), 1e-11 * (1 + std::abs(e.x()))) << "panel " << p;
    EXPECT_NEAR(gy[p], e.y(), 1e-11 * (1 + std::abs(e.y()))) << "panel " << p;
  }
}

GTEST_TEST(SplineGradientTest, QuadraticsExactOnAShearedAffineGrid) {
  // a parallelogram grid: every polynomial of total degree 2 in (x, y) is bi-quadratic in (s, t)
  const Mesh mesh =
      MakeGrid(6, 11, false, [](double s, double t) { return Vector2d(1 + 4 * s + 1.5 * t, -2 + 0.8 * s + 3 * t); });
  auto g = SplineGradient::Build(mesh);
  ASSERT_TRUE(g.has_value()) << g.error();
  const int n = mesh.size();
  Eigen::VectorXd f(n), gx(n), gy(n);
  for (int p = 0; p < n; ++p) {
    const double x = mesh.panels[p].centroid.x(), y = mesh.panels[p].centroid.y();
    f[p] = 1 + 2 * x - 3 * y + 0.5 * x * x - x * y + 0.7 * y * y;
  }
  ASSERT_TRUE(g->Apply(f, gx, gy));  // the Eigen overload
  for (int p = 0; p < n; ++p) {
    const double x = mesh.panels[p].centroid.x(), y = mesh.panels[p].centroid.y();
    EXPECT_NEAR(gx[p], 2 + x - y, 1e-11);
    EXPECT_NEAR(gy[p], -3 - x + 1.4 * y, 1e-11);
  }
  Eigen::VectorXd too_short(n - 1);
  EXPECT_FALSE(g->Apply(f, too_short, gy));
}

GTEST_TEST(SplineGradientTest, ParametricDerivativesOfABiquadraticAreExact) {
  // f given as a function of the centroid parameters (i + 1/2, j + 1/2); independent of the geometry
  const Mesh mesh = StretchedGrid(2);
  auto g = SplineGradient::Build(mesh);
  ASSERT_TRUE(g.has_value()) << g.error();
  const int n = mesh.size();
  std::vector<double> f(n), fs(n), ft(n);
  for (int p = 0; p < n; ++p) {
    const double s = p / mesh.cols + 0.5, t = p % mesh.cols + 0.5;
    f[p] = 3 - s + 0.25 * s * s + s * t * t - 0.1 * s * s * t * t;
  }
  ASSERT_TRUE(g->ApplyParametric(f.data(), fs.data(), ft.data()));
  for (int p = 0; p < n; ++p) {
    const double s = p / mesh.cols + 0.5, t = p % mesh.cols + 0.5;
    EXPECT_NEAR(fs[p], -1 + 0.5 * s + t * t - 0.2 * s * t * t, 1e-10);
    EXPECT_NEAR(ft[p], 2 * s * t - 0.2 * s * s * t, 1e-10);
  }
}

GTEST_TEST(SplineGradientTest, LinearFieldsHaveExactGradientsOnAnyGrid) {
  // a field linear in (x, y) has the geometry's spline, so its gradient is exact even on the O-grid
  for (const Mesh& mesh : {StretchedGrid(3), Annulus(12, 40)}) {
    auto g = SplineGradient::Build(mesh);
    ASSERT_TRUE(g.has_value()) << g.error();
    const int n = mesh.size();
    std::vector<double> f(n), gx(n), gy(n);
    for (int p = 0; p < n; ++p) f[p] = 4 - 1.5 * mesh.panels[p].centroid.x() + 2.5 * mesh.panels[p].centroid.y();
    ASSERT_TRUE(g->Apply(f.data(), gx.data(), gy.data()));
    for (int p = 0; p < n; ++p) {
      EXPECT_NEAR(gx[p], -1.5, 1e-10);
      EXPECT_NEAR(gy[p], 2.5, 1e-10);
    }
  }
}

GTEST_TEST(SplineGradientTest, EvaluateInterpolatesAndMatchesApply) {
  const Mesh mesh = Annulus(10, 36);
  auto g = SplineGradient::Build(mesh);
  ASSERT_TRUE(g.has_value()) << g.error();
  EXPECT_TRUE(g->periodic_cols());
  EXPECT_EQ(g->coefficient_count(), 12 * 36);
  const Field field = RadialWave(kKPolar, 0.0, 0.0);
  const int n = mesh.size();
  std::vector<double> f(n), gx(n), gy(n), c(g->coefficient_count());
  for (int p = 0; p < n; ++p) f[p] = field.f(mesh.panels[p].centroid.x(), mesh.panels[p].centroid.y());
  ASSERT_TRUE(g->Apply(f.data(), gx.data(), gy.data()));
  ASSERT_TRUE(g->Fit(f.data(), c.data()));
  for (int p = 0; p < n; ++p) {
    const double s = p / mesh.cols + 0.5, t = p % mesh.cols + 0.5;
    EXPECT_NEAR(g->Evaluate(c, s, t).value, f[p], 1e-12);
    const Vector2d x = g->Position(s, t);
    EXPECT_NEAR(x.x(), mesh.panels[p].centroid.x(), 1e-12);
    EXPECT_NEAR(x.y(), mesh.panels[p].centroid.y(), 1e-12);
    const Vector2d grad = g->Gradient(c, s, t);
    EXPECT_NEAR(grad.x(), gx[p], 1e-10);
    EXPECT_NEAR(grad.y(), gy[p], 1e-10);
  }
  // periodic in t: the same value one period on, and continuous across the seam
  EXPECT_NEAR(g->Evaluate(c, 3.3, 0.2).value, g->Evaluate(c, 3.3, 36.2).value, 1e-12);
  EXPECT_NEAR(g->Evaluate(c, 3.3, 1e-9).value, g->Evaluate(c, 3.3, 36 - 1e-9).value, 1e-7);
  // between centroids the spline follows the field (about 11 panels per wavelength here)
  const Vector2d mid = g->Position(4.0, 7.0);
  EXPECT_NEAR(g->Evaluate(c, 4.0, 7.0).value, field.f(mid.x(), mid.y()), 0.03);
  // the domain's corners map near the mesh's outer vertices: r(s = rows) = R
  EXPECT_NEAR(g->Position(10.0, 0.0).norm(), kR, 0.02);
}

GTEST_TEST(SplineGradientTest, SecondOrderConvergenceOnAnalyticWaves) {
  const std::vector<int> ppw = {10, 15, 20, 30, 40};
  std::printf("%-24s %-20s %6s %9s %9s %9s %9s %9s\n", "grid", "field", "ppw", "panels", "max err", "rms err",
              "boundary", "interior");
  for (const GridCase& gc : Cases()) {
    const int n_fields = static_cast<int>(gc.fields.size());
    std::vector<double> h;
    std::vector<std::vector<double>> e_max(n_fields), e_rms(n_fields);
    std::vector<std::vector<std::string>> lines(n_fields);
    for (int n : ppw) {
      const Mesh mesh = gc.make(n);
      h.push_back(MaxEdge(mesh));
      auto g = SplineGradient::Build(mesh);
      ASSERT_TRUE(g.has_value()) << g.error();
      for (int k = 0; k < n_fields; ++k) {
        const Field& field = gc.fields[k];
        const GradientError e = MeasureGradient(*g, mesh, field);
        e_max[k].push_back(e.max_rel);
        e_rms[k].push_back(e.rms_rel);
        char line[200];
        std::snprintf(line, sizeof line, "%-24s %-20s %6.1f %9d %8.3f%% %8.3f%% %8.3f%% %8.3f%%", gc.name, field.name,
                      gc.lambda / h.back(), mesh.size(), 100 * e.max_rel, 100 * e.rms_rel, 100 * e.boundary_rel,
                      100 * e.interior_rel);
        lines[k].push_back(line);
        if (n == 20) {  // measured 0.4-0.5 %
          EXPECT_LT(e.max_rel, 0.01) << gc.name << ", " << field.name << " at 20 panels per wavelength";
        }
      }
    }
    for (int k = 0; k < n_fields; ++k) {
      for (const std::string& line : lines[k]) std::printf("%s\n", line.c_str());
      const double order_max = ObservedOrder(h, e_max[k]), order_rms = ObservedOrder(h, e_rms[k]);
      std::printf("%-24s %-20s observed order: max %.2f, rms %.2f\n", gc.name, gc.fields[k].name, order_max, order_rms);
      EXPECT_GE(order_max, 1.8) << gc.name << ", " << gc.fields[k].name;
      EXPECT_GE(order_rms, 1.8) << gc.name << ", " << gc.fields[k].name;
    }
  }
}

GTEST_TEST(SplineGradientTest, CountersSeeAllocations) {
  // the counters below could not fail otherwise
  testing::AllocationCounter counter;
  const long ss0 = g_suitesparse_allocations.load(), m0 = g_malloc_allocations.load();
  auto g = SplineGradient::Build(UniformGrid(4));
  counter.Pause();
  ASSERT_TRUE(g.has_value());
  EXPECT_GT(counter.count(), 0);                         // std::vector in Build
  EXPECT_GT(g_suitesparse_allocations.load() - ss0, 0);  // UMFPACK's symbolic and numeric objects
  if (SHIPSIM_INTERPOSE_MALLOC) {
    EXPECT_GT(g_malloc_allocations.load() - m0, 0);
  }
  EXPECT_TRUE(g_hooks_installed);
}

// The separable solve (the deterministic mode's) is the same system's solution: its coefficients equal UMFPACK's to
// rounding on a periodic O-grid and a stretched non-periodic grid, its gradients of a bi-quadratic are exact, and it
// never calls SuiteSparse.
GTEST_TEST(SplineGradientTest, TheSeparableSolveIsUmfpacksToRounding) {
  for (const Mesh& mesh : {AnnulusPpw(10), StretchedGrid(6), Annulus(40, 96)}) {
    auto u = SplineGradient::Build(mesh);
    const long ss0 = g_suitesparse_allocations.load();
    auto k = SplineGradient::Build(mesh, SplineSolver::kSeparable);
    ASSERT_TRUE(u && k) << mesh.name;
    EXPECT_EQ(g_suitesparse_allocations.load() - ss0, 0) << "the separable build needs no UMFPACK";
    EXPECT_EQ(k->solver(), SplineSolver::kSeparable);
    const int n = mesh.size();
    std::vector<double> f(n), cu(u->coefficient_count()), ck(k->coefficient_count());
    for (int p = 0; p < n; ++p)
      f[p] = std::sin(0.7 * mesh.panels[p].centroid.x()) * std::cos(0.3 * mesh.panels[p].centroid.y()) + 0.1 * p;
    ASSERT_TRUE(u->Fit(f.data(), cu.data()));
    ASSERT_TRUE(k->Fit(f.data(), ck.data()));
    double worst = 0, scale = 0;
    for (size_t i = 0; i < cu.size(); ++i) {
      worst = std::max(worst, std::abs(cu[i] - ck[i]));
      scale = std::max(scale, std::abs(cu[i]));
    }
    std::printf("%s: %d coefficients, separable vs UMFPACK %.2g of %.2g\n", mesh.name.c_str(),
                k->coefficient_count(), worst, scale);
    EXPECT_LT(worst, 1e-11 * scale) << mesh.name;
  }
  // exactness, as the default solver's
  const Mesh mesh = MakeGrid(7, 9, false, [](double s, double t) { return Vector2d(0.2 + 3.5 * s, -1 + 2.7 * t); });
  auto g = SplineGradient::Build(mesh, SplineSolver::kSeparable);
  ASSERT_TRUE(g.has_value()) << g.error();
  const int n = mesh.size();
  std::vector<double> f(n), gx(n), gy(n);
  for (int p = 0; p < n; ++p) {
    const double x = mesh.panels[p].centroid.x(), y = mesh.panels[p].centroid.y();
    f[p] = 1 + 2 * x - 3 * y + 0.5 * x * x - x * y + 0.7 * y * y + x * x * y * y;
  }
  ASSERT_TRUE(g->Apply(f.data(), gx.data(), gy.data()));
  for (int p = 0; p < n; ++p) {
    const double x = mesh.panels[p].centroid.x(), y = mesh.panels[p].centroid.y();
    EXPECT_NEAR(gx[p], 2 + x - y + 2 * x * y * y, 1e-11 * (1 + std::abs(gx[p]))) << p;
    EXPECT_NEAR(gy[p], -3 - x + 1.4 * y + 2 * x * x * y, 1e-11 * (1 + std::abs(gy[p]))) << p;
  }
}

GTEST_TEST(SplineGradientTest, ApplyAllocatesNothing) {
  for (const auto& [mesh, solver] : {std::pair{UniformGrid(10), SplineSolver::kUmfpack},
                                     std::pair{AnnulusPpw(10), SplineSolver::kUmfpack},
                                     std::pair{AnnulusPpw(10), SplineSolver::kSeparable}}) {
    auto g = SplineGradient::Build(mesh, solver);
    ASSERT_TRUE(g.has_value()) << g.error();
    const int n = mesh.size();
    std::vector<double> f(n), gx(n), gy(n), c(g->coefficient_count());
    for (int p = 0; p < n; ++p) f[p] = std::sin(mesh.panels[p].centroid.x()) * mesh.panels[p].centroid.y();
    ASSERT_TRUE(g->Apply(f.data(), gx.data(), gy.data()));  // warm-up
    const long ss0 = g_suitesparse_allocations.load(), m0 = g_malloc_allocations.load();
    bool ok = true;
    {
      testing::AllocationCounter counter;
      for (int k = 0; k < 20; ++k) {
        f[k] += 0.1;
        ok = ok && g->Apply(f.data(), gx.data(), gy.data());
        ok = ok && g->ApplyParametric(f.data(), gx.data(), gy.data());
        ok = ok && g->Fit(f.data(), c.data());
        ok = ok && std::isfinite(g->Gradient(c, 1.7, 2.2).x());
      }
      EXPECT_EQ(counter.count(), 0) << "operator new";
    }
    EXPECT_TRUE(ok);
    EXPECT_EQ(g_suitesparse_allocations.load() - ss0, 0) << "SuiteSparse malloc";
    EXPECT_EQ(g_malloc_allocations.load() - m0, 0) << "malloc";
  }
  std::printf("malloc interposed: %s\n", SHIPSIM_INTERPOSE_MALLOC ? "yes" : "no (ASan build)");
}

GTEST_TEST(SplineGradientTest, ClearErrorsForUnusableMeshes) {
  Mesh unstructured = UniformGrid(3);
  unstructured.rows = 0;
  unstructured.name = "hull";
  auto e = SplineGradient::Build(unstructured);
  ASSERT_FALSE(e.has_value());
  EXPECT_NE(e.error().find("'hull'"), std::string::npos) << e.error();
  EXPECT_NE(e.error().find("not a structured grid"), std::string::npos) << e.error();

  Mesh mismatch = UniformGrid(3);
  mismatch.cols += 1;
  e = SplineGradient::Build(mismatch);
  ASSERT_FALSE(e.has_value());
  EXPECT_NE(e.error().find("panels"), std::string::npos) << e.error();

  e = SplineGradient::Build(MakeGrid(3, 8, false, [](double s, double t) { return Vector2d(s, t); }));
  ASSERT_FALSE(e.has_value());
  EXPECT_NE(e.error().find("at least 4 panels"), std::string::npos) << e.error();
  EXPECT_TRUE(SplineGradient::Build(Annulus(4, 3)).has_value());  // the smallest grids
  EXPECT_TRUE(SplineGradient::Build(MakeGrid(4, 4, false, [](double s, double t) { return Vector2d(s, t); })));

  Mesh no_centroids = UniformGrid(3);
  for (Panel& p : no_centroids.panels) p.centroid.setZero();
  e = SplineGradient::Build(no_centroids);
  ASSERT_FALSE(e.has_value());
  EXPECT_NE(e.error().find("degenerate mapping"), std::string::npos) << e.error();

  Mesh folded = MakeGrid(6, 6, false, [](double s, double t) { return Vector2d(s, t); });
  for (int j = 0; j < 6; ++j) folded.panels[3 * 6 + j].centroid.x() = -5;  // row 3 thrown back across the others
  e = SplineGradient::Build(folded);
  ASSERT_FALSE(e.has_value());
  EXPECT_TRUE(e.error().find("folds") != std::string::npos || e.error().find("degenerate") != std::string::npos)
      << e.error();

  Mesh nan_centroid = UniformGrid(3);
  nan_centroid.panels[5].centroid.y() = std::nan("");
  e = SplineGradient::Build(nan_centroid);
  ASSERT_FALSE(e.has_value());
  EXPECT_NE(e.error().find("non-finite"), std::string::npos) << e.error();
}

GTEST_TEST(SplineGradientTest, MovesAndMovedFromIsEmpty) {
  const Mesh mesh = Annulus(8, 24);
  auto built = SplineGradient::Build(mesh);
  ASSERT_TRUE(built.has_value()) << built.error();
  const int n = mesh.size();
  std::vector<double> f(n), gx(n), gy(n), gx2(n), gy2(n);
  for (int p = 0; p < n; ++p) f[p] = mesh.panels[p].centroid.x() * mesh.panels[p].centroid.y();
  ASSERT_TRUE(built->Apply(f.data(), gx.data(), gy.data()));

  SplineGradient a(std::move(*built));
  EXPECT_EQ(built->size(), 0);
  EXPECT_FALSE(built->Apply(f.data(), gx2.data(), gy2.data()));
  EXPECT_TRUE(std::isnan(built->Position(1, 1).x()));
  ASSERT_TRUE(a.Apply(f.data(), gx2.data(), gy2.data()));
  EXPECT_EQ(gx, gx2);
  EXPECT_EQ(gy, gy2);

  auto other = SplineGradient::Build(UniformGrid(3));
  ASSERT_TRUE(other.has_value());
  SplineGradient b = std::move(*other);
  b = std::move(a);  // frees b's own factorisation (ASan would see a leak otherwise)
  EXPECT_EQ(a.size(), 0);
  EXPECT_EQ(b.size(), n);
  std::fill(gx2.begin(), gx2.end(), 0.0);
  ASSERT_TRUE(b.Apply(f.data(), gx2.data(), gy2.data()));
  EXPECT_EQ(gx, gx2);
  static_assert(!std::is_copy_constructible_v<SplineGradient> && !std::is_copy_assignable_v<SplineGradient>);
  static_assert(std::is_nothrow_move_constructible_v<SplineGradient> &&
                std::is_nothrow_move_assignable_v<SplineGradient>);
}

GTEST_TEST(SplineGradientTest, ApplyCost) {
  // information only: the cost of Apply per panel (no pass/fail on time)
  using Clock = std::chrono::steady_clock;
  std::printf("%-28s %8s %10s %10s %10s %12s %10s\n", "grid", "panels", "unknowns", "nnz(A)", "nnz(LU)", "build ms",
              "ns/panel");
  struct Size {
    const char* name;
    Mesh mesh;
  };
  const std::vector<Size> sizes = {{"rectangle 60 x 40", UniformGrid(20)},
                                   {"rectangle 120 x 80", UniformGrid(40)},
                                   {"O-grid 37 x 189 (20 ppw)", AnnulusPpw(20)},
                                   {"O-grid 40 x 400", Annulus(40, 400)}};
  for (const Size& sz : sizes) {
    const auto t0 = Clock::now();
    auto g = SplineGradient::Build(sz.mesh);
    const double build_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    ASSERT_TRUE(g.has_value()) << g.error();
    const int n = sz.mesh.size();
    std::vector<double> f(n), gx(n), gy(n);
    for (int p = 0; p < n; ++p) f[p] = std::cos(sz.mesh.panels[p].centroid.x());
    const int reps = std::max(3, 1000000 / n);
    ASSERT_TRUE(g->Apply(f.data(), gx.data(), gy.data()));
    const auto t1 = Clock::now();
    for (int k = 0; k < reps; ++k) g->Apply(f.data(), gx.data(), gy.data());
    const double ns = std::chrono::duration<double, std::nano>(Clock::now() - t1).count() / reps / n;
    std::printf("%-28s %8d %10d %10ld %10ld %12.1f %10.1f\n", sz.name, n, g->coefficient_count(), g->matrix_nonzeros(),
                g->factor_nonzeros(), build_ms, ns);
  }
}

}  // namespace
}  // namespace shipsim::panel

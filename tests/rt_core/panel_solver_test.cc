// The Rankine panel solver's building blocks: influence coefficients against brute-force quadrature,
// the discrete Green identity on closed and on free-surface geometries against known harmonic functions, the time
// stepper's stability check, determinism and the no-allocation rule for Step().
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "rt_core/panel/bvp.h"
#include "rt_core/panel/influence.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/time_domain.h"
#include "tests/rt_core/counting_allocator.h"

namespace shipsim::panel {
namespace {
constexpr double kPi = std::numbers::pi;

Mesh OnePanel(const std::vector<Eigen::Vector3d>& v) {
  Mesh m;
  m.vertices = v;
  Panel p;
  p.v = {0, 1, 2, v.size() == 3 ? 2 : 3};
  m.panels.push_back(p);
  ComputePanelGeometry(m);
  return m;
}

// Midpoint rule on an n x n bilinear subdivision of the (planar) panel.
Influence Quadrature(const Mesh& m, const Eigen::Vector3d& x, int n) {
  const Panel& p = m.panels[0];
  const Eigen::Vector3d a = m.vertices[p.v[0]], b = m.vertices[p.v[1]], c = m.vertices[p.v[2]],
                        d = m.vertices[p.v[3]];
  Influence out;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = (i + 0.5) / n, w = (j + 0.5) / n;
      const Eigen::Vector3d xu = (1 - u) * (1 - w) * a + u * (1 - w) * b + u * w * c + (1 - u) * w * d;
      const Eigen::Vector3d su = (1 - w) * (b - a) + w * (c - d), sw = (1 - u) * (d - a) + u * (c - b);
      const double da = su.cross(sw).norm() / (n * n);
      const Eigen::Vector3d r = x - xu;
      const double rn = r.norm();
      out.source += da / rn;
      out.dipole += da * p.normal.dot(r) / (rn * rn * rn);
    }
  return out;
}

GTEST_TEST(PanelInfluenceTest, ExactMatchesQuadratureNearAPanel) {
  const Mesh quad = OnePanel({{0, 0, 0}, {1.0, 0.1, 0}, {0.9, 0.8, 0}, {-0.1, 0.7, 0}});
  const Mesh tri = OnePanel({{0, 0, 0}, {1.0, 0, 0}, {0.3, 0.9, 0}});
  for (const Mesh* m : {&quad, &tri}) {
    ASSERT_NEAR(m->panels[0].normal.z(), 1.0, 1e-12);
    for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.4, 0.3, 0.5), Eigen::Vector3d(0.4, 0.3, -0.2),
                                    Eigen::Vector3d(2.0, -1.0, 0.3), Eigen::Vector3d(1.6, 0.4, 0.0),
                                    Eigen::Vector3d(-0.5, 2.0, -1.5)}) {
      const Influence e = PanelInfluenceExact(*m, m->panels[0], x);
      const Influence q = Quadrature(*m, x, 400);
      EXPECT_NEAR(e.source, q.source, 2e-4 * std::abs(q.source) + 1e-7) << x.transpose();
      EXPECT_NEAR(e.dipole, q.dipole, 2e-3 * std::abs(q.dipole) + 1e-6) << x.transpose();
    }
  }
}

GTEST_TEST(PanelInfluenceTest, SelfInfluenceOfASquare) {
  // int_square dS / r at the centre of a unit square: 4 ln(1 + sqrt 2) (closed form)
  const Mesh sq = OnePanel({{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}});
  const Influence e = PanelInfluenceExact(sq, sq.panels[0], Eigen::Vector3d::Zero());
  EXPECT_NEAR(e.source, 4.0 * std::log(1.0 + std::sqrt(2.0)), 1e-12);
  EXPECT_EQ(e.dipole, 0.0);
  // just above and below: the solid angle tends to +-2 pi
  EXPECT_NEAR(PanelInfluenceExact(sq, sq.panels[0], {0, 0, 1e-9}).dipole, 2 * kPi, 1e-6);
  EXPECT_NEAR(PanelInfluenceExact(sq, sq.panels[0], {0, 0, -1e-9}).dipole, -2 * kPi, 1e-6);
}

GTEST_TEST(PanelInfluenceTest, MultipoleConvergesToExactFarAway) {
  const Mesh quad = OnePanel({{0, 0, 0}, {1.0, 0.1, 0.0}, {0.9, 0.8, 0.0}, {-0.1, 0.7, 0.0}});
  const Panel& p = quad.panels[0];
  double prev_err = 1;
  for (double ratio : {2.0, 4.0, 8.0}) {
    const Eigen::Vector3d x = p.centroid + ratio * p.diameter_m * Eigen::Vector3d(0.6, -0.48, 0.64);
    const Influence e = PanelInfluenceExact(quad, p, x), f = PanelInfluenceMultipole(p, x);
    const double err = std::abs(f.source - e.source) / e.source;
    EXPECT_LT(std::abs(f.dipole - e.dipole), 3e-3 * std::abs(e.dipole) / (ratio * ratio)) << ratio;
    EXPECT_LT(err, prev_err);
    prev_err = err;
  }
  EXPECT_LT(prev_err, 1e-5);  // at 8 diameters: the O((d/R)^3..4) remainder
}

// Closed box, normals out: the solid angles of all panels seen from an inside point sum to -4 pi (the point is on
// the back side of every panel), from an outside point to 0.
GTEST_TEST(PanelInfluenceTest, SolidAnglesOfAClosedSurface) {
  Mesh box = MakeBox(2.0, 1.0, 0.8, 6, 4, 3);
  // close the top (z = 0) with a lid: reuse the box's own waterplane by mirroring it as a second box upside down
  Mesh lid = MakeBox(2.0, 1.0, 0.8, 6, 4, 3);
  for (auto& v : lid.vertices) v.z() = -v.z();
  for (auto& p : lid.panels) std::swap(p.v[1], p.v[3]);
  ComputePanelGeometry(lid);
  const std::pair<Eigen::Vector3d, double> cases[] = {
      {{0.2, 0.1, -0.3}, -4 * kPi}, {{0.3, -0.2, 0.5}, -4 * kPi}, {{1.7, 0.3, -0.2}, 0.0}, {{9, 4, -3}, 0.0}};
  for (const auto& [x, expected] : cases) {
    double sum = 0;
    double sum_far = 0;  // with the multipole expansion beyond 4 diameters
    for (const auto& p : box.panels) sum += PanelInfluenceExact(box, p, x).dipole;
    for (const auto& p : lid.panels) sum += PanelInfluenceExact(lid, p, x).dipole;
    for (const auto& p : box.panels) sum_far += PanelInfluence(box, p, x, 4.0).dipole;
    for (const auto& p : lid.panels) sum_far += PanelInfluence(lid, p, x, 4.0).dipole;
    EXPECT_NEAR(sum, expected, 1e-10) << x.transpose();
    EXPECT_NEAR(sum_far, expected, 1e-4) << x.transpose();
  }
}

}  // namespace
}  // namespace shipsim::panel

namespace shipsim::panel {
namespace {

// A dipole above the free surface, phi = (z - z0) / |x - x0|^3, is harmonic in the fluid (z < 0) and decays like
// 1/r^2, so the unpanelled closure far away costs O((a/R)^2). Given phin on the hemisphere and phi on the free
// surface, the discrete Green identity must return phi on the body and phi_z on the free surface.
struct FieldErrors {
  double body = 0, fs = 0, waterline_ring = 0;
};

FieldErrors HarmonicFieldErrors(int n_azimuth, int n_polar, double fs_panel_m, SolveMode mode) {
  const Mesh body = MakeHemisphere(1.0, n_azimuth, n_polar);
  FreeSurfaceSpec spec;
  spec.outer_distance_m = 19.0;
  spec.max_panel_m = fs_panel_m;
  spec.beach_width_m = 2.0;
  const Mesh fs = MakeFreeSurface(body, spec);
  const Eigen::Vector3d x0(0.2, 0.1, 0.6);
  auto phi = [&](const Eigen::Vector3d& x) { return (x.z() - x0.z()) / std::pow((x - x0).norm(), 3); };
  auto grad = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector3d d = x - x0;
    const double r = d.norm();
    return Eigen::Vector3d(Eigen::Vector3d::UnitZ() / std::pow(r, 3) - 3 * d.z() * d / std::pow(r, 5));
  };
  BoundarySystemOptions o;
  o.mode = mode;
  auto sys = BoundarySystem::Build(body, fs, o);
  EXPECT_TRUE(sys.has_value()) << sys.error();
  const int nb = body.size(), nf = fs.size();
  Eigen::MatrixXd known(nb + nf, 1), unknown(nb + nf, 1);
  for (int i = 0; i < nb; ++i) known(i) = grad(body.panels[i].centroid).dot(body.panels[i].normal);
  for (int i = 0; i < nf; ++i) known(nb + i) = phi(fs.panels[i].centroid);
  sys->Solve(known, unknown);
  double e_body = 0, n_body = 0, e_fs = 0, n_fs = 0, e_wl = 0, n_wl = 0;
  for (int i = 0; i < nb; ++i) {
    const double ex = phi(body.panels[i].centroid);
    e_body += std::pow(unknown(i) - ex, 2) * body.panels[i].area_m2;
    n_body += ex * ex * body.panels[i].area_m2;
  }
  for (int i = 0; i < nf; ++i) {
    // the inner part: near the unpanelled closure (the outer edge) the identity misses its O(1/R^2) contribution
    if (fs.panels[i].centroid.head<2>().norm() > 8.0) continue;
    const double ex = grad(fs.panels[i].centroid).z();
    const double e = std::pow(unknown(nb + i) - ex, 2) * fs.panels[i].area_m2, n = ex * ex * fs.panels[i].area_m2;
    // the ring touching the body: constant panels at the body/free-surface corner converge slowly there
    (i < fs.cols ? e_wl : e_fs) += e;
    (i < fs.cols ? n_wl : n_fs) += n;
  }
  return {std::sqrt(e_body / n_body), std::sqrt(e_fs / n_fs), std::sqrt(e_wl / n_wl)};
}

// A dipole above the free surface, phi = (z - z0) / |x - x0|^3, is harmonic in the fluid (z < 0) and decays like
// 1/r^2, so the unpanelled closure far away costs O((a/R)^2). Given phin on the hemisphere and phi on the free
// surface, the discrete Green identity must return phi on the body and phi_z on the free surface, better on a
// finer mesh.
GTEST_TEST(BoundarySystemTest, ReproducesAHarmonicFieldOnBodyAndFreeSurface) {
  for (SolveMode mode : {SolveMode::kLu, SolveMode::kOperator}) {
    const FieldErrors coarse = HarmonicFieldErrors(16, 6, 1.0, mode), fine = HarmonicFieldErrors(32, 12, 0.5, mode);
    std::printf("rms error phi body %.4f -> %.4f, phi_z free surface %.4f -> %.4f, on the waterline ring %.4f -> "
                "%.4f\n", coarse.body, fine.body, coarse.fs, fine.fs, coarse.waterline_ring, fine.waterline_ring);
    EXPECT_LT(fine.body, 0.7 * coarse.body);
    EXPECT_LT(fine.fs, 0.7 * coarse.fs);
    EXPECT_LT(fine.body, 0.02);
    EXPECT_LT(fine.fs, 0.03);
    EXPECT_LT(fine.waterline_ring, 0.15);  // measured 0.12-0.13 on both meshes: the corner, see docs/seakeeping.md
  }
}

GTEST_TEST(BoundarySystemTest, LuAndOperatorModesAgree) {
  const Mesh body = MakeHemisphere(1.0, 16, 6);
  FreeSurfaceSpec spec;
  spec.outer_distance_m = 6.0;
  spec.max_panel_m = 0.6;
  spec.beach_width_m = 2.0;
  const Mesh fs = MakeFreeSurface(body, spec);
  BoundarySystemOptions lu_o, op_o;
  lu_o.mode = SolveMode::kLu;
  auto a = BoundarySystem::Build(body, fs, lu_o), b = BoundarySystem::Build(body, fs, op_o);
  ASSERT_TRUE(a && b);
  const Eigen::MatrixXd k = Eigen::MatrixXd::Random(a->size(), 3);
  Eigen::MatrixXd xa(a->size(), 3), xb(a->size(), 3);
  a->Solve(k, xa);
  b->Solve(k, xb);
  EXPECT_LT((xa - xb).norm(), 1e-10 * xa.norm());
}

struct Problem {
  Mesh body, fs;
  TimeDomainOptions o;
};

Problem SmallHemisphere() {
  Problem s;
  s.body = MakeHemisphere(1.0, 16, 6);
  FreeSurfaceSpec spec;
  spec.outer_distance_m = 8.0;
  spec.max_panel_m = 0.5;
  spec.beach_width_m = 3.0;
  s.fs = MakeFreeSurface(s.body, spec);
  s.o.dt_s = 2 * kPi / std::sqrt(9.81) / 40;  // ka = 1, 40 steps per period
  s.o.beach_nu_max_1ps = std::sqrt(9.81);
  return s;
}

GTEST_TEST(RankineTimeDomainTest, RejectsAnUnstableTimeStep) {
  Problem s = SmallHemisphere();
  s.o.dt_s = 1.0;
  auto sys = BoundarySystem::Build(s.body, s.fs);
  ASSERT_TRUE(sys);
  auto td = RankineTimeDomain::Create(s.body, s.fs, std::move(*sys), s.o);
  ASSERT_FALSE(td.has_value());
  EXPECT_NE(td.error().find("stability limit"), std::string::npos) << td.error();
  EXPECT_NE(td.error().find("smallest free-surface panel"), std::string::npos) << td.error();
}

std::vector<double> HeaveForces(const Problem& s, int steps) {
  auto sys = BoundarySystem::Build(s.body, s.fs);
  auto td = RankineTimeDomain::Create(s.body, s.fs, std::move(*sys), s.o);
  PrescribedMotion m;
  m.mode = 2;
  m.amplitude = 0.01;
  m.omega_radps = std::sqrt(9.81);
  m.ramp_s = 2 * kPi / m.omega_radps;
  EXPECT_TRUE(td->SetPrescribedMotion(m).has_value());
  std::vector<double> f;
  for (int k = 0; k < steps; ++k) {
    td->Step();
    f.push_back(td->disturbance_force()(2));
    // heave of an axisymmetric body: no surge, sway, roll, pitch or yaw force beyond rounding
    const double tol = 1e-8 * std::abs(td->disturbance_force()(2)) + 1e-9;
    EXPECT_NEAR(td->disturbance_force()(0), 0.0, tol);
    EXPECT_NEAR(td->disturbance_force()(1), 0.0, tol);
  }
  return f;
}

GTEST_TEST(RankineTimeDomainTest, BitIdenticalRepeats) {
  const Problem s = SmallHemisphere();
  const auto a = HeaveForces(s, 80), b = HeaveForces(s, 80);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << k;
}

GTEST_TEST(RankineTimeDomainTest, InfiniteFrequencyAddedMassOfTheHemisphere) {
  // Hulme (1982) / panel_method_reference.md 1a: heave A'(inf) = 0.5 [U, classical], surge A'(inf) = 0.2732
  const Problem s = SmallHemisphere();
  auto sys = BoundarySystem::Build(s.body, s.fs);
  auto td = RankineTimeDomain::Create(s.body, s.fs, std::move(*sys), s.o);
  ASSERT_TRUE(td);
  const double rho_v = 1025.0 * 2.0 / 3.0 * kPi;
  const Matrix6d& a = td->infinite_frequency_added_mass();
  EXPECT_NEAR(a(2, 2) / rho_v, 0.5, 0.03);
  EXPECT_NEAR(a(0, 0) / rho_v, 0.2732, 0.02);
  EXPECT_NEAR(a(0, 0), a(1, 1), 0.02 * a(0, 0));
  EXPECT_LT((a - a.transpose()).norm(), 0.02 * a.norm());  // symmetric to discretisation error
}

GTEST_TEST(RankineTimeDomainTest, StepAllocatesNothing) {
  for (SolveMode mode : {SolveMode::kOperator, SolveMode::kLu}) {
    const Problem s = SmallHemisphere();
    BoundarySystemOptions bo;
    bo.mode = mode;
    auto sys = BoundarySystem::Build(s.body, s.fs, bo);
    auto td = RankineTimeDomain::Create(s.body, s.fs, std::move(*sys), s.o);
    ASSERT_TRUE(td);
    td->SetIncidentWave({0.1, std::sqrt(9.81), kPi, 0.0, 3.0});
    FreeMotion fm;
    fm.mass.diagonal() << 2100, 2100, 2100, 500, 500, 500;
    fm.restoring(2, 2) = 1025 * 9.81 * kPi;
    ASSERT_TRUE(td->SetFreeMotion(fm).has_value());
    td->Step();  // warm-up (BLAS buffers)
    testing::AllocationCounter counter;
    for (int k = 0; k < 50; ++k) td->Step();
    EXPECT_EQ(counter.count(), 0);
    EXPECT_GT(std::abs(td->position()(2)), 0.0);  // the wave moved the body: the loop did work
  }
}

GTEST_TEST(RankineTimeDomainTest, MotionSettersRejectBadInputAndRestartCleanly) {
  const Problem s = SmallHemisphere();
  auto sys = BoundarySystem::Build(s.body, s.fs);
  auto td = RankineTimeDomain::Create(s.body, s.fs, std::move(*sys), s.o);
  ASSERT_TRUE(td);
  PrescribedMotion bad;
  bad.mode = 6;
  EXPECT_FALSE(td->SetPrescribedMotion(bad).has_value());
  FreeMotion none;
  none.free = {false, false, false, false, false, false};
  EXPECT_FALSE(td->SetFreeMotion(none).has_value());
  FreeMotion yaw;  // a free yaw without inertia: M + A_inf singular there (A_inf_66 of a hemisphere is ~0)
  yaw.free = {false, false, false, false, false, true};
  auto e = td->SetFreeMotion(yaw);
  ASSERT_FALSE(e.has_value());
  EXPECT_NE(e.error().find("yaw"), std::string::npos) << e.error();
  // a free heave set after some steps starts from its own initial velocity, as one set at t = 0 does
  FreeMotion heave;
  heave.mass.diagonal() << 2100, 2100, 2100, 500, 500, 500;
  heave.restoring(2, 2) = 1025 * 9.81 * kPi;
  heave.free = {false, false, true, false, false, false};
  heave.initial_velocity(2) = 0.1;
  for (int k = 0; k < 5; ++k) td->Step();
  ASSERT_TRUE(td->SetFreeMotion(heave).has_value());
  const double z0 = td->position()(2);
  td->Step();
  EXPECT_NEAR(td->position()(2) - z0, 0.1 * s.o.dt_s, 0.2 * 0.1 * s.o.dt_s);
}

}  // namespace
}  // namespace shipsim::panel

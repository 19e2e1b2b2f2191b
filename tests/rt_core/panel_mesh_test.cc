// Panel meshes (rt_core/panel/mesh.h): panel geometry, the generators' analytic hydrostatics, the smooth bodies' exact
// hydrostatics (rt_core/panel/analytic_hydrostatics.h), the S-175 hull from its ShipX offsets (config/hull_offsets.h)
// against ShipX's own hydrostatics, quality checks, and the .mgf reader and the ship file's
// `hull_geometry:` section.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "config/config.h"
#include "config/hull_offsets.h"
#include "rt_core/panel/analytic_hydrostatics.h"
#include "rt_core/panel/mesh.h"
#include "tests/config/test_util.h"
#include "tests/support/source_dir.h"

namespace shipsim::panel {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81;

const std::string kMgf = shipsim_test::SourcePath("config/hulls/s175_shipx_geometry.mgf");
const std::string kS175Ship = shipsim_test::SourcePath("config/ships/s175.yaml");

// Reverses a panel's vertex order (its normal then points the other way).
void Flip(Mesh& m, int panel) {
  auto& v = m.panels[panel].v;
  v = v[3] == v[2] ? std::array<int, 4>{v[2], v[1], v[0], v[0]} : std::array<int, 4>{v[3], v[2], v[1], v[0]};
  ComputePanelGeometry(m);
}

void ExpectClean(const Mesh& m, double max_aspect = 10.0) {
  const MeshQuality q = CheckQuality(m, max_aspect);
  EXPECT_EQ(q.inward_normals, 0) << m.name;
  EXPECT_TRUE(q.closed_waterline) << m.name;
  EXPECT_GT(q.min_area_m2, 0) << m.name;
  std::string all;
  for (const auto& p : q.problems) all += p + "\n";
  EXPECT_TRUE(q.problems.empty()) << m.name << ":\n" << all;
}

// ---- panel geometry ------------------------------------------------------------------------------------------------

TEST(PanelGeometry, RectangleAndTriangleExact) {
  Mesh m;
  m.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  m.panels.resize(2);
  m.panels[0].v = {0, 1, 2, 3};
  m.panels[1].v = {0, 1, 2, 2};
  ComputePanelGeometry(m);
  const Panel& r = m.panels[0];
  EXPECT_NEAR(r.area_m2, 2.0, 1e-14);
  EXPECT_TRUE(r.normal.isApprox(Vector3d::UnitZ()));
  EXPECT_TRUE(r.centroid.isApprox(Vector3d(1, 0.5, 0)));
  EXPECT_NEAR(r.diameter_m, std::sqrt(5.0), 1e-14);
  // int (x - cx)^2 dA = b h^3 / 12 about each axis: 2^3 * 1 / 12 and 2 * 1 / 12
  EXPECT_NEAR(r.second_moment(0, 0), 8.0 / 12, 1e-14);
  EXPECT_NEAR(r.second_moment(1, 1), 2.0 / 12, 1e-14);
  EXPECT_NEAR(r.second_moment(0, 1), 0.0, 1e-14);
  EXPECT_NEAR(r.second_moment(2, 2), 0.0, 1e-14);
  const Panel& t = m.panels[1];  // right triangle, legs 2 and 1
  EXPECT_NEAR(t.area_m2, 1.0, 1e-14);
  EXPECT_TRUE(t.centroid.isApprox(Vector3d(4.0 / 3, 1.0 / 3, 0)));
  // about the centroid: b h^3 / 36 with b = 1, h = 2 for x; b = 2, h = 1 for y; product -b^2 h^2 / 72 for this one
  EXPECT_NEAR(t.second_moment(0, 0), 8.0 / 36, 1e-14);
  EXPECT_NEAR(t.second_moment(1, 1), 2.0 / 36, 1e-14);
  EXPECT_NEAR(t.second_moment(0, 1), 4.0 / 72, 1e-14);
}

TEST(PanelGeometry, NonPlanarQuadProjectedOnMeanPlane) {
  Mesh m;
  const double h = 0.1;  // alternate corners up and down: the mean plane is z = 0
  m.vertices = {{0, 0, h}, {1, 0, -h}, {1, 1, h}, {0, 1, -h}};
  m.panels.resize(1);
  m.panels[0].v = {0, 1, 2, 3};
  ComputePanelGeometry(m);
  EXPECT_TRUE(m.panels[0].normal.isApprox(Vector3d::UnitZ()));
  EXPECT_NEAR(m.panels[0].area_m2, 1.0, 1e-14);
  EXPECT_TRUE(m.panels[0].centroid.isApprox(Vector3d(0.5, 0.5, 0)));
  EXPECT_NEAR(CheckQuality(m).max_non_planarity, h / std::sqrt(2.0), 1e-12);  // over the diagonal
}

// ---- analytic bodies -----------------------------------------------------------------------------------------------

TEST(Hemisphere, HydrostaticsConvergeToTheSphere) {
  const double a = 2.0;
  const double v_exact = 2.0 / 3.0 * kPi * a * a * a;
  double previous = 1;
  for (int n : {1, 2, 4}) {
    const Mesh m = MakeHemisphere(a, 16 * n, 4 * n);
    EXPECT_EQ(m.rows, 4 * n);
    EXPECT_EQ(m.cols, 16 * n);
    EXPECT_TRUE(m.periodic_cols);
    EXPECT_EQ(m.size(), m.rows * m.cols);
    for (int j = 0; j < m.cols; ++j) EXPECT_EQ(m.vertices[j].z(), 0.0);  // waterline vertices first
    const Hydrostatics h = ComputeHydrostatics(m, kRho, kG, 0.0);
    const double err = std::abs(h.volume_m3 / v_exact - 1);
    EXPECT_LT(err, previous / 3.5) << n;  // second order: about 4x per halving
    previous = err;
    if (n == 4) {
      EXPECT_LT(err, 5e-3);  // the inscribed polyhedron: 0.40 % small at 64 x 16
      EXPECT_NEAR(h.centre_of_buoyancy_m.z(), -3 * a / 8, 2e-3 * a);
      EXPECT_NEAR(h.waterplane_area_m2, kPi * a * a, 2e-3 * kPi * a * a);
      EXPECT_NEAR(h.bm_t_m, 3 * a / 8, 3e-3 * a);  // I = pi a^4 / 4 over V: the metacentre is the centre
      EXPECT_NEAR(h.gm_t_m, 0.0, 3e-3 * a);
      EXPECT_NEAR(h.centre_of_buoyancy_m.x(), 0.0, 1e-12);
      EXPECT_NEAR(h.lcf_m, 0.0, 1e-12);
    }
  }
}

TEST(Box, HydrostaticsExact) {
  const double l = 10, b = 4, t = 2;
  const Mesh m = MakeBox(l, b, t, 5, 3, 2);
  EXPECT_EQ(m.rows, 2);
  EXPECT_EQ(m.cols, 2 * (5 + 3));
  EXPECT_EQ(m.size(), m.rows * m.cols + 5 * 3);
  const double zg = 0.5;
  const Hydrostatics h = ComputeHydrostatics(m, kRho, kG, zg);
  const double v = l * b * t;
  EXPECT_NEAR(h.volume_m3, v, 1e-12 * v);
  EXPECT_NEAR(h.centre_of_buoyancy_m.z(), -t / 2, 1e-12);
  EXPECT_NEAR(h.centre_of_buoyancy_m.x(), 0, 1e-12);
  EXPECT_NEAR(h.waterplane_area_m2, l * b, 1e-12);
  EXPECT_NEAR(h.lcf_m, 0, 1e-12);
  EXPECT_NEAR(h.bm_t_m, b * b / (12 * t), 1e-12);
  EXPECT_NEAR(h.bm_l_m, l * l / (12 * t), 1e-12);
  EXPECT_NEAR(h.c33, kRho * kG * l * b, 1e-6);
  EXPECT_NEAR(h.c35, 0, 1e-6);
  EXPECT_NEAR(h.c44, kRho * kG * (l * b * b * b / 12 + v * (-t / 2 - zg)), 1e-4);
  EXPECT_NEAR(h.c55, kRho * kG * (b * l * l * l / 12 + v * (-t / 2 - zg)), 1e-4);
  EXPECT_NEAR(h.gm_t_m, -t / 2 + b * b / (12 * t) - zg, 1e-12);
  EXPECT_NEAR(h.c44, kRho * kG * v * h.gm_t_m, 1e-4);
  ExpectClean(m);
}

TEST(Box, OffCentreWaterplaneGivesC35) {
  Mesh m = MakeBox(10, 4, 2, 5, 3, 2);
  for (auto& v : m.vertices) v.x() += 3;  // centre 3 m fwd: bow-down pitch immerses more than it lifts: C35 < 0
  ComputePanelGeometry(m);
  const Hydrostatics h = ComputeHydrostatics(m, kRho, kG, 0);
  EXPECT_NEAR(h.lcf_m, 3, 1e-12);
  EXPECT_NEAR(h.c35, -kRho * kG * 40 * 3, 1e-6);
  EXPECT_NEAR(h.c55, kRho * kG * (4 * 1000.0 / 12 + 40 * 9 + 80 * (-1.0)), 1e-4);
  EXPECT_NEAR(h.bm_l_m, 100.0 / 24, 1e-12);  // about the centre of flotation, not the origin
}

TEST(VerticalCylinder, VolumeIsTheInscribedPolygonPrism) {
  const double a = 1.5, t = 3;
  const int n = 48;
  const Mesh m = MakeVerticalCylinder(a, t, n, 6, 4);
  EXPECT_EQ(m.size(), n * 6 + n * 4);
  const Hydrostatics h = ComputeHydrostatics(m, kRho, kG, 0);
  const double polygon = 0.5 * n * a * a * std::sin(2 * kPi / n);
  EXPECT_NEAR(h.volume_m3, polygon * t, 1e-10);
  EXPECT_NEAR(h.volume_m3, kPi * a * a * t, 3e-3 * kPi * a * a * t);
  EXPECT_NEAR(h.centre_of_buoyancy_m.z(), -t / 2, 1e-12);
  EXPECT_NEAR(h.waterplane_area_m2, polygon, 1e-12);
  ExpectClean(m);
}

double WigleyCb(const WigleyForm& f, int nl, int nd) {
  const Mesh m = MakeWigley(f, nl, nd);
  return ComputeHydrostatics(m, kRho, kG, 0).volume_m3 / (f.length_m * f.beam_m * f.draft_m);
}

TEST(Wigley, BlockCoefficientsConverge) {
  // panel_method_reference.md 1c: Cb = 4/9 for the classical Wigley, 0.5607 for Wigley I (c = 0.2, 0, 1). The
  // exact value of the latter: (1/2)[(2/3)(2 - 0.8 (2/3) - 0.2 (2/5)) + (1/3 - 1/11)(256/315)] = 0.56073.
  WigleyForm classical;
  classical.c1 = classical.c2 = classical.c3 = 0;
  const WigleyForm wigley1;  // the defaults are Wigley I
  const double cb1 = 0.5 * ((2.0 / 3) * (2 - 0.8 * 2 / 3 - 0.2 * 0.4) + (1.0 / 3 - 1.0 / 11) * 256 / 315);
  EXPECT_NEAR(cb1, 0.5607, 1e-4);
  for (const auto& [form, cb] : {std::pair{classical, 4.0 / 9}, std::pair{wigley1, cb1}}) {
    const double coarse = std::abs(WigleyCb(form, 20, 5) - cb);
    const double fine = std::abs(WigleyCb(form, 40, 10) - cb);
    const double finer = std::abs(WigleyCb(form, 80, 20) - cb);
    EXPECT_LT(fine, coarse / 3.5);
    EXPECT_LT(finer, fine / 3.5);
    EXPECT_LT(finer, 2e-3 * cb);
  }
  const Mesh m = MakeWigley(wigley1, 40, 10);
  EXPECT_TRUE(m.periodic_cols);  // sharp ends: the two sides meet on the stem and the stern post
  EXPECT_EQ(m.size(), m.rows * m.cols);
  EXPECT_EQ(WaterlineLoop(m).size(), 80u);
  ExpectClean(m);
}

// ---- the smooth bodies' exact hydrostatics --------------------------------------------------------------------------

// Hemisphere of radius a: V = (1/2)(4/3) pi a^3 = (2/3) pi a^3; the waterplane is a great circle, A_w = pi a^2;
// V z_B = -int_0^a z pi (a^2 - z^2) dz = -pi a^4 / 4, so z_B = -3a/8; I_T = I_L = pi a^4 / 4, so BM = I / V = 3a/8.
// KB + BM = (a - 3a/8) + 3a/8 = a: the metacentre is the sphere's centre, and GM = 0 with G there.
TEST(AnalyticHydrostatics, Hemisphere) {
  const double a = 2.0;
  const AnalyticHydrostatics e = HemisphereHydrostatics(a);
  EXPECT_NEAR(e.volume_m3, 2.0 / 3.0 * kPi * 8, 1e-12);
  EXPECT_NEAR(e.waterplane_area_m2, kPi * 4, 1e-12);
  EXPECT_NEAR(e.centre_of_buoyancy_z_m, -0.75, 1e-15);
  ASSERT_TRUE(e.bm_t_m && e.bm_l_m);
  EXPECT_NEAR(*e.bm_t_m, 0.75, 1e-15);
  EXPECT_NEAR(*e.bm_l_m, 0.75, 1e-15);
  EXPECT_NEAR(MetacentricHeight(a, e.centre_of_buoyancy_z_m, *e.bm_t_m, a), 0.0, 1e-15);
  // the mesh inscribes the sphere: it comes close from below
  const Hydrostatics h = ComputeHydrostatics(MakeHemisphere(a, 64, 16), kRho, kG, 0.0);
  EXPECT_LT(h.volume_m3, e.volume_m3);
  EXPECT_GT(h.volume_m3, 0.995 * e.volume_m3);
  EXPECT_NEAR(h.centre_of_buoyancy_m.z(), e.centre_of_buoyancy_z_m, 2e-3 * a);
  EXPECT_NEAR(h.bm_t_m, *e.bm_t_m, 3e-3 * a);
}

// Vertical cylinder, radius a, draft T: V = pi a^2 T, A_w = pi a^2, z_B = -T/2 (a prism);
// I_T = I_L = pi a^4 / 4, so BM = a^2 / (4T). With a = 1.5, T = 3: V = 6.75 pi, BM = 0.1875 m.
TEST(AnalyticHydrostatics, VerticalCylinder) {
  const double a = 1.5, t = 3;
  const AnalyticHydrostatics e = VerticalCylinderHydrostatics(a, t);
  EXPECT_NEAR(e.volume_m3, 6.75 * kPi, 1e-12);
  EXPECT_NEAR(e.waterplane_area_m2, 2.25 * kPi, 1e-12);
  EXPECT_NEAR(e.centre_of_buoyancy_z_m, -1.5, 1e-15);
  ASSERT_TRUE(e.bm_t_m && e.bm_l_m);
  EXPECT_NEAR(*e.bm_t_m, 0.1875, 1e-15);
  EXPECT_NEAR(*e.bm_l_m, 0.1875, 1e-15);
  // GM = KB + BM - KG = T/2 + a^2/(4T) - KG: with KG = T, -1.5 + 0.1875
  EXPECT_NEAR(MetacentricHeight(t, e.centre_of_buoyancy_z_m, *e.bm_t_m, t), -1.3125, 1e-15);
  const Hydrostatics h = ComputeHydrostatics(MakeVerticalCylinder(a, t, 96, 6, 4), kRho, kG, 0.0);
  EXPECT_NEAR(h.volume_m3, e.volume_m3, 1e-3 * e.volume_m3);
  EXPECT_NEAR(h.bm_t_m, *e.bm_t_m, 3e-3 * *e.bm_t_m);
}

// Box L x B x T: V = L B T, A_w = L B, z_B = -T/2, I_T = L B^3 / 12 and I_L = B L^3 / 12, so BM_T = B^2 / (12T) and
// BM_L = L^2 / (12T). The box mesh is the body itself, so its hydrostatics agree to rounding, GM included.
TEST(AnalyticHydrostatics, BoxEqualsItsMesh) {
  const double l = 10, b = 4, t = 2, kg = 2.5;
  const AnalyticHydrostatics e = BoxHydrostatics(l, b, t);
  EXPECT_NEAR(e.volume_m3, 80, 1e-12);
  EXPECT_NEAR(e.waterplane_area_m2, 40, 1e-12);
  EXPECT_NEAR(e.centre_of_buoyancy_z_m, -1, 1e-15);
  ASSERT_TRUE(e.bm_t_m && e.bm_l_m);
  EXPECT_NEAR(*e.bm_t_m, 16.0 / 24, 1e-15);
  EXPECT_NEAR(*e.bm_l_m, 100.0 / 24, 1e-14);
  const Hydrostatics h = ComputeHydrostatics(MakeBox(l, b, t, 5, 3, 2), kRho, kG, kg - t);
  EXPECT_NEAR(h.volume_m3, e.volume_m3, 1e-12 * e.volume_m3);
  EXPECT_NEAR(h.waterplane_area_m2, e.waterplane_area_m2, 1e-12);
  EXPECT_NEAR(h.centre_of_buoyancy_m.z(), e.centre_of_buoyancy_z_m, 1e-12);
  EXPECT_NEAR(h.bm_t_m, *e.bm_t_m, 1e-12);
  EXPECT_NEAR(h.bm_l_m, *e.bm_l_m, 1e-12);
  EXPECT_NEAR(h.gm_t_m, MetacentricHeight(t, e.centre_of_buoyancy_z_m, *e.bm_t_m, kg), 1e-12);
  EXPECT_NEAR(h.gm_l_m, MetacentricHeight(t, e.centre_of_buoyancy_z_m, *e.bm_l_m, kg), 1e-12);
}

// The modified Wigley form in closed form: with xi = 2x/L, zeta = z/T (dx dz = (L/2) T dxi dzeta) and
// X = int_-1^1 (1 - xi^2)(1 + c1 xi^2 + c2 xi^4) dxi = 4/3 + 4 c1/15 + 4 c2/35, int_-1^0 (1 - zeta^2) = 2/3,
// int_-1^0 zeta^2 (1 - zeta^8) = 1/3 - 1/11 = 8/33, int_-1^1 (1 - xi^2)^4 = 256/315,
// int_-1^0 zeta (1 - zeta^2) = -1/4, int_-1^0 zeta^3 (1 - zeta^8) = -1/6:
//   A_w = (L B / 2) X,   V = (L B T / 2) [(2/3) X + c3 (8/33)(256/315)],
//   z_B = T [-(1/4) X - (c3/6)(256/315)] / [(2/3) X + c3 (8/33)(256/315)]  (classical Wigley: -3T/8).
// The midpoint rule converges to these at second order.
TEST(AnalyticHydrostatics, WigleyMidpointRuleMatchesTheClosedForm) {
  WigleyForm classical;
  classical.c1 = classical.c2 = classical.c3 = 0;
  WigleyForm mixed;  // all three terms
  mixed.length_m = 4;
  mixed.beam_m = 0.5;
  mixed.draft_m = 0.25;
  mixed.c1 = 0.3;
  mixed.c2 = 0.1;
  mixed.c3 = 0.8;
  for (const WigleyForm& f : {classical, WigleyForm{}, mixed}) {
    const double x = 4.0 / 3 + 4 * f.c1 / 15 + 4 * f.c2 / 35;
    const double q = 256.0 / 315;
    const double awp = f.length_m * f.beam_m / 2 * x;
    const double den = 2.0 / 3 * x + f.c3 * 8.0 / 33 * q;
    const double v = f.length_m * f.beam_m * f.draft_m / 2 * den;
    const double zb = f.draft_m * (-x / 4 - f.c3 / 6 * q) / den;
    const AnalyticHydrostatics e = WigleyHydrostatics(f);
    EXPECT_NEAR(e.volume_m3, v, 1e-5 * v) << f.c1 << " " << f.c2 << " " << f.c3;
    EXPECT_NEAR(e.waterplane_area_m2, awp, 1e-5 * awp);
    EXPECT_NEAR(e.centre_of_buoyancy_z_m, zb, 1e-5 * f.draft_m);
    EXPECT_FALSE(e.bm_t_m || e.bm_l_m);
    const double coarse = std::abs(WigleyHydrostatics(f, 100).volume_m3 - v);
    EXPECT_LT(std::abs(e.volume_m3 - v), coarse / 10);  // 4 times the points: about 16 times closer
  }
  EXPECT_NEAR(WigleyHydrostatics(classical).centre_of_buoyancy_z_m, -3 * classical.draft_m / 8, 1e-5);
}

// ---- S-175 ---------------------------------------------------------------------------------------------------------

HullOffsets S175Offsets() {
  const auto r = config::LoadShipxMgf(kMgf);
  EXPECT_TRUE(r.has_value()) << (r ? "" : config::testing::Dump(r.error()));
  return r.value_or(HullOffsets{});
}

TEST(S175, HydrostaticsMatchShipX) {
  // Reference: ShipX/VERES run of the S-175 at T = 9.5 m even keel, cybergalactic/MSS HYDRO/vessels_shipx/s175
  // (S4 of /work/shared/reference/s175_reference.md, 1 and 5.2): volume 24 009.4 m^3 (24 609.6 t at 1025 kg/m^3),
  // LCB 84.953 m from the AP = 2.547 m aft of midship, KB 5.207 m, KG 9.55 m, GMt 0.996 m,
  // C33 = 3.1684e7 N/m (Aw = 3 151 m^2), C35 = -1.3818e8 N, C44 = 2.4052e8 N m, C55 = 4.9355e10 N m (input.re7).
  const Mesh m = MakeShipHull(S175Offsets(), 9.5, 60, 16);
  const double zg = 9.55 - 9.5;
  const Hydrostatics h = ComputeHydrostatics(m, kRho, kG, zg);
  RecordProperty("volume_m3", std::to_string(h.volume_m3));
  EXPECT_NEAR(h.volume_m3, 24009.4, 0.005 * 24009.4);
  EXPECT_NEAR(h.centre_of_buoyancy_m.x(), -2.547, 0.15);
  EXPECT_NEAR(h.centre_of_buoyancy_m.z() + 9.5, 5.207, 0.05);
  EXPECT_NEAR(h.centre_of_buoyancy_m.y(), 0, 1e-9);
  EXPECT_NEAR(h.waterplane_area_m2, 3151, 0.01 * 3151);
  EXPECT_NEAR(h.c33, 3.1684e7, 0.01 * 3.1684e7);
  EXPECT_NEAR(h.gm_t_m, 0.996, 0.03 * 0.996);
  EXPECT_NEAR(h.c44, 2.4052e8, 0.03 * 2.4052e8);
  // LCF from the same offsets: 6.9 m aft of midship (s175_reference.md 1 [C]); BM_L 206.2 m [C], GMl 204.4 m (ShipX)
  EXPECT_NEAR(h.lcf_m, -6.9, 0.2);
  EXPECT_NEAR(h.gm_l_m, 204.4, 0.02 * 204.4);
  // VERES gives C35 and C55 about its motion reference point, LCG on the waterline (x = 2.547 m aft): move the
  // origin there. VERES's C35 is negative, ours positive: its axes or pitch sense differ from this frame's (the
  // .mgf's x runs aft), so compare magnitudes and check our own sign: the LCF lies aft of the reference point, so a
  // bow-down (positive) pitch lifts more waterplane out aft than it immerses forward; the net loss of buoyancy is a
  // downward force F3 = -C35 eta5 < 0: C35 = -rho g int x dA > 0.
  Mesh at_g = m;
  for (auto& v : at_g.vertices) v.x() += 2.547;
  ComputePanelGeometry(at_g);
  const Hydrostatics hg = ComputeHydrostatics(at_g, kRho, kG, zg);
  EXPECT_GT(hg.c35, 0);
  EXPECT_NEAR(hg.c35, 1.3818e8, 0.03 * 1.3818e8);
  EXPECT_NEAR(hg.c55, 4.9355e10, 0.01 * 4.9355e10);
  std::printf(
      "S-175 (60 x 16 per side, %d panels): V %.1f m^3, LCB %.3f m aft, KB %.3f m, Aw %.1f m^2, LCF %.2f m aft,\n"
      "  BM_T %.3f m, GM_T %.4f m, BM_L %.1f m, GM_L %.1f m, C33 %.5g, C44 %.5g; about LCG: C35 %.5g, C55 %.5g\n",
      m.size(), h.volume_m3, -h.centre_of_buoyancy_m.x(), h.centre_of_buoyancy_m.z() + 9.5, h.waterplane_area_m2,
      -h.lcf_m, h.bm_t_m, h.gm_t_m, h.bm_l_m, h.gm_l_m, h.c33, h.c44, hg.c35, hg.c55);
}

TEST(S175, MeshIsClosedAndOutward) {
  const Mesh m = MakeShipHull(S175Offsets(), 9.5, 60, 16);
  EXPECT_EQ(m.rows, 16);
  EXPECT_EQ(m.cols, 120);
  EXPECT_FALSE(m.periodic_cols);  // both ends have wetted area: flat patches after the grid
  EXPECT_EQ(m.size(), 16 * 120 + 2 * 16);
  const MeshQuality q = CheckQuality(m, 1e9);
  EXPECT_EQ(q.inward_normals, 0);
  EXPECT_TRUE(q.closed_waterline);
  EXPECT_GT(q.min_area_m2, 0);
  EXPECT_TRUE(q.problems.empty()) << q.problems.front();
  EXPECT_LT(q.max_non_planarity, 0.1);
  std::printf("S-175 mesh: max aspect ratio %.1f, areas %.3g..%.3g m^2, max non-planarity %.3f\n", q.max_aspect_ratio,
              q.min_area_m2, q.max_area_m2, q.max_non_planarity);
  // The keel is shared by both sides: every vertex on y = 0 below the waterline is used by panels of both sides.
  const std::vector<int> loop = WaterlineLoop(m);
  EXPECT_EQ(loop.size(), 2u * 60 + 2);
  for (int v : loop) EXPECT_EQ(m.vertices[v].z(), 0.0);
  // The stern sections start above the keel: the aftmost station's keel is 9.02 m above base, 0.48 m below water.
  double aft_keel = 0;
  for (const auto& v : m.vertices) {
    if (std::abs(v.x() + 89.1625) < 1e-4) aft_keel = std::min(aft_keel, v.z());
  }
  EXPECT_NEAR(aft_keel, 9.02 - 9.5, 1e-6);  // the file's values are single precision
  // A deliberately flipped panel is found, on the side and on the transom.
  Mesh flipped = m;
  Flip(flipped, 5 * 120 + 30);
  Flip(flipped, m.size() - 1);
  const MeshQuality qf = CheckQuality(flipped, 1e9);
  EXPECT_EQ(qf.inward_normals, 2);
  EXPECT_FALSE(qf.problems.empty());
}

// The bluff ends (the bulb cut at the FP, the transom) split across: the same closed, outward hull, the same
// volume and waterplane (the patch stays in its plane), the waterline loop longer by the added edges, and a free
// surface built on it.
TEST(S175, BluffEndsSplitAcross) {
  const Mesh one = MakeShipHull(S175Offsets(), 9.5, 40, 8);
  const Mesh three = MakeShipHull(S175Offsets(), 9.5, 40, 8, 3);
  EXPECT_EQ(one.size(), 40 * 2 * 8 + 2 * 8);
  EXPECT_EQ(three.size(), 40 * 2 * 8 + 2 * 8 * 3);
  EXPECT_EQ(three.rows, one.rows);
  EXPECT_EQ(three.cols, one.cols);
  const MeshQuality q = CheckQuality(three, 1e9);
  EXPECT_EQ(q.inward_normals, 0);
  EXPECT_TRUE(q.closed_waterline);
  EXPECT_GT(q.min_area_m2, 0);
  EXPECT_TRUE(q.problems.empty()) << q.problems.front();
  const Hydrostatics h1 = ComputeHydrostatics(one, kRho, kG, 0.05), h3 = ComputeHydrostatics(three, kRho, kG, 0.05);
  EXPECT_NEAR(h3.volume_m3, h1.volume_m3, 1e-9 * h1.volume_m3);
  EXPECT_NEAR(h3.waterplane_area_m2, h1.waterplane_area_m2, 1e-9 * h1.waterplane_area_m2);
  EXPECT_NEAR(h3.centre_of_buoyancy_m.x(), h1.centre_of_buoyancy_m.x(), 1e-9);
  EXPECT_EQ(WaterlineLoop(three).size(), WaterlineLoop(one).size() + 2 * 2);
  // every end-patch panel faces fore or aft and lies in its end's plane
  double x_fwd = -1e9, x_aft = 1e9;
  for (const auto& v : three.vertices) x_fwd = std::max(x_fwd, v.x()), x_aft = std::min(x_aft, v.x());
  for (int i = three.rows * three.cols; i < three.size(); ++i) {
    const Panel& p = three.panels[static_cast<std::size_t>(i)];
    EXPECT_NEAR(std::abs(p.normal.x()), 1.0, 1e-12) << "end panel " << i;
    EXPECT_TRUE(std::abs(p.centroid.x() - (p.normal.x() > 0 ? x_fwd : x_aft)) < 1e-9) << "end panel " << i;
  }
  FreeSurfaceSpec fs;
  fs.max_panel_m = 10.0;
  fs.outer_distance_m = 300.0;
  fs.beach_width_m = 100.0;
  EXPECT_NO_THROW(MakeFreeSurface(three, fs));
  EXPECT_THROW(MakeShipHull(S175Offsets(), 9.5, 40, 8, 0), std::invalid_argument);
}

TEST(S175, ErrorsNameTheSection) {
  HullOffsets o = S175Offsets();
  EXPECT_THROW(MakeShipHull(o, 12.0, 40, 8), std::invalid_argument);  // above the 11 m the offsets reach
  try {
    MakeShipHull(o, 12.0, 40, 8);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("section"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("below the draft"), std::string::npos) << e.what();
  }
  o.sections.resize(1);
  EXPECT_THROW(MakeShipHull(o, 9.5, 40, 8), std::invalid_argument);
}

TEST(S175, ShallowDraftEndsWhereTheKeelLeavesTheWater) {
  // At T = 8 m the three aftmost sections (keel 8.2-9.0 m above base) are dry: the hull ends where the keel line
  // crosses 8 m between x = -78.75 m (keel 0) and -83.125 m (keel 8.2 m): closed there, on the centreline.
  const Mesh m = MakeShipHull(S175Offsets(), 8.0, 40, 10);
  double x_min = 0;
  for (const auto& v : m.vertices) x_min = std::min(x_min, v.x());
  EXPECT_NEAR(x_min, -(78.75 + 8.0 / 8.2 * 4.375), 1e-5);  // single-precision offsets
  ExpectClean(m, 1e9);
}

// ---- quality -------------------------------------------------------------------------------------------------------

TEST(Quality, EveryGeneratorIsOutwardAndClosed) {
  ExpectClean(MakeHemisphere(1.0, 24, 6));
  ExpectClean(MakeBox(3, 2, 1, 6, 4, 2));
  ExpectClean(MakeVerticalCylinder(1, 2, 24, 4, 3));
  ExpectClean(MakeWigley(WigleyForm{}, 30, 6));
  const Mesh s175 = MakeShipHull(S175Offsets(), 9.5, 40, 10);
  const MeshQuality q = CheckQuality(s175, 1e9);
  EXPECT_EQ(q.inward_normals, 0);
  EXPECT_TRUE(q.closed_waterline);
}

TEST(Quality, FlippedPanelIsDetected) {
  for (Mesh m : {MakeHemisphere(1.0, 24, 6), MakeBox(3, 2, 1, 6, 4, 2), MakeVerticalCylinder(1, 2, 24, 4, 3)}) {
    for (int panel : {0, m.size() / 2, m.size() - 1}) {  // a waterline panel, one in the middle, a bottom one
      Mesh f = m;
      Flip(f, panel);
      const MeshQuality q = CheckQuality(f);
      EXPECT_EQ(q.inward_normals, 1) << m.name << " panel " << panel;
      EXPECT_FALSE(q.problems.empty());
      const bool named = std::ranges::any_of(
          q.problems, [](const std::string& p) { return p.find("into the body") != std::string::npos; });
      EXPECT_TRUE(named) << m.name;
    }
  }
}

TEST(Quality, HolesAreReported) {
  const Mesh m = MakeHemisphere(1.0, 24, 6);
  for (int panel : {3, 3 * 24 + 5}) {  // in the waterline row; below it
    Mesh holed = m;
    holed.panels.erase(holed.panels.begin() + panel);
    holed.rows = 0;
    const MeshQuality q = CheckQuality(holed);
    EXPECT_FALSE(q.closed_waterline) << panel;
    const bool named =
        std::ranges::any_of(q.problems, [](const std::string& p) { return p.find("hole") != std::string::npos; });
    EXPECT_TRUE(named) << panel;
    if (panel == 3) {
      EXPECT_TRUE(WaterlineLoop(holed).empty());
    } else {
      EXPECT_EQ(WaterlineLoop(holed).size(), 24u);
    }
  }
}

TEST(Quality, AspectRatio) {
  Mesh m;
  m.vertices = {{0, 0, 0}, {5, 0, 0}, {5, 1, 0}, {0, 1, 0}};
  m.panels.resize(1);
  m.panels[0].v = {0, 1, 2, 3};
  ComputePanelGeometry(m);
  const MeshQuality q = CheckQuality(m, 4.0);
  EXPECT_NEAR(q.max_aspect_ratio, 5.0, 1e-12);
  EXPECT_TRUE(
      std::ranges::any_of(q.problems, [](const std::string& p) { return p.find("aspect") != std::string::npos; }));
}

}  // namespace
}  // namespace shipsim::panel

// ---- the .mgf reader and the ship file's hull_geometry
// ---------------------------------------------------------------

namespace shipsim::config {
namespace {

using testing::HasDiagnostic;
using testing::LineOf;
using testing::ReadText;
using testing::Replace;
using testing::TempDir;

TEST(ShipxMgf, ReadsTheS175) {
  const auto r = LoadShipxMgf(panel::kMgf);
  ASSERT_TRUE(r.has_value()) << testing::Dump(r.error());
  EXPECT_EQ(r->name, "S175");
  EXPECT_EQ(r->lpp_m, 175.0);
  ASSERT_EQ(r->sections.size(), 24u);
  const auto& fp = r->sections.front();  // ID 24 at x_file = -87.5 (aft positive): the FP, x = +87.5 forward
  EXPECT_EQ(fp.id, 24);
  EXPECT_EQ(fp.x_m, 87.5);
  ASSERT_EQ(fp.points.size(), 15u);
  EXPECT_NEAR(fp.points.front().x(), 0.28, 1e-7);
  EXPECT_EQ(fp.points.front().y(), 11.0);
  EXPECT_EQ(fp.points.back(), Eigen::Vector2d(0.0, 0.13));
  EXPECT_EQ(r->sections.back().id, 1);
  EXPECT_NEAR(r->sections.back().x_m, -89.1625, 1e-5);  // written as 89.16249847
}

// The S-175 file with one line changed, written to a temporary file.
std::string Edited(const TempDir& dir, const std::string& from, const std::string& to) {
  return dir.Write("hull.mgf", Replace(ReadText(panel::kMgf), from, to));
}

TEST(ShipxMgf, GarbledPointNamesTheLine) {
  TempDir dir;
  const std::string text = ReadText(panel::kMgf);
  const int line = LineOf(text, "0.11000000    10.00000000");
  const std::string path = Edited(dir, "0.11000000    10.00000000", "0.11000000    1O.00000000");
  const auto r = LoadShipxMgf(path);
  ASSERT_FALSE(r.has_value());
  EXPECT_TRUE(HasDiagnostic(r.error(), path, line, "section 24", "point 2 of 15")) << line;
}

TEST(ShipxMgf, TruncatedFileNamesTheLastLine) {
  TempDir dir;
  const std::string text = ReadText(panel::kMgf);
  const size_t cut = text.find("-70.00000000");  // inside section 21's header
  const std::string path = dir.Write("hull.mgf", text.substr(0, cut));
  const int lines = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(cut), '\n'));
  const auto r = LoadShipxMgf(path);
  ASSERT_FALSE(r.has_value());
  EXPECT_TRUE(HasDiagnostic(r.error(), path, lines, "section 21", "the file ends here")) << testing::Dump(r.error());
}

TEST(ShipxMgf, ValueErrors) {
  TempDir dir;
  const std::string text = ReadText(panel::kMgf);
  {
    const std::string path = Edited(dir, "0.28000000    11.00000000", "-0.28000000    11.00000000");
    const auto r = LoadShipxMgf(path);
    ASSERT_FALSE(r.has_value());
    EXPECT_TRUE(HasDiagnostic(r.error(), path, LineOf(text, "0.28000000    11.00000000"), "section 24",
                              "half-breadth must be >= 0"));
  }
  {
    const std::string path = dir.Write("extra.mgf", text + "1 2 3\r\n");
    const auto r = LoadShipxMgf(path);
    ASSERT_FALSE(r.has_value());
    EXPECT_TRUE(HasDiagnostic(r.error(), path, LineOf(text + "1 2 3", "1 2 3"), "section #25", "expected the ID"));
  }
  {  // cut between sections 2 and 1: every section is whole, the countdown tells
    const size_t cut = text.find("\r\n1\r\n89.16249847") + 2;
    const std::string path = dir.Write("cut.mgf", text.substr(0, cut));
    const int last = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(cut), '\n'));
    const auto r = LoadShipxMgf(path);
    ASSERT_FALSE(r.has_value());
    EXPECT_TRUE(HasDiagnostic(r.error(), path, last, "", "ends after section 2")) << testing::Dump(r.error());
  }
  {
    const std::string path = Edited(dir, "175.0", "abc");
    const auto r = LoadShipxMgf(path);
    ASSERT_FALSE(r.has_value());
    EXPECT_TRUE(HasDiagnostic(r.error(), path, 5, "lpp", "expected Lpp"));
  }
  const auto missing = LoadShipxMgf(dir.path().string() + "/nope.mgf");
  ASSERT_FALSE(missing.has_value());
  EXPECT_TRUE(HasDiagnostic(missing.error(), dir.path().string() + "/nope.mgf", 0, "", "no such file"));
}

TEST(HullGeometry, S175ShipFileNamesItsOffsets) {
  const auto r = LoadHullGeometry(panel::kS175Ship);
  ASSERT_TRUE(r.has_value()) << testing::Dump(r.error());
  ASSERT_TRUE(r->has_value());
  const HullGeometrySpec& h = **r;
  EXPECT_EQ(h.format, "shipx_mgf");
  EXPECT_TRUE(std::filesystem::path(h.offsets_file).is_absolute());
  EXPECT_TRUE(std::filesystem::equivalent(h.offsets_file, panel::kMgf));
  EXPECT_NE(h.source.find("MSS"), std::string::npos);
  EXPECT_TRUE(LoadShipFile(panel::kS175Ship).has_value());
  EXPECT_TRUE(CheckFile(panel::kS175Ship).empty());
  // the reader and the mesher from the file the ship names
  const auto offsets = LoadShipxMgf(h.offsets_file);
  ASSERT_TRUE(offsets.has_value());
  EXPECT_EQ(offsets->sections.size(), 24u);
}

TEST(HullGeometry, OptionalAndStrict) {
  const auto none = LoadHullGeometry(shipsim_test::SourcePath("config/ships/kvlcc2.yaml"));
  ASSERT_TRUE(none.has_value()) << testing::Dump(none.error());
  EXPECT_FALSE(none->has_value());
  TempDir dir;
  const std::string ship = ReadText(panel::kS175Ship);
  const std::string key = "  offsets_file: ../hulls/s175_shipx_geometry.mgf";
  const int line = LineOf(ship, key);
  {  // a path that does not exist (relative to the copied ship file)
    const std::string path = dir.Write("ships/s175.yaml", ship);
    const auto r = LoadHullGeometry(path);
    ASSERT_FALSE(r.has_value());
    EXPECT_TRUE(HasDiagnostic(r.error(), path, line, "hull_geometry.offsets_file", "no such hull offsets file"));
    EXPECT_FALSE(CheckFile(path).empty());
  }
  {  // a broken offsets file: the ship file is invalid and the offsets file's own line is named
    dir.Write("hulls/s175_shipx_geometry.mgf",
              Replace(ReadText(panel::kMgf), "0.11000000    10.00000000", "0.11000000"));
    const std::string path = dir.Write("ships/s175.yaml", ship);
    const auto r = LoadHullGeometry(path);
    ASSERT_FALSE(r.has_value());
    EXPECT_TRUE(HasDiagnostic(r.error(), path, line, "hull_geometry.offsets_file", "has errors"));
    const std::string mgf = (dir.path() / "ships/../hulls/s175_shipx_geometry.mgf").lexically_normal().string();
    EXPECT_TRUE(HasDiagnostic(r.error(), mgf, LineOf(ReadText(panel::kMgf), "0.11000000    10.00000000"), "section 24",
                              "point 2 of 15"));
  }
  {  // an unknown key and an unknown format
    const std::string text = Replace(Replace(ship, "  format: shipx_mgf", "  format: wamit_gdf\n  scale: 1"), key,
                                     "  offsets_file: " + panel::kMgf);
    const std::string path = dir.Write("ships/bad.yaml", text);
    const auto r = LoadHullGeometry(path);
    ASSERT_FALSE(r.has_value());
    EXPECT_TRUE(HasDiagnostic(r.error(), path, LineOf(text, "  format:"), "hull_geometry.format", "shipx_mgf"));
    EXPECT_TRUE(HasDiagnostic(r.error(), path, LineOf(text, "  scale:"), "hull_geometry.scale", "unknown key"));
  }
}

}  // namespace
}  // namespace shipsim::config

// config/ships/s175.yaml's estimated coefficients against their published methods, re-derived here independently of
// tools/scripts/s175_coefficients.py (which computed them):
//  * K_T: the Wageningen B-series regression of Oosterveld & van Oossanen (1975), with the coefficient table typed
//    from a second public listing (xdyn, Sirehna, WageningenControlledForceModel.cpp; the script's table is from
//    another), at P/D 0.73 (Seo & Kim 2011 Table 1), Z 5, AE/A0 0.70 (the file's stated assumptions);
//  * the rudder: Fujii's f_alpha = 6.13 L / (L + 2.25) and H_R = sqrt(L A_R) from Table 1;
//  * the linear hull derivatives: Kijima et al. (1990), even keel, from the file's own particulars;
//  * the self-propulsion rate at Fn 0.15 reported in docs/ship_data.md, from the surge balance solved by hand.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "config/config.h"
#include "rt_core/step.h"
#include "tests/support/source_dir.h"

namespace shipsim {
namespace {

// K_T = sum c J^s (P/D)^t (AE/A0)^u Z^v, the 39 terms as xdyn lists them (ct, st, tt, ut, vt)
constexpr double kCt[39] = {0.00880496, -0.204554,   0.166351,    0.158114,    -0.147581,   -0.481497,  0.415437,
                            0.0144043,  -0.0530054,  0.0143481,   0.0606826,   -0.0125894,  0.0109689,  -0.133698,
                            0.00638407, -0.00132718, 0.168496,    -0.0507214,  0.0854559,   -0.0504475, 0.010465,
                            -0.00648272, -0.00841728, 0.0168424,  -0.00102296, -0.0317791,  0.018604,   -0.00410798,
                            -0.000606848, -0.0049819, 0.0025983,  -0.000560528, -0.00163652, -0.000328787,
                            0.000116502, 0.000690904, 0.00421749, 0.0000565229, -0.00146564};
constexpr int kSt[39] = {0, 1, 0, 0, 2, 1, 0, 0, 2, 0, 1, 0, 1, 0, 0, 2, 3, 0, 2, 3,
                         1, 2, 0, 1, 3, 0, 1, 0, 0, 1, 2, 3, 1, 1, 2, 0, 0, 3, 0};
constexpr int kTt[39] = {0, 0, 1, 2, 0, 1, 2, 0, 0, 1, 1, 0, 0, 3, 6, 6, 0, 0, 0, 0,
                         6, 6, 3, 3, 3, 3, 0, 2, 0, 0, 0, 0, 2, 6, 6, 0, 3, 6, 3};
constexpr int kUt[39] = {0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 1, 2, 2, 2,
                         2, 2, 0, 0, 0, 1, 2, 2, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 2};
constexpr int kVt[39] = {0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0,
                         0, 0, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2};

double BSeriesKt(double j, double pd, double ae, double z) {
  double kt = 0;
  for (int i = 0; i < 39; ++i) {
    kt += kCt[i] * std::pow(j, kSt[i]) * std::pow(pd, kTt[i]) * std::pow(ae, kUt[i]) * std::pow(z, kVt[i]);
  }
  return kt;
}

MmgHull LoadS175(ShipParams* params) {
  const auto ship = config::LoadShipFile(shipsim_test::SourcePath("config/ships/s175.yaml"));
  EXPECT_TRUE(ship.has_value());
  *params = ship.value_or(ShipParams{});
  return std::get<MmgHull>(params->hull);
}

GTEST_TEST(S175CoefficientsTest, PropellerCurveIsTheBSeriesAtTable1Pitch) {
  ShipParams p;
  const MmgHull h = LoadS175(&p);
  EXPECT_DOUBLE_EQ(h.prop_diameter_m, 6.507);  // Table 1
  auto quad = [&](double j) { return h.k_t[0] + h.k_t[1] * j + h.k_t[2] * j * j; };
  // the polynomial's zero-thrust advance ratio, by bisection
  double lo = 0, hi = 2;
  for (int i = 0; i < 100; ++i) (BSeriesKt(0.5 * (lo + hi), 0.73, 0.70, 5) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double j0 = 0.5 * (lo + hi);
  EXPECT_NEAR(j0, 0.785, 0.001);
  for (double j = 0; j <= j0; j += 0.01) EXPECT_NEAR(quad(j), BSeriesKt(j, 0.73, 0.70, 5), 0.0020) << "J " << j;
  // near the operating point the fit is much closer than its worst case
  EXPECT_NEAR(quad(0.6), BSeriesKt(0.6, 0.73, 0.70, 5), 0.001);
  // and it is not S1's K_T line (0.527 - 0.455 J): at J = 0.6 that gives 0.254, the B-series 0.094
  EXPECT_GT(std::abs(quad(0.6) - (0.527 - 0.455 * 0.6)), 0.1);
}

GTEST_TEST(S175CoefficientsTest, RudderFromTable1WithFujii) {
  ShipParams p;
  const MmgHull h = LoadS175(&p);
  const double area = 32.46, aspect = 1.83;  // Table 1
  EXPECT_DOUBLE_EQ(h.rudder_area_m2, area);
  EXPECT_NEAR(h.f_alpha, 6.13 * aspect / (aspect + 2.25), 5e-5);
  EXPECT_NEAR(h.rudder_span_m, std::sqrt(aspect * area), 5e-4);
  EXPECT_NEAR(h.rudder_span_m * h.rudder_span_m / h.rudder_area_m2, aspect, 1e-3);
}

GTEST_TEST(S175CoefficientsTest, LinearDerivativesAreKijima1990) {
  ShipParams p;
  const MmgHull h = LoadS175(&p);
  const Particulars& pt = p.particulars;
  const double L = pt.lpp_m, B = pt.breadth_m, d = pt.draft_m, cb = 0.572;  // Cb as stated in the file
  EXPECT_NEAR(pt.displacement_m3 / (L * B * d), cb, 0.005);                 // S4's 0.569 computed
  const double k = 2 * d / L, cbl = cb * B / L;
  const double m_nd = pt.displacement_m3 / (0.5 * L * L * d);
  EXPECT_NEAR(h.y_v, -(0.5 * std::numbers::pi * k + 1.4 * cbl), 1e-5);
  EXPECT_NEAR(h.y_r, m_nd + h.m_x_nd - 1.5 * cbl, 1e-5);
  EXPECT_NEAR(h.n_v, -k, 1e-5);
  EXPECT_NEAR(h.n_r, -0.54 * k + k * k, 1e-5);
  EXPECT_NEAR(h.y_vrr, -5.95 * d * (1 - cb) / B, 1e-5);
  EXPECT_NEAR(h.n_vrr, 0.5 * d * cb / B - 0.05, 1e-5);
}

GTEST_TEST(S175CoefficientsTest, SelfPropulsionAtFn015) {
  // docs/ship_data.md 1.3 reports 1.312 rps. Solved here by hand: R = R'0 q, T = R / (1 - t), and
  // K_T(J) / J^2 = T / (rho D^2 (u (1 - w))^2) with the file's quadratic.
  ShipParams p;
  const MmgHull h = LoadS175(&p);
  const auto model = BuildShipModel(p);
  ASSERT_TRUE(model.has_value());
  const double U = 0.15 * std::sqrt(p.env.g_mps2 * p.particulars.lpp_m);
  const double rho = p.env.rho_kgpm3, D = h.prop_diameter_m;
  const double q = 0.5 * rho * p.particulars.lpp_m * p.particulars.draft_m * U * U;
  const double thrust = h.r0_nd * q / (1 - h.t_p);
  const double va = U * (1 - h.w_p0);
  const double load = thrust / (rho * D * D * va * va);
  // (k2 - load) J^2 + k1 J + k0 = 0
  const double a = h.k_t[2] - load, b = h.k_t[1], c = h.k_t[0];
  const double j = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  const double n_hand = va / (j * D);
  EXPECT_NEAR(n_hand, 1.312, 0.001);
  EXPECT_NEAR(SelfPropulsionRps(*model, U), n_hand, 1e-6);
}

}  // namespace
}  // namespace shipsim

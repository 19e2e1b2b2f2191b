// Tests for rt_core/forces/son_nomoto: the nonlinear SR108 model against an independent derivation, the
// linearised model published beside it (MSS CRAFT/SHIP/models/Lcontainer.m, "S2" in s175_reference.md 2.2):
// M' nu_dot' + N' nu' + G' eta' = b' delta, nu' = (v', r', p'), eta' = (y', psi, phi), rows (Y, N, K).
// We linearise our implementation numerically about straight running at U0 = 7 m/s (Lcontainer's default).
// Lcontainer does not state the propeller rate of its operating point; the rudder inflow there is fixed by one
// entry, b'_Y, which we match by choosing the propeller rate, and every other entry is then a prediction.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "rt_core/step.h"
#include "tests/rt_core/test_ships.h"

namespace shipsim {
namespace {

constexpr double kU0 = 7.0;

// prime generalised forces (Y', N', K') at prime state (v', r', p', phi), rudder delta, rate n
Eigen::Vector3d PrimeForces(const ShipModel& m, double vp, double rp, double pp, double phi, double delta, double n) {
  const double L = m.lpp_m(), rho = m.params.env.rho_kgpm3;
  const double u = std::sqrt(kU0 * kU0 - vp * vp * kU0 * kU0), v = vp * kU0;
  const BodyMotion k{u, v, pp * kU0 / L, rp * kU0 / L, phi};
  const Vector4d t = ComputeForces(m, k, delta, n, Vector4d::Zero(), nullptr);
  const double fq = 0.5 * rho * L * L * kU0 * kU0;
  return {t[kSway] / fq, t[kYaw] / (fq * L), t[kRoll] / (fq * L)};
}

struct Linear {
  Eigen::Matrix3d N, G;
  Eigen::Vector3d b;
};

Linear Linearise(const ShipModel& m, double n) {
  const double h = 1e-6;
  Linear lin;
  for (int j = 0; j < 3; ++j) {
    double a[4] = {0, 0, 0, 0}, c[4] = {0, 0, 0, 0};
    a[j] = h, c[j] = -h;
    lin.N.col(j) = -(PrimeForces(m, a[0], a[1], a[2], 0, 0, n) - PrimeForces(m, c[0], c[1], c[2], 0, 0, n)) / (2 * h);
  }
  lin.G.setZero();
  lin.G.col(2) = -(PrimeForces(m, 0, 0, 0, h, 0, n) - PrimeForces(m, 0, 0, 0, -h, 0, n)) / (2 * h);
  lin.b = (PrimeForces(m, 0, 0, 0, 0, h, n) - PrimeForces(m, 0, 0, 0, 0, -h, n)) / (2 * h);
  return lin;
}

GTEST_TEST(Sr108LinearTest, MassMatrixEqualsLcontainer) {
  const ShipModel m = testing::Build(testing::Sr108Params());
  // our dimensional M back to prime, in Lcontainer's order (v, r, p)
  const double L = m.lpp_m(), s = 0.5 * 1025.0 * L * L * L;
  const int idx[3] = {kSway, kYaw, kRoll}, a[4] = {0, 0, 1, 1};
  const double ref[3][3] = {{0.01497, 0.0003525, -0.0002205}, {0.0003525, 0.000875, 0}, {-0.0002205, 0, 0.0000210}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double prime = m.mass_matrix(idx[i], idx[j]) / (s * std::pow(L, a[idx[i]] + a[idx[j]]));
      // Lcontainer prints four significant digits
      EXPECT_NEAR(prime, ref[i][j], 1e-3 * std::abs(ref[i][j]) + 1e-10) << i << "," << j;
    }
  }
}

GTEST_TEST(Sr108LinearTest, DampingRestoringAndRudderMatchLcontainer) {
  const ShipModel m = testing::Build(testing::Sr108Params());
  // propeller rate at which b'_Y equals Lcontainer's -0.002578 (bisection: |b'_Y| grows with n)
  double lo = 0.3, hi = 3.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (Linearise(m, mid).b[0] < -0.002578 ? hi : lo) = mid;
  }
  const double n = 0.5 * (lo + hi);
  const Linear lin = Linearise(m, n);
  std::printf("operating point: U0 = %.1f m/s, n = %.4f rps (%.1f rpm)\n", kU0, n, 60 * n);

  const double n_ref[3][3] = {{0.012035, 0.00522, 0}, {0.0038436, 0.00243, -0.000213}, {-0.000314, 0.0000692, 0.0000075}};
  const double g_ref[3] = {0.0000704, 0.0001468, 0.0004966};
  const double b_ref[3] = {-0.002578, 0.00126, 0.0000855};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      std::printf("N'(%d,%d) ours %+.7f  Lcontainer %+.7f\n", i, j, lin.N(i, j), n_ref[i][j]);
    }
  }
  for (int i = 0; i < 3; ++i) std::printf("G'(%d,phi) ours %+.7f  Lcontainer %+.7f\n", i, lin.G(i, 2), g_ref[i]);
  for (int i = 0; i < 3; ++i) std::printf("b'(%d) ours %+.7f  Lcontainer %+.7f\n", i, lin.b[i], b_ref[i]);

  // Every damping and rudder entry within 4% (largest: N'(1,0), 3.2%); the zero entries are zero.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(lin.N(i, j), n_ref[i][j], 0.04 * std::abs(n_ref[i][j]) + 1e-9) << i << j;
    EXPECT_NEAR(lin.b[i], b_ref[i], 0.04 * std::abs(b_ref[i])) << i;
  }
  // Roll restoring W' GM' - K_phi at U0: within 0.1%.
  EXPECT_NEAR(lin.G(2, 2), g_ref[2], 1e-3 * g_ref[2]);
  // The heel-induced sway force and yaw moment: Lcontainer lists 7.04e-5 and 1.468e-4 where container.m's
  // -Y_phi and -N_phi are 6.3e-5 and 1.424e-4, so Lcontainer was linearised from slightly different values of
  // these two coefficients (documented in docs/ship_data.md). Our numbers equal container.m's; the gap is 12%/3%.
  EXPECT_NEAR(lin.G(0, 2), 0.000063, 1e-9);
  EXPECT_NEAR(lin.G(1, 2), 0.0001424, 1e-9);
  EXPECT_NEAR(lin.G(0, 2), g_ref[0], 0.12 * g_ref[0]);
  EXPECT_NEAR(lin.G(1, 2), g_ref[1], 0.04 * g_ref[1]);
}

}  // namespace
}  // namespace shipsim

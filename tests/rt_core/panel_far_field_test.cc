// Far-field (momentum flux) mean drift, rt_core/panel/far_field.h, against the exact diffraction of a regular
// deep-water wave by a fixed vertical cylinder of infinite draft (tests/rt_core/cylinder_analytic.h):
// (a) the analytic solution: its phase convention against waves.h, the body condition, and its near-field drift
//     against the table of panel_method_reference.md section 1b(i) (reference values computed there independently);
// (b) MomentumFluxDrift on a MakeFreeSurface O-grid fed the exact total potential at the panel centroids, on rings
//     one and two wavelengths out, head waves and a wave at 30 degrees, and the incident wave alone (zero drift);
// (c) errors. Prints the measured errors (docs/seakeeping.md, "Far field: momentum flux").
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "rt_core/panel/body_meshes.h"
#include "rt_core/panel/far_field.h"
#include "rt_core/panel/free_surface_mesh.h"
#include "rt_core/waves.h"
#include "tests/rt_core/cylinder_analytic.h"

namespace shipsim::panel {
namespace {

using testing::CylinderDiffraction;
using testing::CylinderDrift;
using cd = std::complex<double>;

constexpr double kRho = 1025.0;
constexpr double kG = 9.81;
constexpr double kPi = std::numbers::pi;

// panel_method_reference.md section 1b(i): Fx / (rho g A^2 a) of the fixed infinite-draft cylinder.
struct DriftRow {
  double ka, fx;
};
constexpr DriftRow kTable[] = {{0.3, 0.07673}, {0.5, 0.28599}, {1.0, 0.66493}, {2.0, 0.62717}, {3.0, 0.63292}};

TEST(CylinderAnalytic, IncidentWaveIsTheSolversPlaneWave) {
  // waves::AtPoint's potential and elevation are Re(Phi_I e^{-i omega t}), Re(Z_I e^{-i omega t}).
  CylinderDiffraction c;
  c.k_1pm = 0.7;
  c.amplitude_m = 1.3;
  c.heading_rad = 0.4;
  c.phase_rad = -0.9;
  c.g_mps2 = kG;
  waves::PlaneWave w;
  w.amplitude_m = c.amplitude_m;
  w.omega_radps = c.omega();
  w.k_1pm = c.k_1pm;
  w.to_rad = c.heading_rad;
  w.phase_rad = c.phase_rad;
  const double pts[][3] = {{2.0, -1.0, 0.5}, {-3.5, 4.0, 0.0}, {0.3, 7.0, 2.0}};
  for (const auto& p : pts)
    for (double t : {0.0, 0.37, 1.9}) {
      const waves::WavePoint q = waves::AtPoint(w, kRho, kG, p[0], p[1], p[2], t);
      const cd e = std::exp(cd(0, -c.omega() * t));
      const cd phi = c.PhiIncident(p[0], p[1], -p[2]);
      EXPECT_NEAR((phi * e).real(), q.potential_m2ps, 1e-12 * std::abs(phi));
      const cd zeta = cd(0, c.omega() / kG) * c.PhiIncident(p[0], p[1], 0);
      EXPECT_NEAR((zeta * e).real(), w.amplitude_m * std::cos(waves::Phase(w, p[0], p[1], t)), 1e-12);
    }
}

TEST(CylinderAnalytic, BodyConditionAndWronskianForm) {
  for (double ka : {0.3, 1.0, 4.0}) {
    CylinderDiffraction c;
    c.k_1pm = ka;  // a = 1
    for (double th : {0.0, 0.8, 2.0, 3.1}) {
      const double x = std::cos(th), y = std::sin(th);
      const Eigen::Vector3cd g = c.GradPhi(x, y, -0.3);
      const double scale = c.g_mps2 * c.amplitude_m / c.omega() * c.k_1pm;
      EXPECT_LT(std::abs(x * g[0] + y * g[1]), 1e-10 * scale) << "ka " << ka;  // dPhi/dr = 0 on r = a
      cd psi, dpsi;
      testing::CylinderPsi(ka, th, psi, dpsi);
      EXPECT_LT(std::abs(c.Elevation(x, y) - psi), 1e-10) << "ka " << ka;
      // the tangential derivative on z = 0: (i omega / g) (1/a) dPhi/dtheta = dZ/dtheta = Psi' (a = A = 1)
      const Eigen::Vector3cd g0 = c.GradPhi(x, y, 0);
      const cd phi_t = -y * g0[0] + x * g0[1];
      EXPECT_LT(std::abs(cd(0, c.omega() / c.g_mps2) * phi_t - dpsi), 1e-9) << "ka " << ka;
    }
    // a finite-difference check of the gradient off the body
    const double x = 1.7, y = -0.6, z = -0.2, h = 1e-5;
    const Eigen::Vector3cd g = c.GradPhi(x, y, z);
    EXPECT_LT(std::abs((c.Phi(x + h, y, z) - c.Phi(x - h, y, z)) / (2 * h) - g[0]), 1e-6 * std::abs(g[0]) + 1e-8);
    EXPECT_LT(std::abs((c.Phi(x, y + h, z) - c.Phi(x, y - h, z)) / (2 * h) - g[1]), 1e-6 * std::abs(g[1]) + 1e-8);
    EXPECT_LT(std::abs(c.k_1pm * c.Phi(x, y, z) - g[2]), 1e-12 * std::abs(g[2]));
  }
}

TEST(CylinderAnalytic, NearFieldDriftReproducesTheReferenceTable) {
  for (const DriftRow& row : kTable) {
    const double f = CylinderDrift(row.ka).total;
    std::printf("ka %.1f: exact drift %.5f, reference %.5f\n", row.ka, f, row.fx);
    EXPECT_NEAR(f, row.fx, 1e-3 * row.fx) << "ka " << row.ka;
  }
  // the split (reference: the -|Psi|^2 part "waterline", the |Psi'|^2 part "velocity-squared")
  const auto d1 = CylinderDrift(1.0), d4 = CylinderDrift(4.0);
  std::printf("ka 1: -|Psi|^2 %.4f, |Psi'|^2 %.4f (Pinkster waterline %.4f, velocity-squared %.4f)\n", d1.psi2,
              d1.dpsi2, d1.waterline, d1.velocity_squared);
  std::printf("ka 4: -|Psi|^2 %.4f, |Psi'|^2 %.4f (Pinkster waterline %.4f, velocity-squared %.4f)\n", d4.psi2,
              d4.dpsi2, d4.waterline, d4.velocity_squared);
  EXPECT_NEAR(d1.psi2, 0.5102, 1e-3 * 0.5102);
  EXPECT_NEAR(d1.dpsi2, 0.1547, 1e-3 * 0.1547);
  EXPECT_NEAR(d4.psi2, 0.7492, 1e-3 * 0.7492);
  EXPECT_NEAR(d4.dpsi2, -0.1101, 1e-3 * 0.1101);
  // Pinkster's terms are the same total, differently split
  EXPECT_NEAR(d1.waterline + d1.velocity_squared, d1.total, 1e-12);
  EXPECT_NEAR(d1.waterline, 2 * d1.psi2, 1e-12);
  // the short-wave limit 2/3 (reference: 0.66130 at ka = 20)
  EXPECT_NEAR(CylinderDrift(20.0).total, 0.66130, 1e-3 * 0.66130);
}

// The drift on the exact circle r = R from the exact gradient (no grid): the far-field formula of far_field.h,
// written out here independently of the grid code, must equal the near-field drift.
TEST(CylinderAnalytic, MomentumFluxOnExactCirclesEqualsNearField) {
  for (double ka : {0.5, 1.0, 3.0}) {
    CylinderDiffraction c;
    c.k_1pm = ka;
    const double k = ka, ref = CylinderDrift(ka).total;
    for (double R : {3.0, 10.0}) {
      const int m = 400;
      double fx = 0, fy = 0;
      for (int i = 0; i < m; ++i) {
        const double th = 2 * kPi * (i + 0.5) / m, nx = std::cos(th), ny = std::sin(th);
        const cd phi = c.Phi(R * nx, R * ny, 0);
        const Eigen::Vector3cd g = c.GradPhi(R * nx, R * ny, 0);
        const cd phin = g[0] * nx + g[1] * ny;
        const double a = 0.5 * (k * k * std::norm(phi) - std::norm(g[0]) - std::norm(g[1]));
        fx += (a * nx + (g[0] * std::conj(phin)).real()) * R * 2 * kPi / m;
        fy += (a * ny + (g[1] * std::conj(phin)).real()) * R * 2 * kPi / m;
      }
      const double norm = kRho * c.g_mps2 * c.amplitude_m * c.amplitude_m * c.radius_m;
      const double f = -kRho / (4 * k) * fx / norm;
      std::printf("ka %.1f, R = %.0f a: exact-circle momentum flux %.6f, near field %.6f\n", ka, R, f, ref);
      EXPECT_NEAR(f, ref, 1e-6) << "ka " << ka << " R " << R;
      EXPECT_NEAR(-kRho / (4 * k) * fy / norm, 0.0, 1e-9);
    }
  }
}

// ---- (b) on the O-grid ----------------------------------------------------------------------------------------

struct Grid {
  Mesh body, fs;
};

// A cylinder of radius 1 (only its waterline matters: the potential is the infinite-draft one) and a free surface
// out to 2.3 wavelengths, lambda / 20 panels, no beach.
Grid MakeGrid(double ka, int n_azimuth = 96) {
  Grid g;
  g.body = MakeVerticalCylinder(1.0, 1.0, n_azimuth, 4, 2);
  const double lambda = 2 * kPi / ka;
  FreeSurfaceSpec spec;
  spec.outer_distance_m = 2.3 * lambda;
  spec.beach_width_m = 0;
  spec.max_panel_m = lambda / 20;
  spec.growth = 1.15;
  g.fs = MakeFreeSurface(g.body, spec);
  return g;
}

Eigen::VectorXcd CentroidPhi(const Mesh& fs, const CylinderDiffraction& c) {
  Eigen::VectorXcd phi(fs.size());
  for (int p = 0; p < fs.size(); ++p) phi[p] = c.Phi(fs.panels[p].centroid.x(), fs.panels[p].centroid.y(), 0);
  return phi;
}

TEST(MomentumFluxDrift, CylinderOnTheOGridMatchesTheExactDrift) {
  std::printf("ka | ring (R/a) | Fx far field | exact | error | Fy/Fx | Mz/(Fx a) | ring points per wavelength\n");
  for (const DriftRow& row : kTable) {
    if (row.ka < 0.5) continue;
    const Grid g = MakeGrid(row.ka);
    CylinderDiffraction c;
    c.k_1pm = row.ka;
    c.g_mps2 = kG;
    const Eigen::VectorXcd phi = CentroidPhi(g.fs, c);
    const double lambda = 2 * kPi / row.ka, norm = kRho * kG * c.amplitude_m * c.amplitude_m * c.radius_m;
    const double exact = CylinderDrift(row.ka).total;
    for (double wavelengths : {1.0, 2.0}) {
      const int ring = RingAtDistance(g.fs, 1.0 + wavelengths * lambda);
      ASSERT_GE(ring, 0);
      const auto d = MomentumFluxDrift(g.fs, phi, ring, c.omega(), kRho, kG);
      ASSERT_TRUE(d.has_value()) << d.error();
      const double fx = d->fx_n / norm;
      std::printf("%.1f | %d (%.2f) | %.5f | %.5f | %+.2e | %.1e | %.1e | %.2f\n", row.ka, ring,
                  d->mean_distance_m, fx, exact, fx / exact - 1, d->fy_n / d->fx_n, d->mz_nm / d->fx_n,
                  d->ring_points_per_wavelength);
      EXPECT_EQ(d->ring, ring);
      EXPECT_NEAR(d->mean_distance_m, 1.0 + wavelengths * lambda, 0.05 * lambda);
      EXPECT_NEAR(fx, exact, 1e-3 * exact) << "ka " << row.ka << ", " << wavelengths << " wavelengths";
      EXPECT_LT(std::abs(d->fy_n), 1e-6 * std::abs(d->fx_n));
      EXPECT_LT(std::abs(d->mz_nm), 1e-6 * std::abs(d->fx_n) * c.radius_m);
      EXPECT_GT(d->ring_points_per_wavelength, 2.0);
    }
    // the incident wave alone carries no mean momentum into a closed contour
    CylinderDiffraction inc = c;
    inc.scattered = false;
    const int ring = RingAtDistance(g.fs, 1.0 + lambda);
    const auto d0 = MomentumFluxDrift(g.fs, CentroidPhi(g.fs, inc), ring, c.omega(), kRho, kG);
    ASSERT_TRUE(d0.has_value());
    EXPECT_LT(std::hypot(d0->fx_n, d0->fy_n) / norm, 1e-5);
  }
}

// Maruo's form (the disturbance's own momentum flux plus k / omega times its energy flux along the incident
// wave): the exact drift from the scattered field alone, on any ring (both parts are contour-independent), for a
// wave from any direction; the dissipated power adds k / omega P_diss along the wave; the total field of a fixed
// body carries no net energy in. The exact potential at the centroids, as above.
TEST(MaruoFarFieldDrift, CylinderScatteredFieldAloneGivesTheExactDrift) {
  std::printf("ka | ring (R/a) | Fx Maruo | exact | error | scattered power / (rho g A^2 c_g a) | total's energy flux\n");
  for (const DriftRow& row : kTable) {
    if (row.ka < 0.5) continue;
    const Grid g = MakeGrid(row.ka);
    for (double beta : {0.0, kPi / 6}) {
      CylinderDiffraction c;
      c.k_1pm = row.ka;
      c.g_mps2 = kG;
      c.heading_rad = beta;
      Eigen::VectorXcd dist(g.fs.size()), total(g.fs.size());
      for (int p = 0; p < g.fs.size(); ++p) {
        const Eigen::Vector3d& x = g.fs.panels[p].centroid;
        total[p] = c.Phi(x.x(), x.y(), 0);
        dist[p] = total[p] - c.PhiIncident(x.x(), x.y(), 0);
      }
      const double lambda = 2 * kPi / row.ka, norm = kRho * kG * c.amplitude_m * c.amplitude_m * c.radius_m;
      const double exact = CylinderDrift(row.ka).total;
      for (double wavelengths : {1.0, 2.0}) {
        const int ring = RingAtDistance(g.fs, 1.0 + wavelengths * lambda);
        const auto m = MaruoFarFieldDrift(g.fs, dist, ring, c.omega(), kRho, kG, beta, 0.0);
        ASSERT_TRUE(m.has_value()) << m.error();
        const double f = std::hypot(m->fx_n, m->fy_n) / norm;
        const double cg = 0.5 * c.omega() / c.k_1pm;
        if (beta == 0.0)
          std::printf("%.1f | %d (%.2f) | %.5f | %.5f | %+.2e | %.4f\n", row.ka, ring, m->mean_distance_m, f, exact,
                      f / exact - 1, m->scattered_power_w / (norm * cg));
        EXPECT_EQ(m->ring, ring);
        EXPECT_GT(m->scattered_power_w, 0.0);
        EXPECT_NEAR(f, exact, 1e-3 * exact) << "ka " << row.ka << ", " << wavelengths << " wavelengths";
        EXPECT_NEAR(std::atan2(m->fy_n, m->fx_n), beta, 1e-3);
        // the total field: no net energy into a fixed body (relative to the scattered power)
        const auto t = MomentumFluxDrift(g.fs, total, ring, c.omega(), kRho, kG);
        ASSERT_TRUE(t.has_value());
        EXPECT_LT(std::abs(t->energy_flux_w), 1e-4 * m->scattered_power_w);
        // dissipation inside the contour: k / omega times its power, along the wave
        const auto md = MaruoFarFieldDrift(g.fs, dist, ring, c.omega(), kRho, kG, beta, 2.0 * m->scattered_power_w);
        ASSERT_TRUE(md.has_value());
        const double lost = row.ka / c.omega() * 2.0 * m->scattered_power_w;
        EXPECT_NEAR(md->fx_n - m->fx_n, lost * std::cos(beta), 1e-9 * lost);
        EXPECT_NEAR(md->fy_n - m->fy_n, lost * std::sin(beta), 1e-9 * lost);
      }
    }
  }
  const Grid g = MakeGrid(1.0);
  const Eigen::VectorXcd zero = Eigen::VectorXcd::Zero(g.fs.size());
  EXPECT_FALSE(MaruoFarFieldDrift(g.fs, zero, 5, 3.0, kRho, kG, 0.0, -1.0).has_value());
  EXPECT_FALSE(MaruoFarFieldDrift(g.fs, zero, 5, 3.0, kRho, kG, std::nan(""), 0.0).has_value());
  EXPECT_FALSE(MaruoFarFieldDrift(g.fs, zero, g.fs.rows, 3.0, kRho, kG, 0.0, 0.0).has_value());
}

TEST(MomentumFluxDrift, ObliqueWaveRotatesTheForceAndTheMomentPointShiftsTheMoment) {
  const double ka = 1.0, beta = kPi / 6;
  const Grid g = MakeGrid(ka);
  CylinderDiffraction c;
  c.k_1pm = ka;
  c.g_mps2 = kG;
  c.amplitude_m = 0.8;
  c.heading_rad = beta;
  c.phase_rad = 0.7;  // a phase changes nothing in a mean
  const Eigen::VectorXcd phi = CentroidPhi(g.fs, c);
  const double norm = kRho * kG * c.amplitude_m * c.amplitude_m * c.radius_m;
  const double f0 = CylinderDrift(ka).total * norm;
  const int ring = RingAtDistance(g.fs, 1.0 + 1.5 * 2 * kPi / ka);
  const Eigen::Vector3d p(0.5, -0.3, 0.0);
  const auto d = MomentumFluxDrift(g.fs, phi, ring, c.omega(), kRho, kG, p);
  ASSERT_TRUE(d.has_value()) << d.error();
  std::printf("30 deg: Fx %.5f (exact %.5f), Fy %.5f (exact %.5f), Mz about (0.5, -0.3) %.5f (exact %.5f)\n",
              d->fx_n / norm, f0 * std::cos(beta) / norm, d->fy_n / norm, f0 * std::sin(beta) / norm,
              d->mz_nm / norm, -(p.x() * f0 * std::sin(beta) - p.y() * f0 * std::cos(beta)) / norm);
  EXPECT_NEAR(d->fx_n, f0 * std::cos(beta), 1e-3 * f0);
  EXPECT_NEAR(d->fy_n, f0 * std::sin(beta), 1e-3 * f0);
  // about the origin the moment is 0 (the cylinder's axis); about p it is -(p x F)_z
  EXPECT_NEAR(d->mz_nm, -(p.x() * f0 * std::sin(beta) - p.y() * f0 * std::cos(beta)), 1e-3 * f0 * c.radius_m);
}

TEST(MomentumFluxDrift, EllipticRingsAroundABoxGiveTheSameDrift) {
  // The contour need not be a circle: the O-grid around a 2.4 m x 2.2 m box (its waterline encloses the unit
  // cylinder, whose exact field is used outside it) has elliptic rings and curved, unevenly spaced columns.
  for (double ka : {0.5, 2.0}) {
    const double lambda = 2 * kPi / ka;
    const Mesh box = MakeBox(2.4, 2.2, 1.0, 28, 20, 2);
    FreeSurfaceSpec spec;
    spec.outer_distance_m = 1.3 * lambda;
    spec.beach_width_m = 0;
    spec.max_panel_m = lambda / 20;
    const Mesh fs = MakeFreeSurface(box, spec);
    CylinderDiffraction c;
    c.k_1pm = ka;
    c.g_mps2 = kG;
    c.heading_rad = 0.3;
    const double norm = kRho * kG, f0 = CylinderDrift(ka).total;
    const int ring = RingAtDistance(fs, 1.2 + lambda);
    const auto d = MomentumFluxDrift(fs, CentroidPhi(fs, c), ring, c.omega(), kRho, kG);
    ASSERT_TRUE(d.has_value()) << d.error();
    std::printf("box O-grid %d x %d, ka %.1f, ring %d: |F| %.6f (exact %.6f), direction %.6f rad (0.3), %.2f "
                "points per wavelength on the ring\n",
                fs.rows, fs.cols, ka, ring, std::hypot(d->fx_n, d->fy_n) / norm, f0, std::atan2(d->fy_n, d->fx_n),
                d->ring_points_per_wavelength);
    EXPECT_NEAR(d->fx_n / norm, f0 * std::cos(0.3), 2e-3 * f0);
    EXPECT_NEAR(d->fy_n / norm, f0 * std::sin(0.3), 2e-3 * f0);
    EXPECT_NEAR(d->mz_nm / norm, 0.0, 2e-3 * f0);
  }
}

TEST(MomentumFluxDrift, CoarseColumnsAreFlaggedByRingPointsPerWavelength) {
  // ka = 3, two wavelengths out (k R ~ 16): 32 columns (2.04 points per wavelength along the ring) still resolve the
  // ring, 24 (1.53) do not.
  const double ka = 3.0, exact = CylinderDrift(ka).total;
  CylinderDiffraction c;
  c.k_1pm = ka;
  c.g_mps2 = kG;
  for (int cols : {24, 32}) {
    const Grid g = MakeGrid(ka, cols);
    const int ring = RingAtDistance(g.fs, 1.0 + 2 * 2 * kPi / ka);
    const auto d = MomentumFluxDrift(g.fs, CentroidPhi(g.fs, c), ring, c.omega(), kRho, kG);
    ASSERT_TRUE(d.has_value()) << d.error();
    const double err = d->fx_n / (kRho * kG) / exact - 1;
    std::printf("%d columns, ka 3, 2 wavelengths out: %.2f points per wavelength on the ring, error %+.1e\n", cols,
                d->ring_points_per_wavelength, err);
    if (cols == 24) {
      EXPECT_LT(d->ring_points_per_wavelength, 1.6);
      EXPECT_GT(std::abs(err), 3e-3);  // and the error shows it
    } else {
      EXPECT_GT(d->ring_points_per_wavelength, 2.0);
      EXPECT_LT(std::abs(err), 1e-4);
    }
  }
}

// ---- (c) errors ----------------------------------------------------------------------------------------------------

TEST(MomentumFluxDrift, Errors) {
  const Grid g = MakeGrid(2.0, 32);
  const Eigen::VectorXcd phi = Eigen::VectorXcd::Ones(g.fs.size());
  const double omega = std::sqrt(2.0 * kG);
  EXPECT_TRUE(MomentumFluxDrift(g.fs, phi, 3, omega, kRho, kG).has_value());
  auto err = [](const std::expected<FarFieldDrift, std::string>& d) { return d ? std::string() : d.error(); };
  // not an O-grid
  EXPECT_NE(err(MomentumFluxDrift(Mesh{}, Eigen::VectorXcd(), 0, omega, kRho, kG)).find("O-grid"),
            std::string::npos);
  // the body's periodic grid is not on z = 0
  EXPECT_NE(err(MomentumFluxDrift(g.body, Eigen::VectorXcd::Ones(g.body.size()), 1, omega, kRho, kG)).find("z = 0"),
            std::string::npos);
  // sizes, ring, parameters
  EXPECT_NE(err(MomentumFluxDrift(g.fs, Eigen::VectorXcd::Ones(5), 3, omega, kRho, kG)).find("values"),
            std::string::npos);
  EXPECT_NE(err(MomentumFluxDrift(g.fs, phi, -1, omega, kRho, kG)).find("ring"), std::string::npos);
  EXPECT_NE(err(MomentumFluxDrift(g.fs, phi, g.fs.rows, omega, kRho, kG)).find("ring"), std::string::npos);
  EXPECT_FALSE(MomentumFluxDrift(g.fs, phi, 3, 0.0, kRho, kG).has_value());
  EXPECT_FALSE(MomentumFluxDrift(g.fs, phi, 3, omega, -1.0, kG).has_value());
  EXPECT_FALSE(MomentumFluxDrift(g.fs, phi, 3, omega, kRho, std::nan("")).has_value());
  Eigen::VectorXcd bad = phi;
  bad[3 * g.fs.cols + 1] = cd(std::nan(""), 0);
  EXPECT_NE(err(MomentumFluxDrift(g.fs, bad, 3, omega, kRho, kG)).find("not finite"), std::string::npos);
  // RingAtDistance
  EXPECT_EQ(RingAtDistance(Mesh{}, 1.0), -1);
  EXPECT_EQ(RingAtDistance(g.fs, 0.0), 0);
  EXPECT_EQ(RingAtDistance(g.fs, 1e9), g.fs.rows - 1);
}

}  // namespace
}  // namespace shipsim::panel

// Exact diffraction of a regular deep-water wave by a fixed vertical circular cylinder extending to infinite depth
// (MacCamy & Fuchs 1954 in finite depth; Havelock 1940 in deep water): the total potential, its gradient, the
// elevation, and the exact mean drift force from the near-field (Pinkster) formula of
// /work/shared/reference/panel_method_reference.md section 1b(i). Header-only, for tests.
//
// Frame: x, y horizontal, z up, fluid z < 0 (the seakeeping frame of rt_core/panel/mesh_types.h), the cylinder's
// axis the z axis. Time convention: q(t) = Re(Q e^{-i omega t}). The incident wave is the solver's
// (rt_core/waves.h PlaneWave travelling to `heading_rad` with `phase_rad`, AtPoint):
//   zeta_I = A cos(theta_w),  phi_I = (g A / omega) e^{kz} sin(theta_w),
//   theta_w = k (x cos b + y sin b) - omega t + phase,
// whose complex amplitudes are Z_I = A e^{i(k x' + phase)}, Phi_I = -i (g A / omega) e^{kz} e^{i(k x' + phase)}
// with x' = x cos b + y sin b (since Re(-i e^{i theta}) = sin theta). The elevation is zeta = -phi_t / g on z = 0,
// Z = i omega Phi / g.
// With e^{i k r cos t} = sum_n eps_n i^n J_n(kr) cos(n t) (Jacobi-Anger; eps_0 = 1, eps_n = 2), t = theta - b the
// polar angle from the heading, and outgoing waves H_n = H_n^(1) = J_n + i Y_n (H ~ e^{ikr} with e^{-i omega t}),
// the total potential that satisfies dPhi/dr = 0 on r = a is
//   Phi = -i (g A / omega) e^{kz} e^{i phase}
//         [ e^{i k r cos t} - sum_n eps_n i^n (J_n'(ka) / H_n'(ka)) H_n(kr) cos(n t) ]
// and, on r = a (the Wronskian J_n Y_n' - J_n' Y_n = 2 / (pi x)), Z / A = e^{i phase} Psi(t),
//   Psi(t) = sum_n eps_n i^n 2i / (pi ka H_n'(ka)) cos(n t).
// Exact mean drift (reference 1b(i); n out of the body, heading b = 0):
//   Fx / (rho g A^2 a) = (1/8) oint [ |Psi'|^2 / (ka)^2 - |Psi|^2 ] cos t dt.
// The -|Psi|^2 part is what the reference calls the waterline term: it is the Pinkster waterline term
// (-1/2 rho g oint mean(zeta^2) n dl = -(1/4) oint |Psi|^2 cos t dt) plus the vertical-velocity half of the
// velocity-squared term (+(1/8) oint |Psi|^2 cos t dt, from |Phi_z|^2 = k^2 |Phi|^2 and int e^{2kz} dz = 1/(2k));
// DriftSplit returns both splits.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <numbers>

namespace shipsim::panel::testing {

struct CylinderDiffraction {
  double radius_m = 1;
  double amplitude_m = 1;
  double k_1pm = 1;          // deep-water wavenumber; omega = sqrt(g k)
  double g_mps2 = 9.81;
  double heading_rad = 0;    // the incident wave travels to this direction, from +x towards +y
  double phase_rad = 0;      // PlaneWave::phase_rad
  bool scattered = true;     // false: the incident wave alone (the same conventions)

  using cd = std::complex<double>;

  double omega() const { return std::sqrt(g_mps2 * k_1pm); }
  double ka() const { return k_1pm * radius_m; }
  // Terms of the series: the scattering coefficients fall like (ka/2)^{2n} / (n! (n-1)!) beyond n ~ ka.
  int terms() const { return static_cast<int>(ka() + 4 * std::cbrt(ka()) + 25); }

  static cd Hankel(int n, double x) { return {std::cyl_bessel_j(n, x), std::cyl_neumann(n, x)}; }
  // d/dx H_n(x) = H_{n-1}(x) - (n / x) H_n(x);  H_0' = -H_1.
  static cd HankelPrime(int n, double x) {
    return n == 0 ? -Hankel(1, x) : Hankel(n - 1, x) - (static_cast<double>(n) / x) * Hankel(n, x);
  }
  static double BesselJPrime(int n, double x) {
    return n == 0 ? -std::cyl_bessel_j(1, x)
                  : std::cyl_bessel_j(n - 1, x) - (static_cast<double>(n) / x) * std::cyl_bessel_j(n, x);
  }
  static cd IPow(int n) {
    static constexpr cd kPow[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    return kPow[n & 3];
  }

  // The potential's scale -i (g A / omega) e^{i phase}.
  cd Scale() const { return cd(0, -1) * (g_mps2 * amplitude_m / omega()) * std::exp(cd(0, phase_rad)); }

  // [ ... ] of the file comment and its derivatives d/dr, (1/r) d/dtheta, at (r, t = theta - heading), r >= a.
  void Bracket(double r, double t, cd& f, cd& f_r, cd& f_t_over_r) const {
    const double k = k_1pm, ct = std::cos(t), st = std::sin(t);
    const cd inc = std::exp(cd(0, k * r * ct));
    f = inc;
    f_r = cd(0, k * ct) * inc;
    f_t_over_r = cd(0, -k * st) * inc;
    if (!scattered) return;
    const double x = k * r, x0 = ka();
    for (int n = 0, nn = terms(); n <= nn; ++n) {
      const cd c = (n == 0 ? 1.0 : 2.0) * IPow(n) * BesselJPrime(n, x0) / HankelPrime(n, x0);
      if (c == cd(0)) break;
      const cd h = Hankel(n, x), hp = HankelPrime(n, x);
      if (!std::isfinite(std::abs(c * h))) break;
      f -= c * h * std::cos(n * t);
      f_r -= c * k * hp * std::cos(n * t);
      f_t_over_r -= c * h * (-n * std::sin(n * t)) / r;
    }
  }

  // Complex amplitude of the total potential (m^2/s) at (x, y, z), z <= 0, outside the cylinder.
  cd Phi(double x, double y, double z) const {
    cd f, fr, ft;
    Bracket(std::hypot(x, y), std::atan2(y, x) - heading_rad, f, fr, ft);
    return Scale() * std::exp(k_1pm * z) * f;
  }
  // Its gradient (m/s): d/dx, d/dy, d/dz.
  Eigen::Vector3cd GradPhi(double x, double y, double z) const {
    const double r = std::hypot(x, y), th = std::atan2(y, x);
    cd f, fr, ft;
    Bracket(r, th - heading_rad, f, fr, ft);
    const cd s = Scale() * std::exp(k_1pm * z);
    const double c = std::cos(th), sn = std::sin(th);
    return Eigen::Vector3cd(s * (c * fr - sn * ft), s * (sn * fr + c * ft), s * k_1pm * f);
  }
  // Complex amplitude of the elevation (m) at (x, y): i omega Phi(z = 0) / g.
  cd Elevation(double x, double y) const { return cd(0, omega() / g_mps2) * Phi(x, y, 0); }
  // The incident wave alone (what waves::AtPoint gives: potential = Re(PhiIncident e^{-i omega t})).
  cd PhiIncident(double x, double y, double z) const {
    const double xp = x * std::cos(heading_rad) + y * std::sin(heading_rad);
    return Scale() * std::exp(k_1pm * z) * std::exp(cd(0, k_1pm * xp));
  }
};

// Psi(t) and dPsi/dt on r = a, heading 0, phase 0 (the Wronskian form of the file comment).
inline void CylinderPsi(double ka, double t, std::complex<double>& psi, std::complex<double>& dpsi) {
  using cd = std::complex<double>;
  psi = dpsi = 0;
  const int nn = static_cast<int>(ka + 4 * std::cbrt(ka) + 25);
  for (int n = 0; n <= nn; ++n) {
    const cd hp = CylinderDiffraction::HankelPrime(n, ka);
    if (!std::isfinite(std::abs(hp))) break;
    const cd b = (n == 0 ? 1.0 : 2.0) * CylinderDiffraction::IPow(n) * cd(0, 2) / (std::numbers::pi * ka * hp);
    psi += b * std::cos(n * t);
    dpsi -= b * static_cast<double>(n) * std::sin(n * t);
  }
}

// The exact mean drift Fx / (rho g A^2 a) and its parts (heading 0; Fy = Mz = 0 by symmetry).
struct CylinderDriftSplit {
  double total = 0;
  double psi2 = 0;          // (1/8) oint -|Psi|^2 cos t dt: the reference's "waterline" part
  double dpsi2 = 0;         // (1/8) oint |Psi'|^2 / (ka)^2 cos t dt: the reference's "velocity-squared" part
  double waterline = 0;     // Pinkster's waterline term, -(1/4) oint |Psi|^2 cos t dt
  double velocity_squared = 0;  // Pinkster's velocity-squared term, (1/8) oint (|Psi'|^2 / (ka)^2 + |Psi|^2) cos t dt
};

// Trapezoidal rule on the periodic integrand, exact for its harmonics (< 2 terms + 2) with m points.
inline CylinderDriftSplit CylinderDrift(double ka) {
  const int terms = static_cast<int>(ka + 4 * std::cbrt(ka) + 25);
  const int m = 4 * terms + 16;
  double s_psi2 = 0, s_dpsi2 = 0;
  for (int i = 0; i < m; ++i) {
    const double t = 2 * std::numbers::pi * (i + 0.5) / m;
    std::complex<double> psi, dpsi;
    CylinderPsi(ka, t, psi, dpsi);
    s_psi2 += std::norm(psi) * std::cos(t);
    s_dpsi2 += std::norm(dpsi) * std::cos(t);
  }
  const double dt = 2 * std::numbers::pi / m;
  s_psi2 *= dt;
  s_dpsi2 *= dt;
  CylinderDriftSplit d;
  d.psi2 = -s_psi2 / 8;
  d.dpsi2 = s_dpsi2 / (ka * ka) / 8;
  d.total = d.psi2 + d.dpsi2;
  d.waterline = -s_psi2 / 4;
  d.velocity_squared = (s_dpsi2 / (ka * ka) + s_psi2) / 8;
  return d;
}

}  // namespace shipsim::panel::testing

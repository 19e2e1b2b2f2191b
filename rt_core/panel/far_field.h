// The mean drift force from the far field: the mean momentum flux through a vertical control surface around the
// body (Maruo 1960, Newman 1967; Faltinsen 1990, Sea Loads, ch. 5), at zero forward speed in deep water, evaluated
// on the free-surface solution of the time-domain panel solver. An independent check of the near-field (direct
// pressure integration) drift of drift.h: the same first-order solution, a different second-order evaluation.
//
// Conventions: the seakeeping frame (mesh_types.h: x fwd, y port, z up, fluid z < 0); complex amplitudes
// q(t) = Re(Q e^{-i omega t}), so means of products are mean(a b) = Re(A conj(B)) / 2; zeta = -phi_t / g on z = 0,
// so Z = i omega Phi / g. The incident wave of waves.h (phi = (g A / omega) e^{kz} sin(theta)) has
// Phi_I = -i (g A / omega) e^{kz} e^{i (k x' + phase)}.
//
// Derivation. The fluid between the body surface S_B, the free surface S_F and a fixed vertical surface S_C
// (contour C on z = 0, from z = -inf up to zeta) has momentum M = rho int V dV with
//   dM/dt = -int_{S_B + S_F + S_C} ( p n_f + rho V (V . n_f - U_n) ) dS,
// n_f out of the fluid, U_n the normal velocity of the boundary. On S_F, p = 0 and V . n_f = U_n; on the fixed
// body V . n_f = 0 and int_{S_B} p n_f dS is the force F on the body (n_f points into the body there). Averaged
// over a period (mean dM/dt = 0), with n = n_f on S_C the horizontal normal pointing away from the body:
//   F = -mean oint_C int_{-inf}^{zeta} ( p n + rho V (V . n) ) dz dl.
// Bernoulli p = -rho g z - rho phi_t - 1/2 rho |V|^2, to second order in the wave amplitude:
//   int_{-inf}^{zeta} -rho g z dz = -1/2 rho g zeta^2 (+ a constant, which oint n dl = 0 removes);
//   int_0^{zeta} -rho phi_t dz = -rho phi_t(z = 0) zeta = +rho g zeta^2  (zeta = -phi_t / g);
//   mean int_{-inf}^0 -rho phi_t dz = 0;  the rest of the range 0..zeta is third order. Hence
//   F = -mean oint_C [ 1/2 rho g zeta^2 n + int_{-inf}^0 ( -1/2 rho |V|^2 n + rho V (V . n) ) dz ] dl,
// V = grad phi of the total first-order potential (incident + disturbance). The mean yaw moment about x_r is the
// same with (x - x_r) x (...) (the angular momentum flux rho ((x - x_r) x V) V . n), z component.
// Far from the body (beyond the evanescent part of the disturbance) the field is a superposition of deep-water
// waves of one wavenumber k = omega^2 / g, Phi(x, y, z) = Phi0(x, y) e^{kz}, V = (grad_h Phi0, k Phi0) e^{kz},
// and int_{-inf}^0 e^{2kz} dz = 1 / (2k). With mean(zeta^2) = (omega^2 / g^2) |Phi0|^2 / 2 = (k / g) |Phi0|^2 / 2,
// G = grad_h Phi0, Phi_n = G . n, r = x - x_r (horizontal), a x b = a_x b_y - a_y b_x:
//   F  = -rho / (4k) oint_C [ 1/2 (k^2 |Phi0|^2 - |G|^2) n + Re(G conj(Phi_n)) ] dl
//   Mz = -rho / (4k) oint_C [ 1/2 (k^2 |Phi0|^2 - |G|^2) (r x n) + Re((r x G) conj(Phi_n)) ] dl
// (inside the brackets, times n: the contour's waterline part 1/2 rho g mean(zeta^2) gives k^2 |Phi0|^2, the
// vertical velocity in -1/2 rho |V|^2 gives -k^2 |Phi0|^2 / 2, the horizontal one -|G|^2 / 2; V_z V_n has no
// horizontal part). Checks: a plane wave alone gives 0 (its integrand is a constant vector times e . n); a standing
// wave against a wall (Phi0 = 2C cos kx, fluid x < 0, n = -x) gives rho k |C|^2 / 2 = rho g A^2 / 2 per metre, +x,
// the reflection drift; the cylinder of tests/rt_core/cylinder_analytic.h reproduces the exact drift.
//
// Discretisation on the O-grid (MakeFreeSurface: panel r * cols + j is ring r, column j, columns periodic and
// counter-clockwise seen from above). The contour is the curve through ring `ring`'s panel centroids,
// parametrised by the column index t = j; the integrals are the trapezoidal rule in t (spectrally accurate for a
// smooth periodic integrand). n dl = (dy/dt, -dx/dt) dt, flipped if the ring runs clockwise. Derivatives in the
// index parameters (s = ring, t = column) of Phi0 and of the centroid coordinates x, y with the same operators:
//   along the ring, d/dt: the spectral (DFT) derivative over the ring's cols values (exact for harmonics below
//     cols / 2; the ring needs about 2 centroids per wavelength, see FarFieldDrift::ring_points_per_wavelength);
//   across the rings, d/ds: the finite-difference derivative on up to 7 consecutive rings (6th order; centred when
//     the grid allows, shifted at its ends; 5 or 3 rings on grids with fewer rows);
// then G = J^{-T} (Phi0_s, Phi0_t), J = d(x, y)/d(s, t). A field linear in x, y has the exact gradient on any grid.
// Accuracy (tests/rt_core/panel_far_field_test.cc, the exact cylinder potential at the centroids, 20 panels per
// wavelength across the rings, 96 columns, rings 1 and 2 wavelengths out): within 1.4e-5 of the exact drift for
// ka 0.5..3; 3-ring (2nd-order) radial differences or the bi-quadratic spline gradient (spline_gradient.h) are
// off by up to 4.5 % and 1.2 % there: the drift is a small difference of large fluxes (the incident wave's alone are
// ~(pi/2) rho g A^2 R, cancelling around the contour, against a drift of 0.3..0.7 rho g A^2 a), so the gradient
// must be accurate to well below 1e-3. docs/seakeeping.md ("Far field: momentum flux") has the table.
// Not real-time: allocates, returns errors as strings.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <expected>
#include <string>

#include "rt_core/panel/mesh.h"

namespace shipsim::panel {

struct FarFieldDrift {
  double fx_n = 0, fy_n = 0;   // mean force on the body, N (for the amplitudes given)
  double mz_nm = 0;            // mean yaw moment about moment_point, N m
  int ring = -1;               // the free-surface ring (row of the O-grid) the contour runs through
  double mean_distance_m = 0;  // the contour's mean distance from moment_point, m
  // Resolution along the ring: the wavelength 2 pi / k over the largest distance between neighbouring centroids of
  // the ring. Measured on the exact cylinder field (the error hardly depends on ka or the ring): >= 2 gives the
  // drift within 1e-4 (2.05: 4e-6), 1.8 within 2e-3, 1.5 a few per cent, below that it is useless.
  double ring_points_per_wavelength = 0;
  // The mean power carried out through the contour by the same field, W (for the amplitudes given):
  //   P = mean oint int_{-inf}^0 p V . n dz dl = rho omega / (4k) oint Im(conj(Phi0) Phi_n) dl
  // (p = -rho phi_t, the e^{kz} depth dependence as above). For the disturbance alone it is the power the body
  // scatters and radiates (Maruo's form of the drift, MaruoDrift below, needs it); for the total field it is what
  // the body absorbs, with the sign turned (0 for a fixed body or an undamped free one).
  double energy_flux_w = 0;
};

// fs: the free-surface O-grid (MakeFreeSurface: rows = rings from the waterline out, periodic columns, centroids on
// z = 0). phi_total: complex amplitude of the total potential (incident + disturbance) at the fs panel centroids
// (fs.size()). ring: the ring the contour runs through, 0 <= ring < fs.rows (the radial derivative uses up to 7
// rings around it; choose one in the far field, outside the beach). Errors: a mesh without the O-grid structure
// (rows < 3, cols < 8, not periodic, centroids off z = 0), a bad ring, sizes that do not match, omega, rho or g not
// positive, a degenerate contour.
std::expected<FarFieldDrift, std::string> MomentumFluxDrift(const Mesh& fs, const Eigen::VectorXcd& phi_total,
                                                            int ring, double omega_radps, double rho_kgpm3,
                                                            double g_mps2,
                                                            const Eigen::Vector3d& moment_point =
                                                                Eigen::Vector3d::Zero());

// Maruo's (1960) form of the far-field drift: the momentum flux of the disturbance alone plus the momentum the
// incident wave loses with the energy it gives up. Through a contour at infinity the incident x disturbance cross
// term of the momentum flux is the incident wave's momentum k / omega per unit energy times the power removed from
// it, which is what the body scatters (P_D, the disturbance's own energy flux) plus what it dissipates (P_diss: a
// free body's extra linear damping, e.g. viscous roll; 0 held fixed). With the far field Phi_D ~ A(theta) e^{ikr}
// / sqrt(r) this is F = (rho k / 4) int |A|^2 (e_beta - e_r(theta)) dtheta, Maruo's formula. Both parts are
// quadratic in the disturbance: unlike the cross term, they do not depend on the phase the numerical free surface
// accumulates against the exact incident wave as the disturbance travels out to the contour (a slender ship in head
// seas, whose drift is a small difference of the cross term and the scattered flux, needs that). Horizontal force
// only (the cross term of the yaw moment has no energy form). direction_rad: the incident wave's travel direction.
struct MaruoDrift {
  double fx_n = 0, fy_n = 0;   // N (for the amplitudes given)
  double scattered_power_w = 0, dissipated_power_w = 0;
  int ring = -1;
  double mean_distance_m = 0;
};
// phi_disturbance: the disturbance's complex amplitude at the fs panel centroids; the rest as MomentumFluxDrift.
std::expected<MaruoDrift, std::string> MaruoFarFieldDrift(const Mesh& fs, const Eigen::VectorXcd& phi_disturbance,
                                                          int ring, double omega_radps, double rho_kgpm3,
                                                          double g_mps2, double direction_rad,
                                                          double dissipated_power_w);

// The ring whose centroids' mean horizontal distance from `centre` is closest to distance_m (for choosing a
// contour a given number of wavelengths out); -1 without the O-grid structure.
int RingAtDistance(const Mesh& fs, double distance_m, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

}  // namespace shipsim::panel

// Added mass and radiation damping from forced harmonic oscillation in the time domain.
//
// For one frequency (ka = omega^2 a / g, a the body's characteristic length): a free-surface mesh is sized to the
// wavelength (panels per wavelength, domain and beach widths in wavelengths), the body is oscillated in one mode
// with a smooth start, and once the transient has left the force is projected on cos and sin over whole periods:
// F = -A xi_ddot - B xi_dot with xi = xi_a sin(omega t) gives A = F_s / (xi_a omega^2), B = -F_c / (xi_a omega).
// Nondimensional as Hulme (1982): A' = A / (rho V), B' = B / (rho V omega), V the displaced volume (for moments,
// rho V a^2).
#pragma once

#include <complex>
#include <expected>
#include <string>

#include "rt_core/panel/bvp.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/time_domain.h"

namespace shipsim::panel {

struct RadiationSettings {
  int mode = 2;                       // 0..5 (surge .. yaw)
  double ka = 1.0;
  double length_m = 1.0;              // a
  double volume_m3 = 0;               // for the nondimensional values; 0: from the mesh
  double rho_kgpm3 = 1025.0;
  double g_mps2 = 9.81;
  double panels_per_wavelength = 20;  // free-surface panel size far out: lambda / this (rings grow to it from the body's waterline panel size)
  double domain_wavelengths = 5.0;    // waterline to outer edge, in wavelengths (beach included) ...
  double min_domain_lengths = 6.0;    // ... and at least this many a
  double beach_wavelengths = 2.0;     // width of the beach (a 2-wavelength beach after 3 clear ones: docs/seakeeping.md)
  double beach_strength = 1.0;        // nu_max = this * omega
  double growth = 1.15;
  int steps_per_period = 40;
  int periods = 14;
  int ramp_periods = 3;
  int analysis_periods = 5;           // the last ones
  double amplitude = 0.01;            // of the motion, in m (or rad); the problem is linear
  // Forward speed U (m/s, the body moving along +x; time_domain.h): ka is then that of the frequency the body
  // oscillates at (the encounter frequency), and the coefficients include the speed's m-term and U d/dx parts.
  double forward_speed_mps = 0;
  bool speed_in_free_surface = true;  // TimeDomainOptions::speed_in_free_surface
  BoundarySystemOptions system;
};

struct RadiationResult {
  double ka = 0, omega_radps = 0, wavelength_m = 0;
  double added_mass = 0, damping = 0;          // kg, kg/s (or kg m^2, kg m^2/s)
  double added_mass_nd = 0, damping_nd = 0;
  // The force in every mode j from the oscillation in `mode` k: A_jk, B_jk (SI: kg, kg m, kg m^2 ..., /s for B),
  // so added_mass == added_mass_column(mode). The cross-coupling terms A_35, A_53 ... at forward speed.
  Vector6d added_mass_column = Vector6d::Zero(), damping_column = Vector6d::Zero();
  double a_inf_nd = 0;                         // A_inf / (rho V) of the same mode
  int n_body = 0, n_fs = 0;
  double dt_s = 0, fs_outer_m = 0, fs_panel_m = 0;
  BoundarySystem::Timings timings;
  StabilityReport stability;  // of the run's time stepper (at speed: its Courant and panel Froude numbers)
  // At forward speed: tau = |U| omega / g; near_critical_tau: within kCriticalTauBand of 1/4, where the linear
  // problem has no periodic solution (NearCriticalTau, wave_response.h). periodicity_error: the change of the oscillated mode's force
  // amplitude (complex, at omega) from the last analysed period but one to the last, over the last's: how far the
  // response is from periodic (NaN with one analysis period).
  double tau = 0;
  bool near_critical_tau = false;
  double periodicity_error = 0;
  double stepping_s = 0;
  // the force history of the last run (time, force of the mode), for plots
  std::vector<double> time_s, force;
  // the state at the end of the run, for field output: the free surface used, the disturbance potential and its
  // time derivative on the body, elevation, potential and phi_z on the free surface
  Mesh free_surface;
  Eigen::VectorXd body_phi, body_phi_t, fs_elevation, fs_phi, fs_phi_z;
};

std::expected<RadiationResult, std::string> RunRadiation(const Mesh& body, const RadiationSettings& s,
                                                         const ProgressFn& progress = {});

// Wave excitation on the body held fixed in a regular incident wave of unit amplitude travelling along
// `direction_rad` (0: towards +x): Froude-Krylov + diffraction force per mode as complex amplitudes
// F(t) = Re(X e^{-i omega t}), from the same free-surface sizing and time windows as RunRadiation (settings.mode is
// not used; settings.amplitude is the wave amplitude).
struct ExcitationResult {
  double ka = 0, omega_radps = 0;
  Eigen::Matrix<std::complex<double>, 6, 1> force, froude_krylov;  // per metre of wave amplitude
  int n_body = 0, n_fs = 0;
};
std::expected<ExcitationResult, std::string> RunExcitation(const Mesh& body, const RadiationSettings& s,
                                                           double direction_rad, const ProgressFn& progress = {});

// The free-surface spec RunRadiation uses for these settings (exposed for the CLI's --out mesh files and tests).
FreeSurfaceSpec RadiationFreeSurface(const Mesh& body, const RadiationSettings& s);

}  // namespace shipsim::panel

// A body in regular waves in the time domain, at zero or forward speed (WaveResponseSettings::forward_speed_mps):
// the incident wave and the disturbance (diffraction, and for a free body radiation) solved together, the body
// held fixed or floating freely in 6 DOF, started with a smooth ramp of the incident wave; once the response is
// periodic its first-order amplitudes (motions, exciting force) are Fourier-analysed over whole periods and the mean
// drift force of eq. (9) (drift.h) is averaged over the same window. The far-field drift from the momentum flux
// through a control surface (far_field.h) comes from the same solution, as a check (at zero speed).
//
// Frame and conventions: the seakeeping frame (mesh_types.h), rotations and moments about the reference point;
// the wave travels towards direction_rad (counter-clockwise from +x, pi = head seas), elevation
// A cos(k (x cos b + y sin b) - omega t); complex amplitudes q(t) = Re(Q e^{-i omega t}) (Capytaine's convention,
// rt_core/seakeeping/hydro_db.h), per metre of wave amplitude: motions m/m and rad/m, forces N/m; drift N/m^2 (per
// A^2).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <expected>
#include <string>
#include <vector>

#include "rt_core/panel/bvp.h"
#include "rt_core/panel/drift.h"
#include "rt_core/panel/far_field.h"
#include "rt_core/panel/free_surface_mesh.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/time_domain.h"

namespace shipsim::panel {

using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

struct WaveResponseSettings {
  double omega_radps = 1.0;          // wave frequency
  double direction_rad = 3.14159265358979323846;  // travel towards, ccw from +x (pi: head seas)
  double amplitude_m = 1.0;          // linear: results are per amplitude
  double rho_kgpm3 = 1025.0, g_mps2 = 9.81;
  Eigen::Vector3d reference_point = Eigen::Vector3d::Zero();

  // The body: held fixed (free == false) or free in the modes of `motion` (mass, restoring, extra linear damping
  // (e.g. viscous roll) about the reference point).
  bool free = false;
  FreeMotion motion;
  // Radiation alone: radiation_mode 0..5 (surge ... yaw) oscillates the body in that mode at omega_radps with
  // radiation_amplitude (m or rad) and no incident wave, so the drift is the radiated waves' alone and the far field
  // is their momentum flux, without the incident x disturbance cross term (a check of the motion terms of eq. 9).
  // Results are per radiation_amplitude^2; Maruo's form (an incident wave's) is not computed (ring -1). Not with
  // `free`. -1: off.
  int radiation_mode = -1;
  double radiation_amplitude = 1.0;

  // Free surface sized to the wavelength (as radiation.h)
  double panels_per_wavelength = 20;
  double domain_wavelengths = 5.0;   // waterline to outer edge (beach included) ...
  double min_domain_m = 0;           // ... and at least this
  double beach_wavelengths = 2.0;
  double beach_strength = 1.0;       // nu_max = this * omega
  double growth = 1.15;
  double max_fs_panel_m = 0;         // > 0: free-surface panels no larger than this (a ship's long waves)
  int fs_min_columns = 0;            // FreeSurfaceSpec::min_columns: columns added off a slender body's ends

  // Time windows, in wave periods: ramp of the incident wave, total, and the last analysis_periods analysed
  int steps_per_period = 40;
  int periods = 14;
  int ramp_periods = 3;
  int analysis_periods = 5;
  int drift_window_periods = 1;      // the running mean's window

  // Far field: the control contour's distance from the waterline, in wavelengths (between the body and the beach)
  double far_field_wavelengths = 1.5;

  // Forward speed U (m/s, along +x; time_domain.h, Neumann-Kelvin). The body then meets the wave at the encounter
  // frequency omega_e = omega - k U cos(direction): the time step, the analysis and the drift's window are in
  // encounter periods, and the amplitudes are those at omega_e. The free surface's panels are sized to the shortest
  // wave the body makes at speed as well (ShortestWavelengthAtSpeed; panels_per_short_wavelength per wavelength; 0:
  // not), its domain and beach to the incident wavelength. The far-field checks are the zero-speed ones' and are not
  // computed at speed (ring -1). Following seas with omega_e <= 0 are refused (the ship outruns the waves: the
  // response would be at |omega_e| with its phase reversed, which this driver does not analyse).
  double forward_speed_mps = 0;
  bool speed_in_free_surface = true;  // TimeDomainOptions::speed_in_free_surface
  double panels_per_short_wavelength = 10;
  // At speed: the free surface reaches this many (incident) wavelengths further downstream than elsewhere
  // (FreeSurfaceSpec::downstream_extension_m, on the side the stream leaves: aft for U > 0), with this many times
  // the columns there (FreeSurfaceSpec::downstream_column_density). 0 and 1: the symmetric O-grid.
  double downstream_wavelengths = 0;
  int downstream_column_density = 1;

  DriftOptions drift;
  BoundarySystemOptions system;
};

struct WaveResponseResult {
  // period_s: the encounter period (the wave's at zero speed)
  double omega_radps = 0, k_1pm = 0, wavelength_m = 0, period_s = 0, dt_s = 0;
  // At forward speed: omega_e, tau = U omega_e / g, near_critical_tau (|tau - 1/4| < 0.05: no periodic solution,
  // radiation.h), the shortest wavelength at speed, the stepper's Courant and panel Froude numbers, and the change
  // of the force amplitude over the last analysed period (radiation.h's periodicity_error; NaN with one period).
  double encounter_omega_radps = 0, tau = 0, short_wavelength_m = 0;
  bool near_critical_tau = false;
  double periodicity_error = 0;
  StabilityReport stability;
  Vector6cd motion = Vector6cd::Zero();      // RAOs (free body), per A
  // fixed body: the exciting force (Froude-Krylov + diffraction), per A; radiation alone: the radiation force
  Vector6cd excitation = Vector6cd::Zero();
  Vector6cd froude_krylov = Vector6cd::Zero();
  DriftTerms drift;                          // mean over the analysis window, per A^2 (N/m^2, N m/m^2)
  FarFieldDrift far_field;                   // per A^2, through the contour far_field_wavelengths out
  // the same through contours 0.5, 1, 1.5, 2, 2.5 wavelengths out (those in the clear water): independence of the
  // contour is the check that the free-surface solution carries the momentum flux
  std::vector<std::pair<double, FarFieldDrift>> far_field_contours;
  // Maruo's form on the same contours (far_field.h MaruoFarFieldDrift): the disturbance's own momentum flux and its
  // energy, so insensitive to the free surface's phase error against the incident wave; per A^2, force only
  MaruoDrift far_field_maruo;
  std::vector<std::pair<double, MaruoDrift>> far_field_maruo_contours;
  double dissipated_power_w = 0;             // per A^2: the extra damping's mean power (free body)
  // the running mean (window drift_window_periods) of the total drift at each step: time, fx, fy, mz (per A^2)
  std::vector<double> time_s, drift_fx, drift_fy, drift_mz;
  std::vector<Vector6d> position;            // xi(t) (m, rad), for plots
  double drift_window_s = 0, ramp_s = 0, analysis_start_s = 0;
  // The state at the end of the run, for the wave pattern (field output): the free surface used, the disturbance's
  // elevation on it and the incident wave's at the same time (m; the incident one 0 with radiation alone)
  Mesh free_surface;
  Eigen::VectorXd fs_elevation, fs_incident_elevation;
  double end_time_s = 0;
  int n_body = 0, n_fs = 0;
  FreeSurfaceSpec fs_spec;
  BoundarySystem::Timings timings;
  double setup_s = 0, stepping_s = 0;
};

std::expected<WaveResponseResult, std::string> RunWaveResponse(const Mesh& body, const WaveResponseSettings& s,
                                                               const ProgressFn& progress = {});

// The free surface RunWaveResponse builds for these settings: its spec, and the mesh (refused, with its sizes named,
// when it would need more than 200,000 panels; or when MakeFreeSurface refuses it).
FreeSurfaceSpec WaveResponseFreeSurface(const WaveResponseSettings& s);
std::expected<Mesh, std::string> MakeWaveResponseFreeSurface(const Mesh& body, const WaveResponseSettings& s);
// The time-domain options of a run with these settings at time step dt_s, the beach's damping tuned to omega_e.
TimeDomainOptions WaveResponseTimeDomain(const WaveResponseSettings& s, double dt_s, double omega_e_radps);

// The encounter frequency omega - k U cos(direction) of a deep-water wave (direction: travel towards, ccw from +x).
double EncounterFrequency(double omega_radps, double direction_rad, double forward_speed_mps, double g_mps2);

// tau = U omega_e / g within kCriticalTauBand of 1/4: the waves the body sends upstream travel at its speed (their
// group velocity is U), pile up and never leave, and the linear forward-speed problem has no periodic solution. The
// band is this code's choice (the Wigley at tau 0.25 gave B35 = 1.5 where strip theory's U A33 is 32, at tau 0.5
// nothing of the kind: docs/forward_speed.md); the radiation and wave runs report it, the live worker does not
// answer inside it (live_worker.h).
inline constexpr double kCriticalTauBand = 0.05;
inline bool NearCriticalTau(double tau) { return std::abs(tau - 0.25) < kCriticalTauBand; }

// The shortest wave of the linear free surface at speed U for an oscillation at omega_e: the downstream root k_4 =
// (g / 2U^2) (1 + 2 tau + sqrt(1 + 4 tau)), tau = U omega_e / g, of (omega_e - k U)^2 = g k (the moving frame's
// dispersion relation for a wave running aft, behind the ship; docs/forward_speed.md derives it), as 2 pi / k_4;
// at U = 0 the wave of omega_e itself. At the S-175's Fn 0.15 in head seas of lambda / L = 0.7 it is 11.8 m.
double ShortestWavelengthAtSpeed(double omega_e_radps, double forward_speed_mps, double g_mps2);

}  // namespace shipsim::panel

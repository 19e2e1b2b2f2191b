// `shipsim panel drift BODY|SHIP`: a body in regular waves, at zero or forward speed, in the time-domain Rankine panel solver
// (rt_core/panel/wave_response.h), held fixed or floating freely, with its first-order response (RAOs, or the
// exciting force of a fixed body) and the mean (second-order) wave drift force and yaw moment by direct pressure
// integration, the source paper's eq. (9) (rt_core/panel/drift.h) with its terms apart, and the far-field
// (momentum-flux) drift of the same solution as a check (rt_core/panel/far_field.h).
//
//   shipsim panel drift BODY --ka LIST [--heading DEG] [--free] [--json]     hemisphere | cylinder | box | wigley
//   shipsim panel drift SHIP --lambda-over-l LIST [--heading DEG] [--json]   a ship file with hull_geometry:
//
// Waves: --heading DEG is the ship-hydrodynamics heading relative to the body: 180 head seas, 90 beam seas from
// starboard, 0 following; in the seakeeping frame (x fwd, y port, z up) it is the direction the waves travel to,
// counter-clockwise from +x (Capytaine's beta). Elevation A cos(k (x cos b + y sin b) - omega t), complex amplitudes
// q(t) = Re(Q e^{-i omega t}) = |Q| cos(omega t - phase).
//
// Analytic bodies: ka = omega^2 a / g, a the characteristic length (radius of the hemisphere and the cylinder,
// half-beam of the box and the Wigley hull, as `panel radiation`). Drift F/(rho g A^2 a), M_z/(rho g A^2 a^2).
// Fixed by default; --free frees the modes of --dof (default surge, sway, heave: the rotations need --gyration and
// a positive GM), mass rho V of the mesh, centre of gravity at (x_B of the mesh, 0, KG - T).
//
// Ships: lambda/L with L = Lpp; lighter defaults than the analytic bodies' (the hull at --panels 40, 820 panels;
// 12 free-surface panels per wavelength over 3 wavelengths, at least 1.2 Lpp, beach 1.5; 16 periods, ramp 4,
// analysis 6: about 4,500 panels and a minute per wavelength on two cores), each overridden by its flag. The ship
// is free in the 6 modes (--dof to choose) about its centre of gravity G = (x_B of the mesh, 0, KG - T) (the ship
// file's KG; the mesh's LCB so that it floats level), mass rho V of the mesh,
// radii of gyration kxx, kyy, kzz from the ship file (it has no kyy: kyy = kzz, as the ShipX run of
// ../shared/reference/s175_reference.md 5.1), restoring from the mesh hydrostatics moved to G, and a linear viscous
// roll damping B44 = 2 zeta sqrt(C44 (I44 + A44_inf)), zeta = the ship file's mmg.roll.viscous_damping_ratio
// (--roll-damping-ratio overrides), A44_inf the panel solver's infinite-frequency roll added inertia (computed once,
// before the runs, on a coarse free surface out to one Lpp; the ship file's zeta of 0.0156 already holds the VERES
// wave-radiation part 0.0015, which the panel solver computes itself: counted twice, 10 % of the added damping).
// Drift normalised as the VERES data (ShipX .re2): sigma_x = -F_x/(rho g A^2 B^2/L) (> 0: added resistance, a
// force aft), sigma_y = F_y/(rho g A^2 B^2/L), sigma_n = M_z/(rho g A^2 B^2) about G, y (to port) and z (up) of
// the seakeeping frame. VERES's own axes are x aft, y starboard, z up, and its heading h (0 head seas) sends the
// waves to starboard (config/hydro_db_file.cc ImportVeres): our heading H in 0..180 is VERES h = 180 - H on the
// other side, where by symmetry sigma_x = sigma_X, sigma_y = sigma_Y and sigma_n = -sigma_N. Motions: translations
// per A, rotations per k A (as VERES and the Capytaine data give them), phases in degrees of Q in Re(Q e^{-i w t}).
//
// Forward speed: --froude-number F gives U = F sqrt(g L) (L: Lpp for ships, the waterline length of the other
// bodies, as `panel radiation`), the Neumann-Kelvin solver of docs/forward_speed.md. The body then meets the waves at
// the encounter frequency omega_e = omega - k U cos(beta): time steps and analysis are per encounter period, the
// free surface's panels are also sized to the shortest wave at speed (--panels-per-short-wavelength per wavelength
// of the downstream root, rt_core/panel/wave_response.h; 0: not; ships 2, with the free surface 2 wavelengths out
// and a 1-wavelength beach, the S-175 study's base settings: docs/forward_speed.md), the drift is eq. (9) with the pressure
// (d/dt - U d/dx) Phi (rt_core/panel/drift.h), and the zero-speed far-field checks are left out (null). The rows add
// froude_number, forward_speed_mps, encounter_omega_radps, encounter_period_s, tau, near_critical_tau (no periodic
// solution near tau = 1/4: the row says so and the run still ends), short_wavelength_m, speed_in_free_surface, the
// Courant and panel Froude numbers and periodicity_error. Following seas the ship outruns (omega_e <= 0): refused.
// A ship at speed is held in yaw unless --dof says otherwise: in potential flow the hull has no yaw stiffness, only
// the stream's destabilising moment (the rudder and the hull's lift, the maneuvering model's, give it one), and a
// free yaw grows (the S-175 at Fn 0.15 in beam seas of lambda/L 1.6: yaw 0.52 kA and sigma_x -27, held: 0.03).
//
// --json: stdout is one JSON array (one object per ka or lambda/L), progress on stderr. --out DIR: the drift summary
// (<name>_drift.csv), the running-mean drift time histories (<name>_drift_history.csv) and their plot
// (<name>_drift_history.svg), and per case the wave pattern at the end of the run (panel_wave_pattern.h:
// <name>_lol<L>_waves.vtp, _waves.png, _waves_total.png; _ka<K> for the analytic bodies). Exit 0 ok, 2 bad input (the message names the flag), 1 a run that failed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tools/commands/command.h"
#include "tools/commands/panel_mesh_command.h"

namespace shipsim::tools {

struct PanelDriftOptions {
  PanelMeshOptions body;                       // BODY and its mesh options (shared with `panel mesh`)
  std::vector<double> ka;                      // analytic bodies
  std::vector<double> lambda_over_l;           // ships
  double heading_deg = 180;
  bool free = false, fixed = false;            // analytic bodies are fixed unless --free; ships free unless --fixed
  std::vector<std::string> dof;                // free modes (default: analytic surge,sway,heave; ship all six)
  std::optional<std::vector<double>> gyration_m;  // kxx, kyy, kzz about G
  std::optional<double> roll_damping_ratio;    // overrides the ship file's viscous_damping_ratio
  // Radiation alone: the body oscillated in this mode (surge ... yaw) with no incident wave, so the drift is the
  // radiated waves' own and the far field their momentum flux (a check of eq. (9)'s motion terms); per xi^2
  // (translations) or (xi / k)^2 (rotations), nondimensional as the wave drift
  std::optional<std::string> radiation;
  bool json = false;
  std::optional<std::string> out_dir;
  double panels_per_wavelength = 20;
  int steps_per_period = 40;
  int periods = 14, ramp_periods = 3, analysis_periods = 5;
  double domain_wavelengths = 5.0, beach_wavelengths = 2.0, beach_strength = 1.0;
  std::optional<double> min_domain_m, max_fs_panel_m;
  double far_field_wavelengths = 1.5;
  std::string solve_mode = "operator";         // operator | lu
  bool deterministic = false;                  // CPU-independent factorisation and products (det_linalg.h)
  double froude_number = 0;                    // forward speed U / sqrt(g L)
  bool zero_speed_free_surface = false;        // at speed: the free surface keeps its zero-speed conditions
  double panels_per_short_wavelength = 10;     // at speed: per wavelength of the shortest wave (0: not sized to it)
  double downstream_wavelengths = 0;           // at speed: the free surface this much further out downstream
  int downstream_column_density = 1;           // at speed: this many times the columns downstream
  bool delta_grad_by_parts = false;            // eq. (9)'s delta . grad term by parts (drift.h: DriftOptions)
};

int PanelDriftMain(const PanelDriftOptions& opt);

// The six modes' names in their order (surge, sway, heave, roll, pitch, yaw): --dof, --radiation, the JSON keys.
const std::vector<std::string>& PanelDriftModeNames();
// The analytic bodies (hemisphere, cylinder, box, wigley): --ka, fixed unless --free; the rest are ship files.
bool IsAnalyticBody(const std::string& body);
// The checks that need no mesh (panel_drift_options.cc): empty when fine, else the message naming the flag.
// analytic: BODY is one of the analytic bodies (else a ship file).
std::optional<std::string> CheckPanelDriftOptions(const PanelDriftOptions& o, bool analytic);

// Adds `drift` under the `panel` group (tools/commands/panel_command.h).
CommandHandler AddPanelDriftCommand(CLI::App* panel);

// --downstream-wavelengths and --downstream-column-density (the free surface stretched downstream at speed), in
// `group`: shared by panel drift, panel turn and panel hydro-db.
void AddDownstreamOptions(CLI::App* c, PanelDriftOptions* o, const std::string& group);

}  // namespace shipsim::tools

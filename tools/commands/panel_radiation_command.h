// `shipsim panel radiation BODY --mode heave|surge --ka LIST [--json]`: added mass and radiation damping from
// forced oscillation in the time-domain Rankine panel solver (rt_core/panel/radiation.h), nondimensional as Hulme
// (1982): A' = A / (rho V), B' = B / (rho V omega), ka = omega^2 a / g with a the body's characteristic length
// (radius of the hemisphere and the cylinder, half-beam of the box, the Wigley hull and ships). With --json stdout
// is a JSON array of objects with (at least) the keys `ka`, `added_mass_nd`, `damping_nd`; progress goes to stderr.
// --out DIR writes <name>_<mode>_radiation.csv, the force histories (<name>_<mode>_force.csv), an SVG plot and,
// per ka, the last state as VTK (<name>_<mode>_ka<ka>_fields.vtp: potential, phi_t, pressure on the body;
// elevation, potential, velocity on the free surface, the horizontal velocity from the B-spline gradient) and a
// PNG of the wave elevation.
// --froude-number F runs at forward speed (Neumann-Kelvin, rt_core/panel/time_domain.h); every row then also has
// the cross-coupling terms: `added_mass_column` and `damping_column`, objects keyed surge..yaw with A_jk, B_jk
// (SI) of the force in mode j from the oscillation in --mode k, and their Hulme-style nondimensional values
// (`..._nd`: over rho V a^p, p the number of rotational indices, B also over omega); `froude_number`,
// `forward_speed_mps`, `froude_length_m`, `tau` and `near_critical_tau` (|tau - 1/4| < 0.05, with a warning on
// stderr: no periodic solution there), and the Courant and panel Froude numbers of the run. Every row has
// `periodicity_error` (RadiationResult).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tools/commands/command.h"
#include "tools/commands/panel_mesh_command.h"

namespace shipsim::tools {

struct PanelRadiationOptions {
  PanelMeshOptions body;                  // BODY and its mesh options (shared with `panel mesh`)
  std::string mode = "heave";             // surge | sway | heave | roll | pitch | yaw
  std::vector<double> ka;
  bool json = false;
  std::optional<std::string> out_dir;
  std::optional<std::string> reference_csv;  // ka,A_nd,B_nd rows to plot and compare with (e.g. Hulme's table)
  double panels_per_wavelength = 20;
  int steps_per_period = 40;
  int periods = 14, ramp_periods = 3, analysis_periods = 5;
  double domain_wavelengths = 5.0, beach_wavelengths = 2.0, beach_strength = 1.0;
  std::string solve_mode = "operator";    // operator | lu
  // Forward speed: Fn = U / sqrt(g L), L the ship's Lpp (the body's waterline length for the analytic bodies);
  // ka is then of the frequency of oscillation (the encounter frequency).
  double froude_number = 0;
  bool zero_speed_free_surface = false;   // TimeDomainOptions::speed_in_free_surface = false
};

int PanelRadiationMain(const PanelRadiationOptions& opt);


// `shipsim panel convergence hemisphere --mode M --ka K [--out DIR] [--reference CSV]`: A' and B' at one ka as the
// body panels, the free-surface panels per wavelength, the free-surface extent and the time step are refined one
// at a time from the defaults (CSV + SVG; stdout JSON rows). For docs/seakeeping.md.
int PanelConvergenceMain(const PanelRadiationOptions& opt);
CommandHandler AddPanelConvergenceCommand(CLI::App* panel);

// Adds `radiation` under the `panel` group (tools/commands/panel_command.h).
CommandHandler AddPanelRadiationCommand(CLI::App* panel);

}  // namespace shipsim::tools

// `shipsim panel spectrum BODY --ka K [--froude-number F] [--scheme semi-lagrangian|explicit] [--filter EPS]
// [--json] [--out DIR]`: the eigenvalues of the free surface's time step as a matrix (rt_core/panel/step_spectrum.h)
// for the free surface `panel radiation` would use at that ka, with the body held and no incident wave: the
// stability analysis of docs/forward_speed.md for any body, speed and scheme. The scheme is stable iff the spectral
// radius is at most 1. Dense, O(n_fs^3): meant for meshes up to a few thousand free-surface panels (more is
// refused). The beach is off unless --beach-strength is given, so that nothing damps by construction.
// stdout: one line, or with --json an object with (at least) `spectral_radius`, `unstable_count`, `n_fs`,
// `froude_number`, `scheme`, `filter`, the Courant and panel Froude numbers. --out DIR writes
// <body>_spectrum.csv (re, im, abs of every eigenvalue) and <body>_spectrum.svg (the eigenvalues and the unit
// circle). Bad input: a message and exit 2.
#pragma once

#include <optional>
#include <string>

#include "tools/commands/command.h"
#include "tools/commands/panel_mesh_command.h"

namespace shipsim::tools {

struct PanelSpectrumOptions {
  PanelMeshOptions body;
  double ka = 1.0;
  double froude_number = 0;
  std::string scheme = "semi-lagrangian";  // semi-lagrangian | explicit
  std::optional<double> filter;            // TimeDomainOptions::speed_filter (default: the solver's)
  double panels_per_wavelength = 10, domain_wavelengths = 3.0, beach_wavelengths = 1.0, beach_strength = 0.0;
  int steps_per_period = 40;
  int max_fs = 3000;
  bool json = false;
  std::optional<std::string> out_dir;
};

int PanelSpectrumMain(const PanelSpectrumOptions& opt);
CommandHandler AddPanelSpectrumCommand(CLI::App* panel);

}  // namespace shipsim::tools

// `shipsim panel hydro-db SHIP --speeds LIST --headings LIST --lambda-over-l LIST --out FILE`: a hydrodynamic
// database from the panel solver, so that the tick's reduced-order model (rt_core/seakeeping/reduced_order.h) can
// run on panel results instead of VERES. Every (speed, heading, lambda/L) of the grid is one `panel drift` case
// (rt_core/panel/wave_response.h; the ship free, its set-up as `panel drift`'s, held in yaw at speed: see
// panel_drift_command.h), and FILE gets the database format of docs/hydro_database.md (NetCDF-4, config/hydro_db_file.h):
// `rao` (m/m, rad/m) and `drift_force` (N/m^2, N m/m^2, all six components) about G, per forward_speed (m/s),
// wave_direction and omega (the wave frequency). No added mass, damping or excitation (the free runs do not
// separate them).
//
//   --speeds LIST       forward speeds [m/s], >= 0 (0: zero speed); and/or --froude-numbers LIST (U / sqrt(g Lpp))
//   --headings LIST     [deg] in 0..180, as `panel drift --heading` (180 head seas, 90 beam seas from starboard,
//                       0 following); the other side (180..360) is completed by port-starboard symmetry (sway, roll,
//                       yaw and the drift's y, roll and yaw components negated), as the VERES importer does
//   --lambda-over-l LIST
//   --jobs N            cases run at once, one per worker thread (default 1; each holds its own dense system:
//                       about 1 GB at the ship defaults). With N > 1 OpenBLAS runs single-threaded in each.
//
// Progress on stderr: one line per case as it ends (its drift, RAOs and time) with the cases left and an estimate of
// the time left. Resumable: every finished case is appended at once to FILE.cases.jsonl (one JSON object per line:
// its key, the settings' fingerprint, the RAO and the drift); a rerun with the same settings reuses the cases found
// there and runs only the rest (an interrupted last line, or cases of other settings, are not reused, and the
// message says how many). Cases near tau = 1/4 (no periodic solution) are written all the same and listed at the end.
// A case whose solution diverged (PanelCaseDiverged) is written as unknown - NaN in its RAOs and drift, which the
// reduced-order model reads as zero - and listed in the provenance and at the end: its numbers are not data.
// Exit 0 ok, 2 bad input (the flag named), 1 a case that failed (the finished ones stay in FILE.cases.jsonl).
#pragma once

#include <array>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "tools/commands/command.h"
#include "tools/commands/panel_drift_command.h"

namespace shipsim::tools {

struct PanelHydroDbOptions {
  PanelDriftOptions run;               // the body, the ship's modes and damping, the time-domain settings
  std::vector<double> speeds_mps, froude_numbers, headings_deg;
  std::string out;
  int jobs = 1;
};

// A case's RAOs (per unit amplitude, about G) and drift (per amplitude squared) that are no first-order solution: a
// non-finite value, a translation beyond 10 m/m or a rotation beyond 1 rad/m (57 deg/m: resonant roll with viscous
// damping stays below a tenth of it), a drift force beyond rho g L^2 or moment beyond rho g L^3 per m^2 (the
// largest physical values in the S-175's database are below a thousandth of these). The time-domain solution grows
// without bound where the linear problem has none (following seas at speed, tau below or near 1/4: the S-175 at
// Fn 0.15 in lambda/L 1.4 and 1.6 following waves gave 76 m/m and 1e33).
bool PanelCaseDiverged(const std::array<std::complex<double>, 6>& rao, const std::array<double, 6>& drift,
                       double length_m, double rho_kgpm3, double g_mps2);

int PanelHydroDbMain(const PanelHydroDbOptions& opt);
CommandHandler AddPanelHydroDbCommand(CLI::App* panel);

}  // namespace shipsim::tools

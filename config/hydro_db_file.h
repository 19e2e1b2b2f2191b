// The hydrodynamic database file (rt_core/seakeeping/hydro_db.h in memory) and its importers. The only user of the
// NetCDF C library (libnetcdf). The format is documented in docs/hydro_database.md.
//
// The file is NetCDF-4 in Capytaine's dataset layout (Capytaine's `assemble_dataset` + `separate_complex_values`),
// so that a Capytaine result, or a WAMIT result converted with Capytaine, reads directly:
//  - dimensions/coordinates `omega` (rad/s, wave frequency), `wave_direction` (rad, direction of travel, pi = head
//    seas), `radiating_dof`, `influenced_dof` (strings "Surge" ... "Yaw"), `complex` (strings "re", "im");
//  - `added_mass`, `radiation_damping` (.., omega, radiating_dof, influenced_dof), `excitation_force`
//    (.., wave_direction, omega, influenced_dof, complex), as Capytaine writes them;
//  - shipsim's additions: a `forward_speed` dimension and coordinate (m/s) leading every per-case variable (a plain
//    Capytaine file has a scalar `forward_speed` and reads as one speed), `rao` (forward_speed, wave_direction,
//    omega, influenced_dof, complex; m/m, rad/m), `drift_force` (forward_speed, wave_direction, omega,
//    influenced_dof; real, N/m^2 and N m/m^2, NaN where unknown), the global attributes `shipsim_format_version`,
//    `provenance`, `body_name` and the variables `rho`, `g`, `water_depth` (Capytaine's), `motion_reference`
//    (3, m, seakeeping frame).
// A plain Capytaine file has no `rao`: LoadHydroDatabase computes the RAOs from excitation, added mass, damping,
// `inertia_matrix` and `hydrostatic_stiffness` when all are present ((-w^2 (M + A) - i w B + C) X = F per
// frequency, direction and speed) and says so in `provenance`.
//
// Set-up time only (heap, I/O); never on the real-time path.
#pragma once

#include <array>
#include <expected>
#include <string>

#include "config/config.h"
#include "rt_core/seakeeping/hydro_db.h"

namespace shipsim::config {

// Reads and validates a database file: shipsim's own (shipsim_format_version attribute) or a plain Capytaine
// dataset. Every error names the file (Diagnostic::file) and the variable (Diagnostic::key); line is 0.
// A file that fails any check yields no database.
std::expected<seakeeping::HydroDatabase, Diagnostics> LoadHydroDatabase(const std::string& path);

// Writes `db` as a NetCDF-4 file in shipsim's layout (overwrites `path`). Validates `db` first (array sizes
// against the axes, ascending finite axes); the error message names the path and what is wrong.
std::expected<void, std::string> WriteHydroDatabase(const seakeeping::HydroDatabase& db, const std::string& path);

// Validation of an in-memory database (the same checks LoadHydroDatabase applies); empty: valid. `file` names the
// source in the diagnostics.
Diagnostics ValidateHydroDatabase(const seakeeping::HydroDatabase& db, const std::string& file);

// RAOs from the radiation and excitation data of `db` (added_mass, radiation_damping, excitation must be present)
// and a rigid body's 6x6 inertia and hydrostatic stiffness matrices about db.motion_reference_m (row: influenced
// dof, column: radiating dof, as Capytaine writes inertia_matrix and hydrostatic_stiffness): per speed, frequency
// and direction (-w^2 (M + A) - i w B + C) X = F, time factor e^{-i omega t}, A_ij the force in dof i due to motion
// j. No viscous damping. Replaces db.rao; an error when a part is missing or the system is singular.
std::expected<void, std::string> ComputeRaos(seakeeping::HydroDatabase& db, const std::array<double, 36>& inertia,
                                             const std::array<double, 36>& stiffness);

// ShipX/VERES output of one loading condition: .re1 (motion transfer functions), .re2 (mean drift coefficients),
// .re8 (wave excitation). Converted to the conventions of hydro_db.h (see docs/hydro_database.md): heading
// 0 = head seas -> wave_direction pi, VERES axes -> seakeeping frame, the one-sided 0..180 deg heading range
// completed by port-starboard symmetry, the drift coefficients sigma made dimensional. re2 or re8 may be empty
// (their part is then absent); re1 is required.
std::expected<seakeeping::HydroDatabase, std::string> ImportVeres(const std::string& re1, const std::string& re2,
                                                                  const std::string& re8);

}  // namespace shipsim::config

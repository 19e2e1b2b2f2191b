// The hydrodynamic database in memory: what a frequency-domain seakeeping computation (VERES strip theory, a BEM
// such as Capytaine, later shipsim's own panel solver) gives per forward speed, wave direction and wave frequency.
// Plain data, built once at set-up (config/hydro_db_file.h reads and writes it as NetCDF-4 in Capytaine's layout);
// the tick only reads it (rt_core/seakeeping/reduced_order.h).
//
// Conventions (those of the file, which are Capytaine's, so that a Capytaine result reads without conversion):
//  - frame: the seakeeping frame of rt_core/seakeeping/frames.h: x forward, y to port, z up, origin midship on the
//    calm waterline; degrees of freedom in the order surge, sway, heave, roll, pitch, yaw (rotations about x, y, z
//    of that frame);
//  - wave_direction beta: the direction the waves travel TO, counter-clockwise from +x: pi = head seas, pi/2 = beam
//    seas coming from starboard; the axis covers the full circle [0, 2 pi) in ascending order (an importer of
//    one-sided data completes it by port-starboard symmetry and says so in `provenance`);
//  - omega: the wave (not encounter) frequency in rad/s, ascending;
//  - forward_speed: m/s, ascending, at least one value;
//  - complex amplitudes per unit wave amplitude, time factor e^{-i omega t} (Capytaine's): a quantity is
//    q(t) = Re(Q e^{-i omega t}) when the incident elevation at the origin is Re(e^{-i omega t}) = cos(omega t);
//    RAOs in m/m for translations and rad/m for rotations, about `motion_reference_m`;
//  - mean (second-order) drift per unit amplitude squared, dimensional: N/m^2 for forces, N m/m^2 for moments,
//    about `motion_reference_m`, seakeeping frame; NaN where the source gives nothing for that dof.
#pragma once

#include <array>
#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace shipsim::seakeeping {

inline constexpr int kHydroDof = 6;  // surge, sway, heave, roll, pitch, yaw
inline constexpr int kHydroDbFormatVersion = 1;

struct HydroDatabase {
  int format_version = kHydroDbFormatVersion;
  std::string body_name;             // e.g. "s175"
  std::string provenance;            // program, version, case, who converted it and how (free text)
  double rho_kgpm3 = 0;
  double g_mps2 = 0;
  double water_depth_m = 0;          // +inf: deep water
  std::array<double, 3> motion_reference_m{};  // seakeeping frame

  std::vector<double> forward_speed_mps;   // ns
  std::vector<double> wave_direction_rad;  // nb
  std::vector<double> omega_radps;         // nw

  // Index of (speed s, direction b, frequency w, dof d): ((s * nb + b) * nw + w) * 6 + d. Empty when absent.
  std::vector<std::complex<double>> rao;
  std::vector<std::complex<double>> excitation;  // N/m, N m/m
  std::vector<double> drift;                     // N/m^2, N m/m^2; NaN where unknown
  // Index of (speed s, frequency w, radiating i, influenced j): ((s * nw + w) * 6 + i) * 6 + j. Empty when absent.
  std::vector<double> added_mass;         // kg, kg m, kg m^2
  std::vector<double> radiation_damping;  // kg/s, ...

  size_t ns() const noexcept { return forward_speed_mps.size(); }
  size_t nb() const noexcept { return wave_direction_rad.size(); }
  size_t nw() const noexcept { return omega_radps.size(); }
  size_t Index(size_t s, size_t b, size_t w, int d) const noexcept { return ((s * nb() + b) * nw() + w) * 6 + d; }
  size_t RadiationIndex(size_t s, size_t w, int i, int j) const noexcept { return ((s * nw() + w) * 6 + i) * 6 + j; }
  bool has_rao() const noexcept { return !rao.empty(); }
  bool has_drift() const noexcept { return !drift.empty(); }
};

}  // namespace shipsim::seakeeping

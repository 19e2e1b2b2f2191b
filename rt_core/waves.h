// The one wave model: linear (Airy) deep-water waves, used by the loop's records, the DDS wave field, the panel
// solver's incident wave and the tests. Header-only and allocation-free; the transcendentals are det_math's, so a
// wave evaluated in the tick gives the same bits on every CPU. g is always the caller's (the ship file's
// `environment.gravity`): there is no default g here.
//
// Conventions. A sea state is given as mariners give it: the direction the waves come FROM, clockwise from north
// (WaveEnvironment). A PlaneWave is one component in a horizontal frame (x, y): it travels TO the direction
// `to_rad`, measured from +x towards +y. In the earth frame (x north, y east) that is clockwise from north and
// to = from + pi. The panel solver's frame (x forward, y port, z up) gets its PlaneWave from
// rt_core/seakeeping/frames.h, the one place that converts. Depth is measured down from the calm surface.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "rt_core/det_math.h"

namespace shipsim {

// The spectrum of an irregular sea (rt_core/sea_state.h builds its components).
enum class WaveSpectrum : uint8_t {
  kRegular = 0,            // one regular wave: height_m = H, period_s = T
  kJonswap = 1,            // height_m = Hs, period_s = Tp, peak enhancement gamma
  kPiersonMoskowitz = 2,   // height_m = Hs, period_s = Tp (JONSWAP with gamma = 1)
};

// A sea state as a scenario, the instructor or a console gives it; zero height or period = calm water. Plain,
// fixed-size data (it travels in commands, records and DDS samples).
struct WaveEnvironment {
  double height_m = 0;        // regular: wave height H (crest to trough); irregular: significant height Hs
  double period_s = 0;        // regular: wave period T; irregular: peak period Tp
  double direction_rad = 0;   // direction the waves come FROM, clockwise from north (irregular: the mean direction)
  WaveSpectrum spectrum = WaveSpectrum::kRegular;
  double gamma = 3.3;         // JONSWAP peak enhancement factor (ignored otherwise)
  double spreading_s = 0;     // cos-2s directional spreading exponent s; 0 = long-crested
  uint16_t n_frequencies = 0; // irregular: number of frequency components (0: the sea-state builder's default)
  uint16_t n_directions = 1;  // irregular, short-crested: number of directions
  uint64_t seed = 1;          // irregular: the random phases' seed (the same seed, the same sea, bit for bit)
  bool regular() const noexcept { return spectrum == WaveSpectrum::kRegular; }
};

namespace waves {

inline constexpr double kTwoPi = 2 * std::numbers::pi;

// Deep-water dispersion omega^2 = g k.
constexpr double DeepWaterWavenumber(double omega_radps, double g_mps2) noexcept {
  return omega_radps * omega_radps / g_mps2;
}
constexpr double DeepWaterWavelength(double period_s, double g_mps2) noexcept {
  return g_mps2 * period_s * period_s / kTwoPi;
}
inline double DeepWaterPeriod(double wavelength_m, double g_mps2) noexcept {
  return std::sqrt(kTwoPi * wavelength_m / g_mps2);
}

// zeta = A cos(theta), theta = k (x cos to + y sin to) - omega t + phase.
struct PlaneWave {
  double amplitude_m = 0;
  double omega_radps = 0;
  double k_1pm = 0;           // wavenumber (deep water: omega^2 / g)
  double to_rad = 0;          // direction of travel, from +x towards +y
  double phase_rad = 0;       // phase at the frame's origin at t = 0
  bool active() const noexcept { return amplitude_m != 0 && omega_radps > 0; }
};

// The earth-frame component of a regular sea state (phase zero at the earth origin at t = 0); calm water, or a
// non-finite value, gives an inactive wave.
inline PlaneWave EarthWave(const WaveEnvironment& env, double g_mps2) noexcept {
  PlaneWave w;
  if (!(env.height_m > 0) || !(env.period_s > 0) || !std::isfinite(env.height_m) || !std::isfinite(env.period_s) ||
      !std::isfinite(env.direction_rad))
    return w;
  w.amplitude_m = 0.5 * env.height_m;
  w.omega_radps = kTwoPi / env.period_s;
  w.k_1pm = DeepWaterWavenumber(w.omega_radps, g_mps2);
  w.to_rad = env.direction_rad + std::numbers::pi;
  return w;
}

inline double Phase(const PlaneWave& w, double x_m, double y_m, double t_s) noexcept {
  double s, c;
  dmath::SinCos(w.to_rad, &s, &c);
  return w.k_1pm * (x_m * c + y_m * s) - w.omega_radps * t_s + w.phase_rad;
}

inline double Elevation(const PlaneWave& w, double x_m, double y_m, double t_s) noexcept {
  if (!w.active()) return 0;
  return w.amplitude_m * dmath::Cos(Phase(w, x_m, y_m, t_s));
}

// The incident flow at a point `depth_m` below the calm surface (>= 0; the linear theory stops at z = 0).
struct WavePoint {
  double elevation_m = 0;     // of the surface above the point
  double potential_m2ps = 0;  // phi = (g A / omega) e^{-k d} sin(theta)
  double phi_t_m2ps2 = 0;     // d phi / dt
  double vx_mps = 0, vy_mps = 0;  // orbital velocity along the frame's x and y
  double w_up_mps = 0;        // orbital velocity upward
  double dynamic_pressure_pa = 0;  // -rho d phi / dt = rho g A e^{-k d} cos(theta)
  double ax_mps2 = 0, ay_mps2 = 0, a_up_mps2 = 0;  // d/dt of the orbital velocity (= grad phi_t)
};

inline WavePoint AtPoint(const PlaneWave& w, double rho_kgpm3, double g_mps2, double x_m, double y_m, double depth_m,
                         double t_s) noexcept {
  WavePoint p;
  if (!w.active()) return p;
  double st, ct, sb, cb;
  dmath::SinCos(Phase(w, x_m, y_m, t_s), &st, &ct);
  dmath::SinCos(w.to_rad, &sb, &cb);
  const double decay = dmath::Exp(-w.k_1pm * depth_m);
  const double a = g_mps2 * w.amplitude_m / w.omega_radps * decay;  // potential amplitude at the point
  p.elevation_m = w.amplitude_m * ct;
  p.potential_m2ps = a * st;
  p.phi_t_m2ps2 = -a * w.omega_radps * ct;
  const double v = a * w.k_1pm;  // = omega A e^{-kd} in deep water
  p.vx_mps = v * ct * cb;
  p.vy_mps = v * ct * sb;
  p.w_up_mps = v * st;
  p.dynamic_pressure_pa = -rho_kgpm3 * p.phi_t_m2ps2;
  const double acc = v * w.omega_radps;
  p.ax_mps2 = acc * st * cb;
  p.ay_mps2 = acc * st * sb;
  p.a_up_mps2 = -acc * ct;
  return p;
}

// Encounter frequency of an observer moving with velocity (vx, vy) in the wave's frame: omega - k (v . e_to).
// Head seas raise it, following seas lower it (and may make it negative: the observer overtakes the waves).
inline double EncounterFrequency(const PlaneWave& w, double vx_mps, double vy_mps) noexcept {
  double s, c;
  dmath::SinCos(w.to_rad, &s, &c);
  return w.omega_radps - w.k_1pm * (vx_mps * c + vy_mps * s);
}

}  // namespace waves
}  // namespace shipsim

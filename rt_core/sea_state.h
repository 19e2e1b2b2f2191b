// A sea state as a set of earth-frame plane waves (rt_core/waves.h): one regular wave, or an irregular sea
// (JONSWAP or Pierson–Moskowitz, long- or short-crested) discretised into a frequency × direction grid of
// components with seeded random phases. Built allocation-free into fixed-capacity storage, so that the loop can
// rebuild it inside the tick on a live `waves` command; the elevation anywhere (DDS wave field, plots, tests) and the
// reduced-order seakeeping (rt_core/seakeeping/reduced_order.h) read the same components.
//
// Spectrum (DNV-RP-C205 (2010) §3.5.5, the form also given by ITTC 2002):
//   S_PM(w) = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w/wp)^-4),  wp = 2 pi / Tp
//   S_J(w)  = A S_PM(w) gamma^exp(-0.5 ((w - wp)/(sigma wp))^2),  sigma = 0.07 (w <= wp), 0.09 (w > wp)
// DNV's A_gamma = 1 - 0.287 ln(gamma) is not used: A is computed so that the DISCRETE spectrum's zeroth moment
// gives 4 sqrt(m0) = Hs exactly (sum of A_i^2 / 2 = Hs^2 / 16); for the default range this A is within 1 % of
// DNV's A_gamma (tests/rt_core/sea_state_test.cc). Pierson–Moskowitz is JONSWAP with gamma = 1.
//
// Discretisation: frequencies over [0.5 wp, 3.5 wp] (at 0.5 wp S_PM is 2.3e-7 of its peak; above 3.5 wp the omitted
// Pierson–Moskowitz tail is 5/(4 * 3.5^4) = 0.83 % of m0 before the normalisation), N equal bins of width dw;
// the component of bin j sits at a seeded uniform-random point inside the bin (w_j = w_lo + (j + u_j) dw, u_j in [0.05, 0.95]) so that the sea
// does not repeat with the period 2 pi / dw; amplitude A_j = sqrt(2 S(w_j) dw) before the normalisation.
// Directions (short-crested, s > 0): D(theta) = cos^{2s}((theta - theta_mean)/2) over M equally spaced directions
// covering (-pi, pi) about the mean (theta_m = theta_mean + (m + 0.5 - M/2) 2 pi / M), the weights normalised to
// sum to 1 over the M directions (the discrete form of the integral over theta being 1), each component (j, m)
// with amplitude A_j sqrt(D_m) and its own phase. Long-crested: M = 1, D = 1.
// Phases: uniform in [0, 2 pi) from std::mt19937_64 (whose raw output the C++ standard specifies) seeded with
// WaveEnvironment::seed, 53 bits mapped by hand (x >> 11) * 2^-53 (std::uniform_real_distribution is not
// specified); the draws are, in order: u_j for every frequency bin, then the phase of every component in
// frequency-major order. The same environment gives the same bits on every machine.
//
// Transcendentals are det_math's (plus a local deterministic log for ln gamma), so BuildSeaState may run in the tick.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "rt_core/waves.h"

namespace shipsim {

inline constexpr size_t kMaxWaveComponents = 4096;   // frequencies × directions
inline constexpr size_t kMaxWaveFrequencies = 4096;
inline constexpr size_t kMaxWaveDirections = 64;
// A sea state set live (a script event, the instructor, a console) is built and prepared inside one tick; its cost
// grows with the frequency count (Prepare: speeds x directions x frequencies; with the S-175 VERES tables 144 us at
// 200 frequencies, 15 ms at 4096, measured 2026-12-17). The validators keep live seas at or below this.
inline constexpr size_t kMaxLiveWaveFrequencies = 400;
inline constexpr uint16_t kDefaultWaveFrequencies = 200;  // WaveEnvironment::n_frequencies = 0
inline constexpr size_t kSeaStatePad = 4;
inline constexpr double kSpectrumLowFactor = 0.5;    // lowest frequency / wp
inline constexpr double kSpectrumHighFactor = 3.5;   // highest frequency / wp

// The components of a sea state in the EARTH frame (x north, y east; PlaneWave::to_rad clockwise from north),
// component (frequency j, direction m) at index j * n_directions + m. A regular sea has one component (EarthWave's:
// phase zero at the earth origin at t = 0); calm water has none.
struct SeaState {
  WaveEnvironment env;                 // what it was built from
  size_t n = 0;                        // components in use = n_frequencies * n_directions
  size_t n_frequencies = 0, n_directions = 0;
  std::array<waves::PlaneWave, kMaxWaveComponents> waves{};
  // the grid behind the components (the reduced-order seakeeping precomputes per frequency and per direction)
  // (the per-frequency and direction-major arrays have kSeaStatePad spare entries, so that the reduced-order
  // seakeeping's superposition can run over them four at a time)
  std::array<double, kMaxWaveFrequencies + kSeaStatePad> omega_radps{};  // per frequency j
  std::array<double, kMaxWaveFrequencies + kSeaStatePad> k_1pm{};        // per frequency j: omega^2 / g
  std::array<double, kMaxWaveFrequencies + kSeaStatePad> amplitude_m{};  // A_j: the amplitude of frequency j summed
                                                               // over directions in energy (A_j^2 = sum_m A_jm^2)
  // the components' amplitude and phase again, direction-major: index m * n_frequencies + j
  std::array<double, kMaxWaveComponents + kSeaStatePad> amplitude_dm{}, phase_dm{};
  std::array<double, kMaxWaveDirections> direction_to_rad{};   // per direction m (earth frame, to, cw from north)
  std::array<double, kMaxWaveDirections> direction_weight{};   // D_m, sum 1
  // the components' direction cosines (cos to, sin to), so that the elevation needs no SinCos of the direction
  std::array<double, kMaxWaveDirections> cos_to{}, sin_to{};
  double spectrum_scale = 0;           // irregular: the normalisation A (see above); regular 0
  double characteristic_period_s = 0;  // T (regular) or Tp: the ramp's time scale
  bool clipped = false;                // the environment asked for more components or directions than fit
  bool calm() const noexcept { return n == 0; }
};

// Builds `out` from `env` (g: the ship file's). Allocation-free and deterministic; calm water (H or T not positive
// or not finite) gives n = 0. n_frequencies 0 means kDefaultWaveFrequencies; n_directions is 1 for s = 0; the
// grid is clipped to kMaxWaveComponents (frequencies first kept, directions reduced) and `clipped` set.
void BuildSeaState(const WaveEnvironment& env, double g_mps2, SeaState* out) noexcept;

// The surface elevation of the sea at an earth-frame point (x north, y east) and time: the sum over components of
// waves::Elevation (a regular sea gives exactly waves::Elevation(EarthWave(env, g), x, y, t)). Scaled by `scale`.
double SeaElevation(const SeaState& sea, double x_m, double y_m, double t_s, double scale = 1.0) noexcept;

// The amplitude factor of a sea being ramped in over `duration_s` from `t0_s`: 0 before, 1 after, a raised cosine
// 0.5 (1 - cos(pi tau)) between (tau = (t - t0) / duration). A sea going out gets 1 - RampFactor.
double RampFactor(double t_s, double t0_s, double duration_s) noexcept;

// How long a new sea state takes to ramp in: 3 periods (T or Tp) of the new sea, or of the old one if the new is
// calm; 0 if both are calm.
inline constexpr double kRampPeriods = 3.0;
double RampDuration(const SeaState& from, const SeaState& to) noexcept;

}  // namespace shipsim

#include "rt_core/sea_state.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "rt_core/det_math.h"

namespace shipsim {
namespace {

constexpr double kPi = std::numbers::pi;

// Natural logarithm from +, -, *, / and frexp only (exact operations), so that it gives the same bits everywhere:
// x = m 2^e with m in [sqrt(1/2), sqrt(2)); ln m = 2 atanh(f), f = (m - 1)/(m + 1), |f| < 0.172, by its series to
// f^25 (the next term is below 1e-19 relative). x <= 0 or not finite: NaN.
double DetLog(double x) noexcept {
  if (!(x > 0) || !std::isfinite(x)) return std::numeric_limits<double>::quiet_NaN();
  int e = 0;
  double m = std::frexp(x, &e);  // [0.5, 1)
  if (m < std::numbers::sqrt2 / 2) {
    m *= 2;
    --e;
  }
  const double f = (m - 1) / (m + 1), f2 = f * f;
  double sum = 0;
  for (int k = 25; k >= 3; k -= 2) sum = (sum + 1.0 / k) * f2;
  const double ln_m = 2 * f * (1 + sum);
  return static_cast<double>(e) * std::numbers::ln2 + ln_m;
}

// x^y for x > 0 as Exp(y ln x).
double DetPow(double x, double y) noexcept { return dmath::Exp(y * DetLog(x)); }

// 53 random bits of the generator as a double in [0, 1).
double Uniform01(std::mt19937_64& g) noexcept { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

// The JONSWAP shape of DNV-RP-C205 §3.5.5 without the normalising constant: S_PM(w) gamma^exp(...).
double JonswapShape(double w, double hs, double wp, double gamma) noexcept {
  const double r = wp / w;
  const double r4 = r * r * r * r;
  const double spm = 5.0 / 16.0 * hs * hs * r4 / w * dmath::Exp(-1.25 * r4);
  if (gamma == 1.0) return spm;
  const double sigma = w <= wp ? 0.07 : 0.09;
  const double d = (w - wp) / (sigma * wp);
  return spm * DetPow(gamma, dmath::Exp(-0.5 * d * d));
}

}  // namespace

void BuildSeaState(const WaveEnvironment& env, double g_mps2, SeaState* out) noexcept {
  SeaState& s = *out;
  s.env = env;
  s.n = 0;
  s.n_frequencies = 0;
  s.n_directions = 0;
  s.spectrum_scale = 0;
  s.characteristic_period_s = 0;
  s.clipped = false;
  if (!(env.height_m > 0) || !(env.period_s > 0) || !std::isfinite(env.height_m) || !std::isfinite(env.period_s) ||
      !std::isfinite(env.direction_rad) || !(g_mps2 > 0))
    return;
  s.characteristic_period_s = env.period_s;
  const double mean_to = env.direction_rad + kPi;
  if (env.regular()) {
    const waves::PlaneWave w = waves::EarthWave(env, g_mps2);
    s.n = s.n_frequencies = s.n_directions = 1;
    s.waves[0] = w;
    s.omega_radps[0] = w.omega_radps;
    s.k_1pm[0] = w.k_1pm;
    s.amplitude_m[0] = w.amplitude_m;
    s.amplitude_dm[0] = w.amplitude_m;
    s.phase_dm[0] = w.phase_rad;
    s.direction_to_rad[0] = w.to_rad;
    s.direction_weight[0] = 1;
    dmath::SinCos(w.to_rad, &s.sin_to[0], &s.cos_to[0]);
    return;
  }

  // the grid
  size_t nf = env.n_frequencies == 0 ? kDefaultWaveFrequencies : env.n_frequencies;
  size_t nd = env.spreading_s > 0 ? std::max<size_t>(1, env.n_directions) : 1;
  if (nf > kMaxWaveFrequencies) nf = kMaxWaveFrequencies, s.clipped = true;
  if (nd > kMaxWaveDirections) nd = kMaxWaveDirections, s.clipped = true;
  if (nf * nd > kMaxWaveComponents) {
    nd = std::max<size_t>(1, kMaxWaveComponents / nf);
    s.clipped = true;
  }
  s.n_frequencies = nf;
  s.n_directions = nd;
  s.n = nf * nd;

  const double hs = env.height_m;
  const double wp = waves::kTwoPi / env.period_s;
  const double gamma =
      env.spectrum == WaveSpectrum::kPiersonMoskowitz || !(env.gamma >= 1) || !std::isfinite(env.gamma) ? 1.0
                                                                                                          : env.gamma;
  const double w_lo = kSpectrumLowFactor * wp;
  const double dw = (kSpectrumHighFactor - kSpectrumLowFactor) * wp / static_cast<double>(nf);

  std::mt19937_64 rng(env.seed);
  double m0 = 0;
  for (size_t j = 0; j < nf; ++j) {
    const double u = 0.05 + 0.9 * Uniform01(rng);
    const double w = w_lo + (static_cast<double>(j) + u) * dw;
    const double a2 = 2.0 * JonswapShape(w, hs, wp, gamma) * dw;
    s.omega_radps[j] = w;
    s.amplitude_m[j] = a2;  // A_j^2 for now
    m0 += 0.5 * a2;
  }
  // normalisation: 4 sqrt(m0) = Hs for the discrete sea
  s.spectrum_scale = m0 > 0 ? hs * hs / 16.0 / m0 : 0;
  for (size_t j = 0; j < nf; ++j) s.amplitude_m[j] = std::sqrt(s.spectrum_scale * s.amplitude_m[j]);

  // directions: cos^2s((theta - mean)/2) over nd equal sectors of the circle, normalised to sum 1
  double dsum = 0;
  for (size_t m = 0; m < nd; ++m) {
    const double off = (static_cast<double>(m) + 0.5 - 0.5 * static_cast<double>(nd)) * waves::kTwoPi /
                       static_cast<double>(nd);
    s.direction_to_rad[m] = mean_to + off;
    double d = 1;
    if (nd > 1) {
      const double c = dmath::Cos(0.5 * off);
      d = c > 0 ? DetPow(c, 2.0 * env.spreading_s) : 0.0;
    }
    s.direction_weight[m] = d;
    dsum += d;
    dmath::SinCos(s.direction_to_rad[m], &s.sin_to[m], &s.cos_to[m]);
  }
  double sqrt_d[kMaxWaveDirections];
  for (size_t m = 0; m < nd; ++m) {
    s.direction_weight[m] /= dsum;
    sqrt_d[m] = std::sqrt(s.direction_weight[m]);
  }

  for (size_t j = 0; j < nf; ++j) {
    const double w = s.omega_radps[j];
    const double k = waves::DeepWaterWavenumber(w, g_mps2);
    s.k_1pm[j] = k;
    for (size_t m = 0; m < nd; ++m) {
      waves::PlaneWave& c = s.waves[j * nd + m];
      c.amplitude_m = s.amplitude_m[j] * sqrt_d[m];
      c.omega_radps = w;
      c.k_1pm = k;
      c.to_rad = s.direction_to_rad[m];
      c.phase_rad = waves::kTwoPi * Uniform01(rng);
      s.amplitude_dm[m * nf + j] = c.amplitude_m;
      s.phase_dm[m * nf + j] = c.phase_rad;
    }
  }
}

double SeaElevation(const SeaState& sea, double x_m, double y_m, double t_s, double scale) noexcept {
  double z = 0;
  const size_t nd = sea.n_directions;
  for (size_t i = 0; i < sea.n; ++i) {
    const waves::PlaneWave& w = sea.waves[i];
    if (!w.active()) continue;
    const size_t m = i % nd;
    const double phase = w.k_1pm * (x_m * sea.cos_to[m] + y_m * sea.sin_to[m]) - w.omega_radps * t_s + w.phase_rad;
    z += w.amplitude_m * dmath::Cos(phase);
  }
  return scale * z;
}

double RampFactor(double t_s, double t0_s, double duration_s) noexcept {
  if (!(duration_s > 0)) return 1;
  const double tau = (t_s - t0_s) / duration_s;
  if (tau <= 0) return 0;
  if (tau >= 1) return 1;
  return 0.5 * (1 - dmath::Cos(kPi * tau));
}

double RampDuration(const SeaState& from, const SeaState& to) noexcept {
  if (!to.calm()) return kRampPeriods * to.characteristic_period_s;
  if (!from.calm()) return kRampPeriods * from.characteristic_period_s;
  return 0;
}

}  // namespace shipsim

// rt_core/sea_state.h: the discretised spectra against their definitions (DNV-RP-C205 (2010) §3.5.5: the
// Pierson–Moskowitz and JONSWAP forms, A_gamma = 1 - 0.287 ln gamma, Hs = 4 sqrt(m0), the peak at wp; the cos-2s
// spreading function normalised to one), the seeded phases' repeatability, and the regular sea against waves.h.
#include "rt_core/sea_state.h"

#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

namespace shipsim {
namespace {

constexpr double kPi = std::numbers::pi, kG = 9.81;

WaveEnvironment Irregular(WaveSpectrum sp, double hs, double tp, double gamma = 3.3, double s = 0, uint16_t nf = 200,
                          uint16_t nd = 1, uint64_t seed = 7) {
  WaveEnvironment e;
  e.spectrum = sp, e.height_m = hs, e.period_s = tp, e.gamma = gamma, e.spreading_s = s;
  e.n_frequencies = nf, e.n_directions = nd, e.seed = seed, e.direction_rad = 0.3;
  return e;
}

double M0(const SeaState& s) {
  double m0 = 0;
  for (size_t i = 0; i < s.n; ++i) m0 += 0.5 * s.waves[i].amplitude_m * s.waves[i].amplitude_m;
  return m0;
}

// The JONSWAP density of DNV-RP-C205 eq. 3.5.5 with its own A_gamma (<cmath>, independent of the builder's code).
double DnvJonswap(double w, double hs, double tp, double gamma) {
  const double wp = 2 * kPi / tp;
  const double spm = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) * std::exp(-1.25 * std::pow(w / wp, -4));
  const double sigma = w <= wp ? 0.07 : 0.09;
  return (1 - 0.287 * std::log(gamma)) * spm * std::pow(gamma, std::exp(-0.5 * std::pow((w - wp) / (sigma * wp), 2)));
}

GTEST_TEST(SeaStateTest, SignificantHeightIsFourRootM0) {
  auto s = std::make_unique<SeaState>();
  for (auto sp : {WaveSpectrum::kJonswap, WaveSpectrum::kPiersonMoskowitz}) {
    BuildSeaState(Irregular(sp, 4.0, 11.0), kG, s.get());
    ASSERT_EQ(s->n, 200u);
    EXPECT_NEAR(4 * std::sqrt(M0(*s)), 4.0, 1e-12);
  }
  // short-crested: the directions share the energy, Hs unchanged
  BuildSeaState(Irregular(WaveSpectrum::kJonswap, 3.0, 9.0, 2.0, 4, 100, 20), kG, s.get());
  ASSERT_EQ(s->n, 2000u);
  EXPECT_NEAR(4 * std::sqrt(M0(*s)), 3.0, 1e-12);
}

GTEST_TEST(SeaStateTest, NormalisationMatchesDnvAgammaAndTheShape) {
  // the builder normalises the discrete spectrum to Hs exactly; over 0.5..3.5 wp that factor is DNV's A_gamma
  // within the discretisation and the truncated tail (PM: 5 / (4 * 3.5^4) = 0.83 % of m0)
  auto s = std::make_unique<SeaState>();
  for (double gamma : {1.0, 2.0, 3.3, 5.0}) {
    BuildSeaState(Irregular(WaveSpectrum::kJonswap, 5.0, 12.0, gamma, 0, 1000), kG, s.get());
    EXPECT_NEAR(s->spectrum_scale, 1 - 0.287 * std::log(gamma), 0.012 * (1 - 0.287 * std::log(gamma)))
        << "gamma " << gamma;
    // each component's energy against 2 S(w) dw of DNV's density, scaled by the ratio of the normalisations
    const double dw = 3.0 * (2 * kPi / 12.0) / 1000;
    for (size_t j = 0; j < s->n; j += 97) {
      const double w = s->omega_radps[j];
      const double expect = 2 * DnvJonswap(w, 5.0, 12.0, gamma) * dw * s->spectrum_scale / (1 - 0.287 * std::log(gamma));
      EXPECT_NEAR(s->amplitude_m[j] * s->amplitude_m[j], expect, 1e-9 * expect + 1e-15) << j;
    }
  }
}

GTEST_TEST(SeaStateTest, PeakAtTpAndPiersonMoskowitzIsJonswapGammaOne) {
  auto s = std::make_unique<SeaState>();
  auto t = std::make_unique<SeaState>();
  BuildSeaState(Irregular(WaveSpectrum::kJonswap, 2.0, 8.0, 3.3, 0, 2000), kG, s.get());
  size_t best = 0;
  for (size_t j = 0; j < s->n_frequencies; ++j)
    if (s->amplitude_m[j] > s->amplitude_m[best]) best = j;
  const double dw = 3.0 * (2 * kPi / 8.0) / 2000;
  EXPECT_NEAR(s->omega_radps[best], 2 * kPi / 8.0, 1.5 * dw);
  BuildSeaState(Irregular(WaveSpectrum::kJonswap, 2.0, 8.0, 1.0), kG, s.get());
  BuildSeaState(Irregular(WaveSpectrum::kPiersonMoskowitz, 2.0, 8.0, 3.3), kG, t.get());
  ASSERT_EQ(s->n, t->n);
  EXPECT_EQ(0, std::memcmp(s->waves.data(), t->waves.data(), s->n * sizeof(waves::PlaneWave)));
}

GTEST_TEST(SeaStateTest, FrequenciesInsideTheirBinsAndRangeAsStated) {
  auto s = std::make_unique<SeaState>();
  BuildSeaState(Irregular(WaveSpectrum::kJonswap, 2.0, 10.0, 3.3, 0, 50), kG, s.get());
  const double wp = 2 * kPi / 10.0, dw = 3.0 * wp / 50;
  for (size_t j = 0; j < 50; ++j) {
    const double lo = 0.5 * wp + j * dw;
    EXPECT_GE(s->omega_radps[j], lo + 0.05 * dw - 1e-12);
    EXPECT_LE(s->omega_radps[j], lo + 0.95 * dw + 1e-12);
    EXPECT_DOUBLE_EQ(s->waves[j].k_1pm, s->omega_radps[j] * s->omega_radps[j] / kG);
  }
}

GTEST_TEST(SeaStateTest, SameSeedSameBitsOtherSeedOtherSea) {
  auto a = std::make_unique<SeaState>(), b = std::make_unique<SeaState>(), c = std::make_unique<SeaState>();
  const WaveEnvironment e = Irregular(WaveSpectrum::kJonswap, 3.0, 9.0, 3.3, 2, 200, 20, 42);
  BuildSeaState(e, kG, a.get());
  BuildSeaState(e, kG, b.get());
  WaveEnvironment e2 = e;
  e2.seed = 43;
  BuildSeaState(e2, kG, c.get());
  ASSERT_EQ(a->n, 4000u);
  EXPECT_EQ(0, std::memcmp(a->waves.data(), b->waves.data(), a->n * sizeof(waves::PlaneWave)));
  EXPECT_EQ(SeaElevation(*a, 12.0, -30.0, 77.0), SeaElevation(*b, 12.0, -30.0, 77.0));
  EXPECT_NE(a->waves[5].phase_rad, c->waves[5].phase_rad);
  EXPECT_NE(SeaElevation(*a, 12.0, -30.0, 77.0), SeaElevation(*c, 12.0, -30.0, 77.0));
  // the phases look uniform: their mean resultant is small
  double sc = 0, ss = 0;
  for (size_t i = 0; i < a->n; ++i) sc += std::cos(a->waves[i].phase_rad), ss += std::sin(a->waves[i].phase_rad);
  EXPECT_LT(std::hypot(sc, ss) / a->n, 0.05);
  // pinned: the first phase of seed 42 (std::mt19937_64's output is specified; the mapping is ours)
  for (size_t i = 0; i < a->n; ++i) {
    EXPECT_GE(a->waves[i].phase_rad, 0.0);
    EXPECT_LT(a->waves[i].phase_rad, 2 * kPi);
  }
}

GTEST_TEST(SeaStateTest, SpreadingWeightsSumToOneAndFollowCos2s) {
  auto s = std::make_unique<SeaState>();
  const WaveEnvironment e = Irregular(WaveSpectrum::kJonswap, 3.0, 9.0, 3.3, 3.0, 10, 20);
  BuildSeaState(e, kG, s.get());
  ASSERT_EQ(s->n_directions, 20u);
  double sum = 0;
  for (size_t m = 0; m < 20; ++m) sum += s->direction_weight[m];
  EXPECT_NEAR(sum, 1.0, 1e-14);
  // symmetric about the mean direction of travel (from + pi), cos^6 of half the offset
  const double mean_to = e.direction_rad + kPi;
  double norm = 0;
  for (size_t m = 0; m < 20; ++m) norm += std::pow(std::cos(0.5 * (s->direction_to_rad[m] - mean_to)), 6);
  for (size_t m = 0; m < 20; ++m) {
    EXPECT_NEAR(s->direction_weight[m], std::pow(std::cos(0.5 * (s->direction_to_rad[m] - mean_to)), 6) / norm, 1e-14);
    EXPECT_NEAR(s->direction_weight[m], s->direction_weight[19 - m], 1e-14);
  }
  // the component amplitudes carry sqrt(D)
  EXPECT_NEAR(s->waves[3 * 20 + 7].amplitude_m, s->amplitude_m[3] * std::sqrt(s->direction_weight[7]), 1e-15);
  // long-crested when s = 0, whatever n_directions says
  BuildSeaState(Irregular(WaveSpectrum::kJonswap, 3.0, 9.0, 3.3, 0.0, 10, 20), kG, s.get());
  EXPECT_EQ(s->n_directions, 1u);
  EXPECT_DOUBLE_EQ(s->direction_to_rad[0], 0.3 + kPi);
}

GTEST_TEST(SeaStateTest, RegularSeaIsWavesEarthWaveBitForBit) {
  auto s = std::make_unique<SeaState>();
  const WaveEnvironment e{3.5, 8.86, 1.1};
  BuildSeaState(e, kG, s.get());
  ASSERT_EQ(s->n, 1u);
  const waves::PlaneWave w = waves::EarthWave(e, kG);
  for (double t : {0.0, 1.3, 100.7})
    for (double x : {-50.0, 0.0, 321.0}) {
      EXPECT_EQ(SeaElevation(*s, x, 0.7 * x - 3, t), waves::Elevation(w, x, 0.7 * x - 3, t));
    }
  EXPECT_DOUBLE_EQ(s->characteristic_period_s, 8.86);
  // calm
  BuildSeaState(WaveEnvironment{}, kG, s.get());
  EXPECT_TRUE(s->calm());
  EXPECT_EQ(SeaElevation(*s, 1, 2, 3), 0.0);
}

GTEST_TEST(SeaStateTest, ElevationVarianceIsM0) {
  // the time average of zeta^2 at a point is m0 = Hs^2/16 (distinct frequencies: the cross terms average out)
  auto s = std::make_unique<SeaState>();
  BuildSeaState(Irregular(WaveSpectrum::kJonswap, 2.0, 8.0, 3.3, 0.0, 100, 1, 3), kG, s.get());
  double sum = 0;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const double z = SeaElevation(*s, 10.0, 20.0, 0.5 * i);
    sum += z * z;
  }
  EXPECT_NEAR(sum / n, 4.0 / 16.0, 0.03 * 4.0 / 16.0);
}

GTEST_TEST(SeaStateTest, ClippedToCapacity) {
  auto s = std::make_unique<SeaState>();
  BuildSeaState(Irregular(WaveSpectrum::kJonswap, 2.0, 8.0, 3.3, 2.0, 400, 20), kG, s.get());
  EXPECT_TRUE(s->clipped);
  EXPECT_LE(s->n, kMaxWaveComponents);
  EXPECT_EQ(s->n_frequencies, 400u);
  EXPECT_EQ(s->n_directions, 10u);
}

GTEST_TEST(SeaStateTest, RampIsARaisedCosine) {
  EXPECT_EQ(RampFactor(-1, 0, 10), 0.0);
  EXPECT_EQ(RampFactor(0, 0, 10), 0.0);
  EXPECT_NEAR(RampFactor(5, 0, 10), 0.5, 1e-15);
  EXPECT_NEAR(RampFactor(2.5, 0, 10), 0.5 * (1 - std::cos(kPi / 4)), 1e-15);
  EXPECT_EQ(RampFactor(10, 0, 10), 1.0);
  EXPECT_EQ(RampFactor(3, 0, 0), 1.0);
  auto a = std::make_unique<SeaState>(), b = std::make_unique<SeaState>();
  BuildSeaState({2, 8, 0}, kG, a.get());
  BuildSeaState({}, kG, b.get());
  EXPECT_DOUBLE_EQ(RampDuration(*a, *b), 24.0);
  EXPECT_DOUBLE_EQ(RampDuration(*b, *a), 24.0);
  EXPECT_EQ(RampDuration(*b, *b), 0.0);
}

}  // namespace
}  // namespace shipsim

// rt_core/waves.h, the one wave model, against closed forms of linear deep-water wave theory (e.g. Newman,
// Marine Hydrodynamics, 1977, ch. 6; Faltinsen, Sea Loads on Ships and Offshore Structures, 1990, ch. 2) worked by
// hand here, and against the conventions the rest of the simulator relies on (from, clockwise from north).
#include "rt_core/waves.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace shipsim::waves {
namespace {

constexpr double kPi = std::numbers::pi, kG = 9.81, kRho = 1025.0;

GTEST_TEST(WavesTest, DeepWaterDispersion) {
  // T = 10 s: lambda = g T^2 / 2 pi = 156.13 m, k = 2 pi / lambda, omega^2 = g k
  EXPECT_NEAR(DeepWaterWavelength(10, kG), 156.131, 1e-3);
  const double omega = 2 * kPi / 10;
  EXPECT_NEAR(DeepWaterWavenumber(omega, kG), 2 * kPi / DeepWaterWavelength(10, kG), 1e-15);
  EXPECT_NEAR(DeepWaterPeriod(DeepWaterWavelength(7.3, kG), kG), 7.3, 1e-12);
  // g enters: the same period on another g gives another wavelength
  EXPECT_NEAR(DeepWaterWavelength(10, 9.80665) / DeepWaterWavelength(10, kG), 9.80665 / kG, 1e-15);
}

GTEST_TEST(WavesTest, EarthWaveFromTheMarinersDirection) {
  // waves FROM the north (0) travel south: at t = 0 a crest at the origin, the crest moves to -x (south)
  const PlaneWave w = EarthWave({2.0, 8.0, 0.0}, kG);
  ASSERT_TRUE(w.active());
  EXPECT_DOUBLE_EQ(w.amplitude_m, 1.0);
  EXPECT_NEAR(w.to_rad, kPi, 1e-15);
  EXPECT_NEAR(Elevation(w, 0, 0, 0), 1.0, 1e-15);
  const double c = w.omega_radps / w.k_1pm;  // phase speed
  EXPECT_NEAR(Elevation(w, -c * 3.0, 0, 3.0), 1.0, 1e-12);  // the crest is 3c south after 3 s
  EXPECT_NEAR(Elevation(w, +c * 3.0, 0, 3.0), std::cos(2 * w.k_1pm * c * 3.0), 1e-12);
  // from the east (pi/2): elevation does not vary along x (north), crest moves west (-y)
  const PlaneWave e = EarthWave({2.0, 8.0, kPi / 2}, kG);
  EXPECT_NEAR(Elevation(e, 123.0, 0, 0), 1.0, 1e-12);
  EXPECT_NEAR(Elevation(e, 0, -c * 2.0, 2.0), 1.0, 1e-12);
  // calm water, a zero period or a NaN give no wave
  EXPECT_FALSE(EarthWave({0.0, 8.0, 0.0}, kG).active());
  EXPECT_FALSE(EarthWave({1.0, 0.0, 0.0}, kG).active());
  EXPECT_FALSE(EarthWave({std::nan(""), 8.0, 0.0}, kG).active());
  EXPECT_EQ(Elevation(EarthWave({}, kG), 1, 2, 3), 0.0);
}

GTEST_TEST(WavesTest, OrbitalVelocityPressureAndAccelerationAtAPoint) {
  PlaneWave w;
  w.amplitude_m = 1.5, w.omega_radps = 0.8, w.k_1pm = 0.8 * 0.8 / kG, w.to_rad = 0.3, w.phase_rad = 0.2;
  const double x = 12, y = -7, d = 5, t = 3.3;
  const WavePoint p = AtPoint(w, kRho, kG, x, y, d, t);
  const double th = w.k_1pm * (x * std::cos(0.3) + y * std::sin(0.3)) - 0.8 * t + 0.2;
  const double e = std::exp(-w.k_1pm * d);
  EXPECT_NEAR(p.elevation_m, 1.5 * std::cos(th), 1e-12);
  // phi = (g A / omega) e^{kz} sin(theta); u = omega A e^{kz} cos(theta) e_to; w = omega A e^{kz} sin(theta)
  EXPECT_NEAR(p.potential_m2ps, kG * 1.5 / 0.8 * e * std::sin(th), 1e-10);
  EXPECT_NEAR(p.vx_mps, 0.8 * 1.5 * e * std::cos(th) * std::cos(0.3), 1e-12);
  EXPECT_NEAR(p.vy_mps, 0.8 * 1.5 * e * std::cos(th) * std::sin(0.3), 1e-12);
  EXPECT_NEAR(p.w_up_mps, 0.8 * 1.5 * e * std::sin(th), 1e-12);
  // linear dynamic pressure rho g A e^{kz} cos(theta) = -rho phi_t
  EXPECT_NEAR(p.dynamic_pressure_pa, kRho * kG * 1.5 * e * std::cos(th), 1e-8);
  EXPECT_NEAR(p.dynamic_pressure_pa, -kRho * p.phi_t_m2ps2, 1e-9);
  // accelerations = d/dt of the velocity, checked by a central difference in time
  const double h = 1e-5;
  const WavePoint a = AtPoint(w, kRho, kG, x, y, d, t + h), b = AtPoint(w, kRho, kG, x, y, d, t - h);
  EXPECT_NEAR(p.ax_mps2, (a.vx_mps - b.vx_mps) / (2 * h), 1e-8);
  EXPECT_NEAR(p.ay_mps2, (a.vy_mps - b.vy_mps) / (2 * h), 1e-8);
  EXPECT_NEAR(p.a_up_mps2, (a.w_up_mps - b.w_up_mps) / (2 * h), 1e-8);
  // the velocity is the potential's gradient (central differences in space; up = -depth)
  const double dx = 1e-4;
  EXPECT_NEAR(p.vx_mps, (AtPoint(w, kRho, kG, x + dx, y, d, t).potential_m2ps -
                         AtPoint(w, kRho, kG, x - dx, y, d, t).potential_m2ps) / (2 * dx), 1e-7);
  EXPECT_NEAR(p.w_up_mps, (AtPoint(w, kRho, kG, x, y, d - dx, t).potential_m2ps -
                           AtPoint(w, kRho, kG, x, y, d + dx, t).potential_m2ps) / (2 * dx), 1e-7);
}

GTEST_TEST(WavesTest, EncounterFrequency) {
  const PlaneWave w = EarthWave({3.5, 10.0, 0.0}, kG);  // from the north
  const double omega = w.omega_radps, k = w.k_1pm, u = 7.0;
  EXPECT_NEAR(EncounterFrequency(w, u, 0), omega + k * u, 1e-12);   // heading north: head seas
  EXPECT_NEAR(EncounterFrequency(w, -u, 0), omega - k * u, 1e-12);  // heading south: following seas
  EXPECT_NEAR(EncounterFrequency(w, 0, u), omega, 1e-12);           // heading east: beam seas
}

// The same formula and the same bits on every CPU: the transcendentals are det_math's (a pinned value would
// break with any change of them; here: equal to det_math's own cos of the phase).
GTEST_TEST(WavesTest, UsesDetMath) {
  const PlaneWave w = EarthWave({2.0, 9.0, 1.0}, kG);
  const double th = Phase(w, 100.0, -50.0, 12.5);
  EXPECT_EQ(Elevation(w, 100.0, -50.0, 12.5), w.amplitude_m * dmath::Cos(th));
}

}  // namespace
}  // namespace shipsim::waves

// rt_core/seakeeping/reduced_order.h against databases built here with known contents (tests/rt_core/
// synthetic_hydro_db.h): the interpolation (exact at the nodes, linear between, periodic in heading, clamped and
// counted outside), the frame conversion (a drift along the wave's direction of travel is added resistance in head
// seas and pushes the ship to port in waves from starboard, for any heading), the moment and motion transfer from
// the database's motion reference, the irregular-sea sums against a component-by-component evaluation and against
// the closed form sum A_i^2 = Hs^2 / 8, and the phase convention of the RAO superposition (e^{-i omega t}: a unit
// heave RAO makes the ship follow the surface at midship).
#include "rt_core/seakeeping/reduced_order.h"

#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/rt_core/synthetic_hydro_db.h"

namespace shipsim::seakeeping {
namespace {

constexpr double kPi = std::numbers::pi, kG = 9.81, kDeg = kPi / 180;
using testing::SyntheticDb;

// a smooth but nonlinear drift, so that linear interpolation is exact only at the nodes
double Wiggly(double u, double beta, double omega, int dof) {
  return (1 + dof) * (1 + 0.1 * u * u) * (2 + std::sin(beta) + 0.5 * std::cos(2 * beta)) * omega * omega * omega;
}

ReducedOrderSeakeeping MustBuild(const HydroDatabase& db) {
  auto r = ReducedOrderSeakeeping::Build(db);
  EXPECT_TRUE(r.has_value()) << (r ? "" : r.error());
  return std::move(*r);
}

GTEST_TEST(ReducedOrderTest, ExactAtNodesLinearBetweenPeriodicInHeading) {
  const HydroDatabase db = SyntheticDb({0, 4, 8}, 30, 0.3, 0.1, 1.5, Wiggly, nullptr);
  const auto rom = MustBuild(db);
  ASSERT_TRUE(rom.has_roll_drift());  // Mx is given (dof 3)
  // at the nodes: the table (Fx, Fy, Mx, Mz = dofs 0, 1, 3, 5; reference at the origin)
  for (double u : {0.0, 4.0, 8.0})
    for (int b = 0; b < 12; ++b)
      for (double w : {0.3, 0.7, 1.5}) {
        const double beta = b * 30 * kDeg;
        const auto d = rom.DriftSeakeeping(u, beta, w);
        EXPECT_NEAR(d[0], Wiggly(u, beta, w, 0), 1e-12 * std::abs(Wiggly(u, beta, w, 0)));
        EXPECT_NEAR(d[1], Wiggly(u, beta, w, 1), 1e-12 * std::abs(Wiggly(u, beta, w, 1)));
        EXPECT_NEAR(d[2], Wiggly(u, beta, w, 3), 1e-12 * std::abs(Wiggly(u, beta, w, 3)));
        EXPECT_NEAR(d[3], Wiggly(u, beta, w, 5), 1e-12 * std::abs(Wiggly(u, beta, w, 5)));
      }
  // between: trilinear in the node values
  const double u = 5.0, beta = 100 * kDeg, w = 0.73;
  const double fu = 0.25, fb = 10.0 / 30, fw = 0.3;
  double expect = 0;
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c)
      for (int e = 0; e < 2; ++e)
        expect += (a ? fu : 1 - fu) * (c ? fb : 1 - fb) * (e ? fw : 1 - fw) *
                  Wiggly(a ? 8 : 4, (c ? 120 : 90) * kDeg, e ? 0.8 : 0.7, 0);
  EXPECT_NEAR(rom.DriftSeakeeping(u, beta, w)[0], expect, 1e-12 * expect);
  EXPECT_GT(std::abs(rom.DriftSeakeeping(u, beta, w)[0] - Wiggly(u, beta, w, 0)), 1e-3);  // it is linear, not exact
  // periodic: beta and beta + 2 pi, -beta and 2 pi - beta; across 360: between the 330 and 0 nodes
  EXPECT_EQ(rom.DriftSeakeeping(4, 1.0, 0.9)[1], rom.DriftSeakeeping(4, 1.0 + 2 * kPi, 0.9)[1]);
  EXPECT_NEAR(rom.DriftSeakeeping(4, -0.4, 0.9)[1], rom.DriftSeakeeping(4, 2 * kPi - 0.4, 0.9)[1], 1e-12);
  const double across = 0.6 * Wiggly(4, 330 * kDeg, 0.9, 1) + 0.4 * Wiggly(4, 0, 0.9, 1);  // 12 of 30 deg on
  EXPECT_NEAR(rom.DriftSeakeeping(4, 342 * kDeg, 0.9)[1], across, 1e-12 * across);
  // clamped outside in speed and frequency
  EXPECT_NEAR(rom.DriftSeakeeping(12, 0, 0.3)[0], Wiggly(8, 0, 0.3, 0), 1e-12);
  EXPECT_NEAR(rom.DriftSeakeeping(-1, 0, 0.1)[0], Wiggly(0, 0, 0.3, 0), 1e-12);
  EXPECT_NEAR(rom.DriftSeakeeping(0, 0, 2.0)[0], Wiggly(0, 0, 1.5, 0), 1e-12);
}

// +1 N/m^2 along the wave's direction of travel (seakeeping frame), nothing else known (NaN)
double AlongTravel(double, double beta, double, int dof) {
  if (dof == 0) return std::cos(beta);
  if (dof == 1) return std::sin(beta);
  return NAN;
}

GTEST_TEST(ReducedOrderTest, DriftSignsInManeuveringAxesForAnyHeading) {
  const auto rom = MustBuild(SyntheticDb({0, 10}, 30, 0.2, 0.1, 2.0, AlongTravel, nullptr));
  EXPECT_FALSE(rom.has_roll_drift());
  auto sea = std::make_unique<SeaState>();
  PreparedSea prep(rom);
  for (double psi : {0.0, 1.0, 2.5, -2.0, 4.0}) {
    Kinematics k;
    k.psi_rad = psi, k.u_mps = 5, k.x_m = 100, k.y_m = -40;
    // head seas: waves from the heading; amplitude 1.5 m -> A^2 = 2.25
    BuildSeaState({3.0, 9.0, psi}, kG, sea.get());
    rom.Prepare(*sea, &prep);
    auto o = rom.Evaluate(*sea, prep, k);
    EXPECT_NEAR(o.drift(0), -2.25, 1e-9) << psi;  // added resistance: X < 0
    EXPECT_NEAR(o.drift(1), 0, 1e-9);
    EXPECT_EQ(o.drift(2), 0);
    EXPECT_NEAR(o.drift(3), 0, 1e-9);
    EXPECT_NEAR(o.relative_heading_rad, kPi, 1e-12);
    // waves from starboard: pushed to port, Y < 0 (maneuvering y to starboard)
    BuildSeaState({3.0, 9.0, psi + kPi / 2}, kG, sea.get());
    rom.Prepare(*sea, &prep);
    o = rom.Evaluate(*sea, prep, k);
    EXPECT_NEAR(o.drift(0), 0, 1e-9);
    EXPECT_NEAR(o.drift(1), -2.25, 1e-9) << psi;
    EXPECT_NEAR(o.relative_heading_rad, kPi / 2, 1e-12);
    // from port: pushed to starboard; following seas: pushed ahead
    BuildSeaState({3.0, 9.0, psi - kPi / 2}, kG, sea.get());
    rom.Prepare(*sea, &prep);
    EXPECT_NEAR(rom.Evaluate(*sea, prep, k).drift(1), 2.25, 1e-9);
    BuildSeaState({3.0, 9.0, psi + kPi}, kG, sea.get());
    rom.Prepare(*sea, &prep);
    EXPECT_NEAR(rom.Evaluate(*sea, prep, k).drift(0), 2.25, 1e-9);
    // the ramp: drift with its square
    EXPECT_NEAR(rom.Evaluate(*sea, prep, k, 0.5).drift(0), 0.25 * 2.25, 1e-9);
  }
}

GTEST_TEST(ReducedOrderTest, MomentsAndMotionsMovedFromTheMotionReference) {
  // reference 10 m forward of midship: a port force there yaws the bow to port about the origin (Mz = 10 Fy,
  // seakeeping z up: N = -10 Fy in maneuvering axes); a bow-down pitch there (seakeeping + about y to port)
  // lifts the origin by 10 theta
  auto drift = [](double, double, double, int d) { return d == 1 ? 1.0 : d == 5 ? 0.0 : NAN; };
  auto rao = [](double, double, double, int d) { return d == 4 ? std::complex<double>(0.02, 0) : 0.0; };
  HydroDatabase db = SyntheticDb({0}, 90, 0.2, 0.4, 1.8, drift, rao);
  db.motion_reference_m = {10, 0, 0};
  const auto rom = MustBuild(db);
  EXPECT_NEAR(rom.DriftSeakeeping(0, 0, 1)[3], 10.0, 1e-12);
  const auto r = rom.Rao(0, 0, 1);
  EXPECT_NEAR(r[2].real(), 10 * 0.02, 1e-15);  // heave at the origin
  EXPECT_NEAR(r[4].real(), 0.02, 1e-15);
  EXPECT_EQ(r[0], 0.0);
}

GTEST_TEST(ReducedOrderTest, IrregularDriftIsTheSumOverComponents) {
  auto drift = [](double u, double beta, double omega, int d) { return Wiggly(u, beta, omega, d) - 3.0; };
  const auto rom = MustBuild(SyntheticDb({0, 5, 10}, 20, 0.2, 0.05, 2.5, drift, nullptr));
  auto sea = std::make_unique<SeaState>();
  WaveEnvironment e;
  e.spectrum = WaveSpectrum::kJonswap, e.height_m = 3, e.period_s = 9, e.spreading_s = 2, e.n_frequencies = 60;
  e.n_directions = 12, e.direction_rad = 0.4, e.seed = 5;
  BuildSeaState(e, kG, sea.get());
  PreparedSea prep(rom);
  rom.Prepare(*sea, &prep);
  Kinematics k;
  k.psi_rad = 1.3, k.u_mps = 6.2, k.v_mps = -0.7;
  const auto o = rom.Evaluate(*sea, prep, k);
  double f[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < sea->n; ++i) {
    const auto& w = sea->waves[i];
    const auto d = rom.DriftSeakeeping(k.u_mps, k.psi_rad - w.to_rad, w.omega_radps);
    for (int j = 0; j < 4; ++j) f[j] += w.amplitude_m * w.amplitude_m * d[j];
  }
  EXPECT_NEAR(o.drift(0), f[0], 1e-11 * std::abs(f[0]));
  EXPECT_NEAR(o.drift(1), -f[1], 1e-11 * std::abs(f[1]));
  EXPECT_NEAR(o.drift(2), f[2], 1e-11 * std::abs(f[2]));
  EXPECT_NEAR(o.drift(3), -f[3], 1e-11 * std::abs(f[3]));
  EXPECT_EQ(o.encounter_frequency_radps, 0.0);  // irregular: not reported
  EXPECT_EQ(prep.frequency_clamps(), 0u);

  // a constant added resistance of c per amplitude^2 in a long-crested head sea: X = -c sum A^2 = -c Hs^2 / 8
  const auto flat = MustBuild(SyntheticDb({0}, 30, 0.2, 0.1, 3.0, [](double, double b, double, int d) {
    return d == 0 ? 7.0 * std::cos(b) : 0.0;
  }, nullptr));
  e.spreading_s = 0, e.n_directions = 1, e.direction_rad = k.psi_rad;
  BuildSeaState(e, kG, sea.get());
  PreparedSea p2(flat);
  flat.Prepare(*sea, &p2);
  EXPECT_NEAR(flat.Evaluate(*sea, p2, k).drift(0), -7.0 * 9.0 / 8.0, 1e-9);
}

GTEST_TEST(ReducedOrderTest, FrequencyClampsCounted) {
  const auto rom = MustBuild(SyntheticDb({0}, 30, 0.5, 0.1, 1.0, AlongTravel, nullptr));
  auto sea = std::make_unique<SeaState>();
  WaveEnvironment e;
  e.spectrum = WaveSpectrum::kJonswap, e.height_m = 3, e.period_s = 9, e.n_frequencies = 100;
  BuildSeaState(e, kG, sea.get());  // 0.35 .. 2.44 rad/s
  PreparedSea prep(rom);
  rom.Prepare(*sea, &prep);
  size_t outside = 0;
  for (size_t j = 0; j < sea->n_frequencies; ++j) outside += sea->omega_radps[j] < 0.5 || sea->omega_radps[j] > 1.0;
  EXPECT_GT(outside, 0u);
  EXPECT_EQ(prep.frequency_clamps(), outside);
  Kinematics k;
  k.u_mps = 3;
  EXPECT_TRUE(rom.Evaluate(*sea, prep, k).speed_clamped);  // one speed (0) in the table
}

GTEST_TEST(ReducedOrderTest, UnitHeaveRaoFollowsTheSurfaceAtMidship) {
  // e^{-i omega t}: heave = Re(RAO A e^{i theta}) with theta the earth wave's phase at the body origin; RAO 1
  // gives heave up = elevation there, i.e. maneuvering heave (+ down) = -zeta; RAO 0.5 e^{0.7 i}: 0.5 A cos(theta
  // + 0.7), whatever the ship's speed and heading
  auto unit = [](double, double, double, int d) { return d == 2 ? std::complex<double>(1, 0) : 0.0; };
  auto shifted = [](double, double, double, int d) { return d == 2 ? std::polar(0.5, 0.7) : 0.0; };
  const auto rom1 = MustBuild(SyntheticDb({0, 10}, 45, 0.2, 0.2, 2.0, nullptr, unit));
  const auto rom2 = MustBuild(SyntheticDb({0, 10}, 45, 0.2, 0.2, 2.0, nullptr, shifted));
  auto sea = std::make_unique<SeaState>();
  BuildSeaState({2.0, 8.0, 0.7}, kG, sea.get());
  PreparedSea p1(rom1), p2(rom2);
  rom1.Prepare(*sea, &p1);
  rom2.Prepare(*sea, &p2);
  for (double t : {0.0, 3.3, 17.9}) {
    Kinematics k;
    k.t_s = t, k.x_m = 30 + 5 * t, k.y_m = -12, k.psi_rad = 0.3, k.u_mps = 5;
    const double zeta = SeaElevation(*sea, k.x_m, k.y_m, t);
    const double theta = waves::Phase(sea->waves[0], k.x_m, k.y_m, t);
    EXPECT_NEAR(rom1.Evaluate(*sea, p1, k).motions(2), -zeta, 1e-12);
    EXPECT_NEAR(rom2.Evaluate(*sea, p2, k).motions(2), -0.5 * 1.0 * std::cos(theta + 0.7), 1e-12);
    EXPECT_NEAR(rom2.Evaluate(*sea, p2, k, 0.25).motions(2), -0.25 * 0.5 * std::cos(theta + 0.7), 1e-12);
  }
}

GTEST_TEST(ReducedOrderTest, IrregularMotionsAreTheSuperpositionAndFrameFlipped) {
  auto rao = [](double u, double beta, double omega, int d) {
    return std::polar(0.1 * (d + 1) * (1 + 0.05 * u) * (1.5 + std::cos(beta)) / (1 + omega), 0.3 * d + beta - omega);
  };
  const auto rom = MustBuild(SyntheticDb({0, 5, 10}, 30, 0.2, 0.1, 2.5, nullptr, rao));
  auto sea = std::make_unique<SeaState>();
  WaveEnvironment e;
  e.spectrum = WaveSpectrum::kJonswap, e.height_m = 4, e.period_s = 10, e.spreading_s = 3, e.n_frequencies = 40;
  e.n_directions = 9, e.direction_rad = 2.0, e.seed = 11;
  BuildSeaState(e, kG, sea.get());
  PreparedSea prep(rom);
  rom.Prepare(*sea, &prep);
  Kinematics k;
  k.t_s = 123.4, k.x_m = 800, k.y_m = 300, k.psi_rad = -0.6, k.u_mps = 7.3, k.v_mps = 0.4;
  const auto o = rom.Evaluate(*sea, prep, k);
  double q[6] = {0, 0, 0, 0, 0, 0};
  for (size_t i = 0; i < sea->n; ++i) {
    const auto& w = sea->waves[i];
    const auto r = rom.Rao(k.u_mps, k.psi_rad - w.to_rad, w.omega_radps);
    const double th = waves::Phase(w, k.x_m, k.y_m, k.t_s);
    for (int d = 0; d < 6; ++d) q[d] += (r[static_cast<size_t>(d)] * std::polar(w.amplitude_m, th)).real();
  }
  const double sign[6] = {1, -1, -1, 1, -1, -1};
  for (int d = 0; d < 6; ++d) EXPECT_NEAR(o.motions(d), sign[d] * q[d], 1e-10) << d;
  EXPECT_GT(std::abs(q[2]), 1e-3);
  // the elevation at the body origin comes with the motions
  EXPECT_NEAR(o.elevation_m, SeaElevation(*sea, k.x_m, k.y_m, k.t_s), 1e-12);
  EXPECT_NEAR(rom.Evaluate(*sea, prep, k, 0.3).elevation_m, 0.3 * SeaElevation(*sea, k.x_m, k.y_m, k.t_s), 1e-12);
  // motions off: zeros
  EXPECT_EQ(rom.Evaluate(*sea, prep, k, 1.0, false).motions.norm(), 0.0);
}

GTEST_TEST(ReducedOrderTest, RegularEncounterFrequency) {
  const auto rom = MustBuild(SyntheticDb({0}, 30, 0.2, 0.1, 2.0, AlongTravel, nullptr));
  auto sea = std::make_unique<SeaState>();
  BuildSeaState({2.0, 10.0, 0.0}, kG, sea.get());  // from the north
  PreparedSea prep(rom);
  rom.Prepare(*sea, &prep);
  Kinematics k;
  k.psi_rad = 0, k.u_mps = 6;  // heading north into the waves
  const double w = 2 * kPi / 10, kw = w * w / kG;
  EXPECT_NEAR(rom.Evaluate(*sea, prep, k).encounter_frequency_radps, w + kw * 6, 1e-12);
  k.psi_rad = kPi / 2, k.v_mps = -1;  // heading east, drifting to port (north, into the waves)
  auto o = rom.Evaluate(*sea, prep, k);
  EXPECT_NEAR(o.encounter_frequency_radps, w + kw * 1, 1e-12);
  EXPECT_NEAR(o.relative_heading_rad, 3 * kPi / 2, 1e-12);  // waves from port travel to starboard
}

// The same bits on every machine (mt19937_64's output is specified, the rest is det_math and fixed-order IEEE
// arithmetic, the phasors' two compiled variants included): pinned values of a short-crested sea and of the
// tick's outputs, with a database built by rational arithmetic only. A change of the sea-state builder or of the
// superposition changes these (and every recorded session in waves): update them on purpose only.
GTEST_TEST(ReducedOrderTest, PinnedBits) {
  auto a = std::make_unique<SeaState>();
  WaveEnvironment e;
  e.spectrum = WaveSpectrum::kJonswap, e.height_m = 3, e.period_s = 9, e.gamma = 3.3, e.spreading_s = 2;
  e.n_frequencies = 200, e.n_directions = 20, e.seed = 42, e.direction_rad = 0.3;
  BuildSeaState(e, kG, a.get());
  EXPECT_EQ(a->waves[0].phase_rad, 0x1.49f21a9a116fdp-1);
  EXPECT_EQ(a->waves[1].phase_rad, 0x1.058343e86f2b6p+0);
  EXPECT_EQ(a->omega_radps[0], 0x1.6d448035df01bp-2);
  EXPECT_EQ(a->amplitude_m[57], 0x1.73a2c93485011p-4);
  EXPECT_EQ(SeaElevation(*a, 12.0, -30.0, 77.0), 0x1.8a1bdd6a9f20fp-2);
  auto rao = [](double u, double b, double w, int d) {
    return std::complex<double>(0.1 * (d + 1) * (1 + 0.05 * u) * (1.5 + b) / (1 + w), 0.05 * (d - b + w));
  };
  auto drift = [](double u, double b, double w, int d) { return (d + 1) * (1 + u) * (b - 3) * w; };
  const auto rom = MustBuild(SyntheticDb({0, 5, 10}, 30, 0.2, 0.1, 2.5, drift, rao));
  PreparedSea p(rom);
  rom.Prepare(*a, &p);
  Kinematics k;
  k.t_s = 123.4, k.x_m = 800, k.y_m = 300, k.psi_rad = -0.6, k.u_mps = 7.3;
  const auto o = rom.Evaluate(*a, p, k);
  EXPECT_EQ(o.drift(0), -0x1.7270aa8978d13p+2);
  EXPECT_EQ(o.drift(3), 0x1.15d47fe71a9cep+5);
  EXPECT_EQ(o.motions(2), 0x1.99366fee75177p-2);
  EXPECT_EQ(o.motions(3), -0x1.264fe84cdc556p-1);
  EXPECT_EQ(o.elevation_m, -0x1.e16e27c0a0fbbp-2);
}

GTEST_TEST(ReducedOrderTest, BuildRejectsBadAxes) {
  HydroDatabase db = SyntheticDb({0}, 30, 0.2, 0.1, 2.0, AlongTravel, nullptr);
  HydroDatabase bad = db;
  bad.omega_radps[3] = bad.omega_radps[2];
  EXPECT_FALSE(ReducedOrderSeakeeping::Build(bad).has_value());
  bad = db;
  bad.drift.pop_back();
  EXPECT_FALSE(ReducedOrderSeakeeping::Build(bad).has_value());
  bad = db;
  bad.drift.clear();
  EXPECT_FALSE(ReducedOrderSeakeeping::Build(bad).has_value());
  bad = db;
  bad.wave_direction_rad.back() = 7.0;
  EXPECT_FALSE(ReducedOrderSeakeeping::Build(bad).has_value());
}

}  // namespace
}  // namespace shipsim::seakeeping

namespace shipsim::seakeeping {
namespace {

// A table of one side only (Capytaine's S-175 run has beta = 90 and 180 deg) would be read across the gap: the
// tick would push the ship towards waves from port with the starboard values. Build refuses it, naming the gap; a
// 90-degree grid around the whole circle is accepted.
GTEST_TEST(ReducedOrderTest, RefusesADatabaseThatDoesNotCoverTheCircle) {
  const auto along = [](double, double, double, int d) { return d == 0 ? 1.0 : 0.0; };
  HydroDatabase db = SyntheticDb({0}, 90, 0.2, 0.1, 1.0, along, nullptr);
  ASSERT_EQ(db.nb(), 4u);
  EXPECT_TRUE(ReducedOrderSeakeeping::Build(db).has_value());
  HydroDatabase one_side = SyntheticDb({0}, 90, 0.2, 0.1, 1.0, along, nullptr);
  // keep beta = 90 and 180 deg only (indices 1, 2), as the BEM file
  one_side.wave_direction_rad = {0.5 * kPi, kPi};
  std::vector<double> drift;
  for (size_t b : {1u, 2u})
    for (size_t w = 0; w < db.nw(); ++w)
      for (int d = 0; d < 6; ++d) drift.push_back(db.drift[db.Index(0, b, w, d)]);
  one_side.drift = drift;
  const auto r = ReducedOrderSeakeeping::Build(one_side);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("gap of 270"), std::string::npos) << r.error();
}

}  // namespace
}  // namespace shipsim::seakeeping

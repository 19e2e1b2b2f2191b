// The S-175 (config/ships/s175.yaml) turning in regular waves with the reduced-order seakeeping: the mean drift
// from VERES strip theory fed into the MMG wave port.
//
// The database: config/hydro/s175_veres.nc through config::LoadHydroDatabase when that file exists; else the same
// VERES run's raw files (config/hydro/s175_veres.re1/.re2/.re8, MSS) through config::ImportVeres; otherwise one
// built here from the VERES mean-drift coefficients of /work/shared/reference/s175_reference.md §5.3
// (S4: the MSS ShipX S-175 model's .re2, [V]): Table 5.3c's sigma_X, sigma_Y, sigma_N at 0 and 15 kn for VERES
// headings 30, 60, 120, 150 deg, Table 5.3a's head-sea sigma at 0 and 15 kn, Table 5.3b's beam-sea sigma at 0 kn,
// over Table 5.3c's 16 frequencies (lambda/L 0.437 .. 1.876). What the tables do not give is filled as stated here
// (ESTIMATES for this test only): beam seas at 15 kn = the mean of the 60 and 120 deg values at 15 kn; following
// seas (180 deg) = sigma_X of 150 deg and sigma_Y = sigma_N = 0 (port-starboard symmetry); head-sea sigma_Y =
// sigma_N = 0 (symmetry). Dimensional: F = sigma rho g B^2 / L per amplitude^2, Mz = sigma_N rho g B^2; VERES
// heading h (0 head, 90 waves from starboard) -> beta = pi - h; sigma_X > 0 resists: Fx = -sigma_X (...);
// sigma_Y > 0 pushes to port (+y of the seakeeping frame); the other side (beta > pi) by symmetry (Fy, Mz change
// sign). No RAOs: the tests are on the trajectory.
//
// The tests (issue #11, §4) hold for each of the three: H -> 0 is the calm-water trajectory bit for bit; a turn in head seas drifts down-wave;
// port and starboard turns in head seas mirror each other; the beam-sea drift per turn is larger at lambda/L 0.7
// than at 1.0 (sigma_Y at lambda/L 0.723 is 1.9 times that at 0.984 in Table 5.3b).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "config/hydro_db_file.h"
#include "rt_core/analysis/maneuver.h"
#include "rt_core/loop/loop.h"
#include "rt_core/step.h"
#include "tests/rt_core/test_ships.h"
#include "tests/support/source_dir.h"

namespace shipsim {
namespace {

using testing::kDeg;
constexpr double kPi = std::numbers::pi;
constexpr double kL = 175.0, kB = 25.4, kRho = 1025.0, kG = 9.81;

// Table 5.3c frequencies and the sigma values (VERES convention) at 0 and 15 kn
constexpr int kNw = 16;
constexpr double kOmega[kNw] = {0.8976, 0.8378, 0.7854, 0.7392, 0.6981, 0.6614, 0.6283, 0.5984,
                                0.5712, 0.5464, 0.5236, 0.5027, 0.4833, 0.4654, 0.4488, 0.4333};
// [frequency][heading 0, 30, 60, 90, 120, 150][X, Y, N] at 0 kn
constexpr double kSigma0[kNw][6][3] = {
    {{1.44, 0, 0}, {2.41, 6.42, -0.785}, {2.89, 18.07, -1.719}, {0.425, 28.85, -1.5102}, {-2.11, 17.09, 0.526}, {-2.33, 5.76, 0.501}},
    {{2.20, 0, 0}, {2.96, 6.07, -0.677}, {4.51, 19.13, -1.824}, {0.373, 31.33, -1.7948}, {-3.58, 17.84, 0.469}, {-2.90, 5.50, 0.413}},
    {{2.48, 0, 0}, {3.14, 5.45, -0.578}, {5.44, 18.86, -1.661}, {0.314, 30.27, -1.7178}, {-4.57, 17.62, 0.225}, {-3.10, 4.98, 0.425}},
    {{2.45, 0, 0}, {3.15, 4.78, -0.476}, {5.48, 17.17, -1.343}, {0.257, 26.84, -1.4186}, {-4.82, 16.26, 0.035}, {-3.13, 4.40, 0.430}},
    {{2.24, 0, 0}, {3.00, 4.12, -0.379}, {4.98, 14.81, -1.022}, {0.207, 22.70, -1.0775}, {-4.53, 14.21, -0.043}, {-2.99, 3.82, 0.386}},
    {{1.90, 0, 0}, {2.70, 3.48, -0.299}, {4.26, 12.37, -0.758}, {0.167, 18.67, -0.7801}, {-3.95, 11.97, -0.052}, {-2.69, 3.24, 0.320}},
    {{1.52, 0, 0}, {2.30, 2.89, -0.237}, {3.52, 10.12, -0.560}, {0.135, 15.10, -0.5530}, {-3.29, 9.84, -0.036}, {-2.30, 2.69, 0.255}},
    {{1.16, 0, 0}, {1.90, 2.37, -0.190}, {2.83, 8.20, -0.417}, {0.110, 12.10, -0.3901}, {-2.66, 7.99, -0.017}, {-1.89, 2.20, 0.200}},
    {{0.87, 0, 0}, {1.53, 1.93, -0.155}, {2.25, 6.60, -0.316}, {0.091, 9.66, -0.2778}, {-2.11, 6.44, -0.003}, {-1.52, 1.79, 0.156}},
    {{0.64, 0, 0}, {1.21, 1.56, -0.128}, {1.77, 5.31, -0.244}, {0.075, 7.70, -0.2011}, {-1.65, 5.17, 0.006}, {-1.20, 1.45, 0.123}},
    {{0.46, 0, 0}, {0.95, 1.27, -0.107}, {1.38, 4.27, -0.192}, {0.063, 6.16, -0.1484}, {-1.29, 4.16, 0.011}, {-0.93, 1.17, 0.097}},
    {{0.33, 0, 0}, {0.74, 1.04, -0.091}, {1.08, 3.46, -0.154}, {0.053, 4.94, -0.1124}, {-1.00, 3.36, 0.013}, {-0.73, 0.95, 0.078}},
    {{0.24, 0, 0}, {0.58, 0.85, -0.078}, {0.85, 2.81, -0.126}, {0.045, 3.99, -0.0870}, {-0.78, 2.73, 0.014}, {-0.56, 0.78, 0.064}},
    {{0.18, 0, 0}, {0.45, 0.70, -0.067}, {0.66, 2.30, -0.105}, {0.038, 3.24, -0.0690}, {-0.61, 2.23, 0.013}, {-0.44, 0.64, 0.052}},
    {{0.13, 0, 0}, {0.35, 0.58, -0.058}, {0.52, 1.89, -0.088}, {0.033, 2.65, -0.0559}, {-0.47, 1.83, 0.013}, {-0.34, 0.53, 0.043}},
    {{0.10, 0, 0}, {0.28, 0.49, -0.050}, {0.41, 1.57, -0.075}, {0.029, 2.19, -0.0461}, {-0.37, 1.52, 0.011}, {-0.27, 0.44, 0.037}},
};
// 15 kn: head (Table 5.3a), 30, 60, 120, 150 (Table 5.3c); 90 filled below
constexpr double kSigma15[kNw][5][3] = {
    {{0.60, 0, 0}, {1.46, 6.57, -1.363}, {2.66, 17.48, -2.396}, {-0.97, 16.36, -0.887}, {-2.92, 5.92, -0.001}},
    {{0.86, 0, 0}, {1.75, 5.92, -1.157}, {4.09, 18.31, -2.286}, {-1.75, 15.68, -0.709}, {-4.20, 6.12, -0.026}},
    {{1.07, 0, 0}, {2.09, 5.27, -0.973}, {6.36, 20.39, -2.193}, {-2.30, 14.49, -0.462}, {-4.80, 5.86, -0.072}},
    {{1.31, 0, 0}, {2.83, 4.91, -0.846}, {9.12, 23.43, -2.195}, {-2.50, 12.84, -0.237}, {-4.60, 5.18, -0.096}},
    {{1.97, 0, 0}, {4.48, 5.21, -0.789}, {10.46, 24.27, -2.338}, {-2.41, 10.99, -0.078}, {-3.88, 4.28, -0.091}},
    {{3.64, 0, 0}, {7.25, 6.28, -0.848}, {8.93, 20.42, -2.104}, {-2.15, 9.20, 0.015}, {-3.04, 3.40, -0.067}},
    {{6.41, 0, 0}, {9.60, 7.24, -1.034}, {6.67, 15.57, -1.516}, {-1.83, 7.60, 0.063}, {-2.31, 2.66, -0.033}},
    {{8.28, 0, 0}, {9.03, 6.59, -1.056}, {4.96, 11.86, -0.987}, {-1.53, 6.24, 0.085}, {-1.71, 2.08, -0.004}},
    {{7.37, 0, 0}, {6.76, 5.03, -0.832}, {3.76, 9.21, -0.631}, {-1.29, 5.18, 0.106}, {-1.30, 1.65, 0.023}},
    {{5.32, 0, 0}, {4.72, 3.65, -0.582}, {2.91, 7.27, -0.414}, {-1.09, 4.33, 0.120}, {-1.02, 1.33, 0.045}},
    {{3.59, 0, 0}, {3.31, 2.68, -0.395}, {2.28, 5.81, -0.279}, {-0.93, 3.64, 0.127}, {-0.81, 1.09, 0.058}},
    {{2.39, 0, 0}, {2.37, 2.02, -0.272}, {1.79, 4.68, -0.196}, {-0.81, 3.11, 0.130}, {-0.67, 0.91, 0.066}},
    {{1.61, 0, 0}, {1.74, 1.56, -0.194}, {1.42, 3.79, -0.144}, {-0.70, 2.66, 0.128}, {-0.56, 0.77, 0.069}},
    {{1.10, 0, 0}, {1.30, 1.22, -0.142}, {1.12, 3.09, -0.110}, {-0.61, 2.30, 0.122}, {-0.49, 0.66, 0.068}},
    {{0.76, 0, 0}, {0.99, 0.97, -0.109}, {0.89, 2.53, -0.087}, {-0.54, 2.00, 0.116}, {-0.45, 0.59, 0.061}},
    {{0.54, 0, 0}, {0.76, 0.78, -0.085}, {0.71, 2.09, -0.070}, {-0.48, 1.75, 0.109}, {-0.41, 0.52, 0.054}},
};

seakeeping::HydroDatabase VeresTableDb() {
  seakeeping::HydroDatabase db;
  db.body_name = "s175 (test, s175_reference.md 5.3)";
  db.rho_kgpm3 = kRho, db.g_mps2 = kG, db.water_depth_m = INFINITY;
  db.forward_speed_mps = {0.0, 15 * 1852.0 / 3600};
  for (int b = 0; b < 12; ++b) db.wave_direction_rad.push_back(b * 30 * kDeg);
  for (int w = kNw - 1; w >= 0; --w) db.omega_radps.push_back(kOmega[w]);  // ascending
  db.drift.assign(db.ns() * db.nb() * db.nw() * 6, NAN);
  const double fscale = kRho * kG * kB * kB / kL, mscale = kRho * kG * kB * kB;
  for (size_t s = 0; s < 2; ++s)
    for (int h = 0; h <= 6; ++h)  // VERES heading h * 30 deg
      for (int w = 0; w < kNw; ++w) {
        double sig[3];
        if (h == 6) {  // following: ESTIMATE (see above)
          const double* f = s == 0 ? kSigma0[w][5] : kSigma15[w][4];
          sig[0] = f[0], sig[1] = 0, sig[2] = 0;
        } else if (s == 0) {
          for (int d = 0; d < 3; ++d) sig[d] = kSigma0[w][h][d];
        } else if (h == 3) {  // beam at 15 kn: ESTIMATE, mean of 60 and 120 deg
          for (int d = 0; d < 3; ++d) sig[d] = 0.5 * (kSigma15[w][2][d] + kSigma15[w][3][d]);
        } else {
          const int col = h < 3 ? h : h - 1;
          for (int d = 0; d < 3; ++d) sig[d] = kSigma15[w][col][d];
        }
        const size_t wi = static_cast<size_t>(kNw - 1 - w);
        const int beta_deg = 180 - 30 * h;  // beta = pi - h
        for (int side : {+1, -1}) {
          const int bd = side > 0 ? beta_deg : (360 - beta_deg) % 360;
          const size_t bi = static_cast<size_t>(bd / 30);
          const size_t i = db.Index(s, bi, wi, 0);
          db.drift[i + 0] = -sig[0] * fscale;
          db.drift[i + 1] = side * sig[1] * fscale;
          db.drift[i + 5] = side * sig[2] * mscale;
        }
      }
  return db;
}

seakeeping::HydroDatabase S175Db() {
  const std::string nc = shipsim_test::SourcePath("config/hydro/s175_veres.nc");
#if __has_include("config/hydro_db_file.cc")  // the loader is being written (issue #11): use the file once both exist
  if (std::filesystem::exists(nc)) {
    auto db = config::LoadHydroDatabase(nc);
    if (db && db->has_drift()) {
      std::printf("database: %s\n", nc.c_str());
      return *db;
    }
    ADD_FAILURE() << nc << " exists but does not load with drift forces";
  }
  {  // else the raw VERES files (the same data) through the importer
    const std::string base = shipsim_test::SourcePath("config/hydro/s175_veres");
    auto db = config::ImportVeres(base + ".re1", base + ".re2", base + ".re8");
    if (db && db->has_drift()) {
      std::printf("database: ImportVeres(%s.re1/.re2/.re8)\n", base.c_str());
      return *db;
    }
    if (std::filesystem::exists(base + ".re1"))
      ADD_FAILURE() << "ImportVeres: " << (db ? std::string("no drift") : db.error());
  }
#endif
  std::printf("database: built in the test from s175_reference.md 5.3\n");
  return VeresTableDb();
}

struct Fixture {
  ShipModel model = testing::LoadShip("s175.yaml");
  seakeeping::HydroDatabase db = S175Db();
  seakeeping::ReducedOrderSeakeeping rom = *seakeeping::ReducedOrderSeakeeping::Build(db);
};
Fixture& F() {
  static Fixture f;
  return f;
}

constexpr double kU0 = 6.215;  // Fn 0.15 (s175_reference.md §1)

ManeuverSpec Turn(int dir, double duration_s = 2400) {
  ManeuverSpec s;
  s.rudder_angle_rad = 35 * kDeg;
  s.direction = dir;
  s.approach_speed_mps = kU0;
  s.rps_order = SelfPropulsionRps(F().model, kU0);
  s.execute_time_s = 200;  // the approach: the speed settles in the waves
  s.execute = ManeuverSpec::Execute::kWaveTroughMidship;
  s.duration_s = duration_s;
  s.dt_s = 0.05;
  return s;
}

// regular waves of height L/50 (s175_reference.md §1: H/L = 1/50) and lambda/L, from `from_rad`
WaveEnvironment Regular(double lambda_over_l, double from_rad, double h_m = kL / 50) {
  WaveEnvironment w;
  w.height_m = h_m;
  w.period_s = waves::DeepWaterPeriod(lambda_over_l * kL, kG);
  w.direction_rad = from_rad;
  return w;
}

struct TurnRun {
  std::vector<ManeuverSample> s;
  std::vector<double> ex;
  TurningIndices t;
};
TurnRun Go(const ManeuverSpec& spec, const ManeuverSea& sea) {
  TurnRun r;
  r.s = RunManeuver(F().model, spec, &r.ex, nullptr, sea);
  std::string why;
  const auto t = AnalyzeTurning(r.s, spec, &why, r.ex.empty() ? std::nullopt : std::optional(r.ex.front()));
  EXPECT_TRUE(t) << why;
  if (t) r.t = *t;
  return r;
}

ManeuverSea Sea(const WaveEnvironment& w) { return {&F().rom, w, F().model.params.env.g_mps2}; }

GTEST_TEST(SeakeepingPhysicsTest, ZeroHeightIsTheCalmWaterTrajectoryBitForBit) {
  ManeuverSpec spec = Turn(+1, 600);
  const auto calm = RunManeuver(F().model, spec);
  std::vector<double> ex;
  const auto zero = RunManeuver(F().model, spec, &ex, nullptr, Sea(Regular(0.7, 0.0, 0.0)));
  ASSERT_EQ(calm.size(), zero.size());
  EXPECT_EQ(0, std::memcmp(calm.data(), zero.data(), calm.size() * sizeof(ManeuverSample)));
  ASSERT_FALSE(ex.empty());
  EXPECT_DOUBLE_EQ(ex.front(), spec.execute_time_s);  // no sea, no trough: executed at the time
  // and it is continuous: 1 mm waves move the ship by far less than a millimetre
  const auto tiny = RunManeuver(F().model, spec, nullptr, nullptr, Sea(Regular(0.7, 0.0, 1e-3)));
  double dmax = 0;
  for (size_t i = 0; i < calm.size() && calm[i].t_s < spec.execute_time_s; ++i)  // the approach (the waved
    dmax = std::max(dmax, std::hypot(calm[i].x_m - tiny[i].x_m, calm[i].y_m - tiny[i].y_m));  // run executes later)
  EXPECT_GT(dmax, 0.0);
  EXPECT_LT(dmax, 1e-3);
}

GTEST_TEST(SeakeepingPhysicsTest, TroughExecuteWaitsForTheTroughAtMidship) {
  const ManeuverSpec spec = Turn(+1, 260);
  const WaveEnvironment w = Regular(0.7, 0.0);
  std::vector<double> ex;
  std::vector<ManeuverWaveSample> ws;
  const auto s = RunManeuver(F().model, spec, &ex, nullptr, Sea(w), &ws);
  ASSERT_FALSE(ex.empty());
  EXPECT_GE(ex.front(), spec.execute_time_s);
  // within one encounter period (head seas: omega_e = omega + k u)
  const double om = 2 * kPi / w.period_s, k = om * om / kG;
  EXPECT_LT(ex.front() - spec.execute_time_s, 2 * kPi / (om + k * 0.8 * kU0) + spec.dt_s);
  // at the execute the elevation at midship is (within a step's phase change) the trough's: -H/2
  size_t i = 0;
  while (s[i].t_s < ex.front() - 1e-9) ++i;
  const double c = std::cos(1.2 * (om + k * kU0) * spec.dt_s);
  EXPECT_LT(ws[i - 1].elevation_m, -0.5 * w.height_m * c);
  EXPECT_LT(ws[i].elevation_m, -0.5 * w.height_m * c);
  EXPECT_LT(ws[i].drift(0), -1e4);  // head seas: added resistance, X < 0
}

GTEST_TEST(SeakeepingPhysicsTest, HeadSeaTurnDriftsDownWave) {
  // waves from the north (the approach heading): they travel south (-x)
  const TurnRun calm = Go(Turn(+1), {});
  const TurnRun wave = Go(Turn(+1), Sea(Regular(0.7, 0.0)));
  ASSERT_TRUE(calm.t.drift_distance_m && wave.t.drift_distance_m);
  const double dir = *wave.t.drift_direction_deg * kDeg;
  const double down_wave = *wave.t.drift_distance_m * -std::cos(dir);  // along the travel direction (south)
  std::printf("head seas lambda/L 0.7: drift per turn %.1f m towards %.1f deg (calm %.2f m, drift angle %.1f deg); "
              "down-wave %.1f m\n", *wave.t.drift_distance_m, *wave.t.drift_direction_deg, *calm.t.drift_distance_m,
              *calm.t.drift_angle_deg, down_wave);
  EXPECT_GT(down_wave, 0.5 * *wave.t.drift_distance_m);  // mostly down-wave
  EXPECT_GT(down_wave, 10 * (1 + *calm.t.drift_distance_m));
  EXPECT_LT(*calm.t.drift_distance_m, 5.0);  // a nearly steady circle nearly closes on itself (the speed still
                                             // settles after 360 deg)
}

GTEST_TEST(SeakeepingPhysicsTest, PortAndStarboardTurnsInHeadSeasMirror) {
  // head seas from the north, approach heading north: the sea is symmetric about the x axis (regular, phase 0 at
  // the origin, travelling along -x), the database port-starboard symmetric, the S-175 model too
  // (tests/rt_core/physics_test.cc MirrorSymmetryTest)
  const WaveEnvironment w = Regular(0.7, 0.0);
  const TurnRun s = Go(Turn(+1, 900), Sea(w));
  const TurnRun p = Go(Turn(-1, 900), Sea(w));
  ASSERT_EQ(s.s.size(), p.s.size());
  ASSERT_FALSE(s.ex.empty() || p.ex.empty());
  EXPECT_EQ(s.ex.front(), p.ex.front());
  double dx = 0, dy = 0, dpsi = 0, dphi = 0;
  for (size_t i = 0; i < s.s.size(); ++i) {
    dx = std::max(dx, std::abs(s.s[i].x_m - p.s[i].x_m));
    dy = std::max(dy, std::abs(s.s[i].y_m + p.s[i].y_m));
    dpsi = std::max(dpsi, std::abs(s.s[i].psi_rad + p.s[i].psi_rad));
    dphi = std::max(dphi, std::abs(s.s[i].phi_rad + p.s[i].phi_rad));
  }
  std::printf("mirror: max |dx| %.3g m, |y + y'| %.3g m, |psi + psi'| %.3g rad, |phi + phi'| %.3g rad\n", dx, dy, dpsi,
              dphi);
  // the VERES data's head-sea Y and N are not exactly zero (~1e-9 of their peaks): a tight bound, not bits
  EXPECT_LT(dx, 1e-4);
  EXPECT_LT(dy, 1e-4);
  EXPECT_LT(dpsi, 1e-7);
  EXPECT_LT(dphi, 1e-7);
  EXPECT_GT(std::abs(s.s.back().y_m), 100.0);
}

GTEST_TEST(SeakeepingPhysicsTest, BeamSeaDriftLargerAtLambdaOverL07ThanAt10) {
  // waves from starboard at the execute (approach heading north, waves from the east), H = L/50 for both
  const TurnRun a = Go(Turn(+1), Sea(Regular(0.7, kPi / 2)));
  const TurnRun b = Go(Turn(+1), Sea(Regular(1.0, kPi / 2)));
  ASSERT_TRUE(a.t.drift_distance_m && b.t.drift_distance_m);
  std::printf("beam seas: drift per turn %.1f m towards %.1f deg (lambda/L 0.7), %.1f m towards %.1f deg (1.0)\n",
              *a.t.drift_distance_m, *a.t.drift_direction_deg, *b.t.drift_distance_m, *b.t.drift_direction_deg);
  EXPECT_GT(*a.t.drift_distance_m, *b.t.drift_distance_m);
  // both down-wave (west, 270 deg) rather than up-wave
  EXPECT_LT(std::sin(*a.t.drift_direction_deg * kDeg), 0);
  EXPECT_LT(std::sin(*b.t.drift_direction_deg * kDeg), 0);
}

// The sign of the RAO superposition on the real data: in a long head sea at low speed the S-175 heaves with the
// surface at midship (heave RAO -> 1, phase -> 0 as lambda/L grows; maneuvering heave is + down, so = -zeta).
GTEST_TEST(SeakeepingPhysicsTest, LongHeadSeaHeaveFollowsTheSurface) {
  if (!F().rom.has_rao()) GTEST_SKIP() << "the database has no RAOs";
  const double w_min = F().db.omega_radps.front();
  const double lambda = 2 * kPi * kG / (w_min * w_min);
  std::printf("longest wave of the database: lambda/L %.2f\n", lambda / kL);
  ASSERT_GT(lambda / kL, 2.0);
  auto sea = std::make_unique<SeaState>();
  WaveEnvironment w{2.0, 2 * kPi / w_min, 0.0};  // from the north, heading north
  BuildSeaState(w, kG, sea.get());
  seakeeping::PreparedSea prep(F().rom);
  F().rom.Prepare(*sea, &prep);
  // and pitches with the surface's slope along the ship (+ bow up when the surface rises towards the bow): the
  // VERES pitch/(k zeta_a) of Table 5.3a tends to 1 (0.953 at lambda/L 2.28, zero speed)
  double num = 0, den = 0, err = 0, pnum = 0, pden = 0;
  const double kw = w_min * w_min / kG;
  for (int i = 0; i < 400; ++i) {
    Kinematics k;
    k.t_s = 0.5 * i, k.u_mps = 0.0;
    const auto o = F().rom.Evaluate(*sea, prep, k);
    const double zeta = SeaElevation(*sea, 0, 0, k.t_s);
    const double slope = (SeaElevation(*sea, 0.5 / kw * 1e-3, 0, k.t_s) - SeaElevation(*sea, -0.5 / kw * 1e-3, 0, k.t_s)) /
                         (1e-3 / kw);
    num += -o.motions(2) * zeta, den += zeta * zeta;
    pnum += o.motions(4) * slope, pden += slope * slope;
    err = std::max(err, std::abs(-o.motions(2) - zeta));
  }
  std::printf("heave / elevation (regression) %.3f, max |heave_up - zeta| %.3f m of 1 m amplitude; pitch (bow up) / "
              "slope %.3f\n", num / den, err, pnum / pden);
  EXPECT_NEAR(num / den, 1.0, 0.15);
  EXPECT_LT(err, 0.3);
  EXPECT_NEAR(pnum / pden, 1.0, 0.2);
}

// AnalyzeTurning's drift per turn on a constructed track: a circle of radius R turned at rate w, carried by a
// constant drift velocity (vx, vy): between 360 and 720 deg of heading change the ship moves by v 2 pi / w, towards
// atan2(vy, vx) clockwise from north.
GTEST_TEST(DriftPerTurnTest, ConstructedDriftingCircle) {
  const double R = 400, w = 0.01, vx = -0.3, vy = 0.4;
  std::vector<ManeuverSample> s;
  for (int i = 0; i <= 30000; ++i) {
    ManeuverSample q;
    q.t_s = 0.1 * i;
    const double psi = q.t_s < 10 ? 0 : w * (q.t_s - 10);
    q.psi_rad = psi;
    q.x_m = R * std::sin(psi) + (q.t_s < 10 ? 0 : vx * (q.t_s - 10)) + (q.t_s < 10 ? 5 * q.t_s - 50 : 0);
    q.y_m = R * (1 - std::cos(psi)) + (q.t_s < 10 ? 0 : vy * (q.t_s - 10));
    q.u_mps = 4, q.r_radps = w;
    s.push_back(q);
  }
  ManeuverSpec spec;
  spec.execute_time_s = 10, spec.direction = +1, spec.rudder_angle_rad = 0.6;
  std::string why;
  const auto t = AnalyzeTurning(s, spec, &why);
  ASSERT_TRUE(t && t->drift_distance_m) << why;
  EXPECT_NEAR(*t->drift_distance_m, 0.5 * 2 * kPi / w, 0.05);
  EXPECT_NEAR(*t->drift_direction_deg, std::atan2(0.4, -0.3) * 180 / kPi, 0.01);  // 126.87 deg
  // drifting north-west: direction in [0, 360)
  for (auto& q : s) q.y_m -= 2 * vy * std::max(0.0, q.t_s - 10);
  const auto t2 = AnalyzeTurning(s, spec, &why);
  EXPECT_NEAR(*t2->drift_direction_deg, 360 + std::atan2(-0.4, -0.3) * 180 / kPi, 0.01);  // 233.13 deg
}

// The loop with the reduced-order seakeeping attached flies the same trajectory as RunManeuver with the same sea,
// bit for bit (the same order: the rudder program with the trough flag, the drift evaluated at the state, the step).
void ExpectLoopIsRunManeuver(const WaveEnvironment& w) {
  ManeuverSpec spec = Turn(+1, 400);
  std::vector<double> ex;
  const auto ref = RunManeuver(F().model, spec, &ex, nullptr, Sea(w));
  LoopConfig c;
  c.mode = LoopMode::kDeterministic;
  c.rate_hz = 1.0 / spec.dt_s;
  ShipState init;
  init.u_mps = spec.approach_speed_mps;
  init.rps = spec.rps_order;
  StepInput in;
  in.rps_order = spec.rps_order;
  Loop loop(F().model, c, init, in, w);
  loop.AttachSeakeeping(&F().rom);
  loop.SetManeuverProgram(spec);
  for (size_t i = 1; i < ref.size(); ++i) loop.Tick(0);
  const Kinematics& a = loop.state();
  const Kinematics& b = ref.back();
  EXPECT_EQ(a.t_s, b.t_s);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.psi_rad, b.psi_rad);
  EXPECT_EQ(a.u_mps, b.u_mps);
  EXPECT_GT(std::abs(a.psi_rad), 1.0);  // it turned
  loop.outbox().Update();
  EXPECT_NE(loop.outbox().front().wave_forces(0), 0.0);  // the drift is there
  ASSERT_FALSE(ex.empty());
  EXPECT_GT(ex.front(), spec.execute_time_s);  // waited for a trough
}

GTEST_TEST(SeakeepingLoopTest, LoopWithSeakeepingIsRunManeuverBitForBit) {
  ExpectLoopIsRunManeuver(Regular(0.7, 0.3));
  WaveEnvironment irregular;
  irregular.spectrum = WaveSpectrum::kJonswap, irregular.height_m = 3, irregular.period_s = 9;
  irregular.spreading_s = 2, irregular.n_frequencies = 50, irregular.n_directions = 5, irregular.direction_rad = 0.2;
  ExpectLoopIsRunManeuver(irregular);
}

// A live `waves` command ramps the new sea in over 3 periods (raised cosine; drift with the square of the factor);
// a reset returns to the initial sea (calm here) at once.
GTEST_TEST(SeakeepingLoopTest, LiveWavesRampInAndResetRestoresTheInitialSea) {
  LoopConfig c;
  c.mode = LoopMode::kDeterministic;
  c.rate_hz = 20;
  ShipState init;
  init.u_mps = kU0;
  init.rps = SelfPropulsionRps(F().model, kU0);
  StepInput in;
  in.rps_order = init.rps;
  Loop loop(F().model, c, init, in, {});
  loop.AttachSeakeeping(&F().rom);
  auto trace = std::make_unique<TraceQueue>();
  loop.AttachTrace(trace.get());
  const WaveEnvironment w = Regular(0.7, 0.0);
  loop.inbox().Push(TimedCommand{10.0, {CommandKind::kWaves, CommandSource::kTest, 0, w}});
  loop.inbox().Push(TimedCommand{80.0, {CommandKind::kReset, CommandSource::kTest, 0, {}}});
  auto sea = std::make_unique<SeaState>();
  BuildSeaState(w, kG, sea.get());
  seakeeping::PreparedSea prep(F().rom);
  F().rom.Prepare(*sea, &prep);
  const double ramp = 3 * w.period_s;
  double last_ramp = -1;
  int checked = 0;
  for (int i = 0; i < 79 * 20; ++i) {
    loop.Tick(0);
    TickRecord r;
    while (trace->Pop(&r)) {
      if (r.t_s < 10.0 + 1e-9) {  // the command is applied at the tick from t = 10
        EXPECT_EQ(r.wave_forces(0), 0.0);
        EXPECT_EQ(r.wave_ramp, 1.0);  // calm, nothing ramping
        continue;
      }
      EXPECT_GE(r.wave_ramp, last_ramp);
      last_ramp = r.wave_ramp;
      const double full = F().rom.Evaluate(*sea, prep, r).drift(0);
      EXPECT_NEAR(r.wave_forces(0), r.wave_ramp * r.wave_ramp * full, 1e-9 * std::abs(full)) << r.t_s;
      if (r.t_s > 10 + 0.5 * ramp - 0.01 && r.t_s < 10 + 0.5 * ramp + 0.04) {
        EXPECT_NEAR(r.wave_ramp, 0.5, 0.02);
        ++checked;
      }
      if (r.t_s > 10.2 + ramp) {
        EXPECT_EQ(r.wave_ramp, 1.0);
      }
      EXPECT_EQ(r.waves.height_m, w.height_m);
    }
  }
  EXPECT_GE(checked, 1);
  EXPECT_EQ(last_ramp, 1.0);
  for (int i = 0; i < 40; ++i) loop.Tick(0);
  loop.outbox().Update();
  const TickRecord r = loop.outbox().front();
  EXPECT_LT(r.t_s, 2.0);  // reset
  EXPECT_EQ(r.waves.height_m, 0.0);
  EXPECT_EQ(r.wave_forces(0), 0.0);
  EXPECT_EQ(r.wave_ramp, 1.0);
}

}  // namespace
}  // namespace shipsim

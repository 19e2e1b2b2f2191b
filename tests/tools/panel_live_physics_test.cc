// The source paper's findings (Seo & Kim 2011, section 3.2) at the live worker's level, on the CI-size mesh of
// tests/testdata/scenarios/s175_panel_small.yaml (136 hull panels; not converged: signs and order, not numbers):
// the live panel solver's running-mean drift (eq. 9) for the S-175 on its approach, straight at Fn 0.15, H 3.5 m, fed
// the loop's snapshots as in a run (tools/session/panel_worker.h builds it from the scenario).
//  - head seas: X_W < 0, the added resistance - the ship is pushed the way the waves travel;
//  - beam seas from starboard: Y_W < 0 (to port, down-wave), and larger at lambda/L 0.7 than 1.0 - "lateral drift
//    force and yaw drift moment become large in short wave length", the paper's reason for the larger drift per turn
//    in the shorter waves (its Figs. 4, 5);
//  - the same order in the panel solver's own database on the full mesh (config/hydro/s175_panel.nc, Fn 0.15).
// The turning maneuvers themselves, and the drift per turn, are compared at the converged mesh by
// tools/scripts/s175_live_coupling.py (docs/validation.md, section 5): 45 minutes, not a CI test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "config/hydro_db_file.h"
#include "tests/support/source_dir.h"
#include "tools/common/load_scenario.h"
#include "tools/session/panel_worker.h"

namespace shipsim::tools {
namespace {
constexpr double kPi = std::numbers::pi;

struct Drift {
  double x_n = 0, y_n = 0;
  uint32_t status = 0;
};

// The worker's answer after 70 s straight north at the approach speed in a sea of lambda/L from `from_rad`.
Drift LiveDrift(double lambda_over_l, double from_rad) {
  auto loaded = LoadScenarioAndShip(shipsim_test::SourcePath("tests/testdata/scenarios/s175_panel_small.yaml"));
  EXPECT_TRUE(loaded);
  if (!loaded) return {};
  config::Scenario sc = loaded->scenario;
  const double g = 9.81, lambda = lambda_over_l * 175.0;
  sc.initial_waves.period_s = std::sqrt(2 * kPi * lambda / g);
  sc.initial_waves.direction_rad = from_rad;
  auto built = BuildPanelWorker(sc, /*deterministic=*/true, [](const std::string&) {});
  EXPECT_TRUE(built) << (built ? "" : built.error());
  if (!built) return {};
  panel::LiveWorker& w = *built->worker;
  WorkerResult r;
  for (int i = 0; i <= 700; ++i) {
    WorkerSnapshot s;
    s.t_s = 0.1 * i;
    s.u_mps = sc.approach_speed_mps;
    s.x_m = s.u_mps * s.t_s;
    s.waves = sc.initial_waves;
    w.Compute(s, &r);
  }
  return {r.wave_forces(0), r.wave_forces(1), r.status};
}

// The panel database's (full mesh) drift at Fn 0.15 for the ship heading north in that sea, in maneuvering axes.
Drift DatabaseDrift(double lambda_over_l, bool beam) {
  auto db = config::LoadHydroDatabase(shipsim_test::SourcePath("config/hydro/s175_panel.nc"));
  EXPECT_TRUE(db);
  if (!db) return {};
  const double omega = std::sqrt(2 * kPi * 9.81 / (lambda_over_l * 175.0));
  std::size_t w = 0, b = 0;
  for (std::size_t i = 0; i < db->nw(); ++i)
    if (std::abs(db->omega_radps[i] - omega) < 1e-6) w = i;
  // travel towards, counter-clockwise from the bow: head seas pi; from starboard, travelling to port: pi/2
  const double beta = beam ? kPi / 2 : kPi;
  for (std::size_t i = 0; i < db->nb(); ++i)
    if (std::abs(db->wave_direction_rad[i] - beta) < 1e-9) b = i;
  const double a2 = 1.75 * 1.75;
  // seakeeping axes (y to port) -> maneuvering (y to starboard)
  return {db->drift[db->Index(1, b, w, 0)] * a2, -db->drift[db->Index(1, b, w, 1)] * a2, 0};
}

GTEST_TEST(PanelLivePhysicsTest, HeadSeasPushTheShipBackAndBeamSeasPushItDownWaveMoreInShorterWaves) {
  const Drift head07 = LiveDrift(0.7, 0), head10 = LiveDrift(1.0, 0);
  const Drift beam07 = LiveDrift(0.7, kPi / 2), beam10 = LiveDrift(1.0, kPi / 2);
  for (const Drift* d : {&head07, &head10, &beam07, &beam10}) EXPECT_EQ(d->status, 0u);  // ready, no fault
  const Drift db_h07 = DatabaseDrift(0.7, false), db_h10 = DatabaseDrift(1.0, false);
  const Drift db_b07 = DatabaseDrift(0.7, true), db_b10 = DatabaseDrift(1.0, true);
  std::printf("X_W head 0.7 / 1.0: live %.0f / %.0f N, database %.0f / %.0f N\n", head07.x_n, head10.x_n, db_h07.x_n,
              db_h10.x_n);
  std::printf("Y_W beam 0.7 / 1.0: live %.0f / %.0f N, database %.0f / %.0f N\n", beam07.y_n, beam10.y_n, db_b07.y_n,
              db_b10.y_n);
  EXPECT_LT(head07.x_n, 0);
  EXPECT_LT(head10.x_n, 0);
  EXPECT_LT(beam07.y_n, 0);
  EXPECT_LT(beam10.y_n, 0);
  EXPECT_GT(std::abs(beam07.y_n), std::abs(beam10.y_n));
  // the full mesh's database says the same
  EXPECT_LT(db_h07.x_n, 0);
  EXPECT_LT(db_h10.x_n, 0);
  EXPECT_LT(db_b07.y_n, 0);
  EXPECT_LT(db_b10.y_n, 0);
  EXPECT_GT(std::abs(db_b07.y_n), std::abs(db_b10.y_n));
}

}  // namespace
}  // namespace shipsim::tools

// WaveField (bridge/dds_bridge.h): the sea state's elevation round the ship from the tick's own code, regular and
// irregular, and with a live solver's waves added (seakeeping/disturbance_field.h). Each case its own process in
// its own network namespace (netns_main.cc), its own domain id.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>

#include "bridge/dds_bridge.h"
#include "rt_core/sea_state.h"
#include "tests/bridge/bridge_rig.h"

using namespace shipsim;
using namespace shipsim::bridge;
using namespace shipsim::bridge::testing;

TEST(DdsBridge, WaveFieldIsAiryWaveAroundTheShip) {
  const DdsConfig cfg = Cfg(15);
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  TickRecord r = Record(1000, 0.01);
  r.waves = {3.0, 8.0, 0.3};  // from 0.3 rad (NNE-ish), travelling to 0.3 + pi
  rig.state.Write(r);
  rig.bridge->Start();
  auto client = Client(cfg, {Topic::kWaveField});
  ASSERT_TRUE(client);
  auto w = PollFor(*client, Topic::kWaveField, 5, [](const json&) { return true; });
  ASSERT_TRUE(w);
  const json& j = *w;
  ASSERT_EQ(j["nx"], 5);
  ASSERT_EQ(j["ny"], 5);
  ASSERT_EQ(j["elevation_m"].size(), 25u);
  EXPECT_DOUBLE_EQ(j["center_x_m"].get<double>(), r.x_m);
  EXPECT_DOUBLE_EQ(j["center_y_m"].get<double>(), r.y_m);
  EXPECT_DOUBLE_EQ(j["spacing_m"].get<double>(), 10);
  EXPECT_DOUBLE_EQ(j["sim_time_s"].get<double>(), r.t_s);
  // Airy by hand with the ship file's g (Info()), travelling to 0.3 + pi clockwise from north
  const double w0 = 2 * kPi / 8.0, k = w0 * w0 / Info().g_mps2, beta = 0.3 + kPi;
  for (int i = 0; i < 5; ++i)
    for (int jj = 0; jj < 5; ++jj) {
      const double x = r.x_m + (i - 2) * 10.0, y = r.y_m + (jj - 2) * 10.0;
      const double eta = 1.5 * std::cos(k * (x * std::cos(beta) + y * std::sin(beta)) - w0 * r.t_s);
      EXPECT_NEAR(j["elevation_m"][i * 5 + jj].get<double>(), eta, 1e-5) << i << "," << jj;
    }
  // calm water: zeros
  r.waves = {0.0, 8.0, 0.3};
  rig.state.Write(r);
  auto calm = PollFor(*client, Topic::kWaveField, 5, [](const json& e) {
    for (const auto& v : e["elevation_m"])
      if (v.get<double>() != 0) return false;
    return true;
  });
  EXPECT_TRUE(calm);
}

// A live solver's disturbance (seakeeping/disturbance_field.h; the live panel worker in a run): a fresh grid of the
// bridge's size is added to the sea state's elevation at the grid's own time and centre, and the sample says so;
// one of another size, or older than kDisturbanceMaxAgeS, is not (the sea state alone, disturbance 0).
struct FakeDisturbance : seakeeping::DisturbanceWaveSource {
  seakeeping::DisturbanceGrid grid;
  std::atomic<bool> have{false};
  mutable std::mutex mu;
  bool LatestDisturbance(seakeeping::DisturbanceGrid* out) const override {
    std::lock_guard<std::mutex> lock(mu);
    if (!have.load()) return false;
    *out = grid;
    return true;
  }
};

TEST(DdsBridge, WaveFieldAddsALiveSolversDisturbanceAtItsTimeAndPlace) {
  const DdsConfig cfg = Cfg(24);
  FakeDisturbance src;  // before the rig: it must outlive the bridge's thread, which reads it until the rig stops it
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  {
    std::lock_guard<std::mutex> lock(src.mu);
    src.grid.n = 5;
    src.grid.spacing_m = 10;
    src.grid.elevation_m.resize(25);
    for (int k = 0; k < 25; ++k) src.grid.elevation_m[static_cast<size_t>(k)] = 0.01f * static_cast<float>(k + 1);
  }
  rig.bridge->AttachDisturbance(&src);
  TickRecord r = Record(1000, 0.01);
  r.waves = {3.0, 8.0, 0.3};
  {
    std::lock_guard<std::mutex> lock(src.mu);
    src.grid.t_s = r.t_s - 0.4;  // the worker's last answer, 0.4 s before the record
    src.grid.center_x_m = r.x_m - 2.5, src.grid.center_y_m = r.y_m + 1.0;
  }
  src.have = true;
  rig.state.Write(r);
  rig.bridge->Start();
  auto client = Client(cfg, {Topic::kWaveField});
  ASSERT_TRUE(client);
  auto w = PollFor(*client, Topic::kWaveField, 5, [](const json& e) { return e["disturbance"] == 1; });
  ASSERT_TRUE(w);
  const json& j = *w;
  const double t = r.t_s - 0.4, cx = r.x_m - 2.5, cy = r.y_m + 1.0;
  EXPECT_DOUBLE_EQ(j["sim_time_s"].get<double>(), t);
  EXPECT_DOUBLE_EQ(j["center_x_m"].get<double>(), cx);
  EXPECT_DOUBLE_EQ(j["center_y_m"].get<double>(), cy);
  const double w0 = 2 * kPi / 8.0, k = w0 * w0 / Info().g_mps2, beta = 0.3 + kPi;
  for (int i = 0; i < 5; ++i)
    for (int jj = 0; jj < 5; ++jj) {
      const double x = cx + (i - 2) * 10.0, y = cy + (jj - 2) * 10.0;
      const double eta = 1.5 * std::cos(k * (x * std::cos(beta) + y * std::sin(beta)) - w0 * t);
      EXPECT_NEAR(j["elevation_m"][i * 5 + jj].get<double>(), eta + 0.01 * (i * 5 + jj + 1), 1e-5) << i << "," << jj;
    }
  // stale (the worker stopped answering 3 s ago): the sea state alone, at the record's time and place
  {
    std::lock_guard<std::mutex> lock(src.mu);
    src.grid.t_s = r.t_s - 3.0;
  }
  auto stale = PollFor(*client, Topic::kWaveField, 5, [&](const json& e) {
    return e["disturbance"] == 0 && e["sim_time_s"].get<double>() == r.t_s;
  });
  EXPECT_TRUE(stale);
  // another grid size: not added either
  {
    std::lock_guard<std::mutex> lock(src.mu);
    src.grid.t_s = r.t_s;
    src.grid.n = 4;
    src.grid.elevation_m.resize(16);
  }
  auto other = PollFor(*client, Topic::kWaveField, 5, [&](const json& e) { return e["disturbance"] == 0; });
  EXPECT_TRUE(other);
  EXPECT_GE(rig.bridge->counters().wavefield_with_disturbance, 1u);
}

TEST(DdsBridge, WaveFieldOfAnIrregularSeaIsTheTicksSeaState) {
  const DdsConfig cfg = Cfg(21);
  Rig rig(cfg);
  ASSERT_TRUE(rig.bridge);
  TickRecord r = Record(1000, 0.01);
  r.waves.height_m = 4, r.waves.period_s = 10, r.waves.direction_rad = 0.3;
  r.waves.spectrum = WaveSpectrum::kJonswap, r.waves.gamma = 3.3, r.waves.spreading_s = 2;
  r.waves.n_directions = 5, r.waves.n_frequencies = 40, r.waves.seed = 9;
  r.wave_ramp = 0.5;  // half way through the ramp of a new sea
  rig.state.Write(r);
  rig.bridge->Start();
  auto client = Client(cfg, {Topic::kWaveField});
  ASSERT_TRUE(client);
  auto w = PollFor(*client, Topic::kWaveField, 5, [](const json&) { return true; });
  ASSERT_TRUE(w);
  const json& j = *w;
  EXPECT_EQ(j["spectrum"], 1);
  EXPECT_DOUBLE_EQ(j["height_m"].get<double>(), 4);
  EXPECT_DOUBLE_EQ(j["period_s"].get<double>(), 10);
  EXPECT_DOUBLE_EQ(j["direction_rad"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(j["gamma"].get<double>(), 3.3);
  EXPECT_DOUBLE_EQ(j["spreading_s"].get<double>(), 2);
  EXPECT_EQ(j["n_frequencies"], 40);
  EXPECT_EQ(j["n_directions"], 5);
  EXPECT_EQ(j["seed"], 9);
  EXPECT_DOUBLE_EQ(j["ramp"].get<double>(), 0.5);
  // the elevation is rt_core/sea_state.h's, the tick's own code, scaled by the ramp
  auto sea = std::make_unique<SeaState>();
  BuildSeaState(r.waves, Info().g_mps2, sea.get());
  ASSERT_EQ(sea->n, 200u);
  double largest = 0;
  for (int i = 0; i < 5; ++i)
    for (int jj = 0; jj < 5; ++jj) {
      const double x = r.x_m + (i - 2) * 10.0, y = r.y_m + (jj - 2) * 10.0;
      const double eta = SeaElevation(*sea, x, y, r.t_s, 0.5);
      EXPECT_NEAR(j["elevation_m"][i * 5 + jj].get<double>(), eta, 1e-5) << i << "," << jj;
      largest = std::max(largest, std::abs(eta));
    }
  EXPECT_GT(largest, 0.05);  // a sea, not zeros
}

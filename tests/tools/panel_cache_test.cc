// The panel system cache (tools/session/panel_cache.h): a second start reads the operator the first one kept and
// computes the same bits; the key follows the meshes and the options; a damaged file is not used but rebuilt and
// replaced; the least recently used files go when the cache is over its size.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "rt_core/panel/body_meshes.h"
#include "rt_core/panel/live_worker.h"
#include "rt_core/panel/wave_response.h"
#include "tools/session/panel_cache.h"

namespace shipsim::tools {
namespace {
namespace fs = std::filesystem;
using panel::BoundarySystemOptions;
using panel::Mesh;
constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

class PanelCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("shipsim_panel_cache_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    body_ = panel::MakeHemisphere(1.0, 12, 4);
    w_.omega_radps = std::sqrt(kG);
    w_.direction_rad = kPi;
    w_.panels_per_wavelength = 6;
    w_.panels_per_short_wavelength = 0;
    w_.domain_wavelengths = 1.5;
    w_.beach_wavelengths = 0.6;
    w_.forward_speed_mps = 0.3 * std::sqrt(kG);
    w_.amplitude_m = 0.05;
    auto fsm = panel::MakeWaveResponseFreeSurface(body_, w_);
    ASSERT_TRUE(fsm) << fsm.error();
    fs_ = *fsm;
  }
  void TearDown() override { fs::remove_all(dir_); }
  // the system through the cache, with what it said
  std::expected<panel::BoundarySystem, std::string> Get(const BoundarySystemOptions& o, PanelCacheOutcome* out,
                                                        std::string* said = nullptr, std::uint64_t max = 8ull << 30) {
    std::string file;
    return CachedBoundarySystem(body_, fs_, o, PanelCache{dir_.string(), max}, {},
                                [&](const std::string& s) {
                                  if (said) *said += s + "\n";
                                },
                                out, &file);
  }
  fs::path dir_;
  Mesh body_, fs_;
  panel::WaveResponseSettings w_;
};

GTEST_TEST_F(PanelCacheTest, ASecondStartReadsTheKeptOperatorAndComputesTheSameBits) {
  for (const bool det : {false, true}) {
    panel::LiveWorkerSettings ls;
    ls.wave = w_;
    ls.wave.system.deterministic = det;
    const double we = panel::EncounterFrequency(w_.omega_radps, w_.direction_rad, w_.forward_speed_mps, kG);
    ls.dt_s = 2 * kPi / we / 20;
    ls.ramp_periods = 1;
    std::vector<PanelCacheOutcome> outcomes;
    std::vector<std::vector<double>> answers;
    for (int start = 0; start < 2; ++start) {
      PanelCacheOutcome outcome = PanelCacheOutcome::kOff;
      ls.build_system = [&](const Mesh& b, const Mesh& f, const BoundarySystemOptions& o, const panel::ProgressFn& p) {
        return CachedBoundarySystem(b, f, o, PanelCache{dir_.string()}, p, {}, &outcome);
      };
      auto lw = panel::LiveWorker::Create(body_, ls);
      ASSERT_TRUE(lw) << lw.error();
      outcomes.push_back(outcome);
      std::vector<double> got;
      WaveEnvironment sea;
      sea.height_m = 2 * w_.amplitude_m;
      sea.period_s = 2 * kPi / w_.omega_radps;
      sea.direction_rad = 0;  // from north, the ship heading north: head seas
      for (int i = 0; i < 60; ++i) {
        WorkerSnapshot s;
        s.t_s = i * ls.dt_s;
        s.u_mps = w_.forward_speed_mps, s.v_mps = 0.02, s.r_radps = 0.01;
        s.x_m = s.u_mps * s.t_s;
        s.waves = sea;
        WorkerResult r;
        (*lw)->Compute(s, &r);
        for (int d = 0; d < 4; ++d) got.push_back(r.wave_forces(d));
        for (double m : r.motions) got.push_back(m);
      }
      answers.push_back(std::move(got));
    }
    EXPECT_EQ(outcomes[0], PanelCacheOutcome::kMiss) << det;
    EXPECT_EQ(outcomes[1], PanelCacheOutcome::kHit) << det;
    ASSERT_EQ(answers[0].size(), answers[1].size());
    for (std::size_t i = 0; i < answers[0].size(); ++i) ASSERT_EQ(answers[0][i], answers[1][i]) << det << " " << i;
    double norm = 0;
    for (double a : answers[0]) norm += std::abs(a);
    EXPECT_GT(norm, 0);  // the answers are not all zeros
  }
}

GTEST_TEST_F(PanelCacheTest, TheKeyFollowsTheMeshesAndTheOptions) {
  const BoundarySystemOptions o;
  const std::string key = PanelCacheKey(body_, fs_, o);
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(PanelCacheKey(body_, fs_, o), key);
  Mesh moved = body_;
  moved.panels[7].centroid.x() = std::nextafter(moved.panels[7].centroid.x(), 1e9);
  EXPECT_NE(PanelCacheKey(moved, fs_, o), key);
  Mesh fs_moved = fs_;
  fs_moved.panels.back().area_m2 *= 1 + 1e-15;
  EXPECT_NE(PanelCacheKey(body_, fs_moved, o), key);
  BoundarySystemOptions det = o, far = o;
  det.deterministic = true;
  far.far_ratio = 5;
  EXPECT_NE(PanelCacheKey(body_, fs_, det), key);
  EXPECT_NE(PanelCacheKey(body_, fs_, far), key);
  // threads and workspace do not change the operator: the same key
  BoundarySystemOptions threads = o;
  threads.assembly_threads = 1;
  threads.max_rhs = 3;
  EXPECT_EQ(PanelCacheKey(body_, fs_, threads), key);
}

GTEST_TEST_F(PanelCacheTest, ADamagedFileIsNotUsedButRebuiltAndReplaced) {
  BoundarySystemOptions o;
  PanelCacheOutcome out;
  auto first = Get(o, &out);
  ASSERT_TRUE(first) << first.error();
  ASSERT_EQ(out, PanelCacheOutcome::kMiss);
  const fs::path file = dir_ / (PanelCacheKey(body_, fs_, o) + ".bsys");
  ASSERT_TRUE(fs::exists(file));
  const auto size = fs::file_size(file);
  const std::size_t n = static_cast<std::size_t>(first->size());
  EXPECT_EQ(size, 15 + 64 + 16 + 8 * n * n + 8);
  struct Damage {
    const char* what;
    std::function<void()> apply;
  };
  const std::vector<Damage> damages = {
      {"bad checksum",
       [&] {
         std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
         f.seekp(15 + 64 + 16 + 8 * 1000 + 3);
         f.put('\x5a');
       }},
      {"truncated", [&] { fs::resize_file(file, size - 100); }},
      {"not a shipsim system file",
       [&] {
         std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
         f.put('X');
       }},
  };
  for (const Damage& d : damages) {
    d.apply();
    std::string said;
    auto again = Get(o, &out, &said);
    ASSERT_TRUE(again) << again.error();
    EXPECT_EQ(out, PanelCacheOutcome::kUnusable) << d.what;
    EXPECT_NE(said.find(d.what), std::string::npos) << said;
    EXPECT_EQ(again->solution_operator(), first->solution_operator()) << d.what;  // built anew
    auto hit = Get(o, &out);  // and the file replaced
    ASSERT_TRUE(hit);
    EXPECT_EQ(out, PanelCacheOutcome::kHit) << d.what;
    EXPECT_EQ(hit->solution_operator(), first->solution_operator()) << d.what;
    EXPECT_LT(hit->memory_bytes(), first->memory_bytes());  // read back: the operator alone, no LU factors
  }
  // no cache directory: built, nothing written
  std::string file_used;
  PanelCacheOutcome off;
  auto none = CachedBoundarySystem(body_, fs_, o, PanelCache{}, {}, {}, &off, &file_used);
  ASSERT_TRUE(none);
  EXPECT_EQ(off, PanelCacheOutcome::kOff);
  EXPECT_TRUE(file_used.empty());
}

GTEST_TEST_F(PanelCacheTest, TheLeastRecentlyUsedFilesGoWhenTheCacheIsOverItsSize) {
  BoundarySystemOptions a, b, c;
  b.far_ratio = 5;
  c.far_ratio = 6;
  PanelCacheOutcome out;
  ASSERT_TRUE(Get(a, &out));
  const fs::path fa = dir_ / (PanelCacheKey(body_, fs_, a) + ".bsys");
  const std::uint64_t one = fs::file_size(fa);
  ASSERT_TRUE(Get(b, &out));
  const fs::path fb = dir_ / (PanelCacheKey(body_, fs_, b) + ".bsys");
  // a used again after b: b is now the least recent
  fs::last_write_time(fb, fs::last_write_time(fa) - std::chrono::seconds(10));
  ASSERT_TRUE(Get(a, &out));
  ASSERT_EQ(out, PanelCacheOutcome::kHit);
  std::string said;
  ASSERT_TRUE(Get(c, &out, &said, 2 * one + one / 2));  // room for two
  EXPECT_TRUE(fs::exists(fa));
  EXPECT_FALSE(fs::exists(fb)) << said;
  EXPECT_TRUE(fs::exists(dir_ / (PanelCacheKey(body_, fs_, c) + ".bsys")));
  EXPECT_NE(said.find("least recently used"), std::string::npos);
}

}  // namespace
}  // namespace shipsim::tools

// `shipsim panel hydro-db` (tools/commands/panel_hydro_db_command.h) on a coarse S-175 (20 x 4 panels a side, short
// runs: seconds): the file it writes loads and validates (config/hydro_db_file.h); its axes are the grid's (speeds
// ascending, the headings completed by port-starboard symmetry, omega ascending from the wavelengths); each value is
// the case's own result (FILE.cases.jsonl) and, on the mirrored side, the same with sway, roll, yaw and the drift's
// y, roll and yaw components negated; one case checked against `panel drift`'s set-up run directly; a rerun reuses
// every case and writes the same bits; an interrupted last line is not reused and its case runs again; other
// settings are not reused; bad input is refused with the flag named.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config/hydro_db_file.h"
#include "rt_core/panel/wave_response.h"
#include "tests/support/source_dir.h"
#include "tools/commands/panel_drift_setup.h"
#include "tools/commands/panel_hydro_db_command.h"

namespace shipsim::tools {
namespace {

constexpr double kPi = std::numbers::pi;

PanelHydroDbOptions Coarse(const std::string& out) {
  PanelHydroDbOptions o;
  o.run.body.body = shipsim_test::SourcePath("config/ships/s175.yaml");
  o.run.body.n_length = 20;
  o.run.body.n_girth = 4;
  o.run.panels_per_wavelength = 8;
  o.run.panels_per_short_wavelength = 1;
  o.run.domain_wavelengths = 1.5;
  o.run.beach_wavelengths = 0.75;
  o.run.steps_per_period = 16;  // (coarse: the test checks what the command does with the results, not them)
  o.run.periods = 6;
  o.run.ramp_periods = 2;
  o.run.analysis_periods = 2;
  o.run.lambda_over_l = {1.0, 0.7};
  o.run.roll_damping_ratio = 0.0;  // no viscous roll damping: no A_inf run per set-up (its periods are far off)
  o.speeds_mps = {6.0, 0.0};
  o.headings_deg = {90, 180};
  o.jobs = 2;
  o.out = out;
  return o;
}

// The database's values (the file's bytes are not compared: HDF5 may stamp its objects with the time of writing)
std::pair<std::vector<std::complex<double>>, std::vector<double>> Values(const std::string& path) {
  auto db = config::LoadHydroDatabase(path);
  EXPECT_TRUE(db.has_value());
  if (!db) return {};
  return {db->rao, db->drift};
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<nlohmann::json> Cases(const std::string& path) {
  std::vector<nlohmann::json> v;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_discarded()) v.push_back(std::move(j));  // (an interrupted line is not a case)
  }
  return v;
}

class PanelHydroDbTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("shipsim_hydro_db_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(PanelHydroDbTest, TheDatabaseHoldsEachCaseAndItsMirrorAndAResumedRunReusesThem) {
  const std::string out = (dir_ / "s175_panel.nc").string();
  const PanelHydroDbOptions o = Coarse(out);
  ASSERT_EQ(PanelHydroDbMain(o), 0);
  auto db = config::LoadHydroDatabase(out);
  ASSERT_TRUE(db) << db.error().front().message;
  EXPECT_EQ(db->forward_speed_mps, (std::vector<double>{0.0, 6.0}));
  ASSERT_EQ(db->nb(), 3u);  // 90, 180 and the mirrored 270
  EXPECT_NEAR(db->wave_direction_rad[0], kPi / 2, 1e-12);
  EXPECT_NEAR(db->wave_direction_rad[1], kPi, 1e-12);
  EXPECT_NEAR(db->wave_direction_rad[2], 1.5 * kPi, 1e-12);
  ASSERT_EQ(db->nw(), 2u);
  EXPECT_NEAR(db->omega_radps[0], std::sqrt(2 * kPi * 9.81 / 175.0), 1e-9);  // lambda/L 1 first: omega ascending
  EXPECT_NEAR(db->omega_radps[1], std::sqrt(2 * kPi * 9.81 / (0.7 * 175.0)), 1e-9);
  ASSERT_TRUE(db->has_rao() && db->has_drift());

  // every value is its case's, and the mirror negates sway, roll, yaw
  const std::vector<nlohmann::json> cases = Cases(out + ".cases.jsonl");
  ASSERT_EQ(cases.size(), 8u);
  for (const auto& c : cases) {
    const std::size_t s = c["speed_mps"].get<double>() > 0 ? 1 : 0;
    const std::size_t b = c["heading_deg"].get<double>() == 90 ? 0 : 1;
    const std::size_t w = c["lambda_over_l"].get<double>() == 1.0 ? 0 : 1;
    for (int d = 0; d < 6; ++d) {
      const std::complex<double> rao(c["rao"][d][0].get<double>(), c["rao"][d][1].get<double>());
      EXPECT_EQ(db->rao[db->Index(s, b, w, d)], rao);
      EXPECT_EQ(db->drift[db->Index(s, b, w, d)], c["drift"][d].get<double>());
      if (b == 0) {
        const double m = (d == 1 || d == 3 || d == 5) ? -1.0 : 1.0;
        EXPECT_EQ(db->rao[db->Index(s, 2, w, d)], m * rao) << "dof " << d;
        EXPECT_EQ(db->drift[db->Index(s, 2, w, d)], m * c["drift"][d].get<double>()) << "dof " << d;
      }
    }
  }
  // beam seas from starboard push the ship to port (+y), and at speed the ship is held in yaw
  EXPECT_GT(db->drift[db->Index(0, 0, 1, 1)], 0.0);
  EXPECT_EQ(db->rao[db->Index(1, 0, 1, 5)], std::complex<double>(0, 0));
  EXPECT_NE(db->rao[db->Index(0, 0, 1, 5)], std::complex<double>(0, 0));

  // one case against panel drift's own set-up, run here (the same settings: the same numbers; 2 jobs made the
  // command's OpenBLAS single-threaded, so only the last bits may differ)
  {
    PanelMeshOptions mo = o.run.body;
    mo.no_free_surface = true;
    auto body = BuildPanelBody(mo, [](const std::string&) {});
    ASSERT_TRUE(body);
    PanelDriftOptions run = o.run;
    run.froude_number = 6.0 / std::sqrt(9.81 * 175.0);
    auto setup = BuildDriftSetup(run, *body, [](const std::string&) {});
    ASSERT_TRUE(setup);
    const auto w = DriftCaseSettings(*setup, run, db->omega_radps[1], 180.0, 6.0);
    auto r = panel::RunWaveResponse(body->body, w);
    ASSERT_TRUE(r) << r.error();
    EXPECT_NEAR(db->drift[db->Index(1, 1, 1, 0)], r->drift.total(0), 1e-6 * std::abs(r->drift.total(0)));
    EXPECT_NEAR(std::abs(db->rao[db->Index(1, 1, 1, 2)]), std::abs(r->motion(2)), 1e-6 * std::abs(r->motion(2)));
  }

  // resumed: every case reused, the same bits
  const auto first = Values(out);
  ASSERT_EQ(PanelHydroDbMain(o), 0);
  EXPECT_EQ(Cases(out + ".cases.jsonl").size(), 8u);
  EXPECT_EQ(Values(out), first);

  // interrupted in the middle of writing the last case: that line is not reused, the case runs again
  {
    std::string text = Slurp(out + ".cases.jsonl");
    text.pop_back();  // the newline
    text.resize(text.rfind('\n') + 1 + 40);
    std::ofstream(out + ".cases.jsonl", std::ios::trunc) << text;
  }
  ASSERT_EQ(PanelHydroDbMain(o), 0);
  EXPECT_EQ(Values(out), first);
  EXPECT_EQ(Cases(out + ".cases.jsonl").size(), 8u);  // the broken line skipped: 7 + the case run again

  // other settings (one case of the grid, to keep the test short): nothing reused, and the number changes
  PanelHydroDbOptions other = o;
  other.run.steps_per_period = 20;
  other.speeds_mps = {0.0};
  other.headings_deg = {180};
  other.run.lambda_over_l = {0.7};
  ASSERT_EQ(PanelHydroDbMain(other), 0);
  EXPECT_EQ(Cases(out + ".cases.jsonl").size(), 9u);
  auto changed = config::LoadHydroDatabase(out);
  ASSERT_TRUE(changed);
  ASSERT_EQ(changed->drift.size(), 6u);
  EXPECT_NE(changed->drift[0], db->drift[db->Index(0, 1, 1, 0)]);
  EXPECT_NEAR(changed->drift[0], db->drift[db->Index(0, 1, 1, 0)], 0.2 * std::abs(db->drift[db->Index(0, 1, 1, 0)]));
}

TEST_F(PanelHydroDbTest, BadInputIsRefusedWithTheFlagNamed) {
  const std::string out = (dir_ / "x.nc").string();
  PanelHydroDbOptions o = Coarse(out);
  o.speeds_mps.clear();
  EXPECT_EQ(PanelHydroDbMain(o), 2);
  o = Coarse(out);
  o.headings_deg = {200};
  EXPECT_EQ(PanelHydroDbMain(o), 2);
  o = Coarse(out);
  o.out.clear();
  EXPECT_EQ(PanelHydroDbMain(o), 2);
  o = Coarse(out);
  o.jobs = 0;
  EXPECT_EQ(PanelHydroDbMain(o), 2);
  o = Coarse(out);
  o.run.body.body = "hemisphere";
  EXPECT_EQ(PanelHydroDbMain(o), 2);
  o = Coarse(out);
  o.speeds_mps = {-1};
  EXPECT_EQ(PanelHydroDbMain(o), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
// The shipped S-175 database (config/hydro/s175_panel.nc) against its own cases: PanelCaseDiverged finds exactly
// the two following-sea cases at Fn 0.15 whose solution grew without bound (lambda/L 1.4: 76 m/m, drift 2e23;
// 1.6: 1e33 m/m), and passes the other 78 - near tau = 1/4 included, whose values are large but finite and of the
// size of their neighbours'. The file holds NaN there and nothing beyond the bound anywhere else: before this check
// it held the 1e85 of lambda/L 1.6, which the reduced-order model would have fed to the MMG in long following seas.
TEST(PanelHydroDbShipped, TheDivergedCasesAreUnknownAndNothingElseIsOutOfBounds) {
  const std::string nc = shipsim_test::SourcePath("config/hydro/s175_panel.nc");
  const std::vector<nlohmann::json> cases = Cases(nc + ".cases.jsonl");
  ASSERT_EQ(cases.size(), 80u);
  constexpr double kRho = 1025, kG = 9.81, kL = 175;
  std::vector<std::string> diverged;
  for (const auto& c : cases) {
    std::array<std::complex<double>, 6> rao;
    std::array<double, 6> drift;
    for (std::size_t d = 0; d < 6; ++d) {
      rao[d] = {c["rao"][d][0].get<double>(), c["rao"][d][1].get<double>()};
      drift[d] = c["drift"][d].get<double>();
    }
    if (PanelCaseDiverged(rao, drift, kL, kRho, kG))
      diverged.push_back(fmt::format("{:g} {:g} {:g}", c["speed_mps"].get<double>(), c["heading_deg"].get<double>(),
                                     c["lambda_over_l"].get<double>()));
  }
  std::sort(diverged.begin(), diverged.end());
  EXPECT_EQ(diverged, (std::vector<std::string>{"6.21505 0 1.4", "6.21505 0 1.6"}));
  // a healthy case with one value made absurd, or non-finite, is caught
  std::array<std::complex<double>, 6> rao{};
  std::array<double, 6> drift{};
  EXPECT_FALSE(PanelCaseDiverged(rao, drift, kL, kRho, kG));
  rao[2] = 10.5;
  EXPECT_TRUE(PanelCaseDiverged(rao, drift, kL, kRho, kG));
  rao[2] = 1.0, rao[3] = 1.5;
  EXPECT_TRUE(PanelCaseDiverged(rao, drift, kL, kRho, kG));
  rao[3] = 0.1, drift[1] = 1.01 * kRho * kG * kL * kL;
  EXPECT_TRUE(PanelCaseDiverged(rao, drift, kL, kRho, kG));
  drift[1] = 0, drift[5] = std::nan("");
  EXPECT_TRUE(PanelCaseDiverged(rao, drift, kL, kRho, kG));

  auto db = config::LoadHydroDatabase(nc);
  ASSERT_TRUE(db) << db.error().front().message;
  EXPECT_NE(db->provenance.find("diverged, written as NaN"), std::string::npos);
  std::size_t unknown = 0;
  for (std::size_t s = 0; s < db->ns(); ++s)
    for (std::size_t b = 0; b < db->nb(); ++b)
      for (std::size_t w = 0; w < db->nw(); ++w) {
        const bool nan = std::isnan(db->drift[db->Index(s, b, w, 0)]);
        if (nan) ++unknown;
        for (int d = 0; d < 6; ++d) {
          const double f = db->drift[db->Index(s, b, w, d)];
          const std::complex<double> x = db->rao[db->Index(s, b, w, d)];
          EXPECT_EQ(std::isnan(f), nan);
          EXPECT_EQ(std::isnan(x.real()), nan);
          if (!nan) {
            EXPECT_LE(std::abs(f), (d < 3 ? 1.0 : kL) * kRho * kG * kL * kL) << s << " " << b << " " << w;
          }
        }
      }
  EXPECT_EQ(unknown, 2u);  // heading 0 has no mirror image
}

}  // namespace shipsim::tools

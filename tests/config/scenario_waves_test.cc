// Scenario files: the sea state of `initial.waves` (and a script's `waves`) in its regular and irregular forms,
// the `seakeeping:` section (the hydrodynamic database) and `maneuver.execute: wave_trough_midship`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "config/config.h"
#include "tests/config/test_util.h"

namespace shipsim::config {
namespace {

using testing::HasDiagnostic;
using testing::IsSingleDiagnostic;
using testing::LineOf;
using testing::Replace;

constexpr double kDeg = std::numbers::pi / 180.0;

// The source paper's head-sea case in the form of config/scenarios/s175_turning_35_head_07.yaml (the test ship has
// L = 175 m and g = 9.81 m/s^2, as the S-175).
constexpr const char* kWaves = R"(scenario:
  name: turn in waves
  ship: ../ships/ship.yaml
  duration: 1000 s
initial:
  froude_number: 0.15
  propeller: self_propulsion
  waves: {height: 3.5 m, wavelength_ratio: 0.7, direction: 0 deg}
seakeeping:
  database: ../hydro/db.nc
maneuver:
  type: turning
  rudder_angle: 35 deg
  direction: starboard
  execute: wave_trough_midship
  execute_time: 300 s
)";

constexpr const char* kRegularWaves = "{height: 3.5 m, wavelength_ratio: 0.7, direction: 0 deg}";

class ScenarioWaves : public testing::ScenarioFixture {
 protected:
  ScenarioWaves() { db_path_ = dir_.Write("hydro/db.nc", "not read by the scenario loader"); }
  std::string WithWaves(const std::string& waves) const { return Replace(kWaves, kRegularWaves, waves); }
  std::string db_path_;
};

TEST_F(ScenarioWaves, WavelengthRatioGivesTheDeepWaterPeriod) {
  const Scenario sc = Ok(kWaves);
  // lambda = 0.7 * 175 m = 122.5 m; T = sqrt(2 pi lambda / g) = 8.8578 s (hand: sqrt(769.69 / 9.81) = sqrt(78.460))
  EXPECT_EQ(sc.initial_waves.spectrum, WaveSpectrum::kRegular);
  EXPECT_DOUBLE_EQ(sc.initial_waves.height_m, 3.5);
  EXPECT_NEAR(sc.initial_waves.period_s, std::sqrt(2 * std::numbers::pi * 122.5 / 9.81), 1e-12);
  EXPECT_NEAR(sc.initial_waves.period_s, 8.8578, 5e-4);
  EXPECT_DOUBLE_EQ(sc.initial_waves.direction_rad, 0.0);
  EXPECT_EQ(sc.hydro_database, std::filesystem::path(db_path_).lexically_normal().string());
  ASSERT_TRUE(sc.maneuver.has_value());
  EXPECT_EQ(sc.maneuver->execute, ManeuverSpec::Execute::kWaveTroughMidship);
  EXPECT_DOUBLE_EQ(sc.maneuver->execute_time_s, 300.0);
}

TEST_F(ScenarioWaves, TheOldFormStillReads) {
  const Scenario sc = Ok(WithWaves("{height: 2 m, period: 8 s, direction: 90 deg}"));
  EXPECT_EQ(sc.initial_waves.spectrum, WaveSpectrum::kRegular);
  EXPECT_DOUBLE_EQ(sc.initial_waves.period_s, 8.0);
  EXPECT_NEAR(sc.initial_waves.direction_rad, 90 * kDeg, 1e-15);
}

TEST_F(ScenarioWaves, PeriodAndWavelengthRatioBoth) {
  const std::string text = WithWaves("{height: 2 m, period: 8 s, wavelength_ratio: 1.0, direction: 0 deg}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "  waves:"), "initial.waves.wavelength_ratio",
                                 "give either period or wavelength_ratio (lambda/L), not both"));
}

TEST_F(ScenarioWaves, TooSteep) {
  // lambda/L 0.1: lambda = 17.5 m; H/lambda = 3.5 / 17.5 = 0.2 > 1/7
  const std::string text = WithWaves("{height: 3.5 m, wavelength_ratio: 0.1, direction: 0 deg}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "  waves:"), "initial.waves.height",
                                 "too steep: H/lambda = 0.200 above 1/7"));
}

TEST_F(ScenarioWaves, Jonswap) {
  const Scenario sc = Ok(Replace(WithWaves("{spectrum: jonswap, significant_height: 4 m, peak_period: 10 s, gamma: "
                                           "2.0, spreading: 4, directions: 9, components: 60, seed: 7, direction: "
                                           "30 deg}"),
                                 "  execute: wave_trough_midship\n", ""));
  const WaveEnvironment& w = sc.initial_waves;
  EXPECT_EQ(w.spectrum, WaveSpectrum::kJonswap);
  EXPECT_DOUBLE_EQ(w.height_m, 4.0);
  EXPECT_DOUBLE_EQ(w.period_s, 10.0);
  EXPECT_DOUBLE_EQ(w.gamma, 2.0);
  EXPECT_DOUBLE_EQ(w.spreading_s, 4.0);
  EXPECT_EQ(w.n_directions, 9);
  EXPECT_EQ(w.n_frequencies, 60);
  EXPECT_EQ(w.seed, 7u);
  EXPECT_NEAR(w.direction_rad, 30 * kDeg, 1e-15);
}

TEST_F(ScenarioWaves, JonswapDefaultsAndPiersonMoskowitz) {
  Scenario sc = Ok(Replace(WithWaves("{spectrum: jonswap, significant_height: 4 m, peak_period: 10 s, direction: "
                                     "0 deg}"),
                           "  execute: wave_trough_midship\n", ""));
  EXPECT_DOUBLE_EQ(sc.initial_waves.gamma, 3.3);
  EXPECT_DOUBLE_EQ(sc.initial_waves.spreading_s, 0.0);
  EXPECT_EQ(sc.initial_waves.n_directions, 1);
  EXPECT_EQ(sc.initial_waves.n_frequencies, 0);  // the sea-state builder's default
  sc = Ok(Replace(WithWaves("{spectrum: pierson_moskowitz, significant_height: 4 m, peak_period: 10 s, direction: "
                            "0 deg}"),
                  "  execute: wave_trough_midship\n", ""));
  EXPECT_EQ(sc.initial_waves.spectrum, WaveSpectrum::kPiersonMoskowitz);
  EXPECT_DOUBLE_EQ(sc.initial_waves.gamma, 1.0);
}

TEST_F(ScenarioWaves, IrregularKeysInARegularWaveAndBack) {
  std::string text = WithWaves("{height: 2 m, period: 8 s, direction: 0 deg, gamma: 3.3}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "  waves:"), "initial.waves.gamma",
                                 "applies to irregular seas only"));
  text = Replace(WithWaves("{spectrum: jonswap, height: 2 m, peak_period: 8 s, direction: 0 deg}"),
                 "  execute: wave_trough_midship\n", "");
  const Diagnostics d = Fail(text);
  EXPECT_TRUE(HasDiagnostic(d, path_, LineOf(text, "  waves:"), "initial.waves.height",
                            "applies to regular waves only; spectrum: jonswap takes significant_height"));
  EXPECT_TRUE(HasDiagnostic(d, path_, LineOf(text, "  waves:"), "initial.waves.significant_height",
                            "missing required key"));
}

TEST_F(ScenarioWaves, GammaWithPiersonMoskowitz) {
  const std::string text = Replace(WithWaves("{spectrum: pierson_moskowitz, significant_height: 4 m, peak_period: "
                                             "10 s, gamma: 2, direction: 0 deg}"),
                                   "  execute: wave_trough_midship\n", "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "  waves:"), "initial.waves.gamma",
                                 "pierson_moskowitz has no peak enhancement"));
}

TEST_F(ScenarioWaves, SpreadingAndDirectionsGoTogether) {
  std::string text = Replace(WithWaves("{spectrum: jonswap, significant_height: 4 m, peak_period: 10 s, directions: "
                                       "9, direction: 0 deg}"),
                             "  execute: wave_trough_midship\n", "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "  waves:"), "initial.waves.directions",
                                 "9 directions need a directional spreading"));
  text = Replace(WithWaves("{spectrum: jonswap, significant_height: 4 m, peak_period: 10 s, spreading: 4, "
                           "direction: 0 deg}"),
                 "  execute: wave_trough_midship\n", "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "  waves:"), "initial.waves.spreading",
                                 "needs directions >= 5"));
  text = Replace(WithWaves("{spectrum: jonswap, significant_height: 4 m, peak_period: 10 s, spreading: 4, "
                           "directions: 64, components: 100, direction: 0 deg}"),
                 "  execute: wave_trough_midship\n", "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "  waves:"), "initial.waves.directions",
                                 "100 frequencies x 64 directions exceed the 4096 components"));
}

TEST_F(ScenarioWaves, UnknownSpectrum) {
  const std::string text = WithWaves("{spectrum: bretschneider, height: 2 m, period: 8 s, direction: 0 deg}");
  EXPECT_TRUE(HasDiagnostic(Fail(text), path_, LineOf(text, "  waves:"), "initial.waves.spectrum", "bretschneider"));
}

TEST_F(ScenarioWaves, ScriptWavesTakeTheSameForms) {
  const std::string text = Replace(kWaves, "maneuver:\n", R"(script:
  - t: 100 s
    waves: {spectrum: jonswap, significant_height: 3 m, peak_period: 9 s, direction: 45 deg, seed: 3}
  - t: 200 s
    waves: {height: 2 m, wavelength_ratio: 1.0, direction: 90 deg}
maneuver:
)");
  const Scenario sc = Ok(text);
  ASSERT_EQ(sc.script.size(), 2u);
  EXPECT_EQ(sc.script[0].command.waves.spectrum, WaveSpectrum::kJonswap);
  EXPECT_EQ(sc.script[0].command.waves.seed, 3u);
  EXPECT_NEAR(sc.script[1].command.waves.period_s, std::sqrt(2 * std::numbers::pi * 175.0 / 9.81), 1e-12);
}

TEST_F(ScenarioWaves, DatabaseNoneAndMissing) {
  Scenario sc = Ok(Replace(kWaves, "database: ../hydro/db.nc", "database: none"));
  EXPECT_TRUE(sc.hydro_database.empty());
  sc = Ok(Replace(kWaves, "seakeeping:\n  database: ../hydro/db.nc\n", ""));
  EXPECT_TRUE(sc.hydro_database.empty());
  const std::string text = Replace(kWaves, "database: ../hydro/db.nc", "database: ../hydro/missing.nc");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "database:"), "seakeeping.database",
                                 "missing.nc' (resolved against the scenario's directory) does not exist"));
}

TEST_F(ScenarioWaves, WaveTroughExecuteNeedsRegularWaves) {
  std::string text = Replace(kWaves, "  waves: {height: 3.5 m, wavelength_ratio: 0.7, direction: 0 deg}\n", "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "execute: wave_trough"), "maneuver.execute",
                                 "wave_trough_midship needs regular waves"));
  text = WithWaves("{spectrum: jonswap, significant_height: 4 m, peak_period: 10 s, direction: 0 deg}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "execute: wave_trough"), "maneuver.execute",
                                 "wave_trough_midship needs regular waves"));
  const Scenario sc = Ok(Replace(kWaves, "execute: wave_trough_midship", "execute: time"));
  EXPECT_EQ(sc.maneuver->execute, ManeuverSpec::Execute::kAtTime);
}


// `waves:` at the top level (issue #16 section 1 names the section): the same sea as initial.waves; both is an error
// naming the second and the line of the first
TEST_F(ScenarioWaves, TopLevelWavesSectionIsTheSeaFromTheStart) {
  const std::string text =
      Replace(kWaves, "  waves: {height: 3.5 m, wavelength_ratio: 0.7, direction: 0 deg}\n", "") +
      "waves: {height: 2 m, period: 8 s, direction: 90 deg}\n";
  const Scenario sc = Ok(Replace(text, "  execute: wave_trough_midship\n", ""));
  EXPECT_EQ(sc.initial_waves.spectrum, WaveSpectrum::kRegular);
  EXPECT_DOUBLE_EQ(sc.initial_waves.height_m, 2.0);
  EXPECT_DOUBLE_EQ(sc.initial_waves.period_s, 8.0);
  EXPECT_NEAR(sc.initial_waves.direction_rad, 90 * kDeg, 1e-15);
  // and its errors are named as in initial.waves, under its own path
  const std::string steep = Replace(text, "{height: 2 m, period: 8 s, direction: 90 deg}",
                                    "{height: 3.5 m, wavelength_ratio: 0.1, direction: 0 deg}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(steep), path_, LineOf(steep, "waves: {height: 3.5"), "waves.height",
                                 "too steep: H/lambda = 0.200 above 1/7"));
}

TEST_F(ScenarioWaves, TopLevelWavesAndInitialWavesBothIsAnError) {
  const std::string text = std::string(kWaves) + "waves: {height: 2 m, period: 8 s, direction: 90 deg}\n";
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "waves: {height: 2 m"), "waves",
                                 "the sea from the start is given twice: here and in initial.waves (line " +
                                     std::to_string(LineOf(text, "  waves:")) + "); keep one"));
}

// `shipsim run --waves TEXT`: the section's syntax and checks, on the command line
TEST_F(ScenarioWaves, WavesOptionReadsTheSectionsSyntax) {
  const Scenario sc = Ok(kWaves);
  const auto w = ParseWavesOption("{height: 3.5 m, wavelength_ratio: 1.0, direction: 180 deg}", sc.ship, "--waves");
  ASSERT_TRUE(w.has_value());
  EXPECT_DOUBLE_EQ(w->height_m, 3.5);
  EXPECT_NEAR(w->period_s, std::sqrt(2 * std::numbers::pi * 175.0 / 9.81), 1e-12);
  EXPECT_NEAR(w->direction_rad, std::numbers::pi, 1e-15);
  const auto j = ParseWavesOption("{spectrum: jonswap, significant_height: 4 m, peak_period: 10 s, direction: 30 deg}",
                                  sc.ship, "--waves");
  ASSERT_TRUE(j.has_value());
  EXPECT_EQ(j->spectrum, WaveSpectrum::kJonswap);
  const auto calm = ParseWavesOption("calm", sc.ship, "--waves");
  ASSERT_TRUE(calm.has_value());
  EXPECT_DOUBLE_EQ(calm->height_m, 0.0);
}

TEST_F(ScenarioWaves, WavesOptionErrorsNameTheOptionAndTheKey) {
  const Scenario sc = Ok(kWaves);
  const auto steep = ParseWavesOption("{height: 3.5 m, wavelength_ratio: 0.1, direction: 0 deg}", sc.ship, "--waves");
  ASSERT_FALSE(steep.has_value());
  EXPECT_TRUE(IsSingleDiagnostic(steep.error(), "--waves", 1, "waves.height", "too steep"));
  const auto unknown = ParseWavesOption("{height: 2 m, period: 8 s, from: 0 deg}", sc.ship, "--waves");
  ASSERT_FALSE(unknown.has_value());
  EXPECT_TRUE(HasDiagnostic(unknown.error(), "--waves", 1, "waves.from", "unknown key"));
  const auto scalar = ParseWavesOption("3.5 8.9 180", sc.ship, "--waves");
  ASSERT_FALSE(scalar.has_value());
  EXPECT_TRUE(IsSingleDiagnostic(scalar.error(), "--waves", 1, "waves", "expected 'calm' or a mapping"));
  const auto broken = ParseWavesOption("{height: 2 m", sc.ship, "--waves");
  ASSERT_FALSE(broken.has_value());
  EXPECT_TRUE(IsSingleDiagnostic(broken.error(), "--waves", 1, "waves", "not YAML"));
}

}  // namespace
}  // namespace shipsim::config

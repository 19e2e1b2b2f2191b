// Scenario files for `shipsim run`: the `loop:` section, `initial.waves` and the timed `script:`; one test per rule.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "config/config.h"
#include "tests/config/test_util.h"

namespace shipsim::config {
namespace {

using testing::Fixture;
using testing::IsSingleDiagnostic;
using testing::LineOf;
using testing::Replace;
using testing::TempDir;

constexpr double kDeg = std::numbers::pi / 180.0;

// A run scenario: no maneuver, a loop section, initial waves and a script.
constexpr const char* kRun = R"(scenario:
  name: scripted run
  ship: ../ships/ship.yaml
  dt: 0.01 s
  duration: 10 min
loop:
  rate: 100 Hz
  worker_period: 20
  worker_latency: 7
initial:
  speed: 15 kn
  propeller: self_propulsion
  waves: {height: 2 m, period: 8 s, direction: 45 deg}
script:
  - {t: 0 s, telegraph: 120 rpm}
  - {t: 30 s, rudder: 20 deg}
  - {t: 30 s, rudder: -10 deg}
  - t: 1 min
    waves: {height: 3 m, period: 10 s, direction: -90 deg}
  - {t: 2 min, telegraph: -1.2 rps}
)";

// The minimal run scenario: defaults everywhere.
constexpr const char* kMinimal = R"(scenario:
  name: free run
  ship: ../ships/ship.yaml
  duration: 60 s
initial:
  speed: 15 kn
  propeller: self_propulsion
)";

class ScenarioLoop : public testing::ScenarioFixture {};

TEST_F(ScenarioLoop, DefaultsWithoutLoopWavesOrScript) {
  const Scenario sc = Ok(kMinimal);
  EXPECT_FALSE(sc.maneuver.has_value());
  EXPECT_DOUBLE_EQ(sc.duration_s, 60.0);
  EXPECT_DOUBLE_EQ(sc.dt_s, 0.01);
  EXPECT_DOUBLE_EQ(sc.loop.rate_hz, 100.0);
  EXPECT_EQ(sc.loop.worker_period_ticks, 10);
  EXPECT_EQ(sc.loop.worker_latency_ticks, 5);
  EXPECT_EQ(sc.loop.max_ticks, 6000u);  // duration * rate
  // without a can: section the loop carries the CAN defaults; they apply only once a bus inbox is attached
  EXPECT_DOUBLE_EQ(sc.loop.rudder_watchdog_s, io::CanConfig{}.watchdog_timeout_s);
  EXPECT_DOUBLE_EQ(sc.initial_waves.height_m, 0.0);
  EXPECT_TRUE(sc.script.empty());
}

TEST_F(ScenarioLoop, RateFollowsDtWhenAbsent) {
  const Scenario sc = Ok(Replace(kMinimal, "  duration: 60 s\n", "  dt: 0.02 s\n  duration: 60 s\n"));
  EXPECT_DOUBLE_EQ(sc.dt_s, 0.02);
  EXPECT_DOUBLE_EQ(sc.loop.rate_hz, 50.0);
}

TEST_F(ScenarioLoop, LoopSectionInSi) {
  const Scenario sc = Ok(Replace(kRun, "rate: 100 Hz", "rate: 0.1 kHz"));
  EXPECT_DOUBLE_EQ(sc.loop.rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(sc.dt_s, 0.01);
  EXPECT_EQ(sc.loop.worker_period_ticks, 20);
  EXPECT_EQ(sc.loop.worker_latency_ticks, 7);
}

TEST_F(ScenarioLoop, RateAndDtDisagree) {
  const std::string text = Replace(kRun, "rate: 100 Hz", "rate: 50 Hz");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "rate: 50 Hz"), "loop.rate",
                                 "loop.rate = 50 Hz disagrees with scenario.dt = 0.01 s"));
}

TEST_F(ScenarioLoop, RateOnlySetsDt) {
  const Scenario sc = Ok(Replace(Replace(kRun, "  dt: 0.01 s\n", ""), "rate: 100 Hz", "rate: 1 kHz"));
  EXPECT_DOUBLE_EQ(sc.loop.rate_hz, 1000.0);
  EXPECT_DOUBLE_EQ(sc.dt_s, 0.001);
}

TEST_F(ScenarioLoop, RateNeedsAFrequencyUnit) {
  const std::string text = Replace(kRun, "rate: 100 Hz", "rate: 100 s");
  EXPECT_TRUE(
      IsSingleDiagnostic(Fail(text), path_, LineOf(text, "rate: 100 s"), "loop.rate",
                         "'s' is a time unit, expected a frequency such as '100 Hz'; accepted units: Hz, kHz"));
}

TEST_F(ScenarioLoop, RateAboveTenKilohertz) {
  const std::string text = Replace(Replace(kRun, "  dt: 0.01 s\n", ""), "rate: 100 Hz", "rate: 20 kHz");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "rate: 20 kHz"), "loop.rate",
                                 "must be > 0 and <= 10 kHz (got '20 kHz')"));
}

TEST_F(ScenarioLoop, WorkerLatencyZero) {
  const std::string text = Replace(kRun, "worker_latency: 7", "worker_latency: 0");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "worker_latency"), "loop.worker_latency",
                                 "must be >= 1 (got '0')"));
}

TEST_F(ScenarioLoop, WorkerLatencyBeyondPeriod) {
  const std::string text = Replace(kRun, "worker_latency: 7", "worker_latency: 21");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "worker_latency"), "loop.worker_latency",
                                 "exceeds worker_period = 20 ticks"));
}

TEST_F(ScenarioLoop, WorkerPeriodNotAWholeNumber) {
  const std::string text = Replace(kRun, "worker_period: 20", "worker_period: 2.5");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "worker_period"), "loop.worker_period",
                                 "expected a whole number, got '2.5'"));
}

TEST_F(ScenarioLoop, InitialWavesWithNormalisedDirection) {
  Scenario sc = Ok(kRun);
  EXPECT_DOUBLE_EQ(sc.initial_waves.height_m, 2.0);
  EXPECT_DOUBLE_EQ(sc.initial_waves.period_s, 8.0);
  EXPECT_NEAR(sc.initial_waves.direction_rad, 45 * kDeg, 1e-15);
  sc = Ok(Replace(kRun, "direction: 45 deg", "direction: 450 deg"));
  EXPECT_NEAR(sc.initial_waves.direction_rad, 90 * kDeg, 1e-12);
  sc = Ok(Replace(kRun, "direction: 45 deg", "direction: -1 rad"));
  EXPECT_NEAR(sc.initial_waves.direction_rad, 2 * std::numbers::pi - 1, 1e-12);
}

TEST_F(ScenarioLoop, InitialWavesNeedAPeriod) {
  const std::string text =
      Replace(kRun, "{height: 2 m, period: 8 s, direction: 45 deg}", "{height: 0 m, direction: 0 deg}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "  waves: {height: 0 m"), "initial.waves.period",
                                 "missing required key 'period'"));
}

TEST_F(ScenarioLoop, ScriptInOrderInSi) {
  const Scenario sc = Ok(kRun);
  ASSERT_EQ(sc.script.size(), 5u);
  for (const auto& tc : sc.script) EXPECT_EQ(tc.command.source, CommandSource::kScript);
  EXPECT_DOUBLE_EQ(sc.script[0].t_s, 0.0);
  EXPECT_EQ(sc.script[0].command.kind, CommandKind::kRpsOrder);
  EXPECT_DOUBLE_EQ(sc.script[0].command.value, 2.0);  // 120 rpm
  EXPECT_DOUBLE_EQ(sc.script[1].t_s, 30.0);
  EXPECT_EQ(sc.script[1].command.kind, CommandKind::kRudderOrder);
  EXPECT_NEAR(sc.script[1].command.value, 20 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(sc.script[2].t_s, 30.0);  // equal times are in order
  EXPECT_NEAR(sc.script[2].command.value, -10 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(sc.script[3].t_s, 60.0);
  EXPECT_EQ(sc.script[3].command.kind, CommandKind::kWaves);
  EXPECT_DOUBLE_EQ(sc.script[3].command.waves.height_m, 3.0);
  EXPECT_DOUBLE_EQ(sc.script[3].command.waves.period_s, 10.0);
  EXPECT_NEAR(sc.script[3].command.waves.direction_rad, 270 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(sc.script[4].t_s, 120.0);
  EXPECT_EQ(sc.script[4].command.kind, CommandKind::kRpsOrder);
  EXPECT_DOUBLE_EQ(sc.script[4].command.value, -1.2);
}

TEST_F(ScenarioLoop, ScriptOutOfOrder) {
  const std::string text = Replace(kRun, "  - t: 1 min\n", "  - t: 20 s\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "t: 20 s"), "script[3].t",
                                 "t = 20 s is before the previous event's t = 30 s"));
}

TEST_F(ScenarioLoop, EventWithTwoCommands) {
  const std::string text = Replace(kRun, "{t: 30 s, rudder: 20 deg}", "{t: 30 s, rudder: 20 deg, telegraph: 1 rps}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "telegraph: 1 rps"), "script[1].telegraph",
                                 "an event holds exactly one command, got both 'rudder' and 'telegraph'"));
}

TEST_F(ScenarioLoop, EventWithoutCommand) {
  const std::string text = Replace(kRun, "{t: 30 s, rudder: 20 deg}", "{t: 30 s}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "{t: 30 s}"), "script[1]",
                                 "an event needs exactly one command: rudder, telegraph, waves"));
}

TEST_F(ScenarioLoop, RudderBeyondTheShipLimit) {
  const std::string text = Replace(kRun, "rudder: -10 deg", "rudder: -40 deg");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "rudder: -40 deg"), "script[2].rudder",
                                 "|rudder| = 40 deg exceeds the ship's steering limit max_angle = 35 deg"));
}

TEST_F(ScenarioLoop, TelegraphBeyondTheEngineLimit) {
  const std::string text = Replace(kRun, "telegraph: -1.2 rps", "telegraph: -3 rps");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "telegraph: -3 rps"), "script[4].telegraph",
                                 "|telegraph| = 3 rps exceeds the engine limit max_rate = 2.66667 rps"));
}

TEST_F(ScenarioLoop, EventAfterTheEnd) {
  const std::string text = Replace(kRun, "{t: 2 min, telegraph", "{t: 11 min, telegraph");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "t: 11 min"), "script[4].t",
                                 "t = 660 s is after the end of the run (scenario.duration = 600 s)"));
}

TEST_F(ScenarioLoop, BadWavesInAnEvent) {
  const std::string text = Replace(kRun, "period: 10 s", "period: 0 s");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "period: 0 s"), "script[3].waves.period",
                                 "must be > 0 (got '0 s')"));
}

TEST_F(ScenarioLoop, UnknownKeyInAnEvent) {
  const std::string text = Replace(kRun, "{t: 30 s, rudder: 20 deg}", "{t: 30 s, rudder: 20 deg, ramp: 5 s}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "ramp: 5 s"), "script[1].ramp",
                                 "unknown key 'ramp'; expected one of: t, rudder, telegraph, waves"));
}

TEST_F(ScenarioLoop, ScriptMustBeASequence) {
  const std::string text = Replace(kMinimal, "  propeller: self_propulsion\n",
                                   "  propeller: self_propulsion\nscript: {t: 0 s, rudder: 10 deg}\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "script:"), "script",
                                 "expected a sequence of timed events"));
}

}  // namespace
}  // namespace shipsim::config

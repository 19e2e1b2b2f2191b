// Scenario files: the optional `can:` section (NMEA 2000 node settings -> io::CanConfig); one test per rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "config/config.h"
#include "io/can_config.h"
#include "tests/config/test_util.h"

namespace shipsim::config {
namespace {

using testing::IsSingleDiagnostic;
using testing::LineOf;
using testing::Replace;

// A run scenario without `can:`.
constexpr const char* kMinimal = R"(scenario:
  name: free run
  ship: ../ships/ship.yaml
  duration: 60 s
initial:
  speed: 15 kn
  propeller: self_propulsion
)";

// Every key of `can:` given, none at its default.
constexpr const char* kCan = R"(scenario:
  name: can run
  ship: ../ships/ship.yaml
  duration: 60 s
initial:
  speed: 15 kn
  propeller: self_propulsion
can:
  source_address: 0x41
  accepted_sources: [0x23, 0x24, 17]
  allow_sources:
    127245: [0x23, 0x30]
    65305: [0x24]
  rudder_instance: 1
  engine_instance: 2
  manufacturer_code: 2045
  industry_code: 3
  watchdog: {timeout: 1.5 s, policy: midships}
  origin:
    lat: 59.4 deg
    lon: -10.5 deg
  rates:
    source: "canboat defaults, slowed down for the test"
    rudder: 0.2 s
    engine: 0.5 s
    heading: 0.05 s
    rate_of_turn: 0.01 s
    attitude: 0 s
    position: 1 min
    cog_sog: 0.3 s
    speed: 2 s
)";

std::string WithCan(const std::string& section) { return std::string(kMinimal) + "can:\n" + section; }

double IntervalOf(const io::CanConfig& can, uint32_t pgn) {
  const auto it = std::ranges::find(can.outputs, pgn, &io::OutputRate::pgn);
  EXPECT_NE(it, can.outputs.end()) << "no output for PGN " << pgn;
  return it == can.outputs.end() ? -1.0 : it->interval_s;
}

class ScenarioCan : public testing::ScenarioFixture {};

// ---- values ----------------------------------------------------------------------------------------------------

TEST_F(ScenarioCan, AbsentSectionGivesNullopt) { EXPECT_FALSE(Ok(kMinimal).can.has_value()); }

TEST_F(ScenarioCan, FullSectionParses) {
  const Scenario sc = Ok(kCan);
  ASSERT_TRUE(sc.can.has_value());
  const io::CanConfig& can = *sc.can;
  EXPECT_TRUE(can.interface.empty());  // from the command line, never from the file
  EXPECT_EQ(can.source_address, 0x41);
  EXPECT_EQ(can.accepted_sources, (std::vector<uint8_t>{0x23, 0x24, 17}));
  ASSERT_EQ(can.allow_sources.size(), 2u);
  EXPECT_EQ(can.allow_sources[0].pgn, io::kPgnRudder);
  EXPECT_EQ(can.allow_sources[0].sources, (std::vector<uint8_t>{0x23, 0x30}));
  EXPECT_EQ(can.allow_sources[1].pgn, io::kPgnTelegraphOrder);
  EXPECT_EQ(can.allow_sources[1].sources, (std::vector<uint8_t>{0x24}));
  EXPECT_EQ(can.rudder_instance, 1);
  EXPECT_EQ(can.engine_instance, 2);
  EXPECT_EQ(can.manufacturer_code, 2045);
  EXPECT_EQ(can.industry_code, 3);
  EXPECT_DOUBLE_EQ(can.watchdog_timeout_s, 1.5);
  EXPECT_EQ(can.watchdog_policy, WatchdogPolicy::kMidships);
  // the loop configuration the run command uses as it is carries the watchdog
  EXPECT_DOUBLE_EQ(sc.loop.rudder_watchdog_s, 1.5);
  EXPECT_EQ(sc.loop.watchdog_policy, WatchdogPolicy::kMidships);
  EXPECT_NEAR(can.origin_lat_deg, 59.4, 1e-12);
  EXPECT_NEAR(can.origin_lon_deg, -10.5, 1e-12);
  ASSERT_EQ(can.outputs.size(), io::CanConfig{}.outputs.size());
  EXPECT_DOUBLE_EQ(IntervalOf(can, io::kPgnRudder), 0.2);
  EXPECT_DOUBLE_EQ(IntervalOf(can, io::kPgnEngineRapid), 0.5);
  EXPECT_DOUBLE_EQ(IntervalOf(can, io::kPgnVesselHeading), 0.05);
  EXPECT_DOUBLE_EQ(IntervalOf(can, io::kPgnRateOfTurn), 0.01);
  EXPECT_DOUBLE_EQ(IntervalOf(can, io::kPgnAttitude), 0.0);  // off
  EXPECT_DOUBLE_EQ(IntervalOf(can, io::kPgnPositionRapid), 60.0);
  EXPECT_DOUBLE_EQ(IntervalOf(can, io::kPgnCogSogRapid), 0.3);
  EXPECT_DOUBLE_EQ(IntervalOf(can, io::kPgnSpeed), 2.0);
  // the priorities and the order of the outputs stay those of CanConfig
  const io::CanConfig defaults;
  for (size_t i = 0; i < can.outputs.size(); ++i) {
    EXPECT_EQ(can.outputs[i].pgn, defaults.outputs[i].pgn);
    EXPECT_EQ(can.outputs[i].priority, defaults.outputs[i].priority);
  }
}

TEST_F(ScenarioCan, EmptySectionGivesDefaults) {
  const Scenario sc = Ok(std::string(kMinimal) + "can: {}\n");
  ASSERT_TRUE(sc.can.has_value());
  const io::CanConfig defaults;
  const io::CanConfig& can = *sc.can;
  EXPECT_TRUE(can.interface.empty());
  EXPECT_EQ(can.source_address, defaults.source_address);
  EXPECT_EQ(can.accepted_sources, defaults.accepted_sources);
  EXPECT_TRUE(can.allow_sources.empty());  // no per-PGN lists: accepted_sources for every PGN
  EXPECT_EQ(can.rudder_instance, defaults.rudder_instance);
  EXPECT_EQ(can.engine_instance, defaults.engine_instance);
  EXPECT_EQ(can.manufacturer_code, defaults.manufacturer_code);
  EXPECT_EQ(can.industry_code, defaults.industry_code);
  EXPECT_DOUBLE_EQ(can.watchdog_timeout_s, defaults.watchdog_timeout_s);
  EXPECT_EQ(can.watchdog_policy, defaults.watchdog_policy);
  EXPECT_DOUBLE_EQ(can.origin_lat_deg, 0.0);
  EXPECT_DOUBLE_EQ(can.origin_lon_deg, 0.0);
  ASSERT_EQ(can.outputs.size(), defaults.outputs.size());
  for (size_t i = 0; i < can.outputs.size(); ++i) {
    EXPECT_EQ(can.outputs[i].pgn, defaults.outputs[i].pgn);
    EXPECT_DOUBLE_EQ(can.outputs[i].interval_s, defaults.outputs[i].interval_s);
    EXPECT_EQ(can.outputs[i].priority, defaults.outputs[i].priority);
  }
}

TEST_F(ScenarioCan, OmittedKeysKeepTheirDefaults) {
  const Scenario sc = Ok(WithCan("  rudder_instance: 3\n  rates:\n    rudder: 0.5 s\n"));
  ASSERT_TRUE(sc.can.has_value());
  EXPECT_EQ(sc.can->rudder_instance, 3);
  EXPECT_EQ(sc.can->source_address, 0x40);
  EXPECT_EQ(sc.can->accepted_sources, (std::vector<uint8_t>{0x23}));
  EXPECT_DOUBLE_EQ(IntervalOf(*sc.can, io::kPgnRudder), 0.5);
  EXPECT_DOUBLE_EQ(IntervalOf(*sc.can, io::kPgnAttitude), 1.0);
  EXPECT_DOUBLE_EQ(IntervalOf(*sc.can, io::kPgnCogSogRapid), 0.25);
}

TEST_F(ScenarioCan, DecimalAndHexAreTheSame) {
  const Scenario sc = Ok(Replace(Replace(kCan, "source_address: 0x41", "source_address: 65"), "manufacturer_code: 2045",
                                 "manufacturer_code: 0x7FD"));
  ASSERT_TRUE(sc.can.has_value());
  EXPECT_EQ(sc.can->source_address, 0x41);
  EXPECT_EQ(sc.can->manufacturer_code, 2045);
}

TEST_F(ScenarioCan, OriginInRadiansStoredInDegrees) {
  const Scenario sc = Ok(Replace(kCan, "lat: 59.4 deg", "lat: 0.5 rad"));
  ASSERT_TRUE(sc.can.has_value());
  EXPECT_NEAR(sc.can->origin_lat_deg, 0.5 * 180.0 / 3.14159265358979323846, 1e-12);
}

TEST_F(ScenarioCan, WatchdogHoldLast) {
  const Scenario sc = Ok(Replace(kCan, "policy: midships", "policy: hold_last"));
  ASSERT_TRUE(sc.can.has_value());
  EXPECT_EQ(sc.can->watchdog_policy, WatchdogPolicy::kHoldLast);
}

TEST_F(ScenarioCan, RateWithItsOwnSource) {
  const Scenario sc = Ok(Replace(kCan, "rudder: 0.2 s", "rudder: {value: 200e-3 s, source: \"autopilot manual\"}"));
  ASSERT_TRUE(sc.can.has_value());
  EXPECT_DOUBLE_EQ(IntervalOf(*sc.can, io::kPgnRudder), 0.2);
}

// ---- errors ----------------------------------------------------------------------------------------------------

TEST_F(ScenarioCan, SectionNotAMap) {
  const std::string text = std::string(kMinimal) + "can: vcan0\n";
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "can:"), "can",
                                 "'can' must be a map of keys, got 'vcan0'"));
}

TEST_F(ScenarioCan, UnknownKey) {
  const std::string text = Replace(kCan, "  rudder_instance: 1\n", "  rudder_instanse: 1\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "rudder_instanse"), "can.rudder_instanse",
                                 "unknown key 'rudder_instanse'; did you mean 'rudder_instance'?"));
}

TEST_F(ScenarioCan, InterfaceIsNotInTheFile) {
  const std::string text = Replace(kCan, "  industry_code: 3\n", "  industry_code: 3\n  interface: vcan0\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "interface:"), "can.interface",
                                 "unknown key 'interface'; expected one of: source_address,"));
}

TEST_F(ScenarioCan, DuplicateKey) {
  const std::string text = Replace(kCan, "  industry_code: 3\n", "  industry_code: 3\n  industry_code: 5\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "industry_code: 5"), "can.industry_code",
                                 "duplicate key 'industry_code'"));
}

TEST_F(ScenarioCan, SourceAddressOutOfRange) {
  const std::string text = Replace(kCan, "source_address: 0x41", "source_address: 252");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "source_address"), "can.source_address",
                                 "must be in [0, 251] (252-253 are reserved, 254 is the null and 255 the global "
                                 "address) (got '252')"));
}

TEST_F(ScenarioCan, SourceAddressHexOutOfRange) {
  const std::string text = Replace(kCan, "source_address: 0x41", "source_address: 0xFF");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "source_address"), "can.source_address",
                                 "must be in [0, 251]"));
}

TEST_F(ScenarioCan, SourceAddressNegative) {
  const std::string text = Replace(kCan, "source_address: 0x41", "source_address: -1");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "source_address"), "can.source_address",
                                 "must be in [0, 251]"));
}

TEST_F(ScenarioCan, SourceAddressNotAWholeNumber) {
  const std::string text = Replace(kCan, "source_address: 0x41", "source_address: 64.5");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "source_address"), "can.source_address",
                                 "expected a whole number, got '64.5'"));
}

TEST_F(ScenarioCan, SourceAddressBadHex) {
  const std::string text = Replace(kCan, "source_address: 0x41", "source_address: 0x4G");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "source_address"), "can.source_address",
                                 "expected a whole number, decimal or hex such as 0x40, got '0x4G'"));
}

TEST_F(ScenarioCan, SourceAddressQuoted) {
  const std::string text = Replace(kCan, "source_address: 0x41", "source_address: \"0x41\"");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "source_address"), "can.source_address",
                                 "expected a plain number, got the quoted string \"0x41\""));
}

TEST_F(ScenarioCan, SourceAddressWithUnit) {
  const std::string text = Replace(kCan, "source_address: 0x41", "source_address: 65 m");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "source_address"), "can.source_address",
                                 "expected a plain number without unit, got '65 m'"));
}

TEST_F(ScenarioCan, SourceAddressInDefaultAcceptedSources) {
  const std::string text = WithCan("  source_address: 0x23\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "source_address"), "can.source_address",
                                 "35 (0x23) is in the default accepted_sources"));
}

TEST_F(ScenarioCan, AcceptedSourcesNotASequence) {
  const std::string text = Replace(kCan, "accepted_sources: [0x23, 0x24, 17]", "accepted_sources: 0x23");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "accepted_sources"), "can.accepted_sources",
                                 "expected a sequence of source addresses such as [0x23, 0x24], got '0x23'"));
}

TEST_F(ScenarioCan, AcceptedSourcesEmpty) {
  const std::string text = Replace(kCan, "accepted_sources: [0x23, 0x24, 17]", "accepted_sources: []");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "accepted_sources"), "can.accepted_sources",
                                 "must name at least one source address"));
}

TEST_F(ScenarioCan, AcceptedSourceOutOfRange) {
  const std::string text = Replace(kCan, "accepted_sources: [0x23, 0x24, 17]", "accepted_sources: [0x23, 300]");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "accepted_sources"), "can.accepted_sources[1]",
                                 "must be in [0, 251]"));
}

TEST_F(ScenarioCan, AcceptedSourceWrongType) {
  const std::string text =
      Replace(kCan, "accepted_sources: [0x23, 0x24, 17]", "accepted_sources:\n    - 0x23\n    - helm\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "- helm"), "can.accepted_sources[1]",
                                 "expected a plain number, got 'helm'"));
}

TEST_F(ScenarioCan, AcceptedSourcesDuplicate) {
  // 35 is 0x23
  const std::string text = Replace(kCan, "accepted_sources: [0x23, 0x24, 17]", "accepted_sources: [0x23, 0x24, 35]");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "accepted_sources"), "can.accepted_sources[2]",
                                 "duplicate source address 35 (0x23)"));
}

TEST_F(ScenarioCan, AcceptedSourcesContainOwnAddress) {
  const std::string text = Replace(kCan, "accepted_sources: [0x23, 0x24, 17]", "accepted_sources: [0x23, 65]");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "accepted_sources"), "can.accepted_sources[1]",
                                 "65 (0x41) is the simulator's own address (can.source_address); a command source "
                                 "must be another node"));
}

TEST_F(ScenarioCan, AcceptedSourcesContainDefaultOwnAddress) {
  const std::string text = WithCan("  accepted_sources: [0x40]\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "accepted_sources"), "can.accepted_sources[0]",
                                 "64 (0x40) is the simulator's own address (can.source_address, by default)"));
}

// ---- allow_sources: per command PGN, the only sources obeyed ---------------------------------------------------

constexpr const char* kAllow = "allow_sources:\n    127245: [0x23, 0x30]\n    65305: [0x24]\n";

std::string WithAllow(const std::string& lists) {
  return Replace(kCan, kAllow, "allow_sources:\n" + lists);
}

TEST_F(ScenarioCan, AllowSourcesFlowStyleAndDecimal) {
  const Scenario sc = Ok(Replace(kCan, kAllow, "allow_sources: {127237: [36, 0x25]}\n"));
  ASSERT_TRUE(sc.can.has_value());
  ASSERT_EQ(sc.can->allow_sources.size(), 1u);
  EXPECT_EQ(sc.can->allow_sources[0].pgn, io::kPgnHeadingTrackControl);
  EXPECT_EQ(sc.can->allow_sources[0].sources, (std::vector<uint8_t>{0x24, 0x25}));
}

TEST_F(ScenarioCan, AllowSourcesNotAMap) {
  const std::string text = Replace(kCan, kAllow, "allow_sources: [0x23]\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "allow_sources"), "can.allow_sources",
                                 "expected a map from a PGN number to its source addresses such as "
                                 "{127245: [0x23]}, got a sequence"));
}

TEST_F(ScenarioCan, AllowSourcesPgnNotObeyed) {
  const std::string text = WithAllow("    127488: [0x23]\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "127488"), "can.allow_sources.127488",
                                 "PGN 127488 is not one shipsim obeys (127245 rudder, 127237 heading/track control, "
                                 "65305 telegraph); the PGNs it sends need no allow-list"));
}

TEST_F(ScenarioCan, AllowSourcesKeyNotANumber) {
  const std::string text = WithAllow("    rudder: [0x23]\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "rudder: [0x23]"), "can.allow_sources.rudder",
                                 "expected a PGN number (127245 rudder, 127237 heading/track control, 65305 "
                                 "telegraph) as the key, got 'rudder'"));
}

TEST_F(ScenarioCan, AllowSourcesPgnTwice) {
  const std::string text = WithAllow("    127245: [0x23]\n    127245: [0x24]\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "127245: [0x24]"), "can.allow_sources.127245",
                                 "PGN 127245 is given twice"));
}

TEST_F(ScenarioCan, AllowSourcesEmptyList) {
  const std::string text = WithAllow("    127245: []\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "127245: []"), "can.allow_sources.127245",
                                 "must name at least one source address whose commands are obeyed"));
}

TEST_F(ScenarioCan, AllowSourcesBadAddress) {
  const std::string text = WithAllow("    127245:\n      - 0x23\n      - 0xFF\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "- 0xFF"), "can.allow_sources.127245[1]",
                                 "must be in [0, 251]"));
}

TEST_F(ScenarioCan, AllowSourcesDuplicateAndOwnAddress) {
  const std::string text = WithAllow("    127245: [0x23, 35]\n    65305: [0x41]\n");
  const Diagnostics d = Fail(text);
  EXPECT_EQ(d.size(), 2u);
  EXPECT_TRUE(testing::HasDiagnostic(d, path_, LineOf(text, "127245: [0x23, 35]"), "can.allow_sources.127245[1]",
                                     "duplicate source address 35 (0x23)"));
  EXPECT_TRUE(testing::HasDiagnostic(d, path_, LineOf(text, "65305: [0x41]"), "can.allow_sources.65305[0]",
                                     "65 (0x41) is the simulator's own address (can.source_address)"));
}

TEST_F(ScenarioCan, RudderInstanceOutOfRange) {
  const std::string text = Replace(kCan, "rudder_instance: 1", "rudder_instance: 253");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "rudder_instance"), "can.rudder_instance",
                                 "must be in [0, 252] (253-255 are the reserved, error and not-available values) "
                                 "(got '253')"));
}

TEST_F(ScenarioCan, EngineInstanceOutOfRange) {
  const std::string text = Replace(kCan, "engine_instance: 2", "engine_instance: 0xFF");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "engine_instance"), "can.engine_instance",
                                 "must be in [0, 252]"));
}

TEST_F(ScenarioCan, ManufacturerCodeOutOfRange) {
  const std::string text = Replace(kCan, "manufacturer_code: 2045", "manufacturer_code: 2048");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "manufacturer_code"), "can.manufacturer_code",
                                 "must be in [0, 2047] (an 11-bit code) (got '2048')"));
}

TEST_F(ScenarioCan, IndustryCodeOutOfRange) {
  const std::string text = Replace(kCan, "industry_code: 3", "industry_code: 8");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "industry_code"), "can.industry_code",
                                 "must be in [0, 7] (a 3-bit code) (got '8')"));
}

TEST_F(ScenarioCan, WatchdogNotAMap) {
  const std::string text = Replace(kCan, "watchdog: {timeout: 1.5 s, policy: midships}", "watchdog: 2 s");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "watchdog"), "can.watchdog",
                                 "'can.watchdog' must be a map of keys, got '2 s'"));
}

TEST_F(ScenarioCan, WatchdogMissingTimeout) {
  const std::string text = Replace(kCan, "{timeout: 1.5 s, policy: midships}", "{policy: midships}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "watchdog"), "can.watchdog.timeout",
                                 "missing required key 'timeout' (a time such as '18.8 s')"));
}

TEST_F(ScenarioCan, WatchdogMissingPolicy) {
  const std::string text = Replace(kCan, "{timeout: 1.5 s, policy: midships}", "{timeout: 1.5 s}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "watchdog"), "can.watchdog.policy",
                                 "missing required key 'policy' (one of: hold_last, midships)"));
}

TEST_F(ScenarioCan, WatchdogTimeoutZero) {
  const std::string text = Replace(kCan, "timeout: 1.5 s", "timeout: 0 s");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "watchdog"), "can.watchdog.timeout",
                                 "must be > 0 (got '0 s')"));
}

TEST_F(ScenarioCan, WatchdogTimeoutMissingUnit) {
  const std::string text = Replace(kCan, "timeout: 1.5 s", "timeout: 1.5");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "watchdog"), "can.watchdog.timeout",
                                 "missing unit, expected a time such as '18.8 s'"));
}

TEST_F(ScenarioCan, WatchdogUnknownPolicy) {
  const std::string text = Replace(kCan, "policy: midships", "policy: stop");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "watchdog"), "can.watchdog.policy",
                                 "unknown value 'stop', expected one of: hold_last, midships"));
}

TEST_F(ScenarioCan, WatchdogUnknownKey) {
  const std::string text = Replace(kCan, "policy: midships}", "policy: midships, retries: 3}");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "watchdog"), "can.watchdog.retries",
                                 "unknown key 'retries'; expected one of: timeout, policy"));
}

TEST_F(ScenarioCan, OriginLatitudeOutOfRange) {
  const std::string text = Replace(kCan, "lat: 59.4 deg", "lat: 90.5 deg");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "lat:"), "can.origin.lat",
                                 "must be in [-90, 90] deg (got '90.5 deg')"));
}

TEST_F(ScenarioCan, OriginLongitudeOutOfRange) {
  const std::string text = Replace(kCan, "lon: -10.5 deg", "lon: -181 deg");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "lon:"), "can.origin.lon",
                                 "must be in [-180, 180] deg (got '-181 deg')"));
}

TEST_F(ScenarioCan, OriginLongitudeWrongUnit) {
  const std::string text = Replace(kCan, "lon: -10.5 deg", "lon: -10.5 m");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "lon:"), "can.origin.lon",
                                 "'m' is a length unit, expected an angle such as '35 deg'; accepted units: deg, rad"));
}

TEST_F(ScenarioCan, OriginMissingLongitude) {
  const std::string text = Replace(kCan, "    lon: -10.5 deg\n", "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "origin:"), "can.origin.lon",
                                 "missing required key 'lon' (an angle such as '35 deg')"));
}

TEST_F(ScenarioCan, RateBelowTenMilliseconds) {
  const std::string text = Replace(kCan, "heading: 0.05 s", "heading: 0.005 s");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "heading:"), "can.rates.heading",
                                 "must be 0 s (output off) or in [0.01 s, 60 s] (got '0.005 s')"));
}

TEST_F(ScenarioCan, RateAboveOneMinute) {
  const std::string text = Replace(kCan, "position: 1 min", "position: 1.5 min");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "position:"), "can.rates.position",
                                 "must be 0 s (output off) or in [0.01 s, 60 s] (got '1.5 min')"));
}

TEST_F(ScenarioCan, RateNegative) {
  const std::string text = Replace(kCan, "speed: 2 s", "speed: -2 s");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "speed: -2 s"), "can.rates.speed",
                                 "must be 0 s (output off) or in [0.01 s, 60 s] (got '-2 s')"));
}

TEST_F(ScenarioCan, RateIsAnIntervalNotAFrequency) {
  const std::string text = Replace(kCan, "rudder: 0.2 s", "rudder: 10 Hz");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "rudder: 10 Hz"), "can.rates.rudder",
                                 "'Hz' is a frequency unit, expected a time such as '18.8 s'"));
}

TEST_F(ScenarioCan, RatesUnknownKey) {
  const std::string text = Replace(kCan, "    heading: 0.05 s\n", "    headng: 0.05 s\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "headng"), "can.rates.headng",
                                 "unknown key 'headng'; did you mean 'heading'?"));
}

TEST_F(ScenarioCan, RatesEmptySource) {
  const std::string text = Replace(kCan, "source: \"canboat defaults, slowed down for the test\"", "source: \"\"");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "source: \"\""), "can.rates.source",
                                 "must be a non-empty string"));
}

TEST_F(ScenarioCan, RatesNotAMap) {
  const std::string text = WithCan("  rates: [0.1 s, 0.1 s]\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "rates:"), "can.rates",
                                 "'can.rates' must be a map of keys, got a sequence"));
}

TEST_F(ScenarioCan, AllErrorsReportedInLineOrder) {
  const std::string text = Replace(Replace(Replace(kCan, "source_address: 0x41", "source_address: 300"),
                                           "industry_code: 3", "industry_code: 9"),
                                   "speed: 2 s", "speed: 2");
  const Diagnostics diags = Fail(text);
  ASSERT_EQ(diags.size(), 3u) << testing::Dump(diags);
  EXPECT_EQ(diags[0].key, "can.source_address");
  EXPECT_EQ(diags[1].key, "can.industry_code");
  EXPECT_EQ(diags[2].key, "can.rates.speed");
  EXPECT_EQ(diags[2].line, LineOf(text, "speed: 2\n"));
}

}  // namespace
}  // namespace shipsim::config

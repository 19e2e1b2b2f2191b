// The reference autopilot's gains file (config::LoadAutopilotGainsFile): units, bounds, unknown and missing keys,
// each error with file, line and key; the shipped config/autopilot/s175.yaml loads.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/config/test_util.h"
#include "tests/support/source_dir.h"

namespace shipsim::config {
namespace {

using testing::IsSingleDiagnostic;
using testing::LineOf;
using testing::Replace;
using testing::TempDir;

constexpr double kDeg = std::numbers::pi / 180.0;

const std::string kGains = R"(autopilot:
  name: test autopilot
  source: "a test"
  kp: 2.0
  ki: 0.02 1/s
  kd: 40 s
  max_rudder: 20 deg
  max_rate: 2.3 deg/s
)";

class AutopilotFile : public ::testing::Test {
 protected:
  std::expected<AutopilotGains, Diagnostics> Load(const std::string& text) {
    path_ = dir_.Write("gains.yaml", text);
    return LoadAutopilotGainsFile(path_);
  }
  Diagnostics Fail(const std::string& text) {
    auto r = Load(text);
    EXPECT_FALSE(r.has_value());
    return r ? Diagnostics{} : r.error();
  }
  TempDir dir_;
  std::string path_;
};

TEST_F(AutopilotFile, ReadsEveryValueInSi) {
  const auto g = Load(kGains);
  ASSERT_TRUE(g) << testing::Dump(g.error());
  EXPECT_EQ(g->name, "test autopilot");
  EXPECT_EQ(g->source, "a test");
  EXPECT_DOUBLE_EQ(g->kp, 2.0);
  EXPECT_DOUBLE_EQ(g->ki_per_s, 0.02);
  EXPECT_DOUBLE_EQ(g->kd_s, 40.0);
  EXPECT_DOUBLE_EQ(g->max_rudder_rad, 20 * kDeg);
  EXPECT_DOUBLE_EQ(g->max_rate_radps, 2.3 * kDeg);
  const HeadingPidGains p = g->pid();
  EXPECT_DOUBLE_EQ(p.ti_s, 100.0);  // kp / ki
  EXPECT_DOUBLE_EQ(p.kd_s, 40.0);
  const auto no_i = Load(Replace(kGains, "ki: 0.02 1/s", "ki: 0 1/s"));
  ASSERT_TRUE(no_i);
  EXPECT_EQ(no_i->pid().ti_s, 0.0);  // no integral action
}

TEST_F(AutopilotFile, ErrorsNameFileLineAndKey) {
  std::string t = Replace(kGains, "ki: 0.02 1/s", "ki: 0.02");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(t), path_, LineOf(t, "ki:"), "autopilot.ki", "inverse time"));
  t = Replace(kGains, "kd: 40 s", "kd: 40 deg");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(t), path_, LineOf(t, "kd:"), "autopilot.kd", "time"));
  t = Replace(kGains, "kp: 2.0", "kp: -1");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(t), path_, LineOf(t, "kp:"), "autopilot.kp", "must be > 0"));
  t = Replace(kGains, "max_rudder: 20 deg", "max_rudder: 95 deg");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(t), path_, LineOf(t, "max_rudder:"), "autopilot.max_rudder", "<= 90 deg"));
  t = Replace(kGains, "max_rate: 2.3 deg/s", "max_rate: 0 deg/s");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(t), path_, LineOf(t, "max_rate:"), "autopilot.max_rate", "must be > 0"));
  t = Replace(kGains, "  kd: 40 s\n", "  kd: 40 s\n  kdd: 1 s\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(t), path_, LineOf(t, "kdd:"), "autopilot.kdd", "unknown key"));
  t = Replace(kGains, "  kd: 40 s\n", "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(t), path_, LineOf(t, "autopilot:"), "autopilot.kd", "missing required key 'kd'"));
  t = Replace(kGains, "  source: \"a test\"\n", "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(t), path_, LineOf(t, "autopilot:"), "autopilot.source", "missing required key 'source'"));
  EXPECT_FALSE(Fail("kp: 2\n").empty());
  t = Replace(kGains, "kp: 2.0", "kp: -1");
  path_ = dir_.Write("gains.yaml", t);
  EXPECT_TRUE(IsSingleDiagnostic(CheckFile(path_), path_, LineOf(t, "kp:"), "autopilot.kp", "must be > 0"));
  const auto missing = LoadAutopilotGainsFile(dir_.path() / "none.yaml");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().at(0).line, 0);
}

TEST(ShippedAutopilotGains, S175Loads) {
  const auto g = LoadAutopilotGainsFile(shipsim_test::SourcePath("config/autopilot/s175.yaml"));
  ASSERT_TRUE(g) << testing::Dump(g.error());
  EXPECT_GT(g->kp, 0);
  EXPECT_GT(g->max_rudder_rad, 0);
  EXPECT_FALSE(g->source.empty());
  EXPECT_TRUE(CheckFile(shipsim_test::SourcePath("config/autopilot/s175.yaml")).empty());  // check-config
}

}  // namespace
}  // namespace shipsim::config

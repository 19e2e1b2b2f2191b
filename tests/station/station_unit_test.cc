// Tests for tools/common/instructor_args.cc and the pure parts of tools/station/web_server.cc.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tools/common/instructor_args.h"
#include "tools/station/web_server.h"

namespace shipsim::tools {
namespace {

using A = bridge::InstructorRequest::Action;
constexpr double kDeg = std::numbers::pi / 180.0;

TEST(InstructorArgsTest, ParsesEachActionAsTheCommandLineDoes) {
  auto r = ParseInstructorArgs("waves", {"3.5", "8.86", "30"}, "ship2");
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->action, A::kSetWaves);
  EXPECT_EQ(r->ship_id, "ship2");
  EXPECT_EQ(r->wave_height_m, 3.5);
  EXPECT_EQ(r->wave_period_s, 8.86);
  EXPECT_DOUBLE_EQ(r->wave_direction_rad, 30 * kDeg);
  EXPECT_EQ(r->wave_spectrum, 0);
  r = ParseInstructorArgs("rudder", {"-35"}, "ship1");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->action, A::kSetRudder);
  EXPECT_DOUBLE_EQ(r->rudder_rad, -35 * kDeg);
  r = ParseInstructorArgs("telegraph", {"60"}, "ship1");
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->rps, 1.0);
  EXPECT_EQ(ParseInstructorArgs("reset", {}, "ship1")->action, A::kReset);
  r = ParseInstructorArgs("waves", {"jonswap", "4", "10", "90", "gamma", "2", "spreading", "10"}, "ship1");
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->wave_spectrum, 1);
  EXPECT_EQ(r->wave_gamma, 2);
  EXPECT_EQ(r->wave_directions, 16);  // spreading without `directions`: the command line's default
}

TEST(InstructorArgsTest, ValuesOutOfRangeGoOutAsGiven) {  // the simulator judges them, with its reason
  auto r = ParseInstructorArgs("waves", {"40", "0.5", "0"}, "ship1");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->wave_height_m, 40);
  EXPECT_EQ(ParseInstructorArgs("rudder", {"80"}, "ship1")->rudder_rad, 80 * kDeg);
}

TEST(InstructorArgsTest, BadSyntaxNamesTheActionAndTheValue) {
  EXPECT_EQ(ParseInstructorArgs("rudder", {"abc"}, "s").error(), "rudder: 'abc' is not a number");
  EXPECT_EQ(ParseInstructorArgs("rudder", {"10deg"}, "s").error(), "rudder: '10deg' is not a number");
  EXPECT_EQ(ParseInstructorArgs("rudder", {""}, "s").error(), "rudder: '' is not a number");
  EXPECT_EQ(ParseInstructorArgs("jump", {}, "s").error(),
            "unknown action 'jump' (pause, resume, reset, waves, rudder, telegraph)");
  EXPECT_NE(ParseInstructorArgs("waves", {"1", "2"}, "s").error().find("waves: expected 3 value(s), got 2"),
            std::string::npos);
  EXPECT_NE(ParseInstructorArgs("pause", {"1"}, "s").error().find("pause: expected 0 value(s), got 1"),
            std::string::npos);
  EXPECT_EQ(ParseInstructorArgs("waves", {"pm", "4", "10", "0", "gamma", "2"}, "s").error(),
            "waves pm: gamma applies to jonswap only (Pierson-Moskowitz: 1)");
}

TEST(InstructorArgsTest, DescribesWithoutRoundingNoise) {
  EXPECT_EQ(DescribeInstructorRequest(*ParseInstructorArgs("waves", {"2.5", "9", "30"}, "s")),
            "waves H 2.5 m, T 9 s, from 30 deg");
  EXPECT_EQ(DescribeInstructorRequest(*ParseInstructorArgs("rudder", {"35"}, "s")), "rudder 35 deg");
  EXPECT_EQ(DescribeInstructorRequest(*ParseInstructorArgs("telegraph", {"-20"}, "s")), "telegraph -20 rpm");
}

TEST(StationListenTest, ParsesAddressAndPort) {
  auto l = station::ParseListen("127.0.0.1:8080");
  ASSERT_TRUE(l) << l.error();
  EXPECT_EQ(l->first, "127.0.0.1");
  EXPECT_EQ(l->second, 8080);
  l = station::ParseListen("[::1]:0");
  ASSERT_TRUE(l) << l.error();
  EXPECT_EQ(l->first, "::1");
  EXPECT_EQ(l->second, 0);
}

TEST(StationListenTest, RejectsMalformedWithTheReason) {
  EXPECT_NE(station::ParseListen("127.0.0.1").error().find("expected ADDR:PORT"), std::string::npos);
  EXPECT_NE(station::ParseListen("localhost:80").error().find("'localhost' is not a numeric IP address"),
            std::string::npos);
  EXPECT_NE(station::ParseListen("127.0.0.1:65536").error().find("port '65536'"), std::string::npos);
  EXPECT_NE(station::ParseListen("127.0.0.1:-1").error().find("port '-1'"), std::string::npos);
  EXPECT_NE(station::ParseListen("::1:80").error().find("expected ADDR:PORT"), std::string::npos);
  EXPECT_NE(station::ParseListen("[::1]80").error().find("[IPV6]:PORT"), std::string::npos);
}

TEST(StationListenTest, KnowsLoopback) {
  EXPECT_TRUE(station::IsLoopbackAddress("127.0.0.1"));
  EXPECT_TRUE(station::IsLoopbackAddress("127.1.2.3"));
  EXPECT_TRUE(station::IsLoopbackAddress("::1"));
  EXPECT_TRUE(station::IsLoopbackAddress("::ffff:127.0.0.1"));
  EXPECT_FALSE(station::IsLoopbackAddress("0.0.0.0"));
  EXPECT_FALSE(station::IsLoopbackAddress("::"));
  EXPECT_FALSE(station::IsLoopbackAddress("10.0.0.1"));
  EXPECT_FALSE(station::IsLoopbackAddress("::ffff:10.0.0.1"));
  EXPECT_FALSE(station::IsLoopbackAddress("nonsense"));
}

TEST(StationAssetsTest, ThePageIsBuiltIn) {
  bool index = false, script = false, style = false;
  for (const station::StaticAsset* a = station::EmbeddedAssets(); !a->path.empty(); ++a) {
    if (a->path == "/") index = a->body.starts_with("<!DOCTYPE html>") && a->content_type.starts_with("text/html");
    if (a->path == "/station.js") script = a->body.find("new WebSocket(") != std::string_view::npos;
    if (a->path == "/station.css") style = !a->body.empty();
  }
  EXPECT_TRUE(index && script && style);
}

}  // namespace
}  // namespace shipsim::tools

// Tests for rt_core/traffic.cc: range, bearing, CPA and TCPA against cases computed by hand (below each case),
// and the geodetic form against the lengths of a degree of the WGS84 series (as tests/io/geodesy_test.cc).
#include "rt_core/traffic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace shipsim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kTol_m = 1e-9, kTol_s = 1e-9, kTol_rad = 1e-12;

TEST(TrafficTest, HeadOnMeetsAtZero) {
  // target 10 km ahead (north) steaming south at 5 m/s, own ship north at 5 m/s: p = (10000, 0), w = (-10, 0);
  // TCPA = -(p.w)/|w|^2 = 100000/100 = 1000 s, CPA = |(10000 - 10000, 0)| = 0
  const RelativeMotion m = RelativeMotionLocal(10000, 0, -10, 0);
  EXPECT_NEAR(m.range_m, 10000, kTol_m);
  EXPECT_NEAR(m.bearing_rad, 0, kTol_rad);
  EXPECT_NEAR(m.tcpa_s, 1000, kTol_s);
  EXPECT_NEAR(m.cpa_m, 0, kTol_m);
}

TEST(TrafficTest, CrossingFromStarboard) {
  // target 4 km east heading west at 4 m/s, own ship north at 3 m/s: p = (0, 4000), w = (-3, -4), |w|^2 = 25,
  // p.w = -16000, TCPA = 640 s; p + w TCPA = (-1920, 1440), CPA = sqrt(1920^2 + 1440^2) = 2400 m
  const RelativeMotion m = RelativeMotionLocal(0, 4000, -3, -4);
  EXPECT_NEAR(m.range_m, 4000, kTol_m);
  EXPECT_NEAR(m.bearing_rad, 90 * kDeg, kTol_rad);
  EXPECT_NEAR(m.tcpa_s, 640, kTol_s);
  EXPECT_NEAR(m.cpa_m, 2400, kTol_m);
}

TEST(TrafficTest, OpeningGivesNegativeTcpa) {
  // target 1 km astern at 3 m/s north, own ship 5 m/s north: p = (-1000, 0), w = (-2, 0), p.w = 2000:
  // TCPA = -500 s (it was alongside 500 s ago), CPA = |-1000 + (-2)(-500)| = 0
  const RelativeMotion m = RelativeMotionLocal(-1000, 0, -2, 0);
  EXPECT_NEAR(m.bearing_rad, 180 * kDeg, kTol_rad);
  EXPECT_NEAR(m.tcpa_s, -500, kTol_s);
  EXPECT_NEAR(m.cpa_m, 0, kTol_m);
  // abeam to port and opening to port: p = (0, -300), w = (0, -1): TCPA = -300 s, CPA 0; bearing 270
  const RelativeMotion b = RelativeMotionLocal(0, -300, 0, -1);
  EXPECT_NEAR(b.bearing_rad, 270 * kDeg, kTol_rad);
  EXPECT_NEAR(b.tcpa_s, -300, kTol_s);
}

TEST(TrafficTest, NoRelativeMotionKeepsTheRange) {
  // same course and speed: the range never changes; bearing of (-300, -300) is 225 deg, range 300 sqrt 2
  const RelativeMotion m = RelativeMotionLocal(-300, -300, 0, 0);
  EXPECT_NEAR(m.range_m, 300 * std::sqrt(2.0), kTol_m);
  EXPECT_NEAR(m.bearing_rad, 225 * kDeg, kTol_rad);
  EXPECT_EQ(m.tcpa_s, 0);
  EXPECT_NEAR(m.cpa_m, m.range_m, kTol_m);
  // passing abeam at a steady distance: p = (0, 500), w = (-2, 0): TCPA 0 (now), CPA 500
  const RelativeMotion a = RelativeMotionLocal(0, 500, -2, 0);
  EXPECT_NEAR(a.tcpa_s, 0, kTol_s);
  EXPECT_NEAR(a.cpa_m, 500, kTol_m);
}

TEST(TrafficTest, BearingStaysInRange) {
  EXPECT_NEAR(RelativeMotionLocal(100, -1e-300, 0, 0).bearing_rad, 0, kTol_rad);  // just west of north: not 2 pi
  EXPECT_LT(RelativeMotionLocal(100, -1e-13, 0, 0).bearing_rad, 2 * std::numbers::pi);
  EXPECT_NEAR(RelativeMotionLocal(-1, 1e-300, 0, 0).bearing_rad, std::numbers::pi, kTol_rad);
}

TEST(TrafficTest, GeodeticFormUsesTheLocalPlane) {
  // 60 N: one arc-minute of latitude is 1856.9 m (WGS84 series: (111132.92 - 559.82 cos 120 + 1.175 cos 240
  // - 0.0023 cos 360) / 60 = 1856.88 m); 0.01 deg of longitude is (111412.84 cos 60 - 93.5 cos 180
  // + 0.118 cos 300) / 100 = 558.00 m
  TrackPoint own{{60.0, 10.0}, 0.0, 5.0};   // north at 5 m/s
  TrackPoint ahead{{60.0 + 1.0 / 60, 10.0}, std::numbers::pi, 5.0};  // 1' north, south at 5 m/s
  const RelativeMotion m = RelativeMotionOf(own, ahead);
  EXPECT_NEAR(m.range_m, 1856.88, 0.05);
  EXPECT_NEAR(m.bearing_rad, 0, 1e-9);
  EXPECT_NEAR(m.tcpa_s, 185.688, 0.005);  // range / 10 m/s
  EXPECT_NEAR(m.cpa_m, 0, 1e-6);
  TrackPoint east{{60.0, 10.01}, 0.0, 5.0};  // same course and speed, 0.01 deg east
  const RelativeMotion e = RelativeMotionOf(own, east);
  EXPECT_NEAR(e.range_m, 558.00, 0.05);
  EXPECT_NEAR(e.bearing_rad, 90 * kDeg, 1e-9);
  EXPECT_EQ(e.tcpa_s, 0);
  EXPECT_NEAR(e.cpa_m, e.range_m, 1e-9);
  // the other way round: the own ship is due west of the other
  EXPECT_NEAR(RelativeMotionOf(east, own).bearing_rad, 270 * kDeg, 1e-9);
}

}  // namespace
}  // namespace shipsim

// rt_core/seakeeping/frames.h, the seam between the panel solver's frame (x fwd, y port, z up) and the
// maneuvering frame (x fwd, y starboard, z down): known forces and moments turned both ways, and the earth-frame
// wave seen from a ship.
#include "rt_core/seakeeping/frames.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace shipsim::seakeeping {
namespace {

constexpr double kPi = std::numbers::pi;

// A force pushing the ship to starboard with a moment turning the bow to starboard and heeling it to starboard:
// in the maneuvering frame Y > 0, N > 0, K > 0; in the seakeeping frame (y port, z up) that force points to -y,
// the yaw moment about +z (up) is negative, and the heel to starboard is a positive rotation about +x in both.
GTEST_TEST(SeakeepingFramesTest, KnownForceAndMomentBothWays) {
  Vector6d sk;  // Fx, Fy, Fz, Mx, My, Mz in the seakeeping frame
  sk << 1e5, -2e5, 3e5, 4e6, -5e6, -6e6;
  const Vector6d m = ManeuveringFromSeakeeping(sk);
  EXPECT_EQ(m(0), 1e5);   // X: forward in both
  EXPECT_EQ(m(1), 2e5);   // Y: to starboard
  EXPECT_EQ(m(2), -3e5);  // Z: the upward 3e5 N is -3e5 N along z down
  EXPECT_EQ(m(3), 4e6);   // K: starboard down, + about x in both
  EXPECT_EQ(m(4), 5e6);   // M: bow up, - about y port and + about y starboard
  EXPECT_EQ(m(5), 6e6);   // N: bow to starboard
  const Vector4d xykn = ManeuveringForces(sk);
  EXPECT_EQ(xykn, Vector4d(1e5, 2e5, 4e6, 6e6));
  // back
  EXPECT_EQ(SeakeepingFromManeuvering(m), sk);
  const Vector6d back = SeakeepingForces(xykn);
  EXPECT_EQ(back(0), 1e5);
  EXPECT_EQ(back(1), -2e5);
  EXPECT_EQ(back(2), 0.0);
  EXPECT_EQ(back(3), 4e6);
  EXPECT_EQ(back(4), 0.0);
  EXPECT_EQ(back(5), -6e6);
}

// The moment of a force about the origin, r x F, computed in each frame from the same physical point and force,
// agrees with the conversion: the map is the rotation by pi about x, under which moments turn like forces.
GTEST_TEST(SeakeepingFramesTest, MomentsOfAForceAgreeInBothFrames) {
  const Eigen::Vector3d r_sk(10, 3, -2), f_sk(1000, -500, 2000);  // point and force in the seakeeping frame
  const Eigen::Vector3d m_sk = r_sk.cross(f_sk);
  const Eigen::Vector3d r_m(r_sk.x(), -r_sk.y(), -r_sk.z()), f_m(f_sk.x(), -f_sk.y(), -f_sk.z());
  const Eigen::Vector3d m_m = r_m.cross(f_m);
  Vector6d sk;
  sk << f_sk, m_sk;
  const Vector6d conv = ManeuveringFromSeakeeping(sk);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(conv(i), f_m(i));
    EXPECT_DOUBLE_EQ(conv(3 + i), m_m(i));
  }
}

// Head seas are pi in the seakeeping frame whatever the heading; waves from starboard travel to port (+y: pi/2).
GTEST_TEST(SeakeepingFramesTest, EarthWaveInTheShipsFrame) {
  for (double psi : {0.0, 0.7, -2.1, 3.0}) {
    const waves::PlaneWave head = SeakeepingWave(waves::EarthWave({3.5, 10.0, psi}, 9.81), {0, 0, psi});
    EXPECT_NEAR(std::remainder(head.to_rad - kPi, 2 * kPi), 0.0, 1e-12) << psi;
    const waves::PlaneWave stbd = SeakeepingWave(waves::EarthWave({3.5, 10.0, psi + kPi / 2}, 9.81), {0, 0, psi});
    EXPECT_NEAR(std::remainder(stbd.to_rad - kPi / 2, 2 * kPi), 0.0, 1e-12) << psi;
    EXPECT_NEAR(std::remainder(EarthFromDirection(stbd.to_rad, psi) - (psi + kPi / 2), 2 * kPi), 0.0, 1e-12);
  }
}

// The elevation at any point is the same whether evaluated in the earth frame or, after the conversion, in the
// ship's frame: position, heading and phase are all carried.
GTEST_TEST(SeakeepingFramesTest, ElevationIsFrameIndependent) {
  const waves::PlaneWave earth = waves::EarthWave({2.0, 8.0, 0.9}, 9.81);
  const Pose pose{350.0, -120.0, 2.2};
  const waves::PlaneWave body = SeakeepingWave(earth, pose);
  const double cpsi = std::cos(pose.psi_rad), spsi = std::sin(pose.psi_rad);
  for (double xb : {-80.0, 0.0, 45.0})
    for (double yb : {-12.0, 0.0, 20.0}) {  // y to port
      // body (x fwd, y port) -> earth (x north, y east): forward = (cos psi, sin psi), port = (sin psi, -cos psi)
      const double xe = pose.x_m + xb * cpsi + yb * spsi, ye = pose.y_m + xb * spsi - yb * cpsi;
      for (double t : {0.0, 3.7})
        EXPECT_NEAR(waves::Elevation(body, xb, yb, t), waves::Elevation(earth, xe, ye, t), 1e-9)
            << xb << "," << yb << "," << t;
    }
}

}  // namespace
}  // namespace shipsim::seakeeping

// The seam between seakeeping and maneuvering: the one place that converts between the seakeeping frame of the
// panel solver (body-fixed, origin on the calm waterplane at midship, x forward, y to PORT, z UP; six degrees of
// freedom) and the maneuvering frame (body axes at the same origin, x forward, y to STARBOARD, z DOWN; X, Y, K, N),
// and the earth-fixed wave (from, clockwise from north) into the seakeeping frame's incident wave.
//
// The two body frames differ by a rotation of pi about x: y and z change sign. Forces and moments (and the
// translations and rotations of a motion) transform alike, since a proper rotation turns axial vectors as it turns
// polar ones: (X, Y, Z, K, M, N) = (Fx, -Fy, -Fz, Mx, -My, -Mz). The map is its own inverse. Header-only.
#pragma once

#include <Eigen/Core>

#include "rt_core/det_math.h"
#include "rt_core/ship_model.h"
#include "rt_core/waves.h"

namespace shipsim::seakeeping {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// Six components in one body frame -> the other: forces (Fx, Fy, Fz, Mx, My, Mz), or motions (surge, sway, heave,
// roll, pitch, yaw). Either direction.
inline Vector6d FlipYZ(const Vector6d& v) noexcept {
  Vector6d out;
  out << v(0), -v(1), -v(2), v(3), -v(4), -v(5);
  return out;
}
inline Vector6d ManeuveringFromSeakeeping(const Vector6d& seakeeping) noexcept { return FlipYZ(seakeeping); }
inline Vector6d SeakeepingFromManeuvering(const Vector6d& maneuvering) noexcept { return FlipYZ(maneuvering); }

// The four components the 4-DOF maneuvering model takes (StepInput::wave_forces): X, Y, K, N.
inline Vector4d ManeuveringForces(const Vector6d& seakeeping_force) noexcept {
  const Vector6d m = ManeuveringFromSeakeeping(seakeeping_force);
  return {m(0), m(1), m(3), m(5)};
}
// X, Y, K, N -> (Fx, Fy, Fz, Mx, My, Mz) in the seakeeping frame, with Z = M = 0.
inline Vector6d SeakeepingForces(const Vector4d& xykn) noexcept {
  Vector6d m;
  m << xykn(0), xykn(1), 0, xykn(2), 0, xykn(3);
  return SeakeepingFromManeuvering(m);
}

// Where the ship is: the body origin in the earth frame and the heading (clockwise from north).
struct Pose {
  double x_m = 0, y_m = 0, psi_rad = 0;
};

// An earth-frame plane wave (x north, y east, travelling to `to_rad` clockwise from north) as seen in the
// seakeeping frame of a ship at `pose`: the same amplitude, frequency and wavenumber, the direction of travel
// counter-clockwise from the bow seen from above (psi - to: head seas pi, waves from starboard pi/2), and the phase
// at the body origin.
inline waves::PlaneWave SeakeepingWave(const waves::PlaneWave& earth, const Pose& pose) noexcept {
  waves::PlaneWave w = earth;
  w.to_rad = pose.psi_rad - earth.to_rad;
  w.phase_rad = waves::Phase(earth, pose.x_m, pose.y_m, 0.0);
  return w;
}

// The direction waves come FROM, clockwise from north, that gives the seakeeping frame's direction of travel
// `to_rad` (counter-clockwise from the bow) for a ship heading `psi_rad`: the inverse of SeakeepingWave's.
inline double EarthFromDirection(double seakeeping_to_rad, double psi_rad) noexcept {
  return psi_rad - seakeeping_to_rad - std::numbers::pi;
}

}  // namespace shipsim::seakeeping

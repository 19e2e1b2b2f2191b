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
#include <cmath>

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
// The seakeeping earth frame: the loop's earth frame (x north, y east, z down) turned to z up: x north, y west, z up,
// headings counter-clockwise from north seen from above. The panel solver's maneuvering frame (panel/basis_flow.h)
// moves in it; its pose there is the ship's (x, -y, -psi), and its basis flow the maneuvering velocities (u, -v, -r).
inline Pose SeakeepingEarthPose(double x_north_m, double y_east_m, double psi_rad) noexcept {
  return {x_north_m, -y_east_m, -psi_rad};
}
// An earth-frame wave of the loop (travel direction from north towards east, phase at the origin at t = 0) in the
// seakeeping earth frame, with the time origin moved to t0_s: its phase at the origin at t = t0_s is the returned
// phase_rad at time 0 (the elevation at a point and time is the same number: -to in a frame with y = -y).
inline waves::PlaneWave SeakeepingEarthWave(const waves::PlaneWave& earth, double t0_s) noexcept {
  waves::PlaneWave w = earth;
  w.to_rad = -earth.to_rad;
  w.phase_rad = std::remainder(earth.phase_rad - earth.omega_radps * t0_s, waves::kTwoPi);
  return w;
}

inline double EarthFromDirection(double seakeeping_to_rad, double psi_rad) noexcept {
  return psi_rad - seakeeping_to_rad - std::numbers::pi;
}

}  // namespace shipsim::seakeeping

// The ship's kinematic state as every part of the simulator passes it on (the state, the loop's records, the worker's
// snapshot, a maneuver's samples), and small kinematic helpers shared by the state publishers (CAN, DDS).
// Header-only, allocation-free.
#pragma once

#include <cmath>
#include <numbers>

#include "rt_core/det_math.h"

namespace shipsim {

// Position, attitude, velocities and actuators at one instant. Earth frame x north, y east; body axes x forward,
// y starboard, z down; velocities at the body origin (midship, waterline).
struct Kinematics {
  double t_s = 0;        // simulation time
  double x_m = 0, y_m = 0;
  double psi_rad = 0;    // heading, clockwise from north
  double phi_rad = 0;    // roll (heel), + starboard down
  double u_mps = 0, v_mps = 0;
  double p_radps = 0, r_radps = 0;
  double rudder_rad = 0;  // actual rudder angle, + to starboard (turns the ship to starboard)
  double rps = 0;         // actual propeller rate, rev/s
};

// An angle in [0, 2 pi).
inline double WrapTwoPi(double a) noexcept {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  double w = std::fmod(a, kTwoPi);
  if (w < 0) w += kTwoPi;
  return w >= kTwoPi ? 0 : w;  // -tiny + 2 pi rounds to 2 pi
}

struct GroundTrack {
  double cog_rad = 0;  // course over ground, [0, 2 pi), clockwise from north
  double sog_mps = 0;  // speed over ground
};

// The earth-fixed horizontal velocity (x north, y east) of the body origin: the body velocities u, v turned by the
// heading, v foreshortened by the heel (x_dot = u cos psi - v sin psi cos phi, y_dot = u sin psi + v cos psi cos phi).
// Step() integrates it; the publishers derive course and speed over ground from it.
struct PlaneVelocity {
  double x_mps = 0, y_mps = 0;
};
inline PlaneVelocity PlaneVelocityFrom(double u_mps, double v_mps, double psi_rad, double cos_phi) noexcept {
  double spsi, cpsi;
  dmath::SinCos(psi_rad, &spsi, &cpsi);
  return {u_mps * cpsi - v_mps * spsi * cos_phi, u_mps * spsi + v_mps * cpsi * cos_phi};
}

// Course and speed over ground from the body velocities at the origin, heading and heel. Calm water, no current.
inline GroundTrack GroundTrackFrom(double u_mps, double v_mps, double psi_rad, double phi_rad) noexcept {
  const auto [xd, yd] = PlaneVelocityFrom(u_mps, v_mps, psi_rad, dmath::Cos(phi_rad));
  return {WrapTwoPi(dmath::Atan2(yd, xd)), std::sqrt(xd * xd + yd * yd)};  // not hypot: glibc's changed in 2.35
}

}  // namespace shipsim

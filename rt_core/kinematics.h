// Small kinematic helpers shared by the state publishers (CAN, DDS). Header-only, allocation-free.
#pragma once

#include <cmath>
#include <numbers>

#include "rt_core/det_math.h"

namespace shipsim {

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

// Course and speed over ground from the body velocities at the origin, heading and heel: the horizontal velocity
// of the heeled body axes (the same kinematics as Step(): x_dot = u cos psi - v sin psi cos phi, ...). Calm water,
// no current.
inline GroundTrack GroundTrackFrom(double u_mps, double v_mps, double psi_rad, double phi_rad) noexcept {
  double spsi, cpsi;
  dmath::SinCos(psi_rad, &spsi, &cpsi);
  const double cphi = dmath::Cos(phi_rad);
  const double xd = u_mps * cpsi - v_mps * spsi * cphi, yd = u_mps * spsi + v_mps * cpsi * cphi;
  return {WrapTwoPi(dmath::Atan2(yd, xd)), std::sqrt(xd * xd + yd * yd)};  // not hypot: glibc's changed in 2.35
}

}  // namespace shipsim

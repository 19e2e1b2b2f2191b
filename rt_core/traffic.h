// Relative motion of another ship (a target) seen from the own ship, as a console's traffic list or an ARPA shows
// it: range, true bearing, and the closest point of approach (CPA) with its time (TCPA) if both keep course and
// speed. Pure math, no I/O (docs/dds.md "Several ships in one exercise").
//
// With p the target's position relative to the own ship and w = v_target - v_own the relative velocity, both in
// the own ship's local frame (x north, y east, metres and m/s), the distance |p + w t| is smallest at
//   TCPA = -(p . w) / |w|^2,    CPA = |p + w TCPA|.
// A negative TCPA means the CPA is behind: the ships are opening. Without relative motion (|w| below
// kNoRelativeMotionMps) the range never changes: TCPA = 0 and CPA = range.
#pragma once

#include "rt_core/geodesy.h"

namespace shipsim {

inline constexpr double kNoRelativeMotionMps = 1e-6;

struct RelativeMotion {
  double range_m = 0;
  double bearing_rad = 0;  // true bearing of the target from the own ship, clockwise from north, [0, 2 pi)
  double cpa_m = 0;
  double tcpa_s = 0;       // < 0: the CPA was that long ago (opening)
};

// From the target's position relative to the own ship (north, east) and the relative velocity (north, east).
RelativeMotion RelativeMotionLocal(double dx_north_m, double dy_east_m, double dvx_north_mps,
                                   double dvy_east_mps) noexcept;

// Course over ground (rad, clockwise from north) and speed over ground of one ship at a geodetic position.
struct TrackPoint {
  GeodeticPoint position;
  double cog_rad = 0, sog_mps = 0;
};

// The same from two ships' geodetic positions and ground tracks: the target's position in the own ship's local
// tangent plane (rt_core/geodesy.h, origin at the own ship), so ships of scenarios with different origins compare.
RelativeMotion RelativeMotionOf(const TrackPoint& own, const TrackPoint& target) noexcept;

}  // namespace shipsim

#include "rt_core/traffic.h"

#include <cmath>

#include "rt_core/kinematics.h"

namespace shipsim {

RelativeMotion RelativeMotionLocal(double dx_north_m, double dy_east_m, double dvx_north_mps,
                                   double dvy_east_mps) noexcept {
  RelativeMotion m;
  m.range_m = std::hypot(dx_north_m, dy_east_m);
  m.bearing_rad = WrapTwoPi(std::atan2(dy_east_m, dx_north_m));
  const double w2 = dvx_north_mps * dvx_north_mps + dvy_east_mps * dvy_east_mps;
  if (w2 < kNoRelativeMotionMps * kNoRelativeMotionMps) {
    m.cpa_m = m.range_m;
    m.tcpa_s = 0;
    return m;
  }
  m.tcpa_s = -(dx_north_m * dvx_north_mps + dy_east_m * dvy_east_mps) / w2;
  m.cpa_m = std::hypot(dx_north_m + dvx_north_mps * m.tcpa_s, dy_east_m + dvy_east_mps * m.tcpa_s);
  return m;
}

RelativeMotion RelativeMotionOf(const TrackPoint& own, const TrackPoint& target) noexcept {
  double dx = 0, dy = 0;
  GeodeticToLocal(own.position, target.position, &dx, &dy);
  const double dvx = target.sog_mps * std::cos(target.cog_rad) - own.sog_mps * std::cos(own.cog_rad);
  const double dvy = target.sog_mps * std::sin(target.cog_rad) - own.sog_mps * std::sin(own.cog_rad);
  return RelativeMotionLocal(dx, dy, dvx, dvy);
}

}  // namespace shipsim

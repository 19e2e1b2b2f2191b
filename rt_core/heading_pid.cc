#include "rt_core/heading_pid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rt_core/kinematics.h"

namespace shipsim {

double HeadingDifference(double a_rad, double b_rad) noexcept {
  return WrapTwoPi(a_rad - b_rad + std::numbers::pi) - std::numbers::pi;
}

void HeadingPid::Reset() noexcept {
  integral_rad_s_ = 0;
  last_t_s_ = 0;
  order_rad_ = 0;
  last_error_rad_ = 0;
  started_ = false;
  limited_ = false;
}

double HeadingPid::Order(double t_s, double set_rad, double psi_rad, double r_radps) noexcept {
  const auto& g = gains_;
  const double dt = started_ ? t_s - last_t_s_ : 0.0;
  const bool first = !started_;
  started_ = true;
  last_t_s_ = t_s;
  const double e = HeadingDifference(psi_rad, set_rad);
  last_error_rad_ = e;
  const double lim = g.max_rudder_rad;
  const double integral = g.ti_s > 0 && dt > 0 ? integral_rad_s_ + e * dt : integral_rad_s_;
  const double raw = -g.kp * (e + (g.ti_s > 0 ? integral / g.ti_s : 0.0)) - g.kd_s * r_radps;
  double order = std::clamp(raw, -lim, lim);
  bool limited = !(std::abs(raw) < lim);
  if (g.max_rate_radps > 0 && !first) {
    const double step = g.max_rate_radps * std::max(dt, 0.0);
    const double moved = std::clamp(order, order_rad_ - step, order_rad_ + step);
    limited = limited || moved != order;
    order = moved;
  }
  if (!limited) integral_rad_s_ = integral;  // anti-windup: the integral does not grow while the order is limited
  limited_ = limited;
  order_rad_ = order;
  return order;
}

}  // namespace shipsim

#include "rt_core/rudder_program.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rt_core/kinematics.h"

namespace shipsim {

RudderProgram::RudderProgram(const ManeuverSpec& spec, double initial_heading_rad)
    : spec_(spec), psi0_(initial_heading_rad) {
  execute_times_s_.reserve(kMaxRecordedExecutes);  // Order() then never allocates (it runs inside the loop's tick)
}

void RudderProgram::Restart(double initial_heading_rad) noexcept {
  psi0_ = initial_heading_rad;
  order_ = 0;
  integral_rad_s_ = 0;
  last_t_s_ = 0;
  started_ = false;
  execute_times_s_.clear();  // capacity stays: no allocation
}

void RudderProgram::RecordExecute(double t_s) noexcept {
  if (execute_times_s_.size() < kMaxRecordedExecutes) execute_times_s_.push_back(t_s);
}

// PID on the heading error (wrapped to (-pi, pi]); the integral is frozen while the order saturates (anti-windup).
double RudderProgram::ApproachOrder(double t_s, double psi_rad, double r_radps) noexcept {
  const auto& ap = spec_.approach_autopilot;
  const double dt = started_ ? t_s - last_t_s_ : 0.0;
  started_ = true;
  last_t_s_ = t_s;
  const double e = WrapTwoPi(psi_rad - psi0_ + std::numbers::pi) - std::numbers::pi;
  const double lim = ap.max_rudder_rad;
  const double integral = ap.ti_s > 0 && dt > 0 ? integral_rad_s_ + e * dt : integral_rad_s_;
  const double raw = -ap.kp * (e + (ap.ti_s > 0 ? integral / ap.ti_s : 0.0)) - ap.kd_s * r_radps;
  if (std::abs(raw) < lim) integral_rad_s_ = integral;  // anti-windup: the integral does not grow while saturated
  return std::clamp(raw, -lim, lim);
}

double RudderProgram::Order(double t_s, double psi_rad, bool wave_trough, double r_radps) noexcept {
  const bool hold = spec_.approach_autopilot.enabled;
  if (t_s < spec_.execute_time_s) return hold ? ApproachOrder(t_s, psi_rad, r_radps) : 0.0;
  const double dir = spec_.direction;
  if (execute_times_s_.empty()) {
    if (spec_.execute == ManeuverSpec::Execute::kWaveTroughMidship && !wave_trough)
      return hold ? ApproachOrder(t_s, psi_rad, r_radps) : 0.0;
    order_ = dir * spec_.rudder_angle_rad;
    RecordExecute(t_s);
    return order_;
  }
  if (spec_.type == ManeuverType::kZigzag) {
    const double dev = dir * (psi_rad - psi0_);  // heading change in the first rudder's direction
    const bool to_first_side = order_ * dir > 0;
    if (to_first_side && dev >= spec_.heading_change_rad) {
      order_ = -dir * spec_.rudder_angle_rad;
      RecordExecute(t_s);
    } else if (!to_first_side && dev <= -spec_.heading_change_rad) {
      order_ = dir * spec_.rudder_angle_rad;
      RecordExecute(t_s);
    }
  }
  return order_;
}

}  // namespace shipsim

#include "rt_core/rudder_program.h"

#include <algorithm>
#include <cmath>

#include "rt_core/kinematics.h"

namespace shipsim {

HeadingPidGains ApproachGains(const ManeuverSpec::ApproachAutopilot& ap) noexcept {
  return {.kp = ap.kp, .ti_s = ap.ti_s, .kd_s = ap.kd_s, .max_rudder_rad = ap.max_rudder_rad, .max_rate_radps = 0};
}

RudderProgram::RudderProgram(const ManeuverSpec& spec, double initial_heading_rad)
    : spec_(spec), psi0_(initial_heading_rad), approach_pid_(ApproachGains(spec.approach_autopilot)) {
  execute_times_s_.reserve(kMaxRecordedExecutes);  // Order() then never allocates (it runs inside the loop's tick)
}

void RudderProgram::Restart(double initial_heading_rad) noexcept {
  psi0_ = initial_heading_rad;
  order_ = 0;
  approach_pid_.Reset();
  execute_times_s_.clear();  // capacity stays: no allocation
}

void RudderProgram::RecordExecute(double t_s) noexcept {
  if (execute_times_s_.size() < kMaxRecordedExecutes) execute_times_s_.push_back(t_s);
}

// The shared heading PID (rt_core/heading_pid.h) on the initial heading; the integral is frozen while the order
// saturates (anti-windup).
double RudderProgram::ApproachOrder(double t_s, double psi_rad, double r_radps) noexcept {
  return approach_pid_.Order(t_s, psi0_, psi_rad, r_radps);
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

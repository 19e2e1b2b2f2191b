// The heading-keeping PID law, shared by the approach autopilot of a maneuver (rt_core/rudder_program.h, in the
// loop's tick) and the reference autopilot on the CAN bus (`shipsim autopilot`, tools/common/autopilot.h):
//
//   e     = heading - set heading, wrapped to [-pi, pi)          (+: the bow is to starboard of the set heading)
//   raw   = -kp (e + I / ti) - kd r                              (r: the measured yaw rate, + to starboard)
//   order = raw limited to +-max_rudder, then moved towards it by at most max_rate * dt (0: no rate limit)
//   I    += e dt, except while the order is limited (anti-windup: the integral does not grow while saturated)
//
// The derivative acts on the measured rate of turn, not on the error, so a step of the set heading gives no kick.
// Standard (ISA) form with the integral time ti: the approach autopilot's gains are written so in the scenario files
// and this keeps its arithmetic (and so its trajectories) bit for bit; the autopilot's gains file gives ki = kp/ti.
// Allocation-free and exception-free: it runs inside the tick.
#pragma once

namespace shipsim {

struct HeadingPidGains {
  double kp = 0;              // rudder per heading error, rad/rad (> 0)
  double ti_s = 0;            // integral time, s (0: no integral action)
  double kd_s = 0;            // rudder per yaw rate, rad/(rad/s) (>= 0)
  double max_rudder_rad = 0;  // |order| limit (> 0)
  double max_rate_radps = 0;  // |d order / dt| limit of the order (0: none)
};

class HeadingPid {
 public:
  HeadingPid() = default;
  explicit HeadingPid(const HeadingPidGains& gains) : gains_(gains) {}

  // The rudder order at time t_s (seconds, any origin, non-decreasing) for heading psi_rad, set heading
  // set_rad and yaw rate r_radps; + starboard. The first call after construction or Reset() has dt = 0 (no
  // integral step, no rate limit: the order is the limited raw law).
  double Order(double t_s, double set_rad, double psi_rad, double r_radps) noexcept;
  void Reset() noexcept;

  const HeadingPidGains& gains() const noexcept { return gains_; }
  double integral_rad_s() const noexcept { return integral_rad_s_; }
  // The last heading error, wrapped to [-pi, pi).
  double last_error_rad() const noexcept { return last_error_rad_; }
  // Whether the last order was limited (by max_rudder or max_rate).
  bool limited() const noexcept { return limited_; }

 private:
  HeadingPidGains gains_;
  double integral_rad_s_ = 0;
  double last_t_s_ = 0;
  double order_rad_ = 0;
  double last_error_rad_ = 0;
  bool started_ = false;
  bool limited_ = false;
};

// a - b wrapped to [-pi, pi): the heading error
double HeadingDifference(double a_rad, double b_rad) noexcept;

}  // namespace shipsim

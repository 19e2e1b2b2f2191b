// The maneuver a scenario describes and the rudder program that flies it: a constant order for a turn, bang-bang
// on heading for a zig-zag. The loop's tick calls RudderProgram::Order (allocation-free); the offline analysis of
// the indices is rt_core/analysis/maneuver.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rt_core/heading_pid.h"

namespace shipsim {

enum class ManeuverType { kTurning, kZigzag };

struct ManeuverSpec {
  ManeuverType type = ManeuverType::kTurning;
  double rudder_angle_rad = 0;      // commanded |rudder angle| of the maneuver (> 0)
  double heading_change_rad = 0;    // zig-zag: heading deviation that triggers each rudder reversal
  int direction = +1;               // +1: first rudder order to starboard, -1: to port
  double approach_speed_mps = 0;    // initial surge speed (straight, steady)
  double rps_order = 0;             // propeller order held during the maneuver
  double execute_time_s = 0;        // time of the first rudder order (straight running before it); with
                                    // kWaveTroughMidship: the earliest time (the approach), the order then waits
                                    // for the next wave trough at midship
  // When the first rudder order is given: at execute_time_s, or at the first passage of a wave trough at midship
  // after it (the source paper's execute in regular waves; needs a regular sea).
  enum class Execute : uint8_t { kAtTime = 0, kWaveTroughMidship = 1 } execute = Execute::kAtTime;
  double duration_s = 0;            // total simulated time
  double dt_s = 0.01;               // RK4 step
  // Heading hold on the approach (before the first order): a PID autopilot on the initial heading, as a towing
  // tank steers a model's approach run, so that a sea with a mean yaw moment and side force (beam waves) meets the
  // ship at the intended angle at the execute. Off (the default): the rudder stays amidships until the execute.
  struct ApproachAutopilot {
    bool enabled = false;
    double kp = 0;                 // rudder per heading error, rad/rad
    double kd_s = 0;               // rudder per yaw rate, rad/(rad/s)
    double ti_s = 0;               // integral time (0: no integral action)
    double max_rudder_rad = 0;     // |order| limit of the autopilot
  } approach_autopilot;
};

// The approach autopilot's gains in the shared heading PID's terms (no rate limit: the steering gear's own).
HeadingPidGains ApproachGains(const ManeuverSpec::ApproachAutopilot& ap) noexcept;

// The rudder order a maneuver gives at a state: constant for a turn, bang-bang on heading for a zig-zag.
// Holds the zig-zag's switching state; feed it every step in time order.
class RudderProgram {
 public:
  RudderProgram(const ManeuverSpec& spec, double initial_heading_rad);
  // `wave_trough`: a wave trough passed midship since the previous call (only kWaveTroughMidship reads it: the
  // first order is given at the first call with t >= execute_time_s and wave_trough).
  // `r_radps`: the yaw rate, read only by the approach autopilot.
  double Order(double t_s, double psi_rad, bool wave_trough = false, double r_radps = 0) noexcept;
  // Back to the start (an instructor's reset), from this heading; keeps the recorded executes' storage.
  void Restart(double initial_heading_rad) noexcept;
  // times at which the rudder order changed (first execute, then every reversal; the first 256 are kept)
  const std::vector<double>& execute_times_s() const { return execute_times_s_; }
  static constexpr size_t kMaxRecordedExecutes = 256;

 private:
  void RecordExecute(double t_s) noexcept;
  double ApproachOrder(double t_s, double psi_rad, double r_radps) noexcept;
  ManeuverSpec spec_;
  double psi0_;
  double order_ = 0;
  HeadingPid approach_pid_;         // the approach autopilot: the shared heading PID on psi0_
  std::vector<double> execute_times_s_;
};

}  // namespace shipsim

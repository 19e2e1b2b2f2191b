// The reference autopilot (`shipsim autopilot`, tools/commands/autopilot_command.h): a bus node that reads the
// heading (PGN 127250) and rate of turn (127251) of the ship and sends rudder angle orders (127245), steering by
// the shared heading PID (rt_core/heading_pid.h) on a set course with an optional schedule of course changes; and
// the report of a run (heading error, overshoot, rudder activity). The node is driven by its caller's clock
// (Poll(now)), so the tests drive it in simulated time over a socketpair.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/can_config.h"
#include "io/can_transport.h"
#include "io/n2k.h"
#include "rt_core/heading_pid.h"

namespace shipsim::tools {

// A change of the set course by change_rad (+ to starboard) at at_s (seconds since the first heading received).
struct CourseChange {
  double at_s = 0;
  double change_rad = 0;
};

// The set course over time: the initial course, then each change in time order.
class CourseSchedule {
 public:
  CourseSchedule() = default;
  CourseSchedule(double course_rad, std::vector<CourseChange> changes);  // sorts the changes by time
  double CourseAt(double t_s) const noexcept;                            // in [0, 2 pi)
  double initial_rad() const noexcept { return course_rad_; }
  const std::vector<CourseChange>& changes() const noexcept { return changes_; }

 private:
  double course_rad_ = 0;
  std::vector<CourseChange> changes_;
};

// One control step: what the autopilot saw and ordered.
struct AutopilotSample {
  double t_s = 0;          // seconds since the first heading received
  double set_rad = 0;      // the set course
  double psi_rad = 0;      // the heading received
  double r_radps = 0;      // the rate of turn received (NaN: none yet)
  double order_rad = 0;    // the rudder order sent
  double rudder_rad = 0;   // the rudder angle fed back (127245 position; NaN: none yet)
};

// What a run's report says (docs/autopilot.md). The steady windows are each course's time from `settle_s` after
// it was set (after the start, after each change) to the next change or the end.
struct AutopilotChangeMetrics {
  double at_s = 0, change_deg = 0, course_deg = 0;
  double overshoot_deg = 0;                   // largest excursion beyond the new course, in the change's direction
  std::optional<double> time_to_course_s;     // from the change to the first crossing of the new course
};
struct AutopilotMetrics {
  double duration_s = 0;                      // first to last sample
  size_t samples = 0;
  double heading_error_rms_deg = 0, heading_error_max_deg = 0;  // over the steady windows
  double steady_time_s = 0;                   // the steady windows' total length
  double overshoot_deg = 0;                   // the largest of the changes' (0 without a change)
  double rudder_rms_deg = 0, rudder_max_abs_deg = 0;  // of the orders, over the whole run
  double rudder_rate_mean_abs_degps = 0;      // mean |d order / dt| over the whole run (sum of |steps| / duration)
  std::vector<AutopilotChangeMetrics> changes;
};
AutopilotMetrics ComputeAutopilotMetrics(const std::vector<AutopilotSample>& samples, const CourseSchedule& schedule,
                                         double settle_s);

class AutopilotNode {
 public:
  // `cfg`: the simulator's CAN settings (its source address, whose heading we read; the rudder instance);
  // `source`: our own address.
  AutopilotNode(io::CanTransport& bus, const io::CanConfig& cfg, uint8_t source, const HeadingPidGains& gains,
                CourseSchedule schedule);
  // Drains the received frames; at each heading from the simulator: one control step and one rudder order
  // (the order is repeated at the heading's rate, which keeps the simulator's watchdog fed). `now_s`: the caller's
  // clock, any origin; the node's time starts at the first heading. Returns the number of orders sent.
  int Poll(double now_s);

  bool started() const noexcept { return t0_.has_value(); }
  // the node's time of `now_s` (0 before the first heading)
  double Elapsed(double now_s) const noexcept { return t0_ ? now_s - *t0_ : 0.0; }
  // the time of the last heading received (node time); nullopt before the first
  std::optional<double> last_heading_s() const noexcept { return last_heading_s_; }
  uint64_t orders_sent() const noexcept { return sent_; }
  uint64_t orders_failed() const noexcept { return failed_; }
  const std::vector<AutopilotSample>& samples() const noexcept { return samples_; }
  const CourseSchedule& schedule() const noexcept { return schedule_; }

 private:
  io::CanTransport& bus_;
  io::CanConfig cfg_;
  uint8_t source_;
  HeadingPid pid_;
  CourseSchedule schedule_;
  std::optional<double> t0_, last_heading_s_;
  double rot_radps_ = 0;
  bool have_rot_ = false;
  double rudder_rad_ = 0;
  bool have_rudder_ = false;
  uint64_t sent_ = 0, failed_ = 0;
  std::vector<AutopilotSample> samples_;
};

// The report file's JSON (docs/autopilot.md): the metrics, the gains, the counts.
nlohmann::json AutopilotReportJson(const AutopilotMetrics& m, const HeadingPidGains& gains, const CourseSchedule& s,
                                   double settle_s, uint64_t orders_sent, uint64_t orders_failed);

}  // namespace shipsim::tools

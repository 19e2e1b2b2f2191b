#include "tools/common/autopilot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "rt_core/kinematics.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

CourseSchedule::CourseSchedule(double course_rad, std::vector<CourseChange> changes)
    : course_rad_(WrapTwoPi(course_rad)), changes_(std::move(changes)) {
  std::ranges::stable_sort(changes_, {}, &CourseChange::at_s);
}

double CourseSchedule::CourseAt(double t_s) const noexcept {
  double c = course_rad_;
  for (const auto& ch : changes_) {
    if (t_s < ch.at_s) break;
    c += ch.change_rad;
  }
  return WrapTwoPi(c);
}

AutopilotNode::AutopilotNode(io::CanTransport& bus, const io::CanConfig& cfg, uint8_t source,
                             const HeadingPidGains& gains, CourseSchedule schedule)
    : bus_(bus), cfg_(cfg), source_(source), pid_(gains), schedule_(std::move(schedule)) {}

int AutopilotNode::Poll(double now_s) {
  int sent = 0;
  can_frame f;
  io::RxInfo info;
  while (bus_.Receive(&f, &info) == io::IoStatus::kOk) {
    const auto id = io::ParseCanId(f.can_id);
    if (!id || id->source != cfg_.source_address) continue;
    io::SensorValues v;
    if (!io::DecodeSensorFrame(*id, f, &v)) continue;
    if (id->pgn == io::kPgnRateOfTurn && std::isfinite(v.rate_of_turn_radps)) {
      rot_radps_ = v.rate_of_turn_radps;
      have_rot_ = true;
    }
    if (id->pgn == io::kPgnRudder && std::isfinite(v.rudder_angle_rad)) {
      rudder_rad_ = v.rudder_angle_rad;
      have_rudder_ = true;
    }
    if (id->pgn != io::kPgnVesselHeading || !std::isfinite(v.heading_rad)) continue;
    if (!t0_) t0_ = now_s;
    const double t = now_s - *t0_;
    last_heading_s_ = t;
    // the rate of turn of the same instant comes right after the heading (same SID); the latest one is at most one
    // publication interval old, and without any yet the derivative term waits (r = 0)
    const double set = schedule_.CourseAt(t);
    const double order = pid_.Order(t, set, v.heading_rad, have_rot_ ? rot_radps_ : 0.0);
    can_frame out{};
    if (io::EncodeRudderOrderFrame(order, cfg_, source_, &out)) {
      if (bus_.Send(out) == io::IoStatus::kOk) {
        ++sent_;
        ++sent;
      } else {
        ++failed_;
      }
    }
    samples_.push_back({t, set, v.heading_rad, have_rot_ ? rot_radps_ : kNaN, order, have_rudder_ ? rudder_rad_ : kNaN});
  }
  return sent;
}

AutopilotMetrics ComputeAutopilotMetrics(const std::vector<AutopilotSample>& s, const CourseSchedule& schedule,
                                         double settle_s) {
  AutopilotMetrics m;
  m.samples = s.size();
  if (s.empty()) return m;
  m.duration_s = s.back().t_s - s.front().t_s;
  // the times at which a course was set: the start and each change
  std::vector<double> starts = {s.front().t_s};
  for (const auto& ch : schedule.changes()) starts.push_back(ch.at_s);
  auto steady = [&](double t) {
    double start = starts.front();
    for (double b : starts) {
      if (t >= b) start = b;
    }
    return t >= start + settle_s;
  };
  double e2 = 0;
  size_t n_steady = 0;
  double order2 = 0, rate_sum = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double e = HeadingDifference(s[i].psi_rad, s[i].set_rad) / kDeg;
    if (steady(s[i].t_s)) {
      e2 += e * e;
      ++n_steady;
      m.heading_error_max_deg = std::max(m.heading_error_max_deg, std::abs(e));
      if (i > 0 && steady(s[i - 1].t_s)) m.steady_time_s += s[i].t_s - s[i - 1].t_s;
    }
    const double d = s[i].order_rad / kDeg;
    order2 += d * d;
    m.rudder_max_abs_deg = std::max(m.rudder_max_abs_deg, std::abs(d));
    if (i > 0) rate_sum += std::abs(s[i].order_rad - s[i - 1].order_rad) / kDeg;
  }
  m.heading_error_rms_deg = n_steady ? std::sqrt(e2 / static_cast<double>(n_steady)) : 0.0;
  m.rudder_rms_deg = std::sqrt(order2 / static_cast<double>(s.size()));
  m.rudder_rate_mean_abs_degps = m.duration_s > 0 ? rate_sum / m.duration_s : 0.0;
  const auto& changes = schedule.changes();
  for (size_t k = 0; k < changes.size(); ++k) {
    AutopilotChangeMetrics c;
    c.at_s = changes[k].at_s;
    c.change_deg = changes[k].change_rad / kDeg;
    const double course = schedule.CourseAt(c.at_s);
    c.course_deg = course / kDeg;
    const double end = k + 1 < changes.size() ? changes[k + 1].at_s : std::numeric_limits<double>::infinity();
    const double dir = changes[k].change_rad >= 0 ? 1.0 : -1.0;
    double prev = kNaN;
    for (const auto& x : s) {
      if (x.t_s < c.at_s || x.t_s >= end) continue;
      const double past = dir * HeadingDifference(x.psi_rad, course) / kDeg;  // > 0: beyond the new course
      c.overshoot_deg = std::max(c.overshoot_deg, past);
      if (!c.time_to_course_s && std::isfinite(prev) && prev < 0 && past >= 0) c.time_to_course_s = x.t_s - c.at_s;
      prev = past;
    }
    m.overshoot_deg = std::max(m.overshoot_deg, c.overshoot_deg);
    m.changes.push_back(c);
  }
  return m;
}

nlohmann::json AutopilotReportJson(const AutopilotMetrics& m, const HeadingPidGains& g, const CourseSchedule& s,
                                   double settle_s, uint64_t orders_sent, uint64_t orders_failed) {
  nlohmann::json j;
  j["course_deg"] = s.initial_rad() / kDeg;
  j["settle_s"] = settle_s;
  j["duration_s"] = m.duration_s;
  j["heading_samples"] = m.samples;
  j["orders_sent"] = orders_sent;
  j["orders_failed"] = orders_failed;
  j["steady_time_s"] = m.steady_time_s;
  j["heading_error_rms_deg"] = m.heading_error_rms_deg;
  j["heading_error_max_deg"] = m.heading_error_max_deg;
  j["overshoot_deg"] = m.overshoot_deg;
  j["rudder_rms_deg"] = m.rudder_rms_deg;
  j["rudder_max_abs_deg"] = m.rudder_max_abs_deg;
  j["rudder_rate_mean_abs_degps"] = m.rudder_rate_mean_abs_degps;
  nlohmann::json ch = nlohmann::json::array();
  for (const auto& c : m.changes) {
    nlohmann::json x = {{"at_s", c.at_s}, {"change_deg", c.change_deg}, {"course_deg", c.course_deg},
                        {"overshoot_deg", c.overshoot_deg}};
    x["time_to_course_s"] = c.time_to_course_s ? nlohmann::json(*c.time_to_course_s) : nlohmann::json(nullptr);
    ch.push_back(x);
  }
  j["changes"] = ch;
  j["gains"] = {{"kp", g.kp},
                {"ki_per_s", g.ti_s > 0 ? g.kp / g.ti_s : 0.0},
                {"kd_s", g.kd_s},
                {"max_rudder_deg", g.max_rudder_rad / kDeg},
                {"max_rate_degps", g.max_rate_radps / kDeg}};
  return j;
}

}  // namespace shipsim::tools

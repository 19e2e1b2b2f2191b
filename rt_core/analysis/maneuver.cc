#include "rt_core/analysis/maneuver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "rt_core/step.h"

namespace shipsim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Linear interpolation of a sample field at the first crossing of `level` by the monotone-in-time series f.
template <typename F, typename G>
std::optional<double> AtFirstCrossing(const std::vector<ManeuverSample>& s, size_t from, F f, double level, G g) {
  for (size_t i = std::max<size_t>(from, 1); i < s.size(); ++i) {
    const double a = f(s[i - 1]), b = f(s[i]);
    if (a < level && b >= level) {
      const double w = (level - a) / (b - a);
      return g(s[i - 1]) + w * (g(s[i]) - g(s[i - 1]));
    }
  }
  return std::nullopt;
}

// Least-squares circle through points (Kasa fit); returns the diameter.
std::optional<double> FitCircleDiameter(const std::vector<ManeuverSample>& s, size_t i0, size_t i1) {
  const size_t n = i1 - i0;
  if (n < 10) return std::nullopt;
  double mx = 0, my = 0;
  for (size_t i = i0; i < i1; ++i) mx += s[i].x_m, my += s[i].y_m;
  mx /= n, my /= n;
  double suu = 0, svv = 0, suv = 0, suuu = 0, svvv = 0, suvv = 0, svuu = 0;
  for (size_t i = i0; i < i1; ++i) {
    const double u = s[i].x_m - mx, v = s[i].y_m - my;
    suu += u * u, svv += v * v, suv += u * v;
    suuu += u * u * u, svvv += v * v * v, suvv += u * v * v, svuu += v * u * u;
  }
  const double det = suu * svv - suv * suv;
  if (std::abs(det) < 1e-12) return std::nullopt;
  const double b1 = 0.5 * (suuu + suvv), b2 = 0.5 * (svvv + svuu);
  const double uc = (b1 * svv - b2 * suv) / det, vc = (suu * b2 - suv * b1) / det;
  const double r2 = uc * uc + vc * vc + (suu + svv) / n;
  return 2.0 * std::sqrt(r2);
}

}  // namespace

std::vector<ManeuverSample> RunManeuver(const ShipModel& model, const ManeuverSpec& spec,
                                        std::vector<double>* execute_times_s, StepCounters* counters,
                                        const ManeuverSea& sea, std::vector<ManeuverWaveSample>* wave_samples) {
  ShipState st;
  st.u_mps = spec.approach_speed_mps;
  st.rps = spec.rps_order;
  const auto steps = static_cast<size_t>(std::llround(spec.duration_s / spec.dt_s));
  std::vector<ManeuverSample> out;
  out.reserve(steps + 1);
  if (wave_samples) {
    wave_samples->clear();
    wave_samples->reserve(steps + 1);
  }

  // the sea: there from t = 0, unramped
  std::unique_ptr<SeaState> sea_state;
  seakeeping::PreparedSea prepared;
  if (sea.rom) {
    sea_state = std::make_unique<SeaState>();
    BuildSeaState(sea.waves, sea.g_mps2, sea_state.get());
    prepared = seakeeping::PreparedSea(*sea.rom);
    sea.rom->Prepare(*sea_state, &prepared);
  }
  const bool wavy = sea_state && !sea_state->calm();
  const bool trough_execute = spec.execute == ManeuverSpec::Execute::kWaveTroughMidship && wavy;
  ManeuverSpec run_spec = spec;
  if (!trough_execute) run_spec.execute = ManeuverSpec::Execute::kAtTime;  // calm water: at the time
  RudderProgram program(run_spec, st.psi_rad);

  StepInput in;
  in.rps_order = spec.rps_order;
  seakeeping::SeakeepingOutput wave;
  double eta_prev2 = 0, eta_prev = 0, phase_prev = 0;
  bool trough = false;
  size_t evaluations = 0;
  auto evaluate = [&] {
    if (!wavy) return;
    wave = sea.rom->Evaluate(*sea_state, prepared, st);
    in.wave_forces = wave.drift;
    const double eta = wave.elevation_m;  // at the body origin, from the same phasors as the motions
    trough = false;
    if (sea_state->n == 1) {  // regular: the phase at the origin crossed pi
      const double th = -waves::Phase(sea_state->waves[0], st.x_m, st.y_m, st.t_s);
      if (evaluations > 0)
        trough = std::floor((th - std::numbers::pi) / waves::kTwoPi) !=
                 std::floor((phase_prev - std::numbers::pi) / waves::kTwoPi);
      phase_prev = th;
    } else {  // irregular: a local minimum below the calm surface at the origin (one step late), as the loop does
      if (evaluations >= 2) trough = eta_prev < 0 && eta_prev < eta_prev2 && eta_prev <= eta;
      eta_prev2 = eta_prev;
      eta_prev = eta;
    }
    ++evaluations;
    if (wave_samples) {
      ManeuverWaveSample w;
      w.drift = wave.drift;
      for (int i = 0; i < 6; ++i) w.motions[static_cast<size_t>(i)] = wave.motions(i);
      w.elevation_m = eta;
      wave_samples->back() = w;
    }
  };
  auto record = [&] {
    out.push_back(static_cast<const Kinematics&>(st));
    if (wave_samples) wave_samples->emplace_back();
  };
  record();
  evaluate();
  for (size_t i = 0; i < steps; ++i) {
    in.rudder_order_rad = program.Order(st.t_s, st.psi_rad, trough, st.r_radps);
    Step(model, in, spec.dt_s, &st);
    st.t_s = static_cast<double>(i + 1) * spec.dt_s;  // no accumulated round-off in time
    record();
    evaluate();
  }
  if (execute_times_s) *execute_times_s = program.execute_times_s();
  if (counters) *counters = st.counters;
  return out;
}

std::optional<TurningIndices> AnalyzeTurning(const std::vector<ManeuverSample>& s, const ManeuverSpec& spec,
                                             std::string* why, std::optional<double> execute_time_s) {
  auto fail = [&](std::string msg) -> std::optional<TurningIndices> {
    if (why) *why = std::move(msg);
    return std::nullopt;
  };
  size_t i0 = 0;
  const double t_execute = execute_time_s.value_or(spec.execute_time_s);
  while (i0 < s.size() && s[i0].t_s < t_execute) ++i0;
  if (i0 >= s.size()) return fail("the run ends before the rudder execute");
  const ManeuverSample e = s[i0];
  const double dir = spec.direction;
  const double c0 = std::cos(e.psi_rad), s0 = std::sin(e.psi_rad);
  auto dpsi = [&](const ManeuverSample& q) { return dir * (q.psi_rad - e.psi_rad); };
  auto along = [&](const ManeuverSample& q) { return (q.x_m - e.x_m) * c0 + (q.y_m - e.y_m) * s0; };
  auto across = [&](const ManeuverSample& q) { return dir * (-(q.x_m - e.x_m) * s0 + (q.y_m - e.y_m) * c0); };
  auto time = [](const ManeuverSample& q) { return q.t_s; };

  TurningIndices t;
  const auto adv = AtFirstCrossing(s, i0, dpsi, 90 * kDeg, along);
  const auto tr = AtFirstCrossing(s, i0, dpsi, 90 * kDeg, across);
  const auto td = AtFirstCrossing(s, i0, dpsi, 180 * kDeg, across);
  if (!adv || !td) return fail("the heading did not change by 180 deg within the run");
  t.advance_m = *adv;
  t.transfer_m = *tr;
  t.tactical_diameter_m = *td;
  t.time_to_90_s = *AtFirstCrossing(s, i0, dpsi, 90 * kDeg, time) - e.t_s;
  t.time_to_180_s = *AtFirstCrossing(s, i0, dpsi, 180 * kDeg, time) - e.t_s;
  for (size_t i = i0; i < s.size(); ++i) {
    if (std::abs(s[i].phi_rad) > std::abs(t.max_heel_deg * kDeg)) t.max_heel_deg = s[i].phi_rad / kDeg;
  }

  // steady turning: the last full 360 deg of heading change, provided it starts after the first 360 deg
  const double end_change = dpsi(s.back());
  if (end_change >= 720 * kDeg) {
    size_t j0 = i0;
    while (j0 < s.size() && dpsi(s[j0]) < end_change - 360 * kDeg) ++j0;
    const size_t j1 = s.size();
    double su = 0, sb = 0, sp = 0, sr = 0;
    for (size_t i = j0; i < j1; ++i) {
      su += std::hypot(s[i].u_mps, s[i].v_mps);
      sb += std::atan2(-s[i].v_mps, s[i].u_mps);
      sp += s[i].phi_rad;
      sr += s[i].r_radps;
    }
    const double n = static_cast<double>(j1 - j0);
    t.steady_speed_mps = su / n;
    t.drift_angle_deg = dir * sb / n / kDeg;
    t.steady_heel_deg = sp / n / kDeg;
    t.steady_rate_degps = sr / n / kDeg;
    t.steady_diameter_m = FitCircleDiameter(s, j0, j1);
    // drift per turn: from the position at 360 deg of heading change to that at 720 deg
    auto x = [](const ManeuverSample& q) { return q.x_m; };
    auto y = [](const ManeuverSample& q) { return q.y_m; };
    const auto x1 = AtFirstCrossing(s, i0, dpsi, 360 * kDeg, x), y1 = AtFirstCrossing(s, i0, dpsi, 360 * kDeg, y);
    const auto x2 = AtFirstCrossing(s, i0, dpsi, 720 * kDeg, x), y2 = AtFirstCrossing(s, i0, dpsi, 720 * kDeg, y);
    if (x1 && y1 && x2 && y2) {
      const double dx = *x2 - *x1, dy = *y2 - *y1;
      t.drift_distance_m = std::hypot(dx, dy);
      double dir = std::atan2(dy, dx) / kDeg;  // x north, y east: clockwise from north
      if (dir < 0) dir += 360;
      if (dir >= 360) dir -= 360;
      t.drift_direction_deg = dir;
    }
  }
  return t;
}

std::optional<ZigzagIndices> AnalyzeZigzag(const std::vector<ManeuverSample>& s, const ManeuverSpec& spec,
                                           const std::vector<double>& ex, std::string* why) {
  auto fail = [&](std::string msg) -> std::optional<ZigzagIndices> {
    if (why) *why = std::move(msg);
    return std::nullopt;
  };
  if (ex.size() < 3) {
    return fail("the zig-zag reached " + std::to_string(ex.size()) + " rudder executes, 3 are needed for two overshoots");
  }
  size_t i0 = 0;
  while (i0 < s.size() && s[i0].t_s < ex[0]) ++i0;
  const double psi0 = s[i0].psi_rad, dir = spec.direction;
  auto dev = [&](const ManeuverSample& q) { return dir * (q.psi_rad - psi0); };
  auto peak = [&](double t_from, double t_to, double sign) {
    double best = -1e300;
    for (const auto& q : s) {
      if (q.t_s >= t_from && q.t_s <= t_to) best = std::max(best, sign * dev(q));
    }
    return best;
  };
  const double t_end = s.back().t_s;
  ZigzagIndices z;
  const double sw = spec.heading_change_rad;
  // the heading keeps growing after the reversal until the yaw is checked; the peak lies between executes
  z.overshoot1_deg = (peak(ex[1], ex[2], +1) - sw) / kDeg;
  z.overshoot2_deg = (peak(ex[2], ex.size() > 3 ? ex[3] : t_end, -1) - sw) / kDeg;
  if (ex.size() <= 3) {
    // the second overshoot is complete once the heading turns back; check it did
    const double last = -dev(s.back());
    if (last >= peak(ex[2], t_end, -1) - 1e-9) return fail("the run ends before the second overshoot peak");
  }
  z.time_to_second_execute_s = ex[1] - ex[0];
  double track = 0;
  for (size_t i = i0 + 1; i < s.size(); ++i) {
    const double d = std::hypot(s[i].x_m - s[i - 1].x_m, s[i].y_m - s[i - 1].y_m);
    if (dev(s[i]) >= sw) {
      const double a = dev(s[i - 1]), b = dev(s[i]);
      track += d * (sw - a) / (b - a);
      break;
    }
    track += d;
  }
  z.initial_turning_reach_m = track;
  if (ex.size() >= 5) z.period_s = ex[4] - ex[2];
  return z;
}

std::vector<ImoCriterion> ImoTurningCriteria(const TurningIndices& t, double lpp_m) {
  return {
      {"advance <= 4.5 L", t.advance_m / lpp_m, 4.5, "L", t.advance_m / lpp_m <= 4.5},
      {"tactical diameter <= 5 L", t.tactical_diameter_m / lpp_m, 5.0, "L", t.tactical_diameter_m / lpp_m <= 5.0},
  };
}

std::vector<ImoCriterion> ImoZigzagCriteria(const ZigzagIndices& z, double angle_deg, double heading_deg,
                                            double lpp_m, double approach_speed_mps) {
  std::vector<ImoCriterion> out;
  const bool is_10 = std::abs(angle_deg - 10) < 1e-9 && std::abs(heading_deg - 10) < 1e-9;
  const bool is_20 = std::abs(angle_deg - 20) < 1e-9 && std::abs(heading_deg - 20) < 1e-9;
  const double l_over_v = lpp_m / approach_speed_mps;
  if (is_10) {
    const double first = l_over_v < 10 ? 10.0 : l_over_v >= 30 ? 20.0 : 5.0 + 0.5 * l_over_v;
    const double second = l_over_v < 10 ? 25.0 : l_over_v >= 30 ? 40.0 : 17.5 + 0.75 * l_over_v;
    char a[120], b[120];
    std::snprintf(a, sizeof a, "10/10 first overshoot <= %.1f deg (L/V = %.1f s)", first, l_over_v);
    std::snprintf(b, sizeof b, "10/10 second overshoot <= %.1f deg (L/V = %.1f s)", second, l_over_v);
    out.push_back({a, z.overshoot1_deg, first, "deg", z.overshoot1_deg <= first});
    out.push_back({b, z.overshoot2_deg, second, "deg", z.overshoot2_deg <= second});
    const double reach = z.initial_turning_reach_m / lpp_m;
    out.push_back({"initial turning: track reach at 10 deg heading change <= 2.5 L", reach, 2.5, "L", reach <= 2.5});
  } else if (is_20) {
    out.push_back({"20/20 first overshoot <= 25 deg", z.overshoot1_deg, 25.0, "deg", z.overshoot1_deg <= 25.0});
  }
  return out;
}

}  // namespace shipsim

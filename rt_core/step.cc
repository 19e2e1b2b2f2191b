#include "rt_core/step.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "rt_core/det_math.h"
#include "rt_core/forces/mmg.h"
#include "rt_core/forces/son_nomoto.h"
#include "rt_core/kinematics.h"

namespace shipsim {
namespace {

// RK4 state: u, v, p, r, x, y, psi, phi
using Vector8d = Eigen::Matrix<double, 8, 1>;

// The rudder angle of a stage and its sine and cosine (dmath::SinCos)
struct RudderTrig {
  double rad = 0, sin = 0, cos = 1;
};
RudderTrig RudderTrigOf(double rad) noexcept {
  RudderTrig t{rad};
  dmath::SinCos(rad, &t.sin, &t.cos);
  return t;
}
// `same` if rad has its bits (then SinCos would give its values again: +0 and -0 differ), else computed
RudderTrig RudderTrigOf(double rad, const RudderTrig& same) noexcept {
  return std::bit_cast<uint64_t>(rad) == std::bit_cast<uint64_t>(same.rad) ? same : RudderTrigOf(rad);
}

Vector8d Derivative(const ShipModel& model, const Vector8d& s, const RudderTrig& rudder, double rps,
                    const Vector4d& wave, ForceBreakdown* breakdown) noexcept {
  const BodyMotion k{s[0], s[1], s[2], s[3], s[7]};
  AngleTrig trig;
  dmath::SinCos(s[7], &trig.sin_phi, &trig.cos_phi);  // the heel's sine for the restoring moment, cosine below
  trig.sin_rudder = rudder.sin;
  trig.cos_rudder = rudder.cos;
  const Vector4d tau = ComputeForces(model, k, rudder.rad, trig, rps, wave, breakdown);
  Vector4d nu_dot = model.mass_matrix_inv * tau;
  if (!model.has_roll) nu_dot[kRoll] = 0;
  const double cphi = trig.cos_phi;
  const PlaneVelocity xy = PlaneVelocityFrom(s[0], s[1], s[6], cphi);
  Vector8d ds;
  ds << nu_dot, xy.x_mps, xy.y_mps, s[3] * cphi, s[2];
  return ds;
}

}  // namespace

AngleTrig AngleTrigOf(double phi_rad, double rudder_rad) noexcept {
  AngleTrig t;
  dmath::SinCos(phi_rad, &t.sin_phi, &t.cos_phi);
  dmath::SinCos(rudder_rad, &t.sin_rudder, &t.cos_rudder);
  return t;
}

Vector4d ComputeForces(const ShipModel& model, const BodyMotion& k, double rudder_rad, double rps,
                       const Vector4d& wave_forces, ForceBreakdown* breakdown) noexcept {
  return ComputeForces(model, k, rudder_rad, AngleTrigOf(k.phi_rad, rudder_rad), rps, wave_forces, breakdown);
}

Vector4d ComputeForces(const ShipModel& model, const BodyMotion& k, double rudder_rad, const AngleTrig& trig,
                       double rps, const Vector4d& wave_forces, ForceBreakdown* breakdown) noexcept {
  ForceBreakdown local;
  ForceBreakdown* b = breakdown ? breakdown : &local;
  Vector4d coriolis;
  if (const auto* mmg = std::get_if<MmgHull>(&model.params.hull)) {
    MmgForces(model, *mmg, k, rudder_rad, trig, rps, b, breakdown != nullptr);
    // rigid-body and added-mass terms moved to the right-hand side (Yasukawa & Yoshimura 2015 eq. 4, with roll)
    const Particulars& pt = model.params.particulars;
    const double m = pt.mass_kg;
    const double m_x = model.mass_matrix(0, 0) - m;
    const double m_y = model.mass_matrix(1, 1) - m;
    const double u = k.u_mps, v = k.v_mps, r = k.r_radps;
    coriolis = Vector4d((m + m_y) * v * r + m * pt.x_g_m * r * r, -(m + m_x) * u * r,
                        mmg->has_roll ? (m * pt.z_g_m + m_x * mmg->z_added_mass_m) * u * r : 0.0,
                        -m * pt.x_g_m * u * r);
  } else {
    coriolis = SonNomotoForces(model, std::get<SonNomotoHull>(model.params.hull), k, rudder_rad, trig, rps, b,
                               breakdown != nullptr);
  }
  b->wave = wave_forces;
  return b->hull + b->propeller + b->rudder + coriolis + wave_forces;
}

double AdvanceRudder(const SteeringGear& gear, double rudder_rad, double order_rad, double dt_s) noexcept {
  const double target = std::clamp(order_rad, -gear.max_angle_rad, gear.max_angle_rad);
  const double max_move = gear.max_rate_radps * dt_s;
  if (gear.time_constant_s <= 0) return rudder_rad + std::clamp(target - rudder_rad, -max_move, max_move);
  // First-order lag delta_dot = (target - delta) / T with |delta_dot| <= max_rate, solved exactly over the step:
  // the rate limit binds while |target - delta| > T * max_rate (the error then shrinks linearly), after which the
  // error decays as exp(-t / T). Exact for any dt, so stable for dt comparable to or larger than T.
  const double T = gear.time_constant_s;
  const double e0 = target - rudder_rad;
  const double e_abs = std::abs(e0);
  const double e_lin = T * gear.max_rate_radps;  // |error| below which the lag, not the rate limit, governs
  const double sign = e0 < 0 ? -1.0 : 1.0;
  if (e_abs > e_lin) {
    if (e_abs - max_move >= e_lin) return rudder_rad + sign * max_move;  // rate-limited for the whole step
    const double t_lin = (e_abs - e_lin) / gear.max_rate_radps;      // time spent rate-limited
    return target - sign * e_lin * dmath::Exp(-(dt_s - t_lin) / T);
  }
  return target - e0 * dmath::Exp(-dt_s / T);
}

double AdvanceShaft(const Engine& engine, double rps, double order_rps, double dt_s) noexcept {
  const double target = std::clamp(order_rps, -engine.max_rps, engine.max_rps);
  double tc = engine.time_constant_s;
  if (engine.inverse_rps_coefficient > 0 && std::abs(rps) > engine.inverse_rps_threshold_rps) {
    tc = engine.inverse_rps_coefficient / std::abs(rps);
  }
  if (tc <= 0) return target;
  const double x = -dt_s / tc;
  // A settled shaft (rps == target, the usual case under a steady order) skips the Exp with the same result: then
  // rps - target is a signed zero, Exp(x <= 0) is finite and >= +0, so the product is that same zero.
  if (rps == target && x <= 0) return target + (rps - target);
  return target + (rps - target) * dmath::Exp(x);
}

StepStatus Step(const ShipModel& model, const StepInput& in, double dt_s, ShipState* st) noexcept {
  StepCounters& c = st->counters;
  const SteeringGear& gear = model.params.steering;
  const Engine& engine = model.params.engine;
  if (std::abs(in.rudder_order_rad) > gear.max_angle_rad) ++c.rudder_order_clipped;
  if (std::abs(in.rps_order) > engine.max_rps) ++c.rps_order_clipped;

  // actuators: exact over the step; linear in between for the RK4 stages
  const double d0 = st->rudder_rad, d1 = AdvanceRudder(gear, d0, in.rudder_order_rad, dt_s);
  const double n0 = st->rps, n1 = AdvanceShaft(engine, n0, in.rps_order, dt_s);
  const double dh = 0.5 * (d0 + d1), nh = 0.5 * (n0 + n1);

  Vector8d s;
  s << st->u_mps, st->v_mps, st->p_radps, st->r_radps, st->x_m, st->y_m, st->psi_rad, st->phi_rad;
  // the rudder's sine and cosine once per distinct angle: stages 2 and 3 share dh, and a rudder at rest (d0 = d1,
  // so dh = d0 too) needs one SinCos for all four stages
  const RudderTrig t0 = RudderTrigOf(d0), th = RudderTrigOf(dh, t0), t1 = RudderTrigOf(d1, th);
  ForceBreakdown b0;
  const Vector8d k1 = Derivative(model, s, t0, n0, in.wave_forces, &b0);
  const Vector8d k2 = Derivative(model, s + 0.5 * dt_s * k1, th, nh, in.wave_forces, nullptr);
  const Vector8d k3 = Derivative(model, s + 0.5 * dt_s * k2, th, nh, in.wave_forces, nullptr);
  const Vector8d k4 = Derivative(model, s + dt_s * k3, t1, n1, in.wave_forces, nullptr);
  const Vector8d s1 = s + (dt_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);

  ++c.steps;
  if (st->u_mps * st->u_mps + st->v_mps * st->v_mps < kMmgMinSpeedMps * kMmgMinSpeedMps) ++c.low_speed;
  if (n0 < 0) ++c.astern;
  if (!s1.allFinite()) {
    ++c.non_finite;
    return StepStatus::kNonFinite;
  }
  st->u_mps = s1[0];
  st->v_mps = s1[1];
  st->p_radps = s1[2];
  st->r_radps = s1[3];
  st->x_m = s1[4];
  st->y_m = s1[5];
  st->psi_rad = s1[6];
  st->phi_rad = s1[7];
  st->rudder_rad = d1;
  st->rps = n1;
  st->forces = b0;
  st->t_s += dt_s;
  return StepStatus::kOk;
}

double SelfPropulsionRps(const ShipModel& model, double u_mps) noexcept {
  const BodyMotion k{u_mps, 0, 0, 0, 0};
  auto surge = [&](double n) { return ComputeForces(model, k, 0.0, n, Vector4d::Zero(), nullptr)[kSurge]; };
  double lo = 0.0, hi = model.params.engine.max_rps;
  if (surge(hi) < 0 || surge(lo) > 0) return -1.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (surge(mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace shipsim

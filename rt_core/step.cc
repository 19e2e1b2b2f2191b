#include "rt_core/step.h"

#include <algorithm>
#include <cmath>

#include "rt_core/det_math.h"
#include "rt_core/forces/mmg.h"
#include "rt_core/forces/son_nomoto.h"
#include "rt_core/kinematics.h"

namespace shipsim {
namespace {

// RK4 state: u, v, p, r, x, y, psi, phi
using Vector8d = Eigen::Matrix<double, 8, 1>;

Vector8d Derivative(const ShipModel& model, const Vector8d& s, double rudder_rad, double rps,
                    const Vector4d& wave, ForceBreakdown* breakdown) noexcept {
  const BodyMotion k{s[0], s[1], s[2], s[3], s[7]};
  const Vector4d tau = ComputeForces(model, k, rudder_rad, rps, wave, breakdown);
  Vector4d nu_dot = model.mass_matrix_inv * tau;
  if (!model.has_roll) nu_dot[kRoll] = 0;
  const double cphi = dmath::Cos(s[7]);
  const PlaneVelocity xy = PlaneVelocityFrom(s[0], s[1], s[6], cphi);
  Vector8d ds;
  ds << nu_dot, xy.x_mps, xy.y_mps, s[3] * cphi, s[2];
  return ds;
}

}  // namespace

Vector4d ComputeForces(const ShipModel& model, const BodyMotion& k, double rudder_rad, double rps,
                       const Vector4d& wave_forces, ForceBreakdown* breakdown) noexcept {
  ForceBreakdown local;
  ForceBreakdown* b = breakdown ? breakdown : &local;
  Vector4d coriolis;
  if (const auto* mmg = std::get_if<MmgHull>(&model.params.hull)) {
    MmgForces(model, *mmg, k, rudder_rad, rps, b, breakdown != nullptr);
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
    coriolis = SonNomotoForces(model, std::get<SonNomotoHull>(model.params.hull), k, rudder_rad, rps, b,
                               breakdown != nullptr);
  }
  b->wave = wave_forces;
  return b->hull + b->propeller + b->rudder + coriolis + wave_forces;
}

double AdvanceRudder(const SteeringGear& gear, double rudder_rad, double order_rad, double dt_s) noexcept {
  const double target = std::clamp(order_rad, -gear.max_angle_rad, gear.max_angle_rad);
  const double max_move = gear.max_rate_radps * dt_s;
  return rudder_rad + std::clamp(target - rudder_rad, -max_move, max_move);
}

double AdvanceShaft(const Engine& engine, double rps, double order_rps, double dt_s) noexcept {
  const double target = std::clamp(order_rps, -engine.max_rps, engine.max_rps);
  double tc = engine.time_constant_s;
  if (engine.inverse_rps_coefficient > 0 && std::abs(rps) > engine.inverse_rps_threshold_rps) {
    tc = engine.inverse_rps_coefficient / std::abs(rps);
  }
  if (tc <= 0) return target;
  return target + (rps - target) * dmath::Exp(-dt_s / tc);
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
  ForceBreakdown b0;
  const Vector8d k1 = Derivative(model, s, d0, n0, in.wave_forces, &b0);
  const Vector8d k2 = Derivative(model, s + 0.5 * dt_s * k1, dh, nh, in.wave_forces, nullptr);
  const Vector8d k3 = Derivative(model, s + 0.5 * dt_s * k2, dh, nh, in.wave_forces, nullptr);
  const Vector8d k4 = Derivative(model, s + dt_s * k3, d1, n1, in.wave_forces, nullptr);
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

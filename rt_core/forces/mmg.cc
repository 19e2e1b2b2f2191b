#include "rt_core/forces/mmg.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rt_core/det_math.h"

namespace shipsim {

void MmgForces(const ShipModel& model, const MmgHull& h, const BodyMotion& k, double rudder_rad, double rps,
               ForceBreakdown* out, bool details) noexcept {
  MmgForces(model, h, k, rudder_rad, AngleTrigOf(k.phi_rad, rudder_rad), rps, out, details);
}

void MmgForces(const ShipModel& model, const MmgHull& h, const BodyMotion& k, double rudder_rad,
               const AngleTrig& trig, double rps, ForceBreakdown* out, bool details) noexcept {
  const Particulars& pt = model.params.particulars;
  const double rho = model.params.env.rho_kgpm3;
  const double L = pt.lpp_m;
  const double d = pt.draft_m;
  const double u = k.u_mps;
  const double v = k.v_mps;
  const double r = k.r_radps;

  const double U = std::max(std::sqrt(u * u + v * v), kMmgMinSpeedMps);
  const double vp = v / U;           // v'
  const double rp = r * L / U;       // r'
  const double beta = dmath::Atan2(-v, u);  // drift angle at midship, + when the ship drifts to port
  const double q = 0.5 * rho * L * d * U * U;  // force scale

  // hull (Yasukawa & Yoshimura 2015, eqs. 9-11)
  const double vv = vp * vp, rr = rp * rp;
  const double x_h = q * (-h.r0_nd + h.x_vv * vv + h.x_vr * vp * rp + h.x_rr * rr + h.x_vvvv * vv * vv);
  const double y_h = q * (h.y_v * vp + h.y_r * rp + h.y_vvv * vv * vp + h.y_vvr * vv * rp + h.y_vrr * vp * rr +
                          h.y_rrr * rr * rp);
  const double n_h = q * L * (h.n_v * vp + h.n_r * rp + h.n_vvv * vv * vp + h.n_vvr * vv * rp + h.n_vrr * vp * rr +
                              h.n_rrr * rr * rp);

  // propeller (eqs. 12-16): wake changes with the geometric inflow angle at the propeller
  const double D = h.prop_diameter_m;
  const double beta_p = beta - h.x_p_nd * rp;
  double w_p;
  if (h.wake_model == MmgHull::WakeModel::kYasukawa2015) {
    const double c2 = beta_p > 0 ? h.wake_c2_pos : h.wake_c2_neg;
    w_p = 1.0 - (1.0 - h.w_p0) * (1.0 + (1.0 - dmath::Exp(-h.wake_c1 * std::abs(beta_p))) * (c2 - 1.0));
  } else {
    const double a = vp + h.x_p_nd * rp;
    w_p = h.w_p0 - h.wake_tau * a * a;
  }
  const double u_p = u * (1.0 - w_p);
  const double n_abs = std::abs(rps);
  double j = 0, k_t = 0, thrust = 0;
  constexpr double kMinRps = 1e-6;
  if (n_abs > kMinRps) {
    j = u_p / (n_abs * D);
    k_t = h.k_t[0] + h.k_t[1] * j + h.k_t[2] * j * j;
    thrust = rho * rps * n_abs * D * D * D * D * k_t;
  }
  const double x_p = (1.0 - h.t_p) * thrust;

  // rudder (eqs. 17-27): effective inflow from the propeller slipstream and the flow straightening
  const double eta = D / h.rudder_span_m;
  double u_r = h.epsilon * u_p;
  if (n_abs > kMinRps && rps > 0 && j > 0) {
    const double load = 8.0 * k_t / (std::numbers::pi * j * j);
    if (h.rudder_inflow == MmgHull::RudderInflowModel::kYasukawa2015) {
      const double a = 1.0 + h.kappa * (std::sqrt(std::max(0.0, 1.0 + load)) - 1.0);
      u_r = h.epsilon * u_p * std::sqrt(eta * a * a + (1.0 - eta));
    } else {
      u_r = h.epsilon * u_p * std::sqrt(std::max(0.0, 1.0 + h.kappa * load));
    }
  }
  const double beta_r = beta - h.l_r_nd * rp;
  const double gamma_r = beta_r < 0 ? h.gamma_r_neg : h.gamma_r_pos;
  const double v_r = U * gamma_r * beta_r;
  // alpha_R = delta - atan(v_R/u_R); U_R^2 sin(alpha_R) = U_R (u_R sin(delta) - v_R cos(delta)), no atan needed
  const double sd = trig.sin_rudder, cd = trig.cos_rudder;
  const double u_r2 = u_r * u_r + v_r * v_r;
  const double u_r_abs = std::sqrt(u_r2);
  const double f_n = 0.5 * rho * h.rudder_area_m2 * h.f_alpha * u_r_abs * (u_r * sd - v_r * cd);
  const double x_r = -(1.0 - h.t_r) * f_n * sd;
  const double y_r = -(1.0 + h.a_h) * f_n * cd;
  const double n_r = -(h.x_r_nd + h.a_h * h.x_h_nd) * L * f_n * cd;

  // roll extension: lateral forces act at their vertical levers; linear damping; restoring from GM
  double k_h = 0, k_r = 0;
  if (h.has_roll) {
    k_h = -h.z_h_m * y_h - model.roll_damping_Nms * k.p_radps - model.weight_N * pt.gm_m * trig.sin_phi;
    k_r = -h.z_r_m * y_r;
  }

  out->hull = Vector4d(x_h, y_h, k_h, n_h);
  out->propeller = Vector4d(x_p, 0, 0, 0);
  out->rudder = Vector4d(x_r, y_r, k_r, n_r);
  out->thrust_N = thrust;
  out->advance_ratio = j;
  out->wake_fraction = w_p;
  out->rudder_inflow_mps = u_r_abs;
  out->rudder_angle_of_attack_rad = details ? rudder_rad - dmath::Atan2(v_r, u_r) : 0.0;
  out->rudder_normal_force_N = f_n;
}

}  // namespace shipsim

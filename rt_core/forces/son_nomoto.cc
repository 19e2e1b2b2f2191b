#include "rt_core/forces/son_nomoto.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rt_core/det_math.h"

namespace shipsim {
namespace {

// The 12-term lateral polynomial of Son & Nomoto, order v, r, p, phi, vvv, rrr, vvr, vrr, vvphi, vphiphi, rrphi,
// rphiphi (all prime).
double Poly12(const double (&c)[12], double v, double r, double p, double phi) noexcept {
  return c[0] * v + c[1] * r + c[2] * p + c[3] * phi + c[4] * v * v * v + c[5] * r * r * r + c[6] * v * v * r +
         c[7] * v * r * r + c[8] * v * v * phi + c[9] * v * phi * phi + c[10] * r * r * phi + c[11] * r * phi * phi;
}

}  // namespace

Vector4d SonNomotoForces(const ShipModel& model, const SonNomotoHull& h, const BodyMotion& k, double rudder_rad,
                         double rps, ForceBreakdown* out, bool details) noexcept {
  return SonNomotoForces(model, h, k, rudder_rad, AngleTrigOf(k.phi_rad, rudder_rad), rps, out, details);
}

Vector4d SonNomotoForces(const ShipModel& model, const SonNomotoHull& h, const BodyMotion& k, double rudder_rad,
                         const AngleTrig& trig, double rps, ForceBreakdown* out, bool details) noexcept {
  const Particulars& pt = model.params.particulars;
  const double rho = model.params.env.rho_kgpm3;
  const double g = model.params.env.g_mps2;
  const double L = pt.lpp_m;
  const double U = std::max(std::sqrt(k.u_mps * k.u_mps + k.v_mps * k.v_mps), kSonNomotoMinSpeedMps);

  // prime variables
  const double u = k.u_mps / U, v = k.v_mps / U, r = k.r_radps * L / U, p = k.p_radps * L / U, phi = k.phi_rad;
  const double delta = rudder_rad;
  const double n = rps;  // rev/s, dimensional in J and T as in container.m

  const double v_r = h.gamma * v + h.c_rr * r + h.c_rrrr * r * r * r + h.c_rrrv * r * r * v;
  const double front = h.inflow_fix_2022 ? u : dmath::Cos(v);
  const double u_p = front * ((1.0 - h.w_p) + h.tau * ((v + h.x_p * r) * (v + h.x_p * r) + h.c_pv * v + h.c_pr * r));
  const double D = h.prop_diameter_m;
  double j = 0, k_t = 0, t_nd = 0;
  double u_r = u_p * h.epsilon;
  constexpr double kMinRps = 1e-6;
  if (std::abs(n) > kMinRps) {
    j = u_p * U / (std::abs(n) * D);
    k_t = h.k_t0 + h.k_t1 * j;
    if (n > 0 && j > 0) {
      u_r = u_p * h.epsilon * std::sqrt(std::max(0.0, 1.0 + 8.0 * h.kappa * k_t / (std::numbers::pi * j * j)));
    }
    t_nd = 2.0 * rho * D * D * D * D / (U * U * L * L * rho) * k_t * n * std::abs(n);
  }
  // alpha_R = delta + atan(v_R/u_R); U_R^2 sin(alpha_R) = U_R (u_R sin(delta) + v_R cos(delta)), no atan needed
  const double sd = trig.sin_rudder, cd = trig.cos_rudder;  // of delta
  const double u_r_abs = std::sqrt(u_r * u_r + v_r * v_r);
  const double lam = h.rudder_aspect_ratio;
  const double f_n = -((6.13 * lam) / (lam + 2.25)) * (h.rudder_area_m2 / (L * L)) * u_r_abs * (u_r * sd + v_r * cd);

  const double w_nd = rho * g * pt.displacement_m3 / (0.5 * rho * L * L * U * U);
  const double gm_nd = pt.gm_m / L;

  // hull parts (prime)
  const double x_hull = h.x_uu * u * u + h.x_vr * v * r + h.x_vv * v * v + h.x_rr * r * r + h.x_phiphi * phi * phi;
  const double y_hull = Poly12(h.y, v, r, p, phi);
  const double k_hull = Poly12(h.k, v, r, p, phi) - w_nd * gm_nd * phi;
  const double n_hull = Poly12(h.n, v, r, p, phi);
  // propeller and rudder parts (prime)
  const double x_prop = (1.0 - h.thrust_deduction) * t_nd;
  const double x_rud = h.c_rx * f_n * sd;
  const double y_rud = (1.0 + h.a_h) * f_n * cd;
  const double k_rud = -(1.0 + h.a_h) * h.z_r * f_n * cd;
  const double n_rud = (h.x_r + h.a_h * h.x_h) * f_n * cd;
  // the model's own inertial coupling terms (prime)
  const Vector4d cor((h.m + h.m_y) * v * r, -(h.m + h.m_x) * u * r, h.m_x * h.l_x * u * r, 0.0);

  const double fq = 0.5 * rho * L * L * U * U;  // force scale
  const Vector4d scale(fq, fq, fq * L, fq * L);
  out->hull = Vector4d(x_hull, y_hull, k_hull, n_hull).cwiseProduct(scale);
  out->propeller = Vector4d(x_prop * fq, 0, 0, 0);
  out->rudder = Vector4d(x_rud, y_rud, k_rud, n_rud).cwiseProduct(scale);
  out->thrust_N = t_nd * fq;
  out->advance_ratio = j;
  out->wake_fraction = h.w_p;
  out->rudder_inflow_mps = u_r_abs * U;
  out->rudder_angle_of_attack_rad = details ? delta + dmath::Atan2(v_r, u_r) : 0.0;
  out->rudder_normal_force_N = f_n * fq;
  return cor.cwiseProduct(scale);
}

}  // namespace shipsim

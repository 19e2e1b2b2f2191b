#include "rt_core/ship_model.h"

#include <cmath>
#include <cstdio>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "rt_core/det_math.h"

namespace shipsim {
namespace {

Matrix4d MmgMassMatrix(const ShipParams& p, const MmgHull& h, double* j_xx_total) {
  const Particulars& pt = p.particulars;
  const double rho = p.env.rho_kgpm3;
  const double L = pt.lpp_m, d = pt.draft_m, m = pt.mass_kg;
  const double mass_scale = 0.5 * rho * L * L * d;
  const double m_x = h.m_x_nd * mass_scale;
  const double m_y = h.m_y_nd * mass_scale;
  const double j_z = h.j_z_nd * mass_scale * L * L;
  const double i_zg = m * pt.k_zz_m * pt.k_zz_m;
  const double i_xo = m * (pt.k_xx_m * pt.k_xx_m + pt.z_g_m * pt.z_g_m);  // about the body origin
  Matrix4d M = Matrix4d::Zero();
  M(0, 0) = m + m_x;
  M(1, 1) = m + m_y;
  M(1, 3) = M(3, 1) = m * pt.x_g_m;
  M(3, 3) = i_zg + m * pt.x_g_m * pt.x_g_m + j_z;
  if (h.has_roll) {
    // the added-mass force -m_y v_dot acts at z_added_mass below the origin (Son & Nomoto's m32 = -m_y l_y)
    M(1, 2) = M(2, 1) = -m * pt.z_g_m - m_y * h.z_added_mass_m;
    M(2, 2) = i_xo + h.j_xx_kgm2;
  } else {
    M(2, 2) = 1.0;  // roll frozen: p_dot = 0 from a zero right-hand side
  }
  *j_xx_total = i_xo + h.j_xx_kgm2;
  return M;
}

Matrix4d SonNomotoMassMatrix(const ShipParams& p, const SonNomotoHull& h) {
  // prime matrix in order (u, v, p, r); entry (i, j) scales with 0.5 rho L^(3 + a_i + a_j), a = (0, 0, 1, 1)
  Matrix4d Mp = Matrix4d::Zero();
  Mp(0, 0) = h.m + h.m_x;
  Mp(1, 1) = h.m + h.m_y;
  Mp(1, 2) = Mp(2, 1) = -h.m_y * h.l_y;
  Mp(1, 3) = Mp(3, 1) = h.m_y * h.alpha_y;
  Mp(2, 2) = h.i_x + h.j_x;
  Mp(3, 3) = h.i_z + h.j_z;
  const double L = p.particulars.lpp_m;
  const int a[4] = {0, 0, 1, 1};
  Matrix4d M;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) M(i, j) = Mp(i, j) * 0.5 * p.env.rho_kgpm3 * dmath::IntPow(L, 3 + a[i] + a[j]);
  }
  return M;
}

}  // namespace

const char* HullModelName(const HullModel& hull) {
  return std::holds_alternative<MmgHull>(hull) ? "MMG (Yasukawa & Yoshimura 2015)"
                                               : "Son & Nomoto (1981), MSS container.m";
}

std::expected<ShipModel, std::string> BuildShipModel(const ShipParams& params) {
  ShipModel model;
  model.params = params;
  const Particulars& pt = params.particulars;
  model.weight_N = params.env.rho_kgpm3 * params.env.g_mps2 * pt.displacement_m3;

  if (const auto* mmg = std::get_if<MmgHull>(&params.hull)) {
    double j_xx_total = 0;
    model.mass_matrix = MmgMassMatrix(params, *mmg, &j_xx_total);
    model.has_roll = mmg->has_roll;
    if (mmg->has_roll) {
      if (pt.gm_m <= 0) return std::unexpected("roll model needs GM > 0, got " + std::to_string(pt.gm_m) + " m");
      const double zeta = mmg->roll_damping_ratio + mmg->roll_viscous_damping_ratio;
      model.roll_damping_Nms = 2.0 * zeta * std::sqrt(j_xx_total * model.weight_N * pt.gm_m);
    }
    if (mmg->rudder_span_m <= 0) return std::unexpected("rudder span must be > 0");
    if (mmg->prop_diameter_m <= 0) return std::unexpected("propeller diameter must be > 0");
  } else {
    const auto& sn = std::get<SonNomotoHull>(params.hull);
    model.mass_matrix = SonNomotoMassMatrix(params, sn);
    model.has_roll = true;
    // the model's prime mass must describe the same ship as the particulars
    const double m_dim = sn.m * 0.5 * params.env.rho_kgpm3 * dmath::IntPow(pt.lpp_m, 3);
    const double rel = std::abs(m_dim - pt.mass_kg) / pt.mass_kg;
    if (rel > 0.01) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "Son & Nomoto prime mass m' = %g gives %.0f kg, but the particulars give %.0f kg (%.1f%% apart)",
                    sn.m, m_dim, pt.mass_kg, 100 * rel);
      return std::unexpected(std::string(buf));
    }
  }

  Eigen::LLT<Matrix4d> llt(model.mass_matrix);
  if (llt.info() != Eigen::Success) return std::unexpected("mass matrix (rigid body + added mass) is not positive definite");
  model.mass_matrix_inv = model.mass_matrix.inverse();
  return model;
}

}  // namespace shipsim

// Parameter sets built in code for rt_core unit tests, so that they do not depend on the config loader.
// KVLCC2: MMG standard set (Yasukawa & Yoshimura 2015, as copied in ShipMMG/shipmmg and nikpau/mmgdynamics;
// see docs/ship_data.md). SR108: Son & Nomoto (1981), MSS container.m (s175_reference.md 2.1).
#pragma once

#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "config/config.h"
#include "rt_core/ship_model.h"
#include "tests/support/source_dir.h"

namespace shipsim::testing {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline ShipParams Kvlcc2Params() {
  ShipParams p;
  p.name = "KVLCC2 (test)";
  Particulars& pt = p.particulars;
  pt.lpp_m = 320, pt.breadth_m = 58, pt.draft_m = 20.8, pt.displacement_m3 = 312600;
  pt.mass_kg = 1025.0 * pt.displacement_m3, pt.x_g_m = 11.2, pt.k_zz_m = 0.25 * 320, pt.k_xx_m = 0.4 * 58;
  pt.gm_m = 5.71;
  MmgHull h;
  h.m_x_nd = 0.022, h.m_y_nd = 0.223, h.j_z_nd = 0.011;
  h.r0_nd = 0.022, h.x_vv = -0.040, h.x_vr = 0.002, h.x_rr = 0.011, h.x_vvvv = 0.771;
  h.y_v = -0.315, h.y_r = 0.083, h.y_vvv = -1.607, h.y_vvr = 0.379, h.y_vrr = -0.391, h.y_rrr = 0.008;
  h.n_v = -0.137, h.n_r = -0.049, h.n_vvv = -0.030, h.n_vvr = -0.294, h.n_vrr = 0.055, h.n_rrr = -0.013;
  h.prop_diameter_m = 9.86, h.t_p = 0.220, h.w_p0 = 0.40, h.k_t[0] = 0.2931, h.k_t[1] = -0.2753, h.k_t[2] = -0.1385;
  h.x_p_nd = -0.48, h.wake_c1 = 2.0, h.wake_c2_pos = 1.6, h.wake_c2_neg = 1.1;
  h.rudder_area_m2 = 112.5, h.rudder_span_m = 15.75, h.f_alpha = 2.747, h.t_r = 0.387, h.a_h = 0.312;
  h.x_h_nd = -0.464, h.x_r_nd = -0.5, h.epsilon = 1.09, h.kappa = 0.50, h.l_r_nd = -0.710;
  h.gamma_r_neg = 0.395, h.gamma_r_pos = 0.640;
  p.hull = h;
  p.steering = {35 * kDeg, 2.34 * kDeg};
  p.engine.max_rps = 4.0;
  return p;
}

inline ShipParams Sr108Params() {
  ShipParams p;
  p.name = "SR108 (test)";
  Particulars& pt = p.particulars;
  pt.lpp_m = 175, pt.breadth_m = 25.4, pt.draft_m = 8.5, pt.displacement_m3 = 21222, pt.gm_m = 0.3;
  pt.mass_kg = 1025.0 * 21222;
  SonNomotoHull h;
  h.m = 0.00792, h.m_x = 0.000238, h.m_y = 0.007049, h.i_x = 0.0000176, h.i_z = 0.000456, h.j_x = 0.0000034;
  h.j_z = 0.000419, h.alpha_y = 0.05, h.l_x = 0.0313, h.l_y = 0.0313;
  h.x_uu = -0.0004226, h.x_vr = -0.00311, h.x_rr = 0.00020, h.x_phiphi = -0.00020, h.x_vv = -0.00386;
  const double y[12] = {-0.0116, 0.00242, 0, -0.000063, -0.109, 0.00177, 0.0214, -0.0405, 0.04605, 0.00304, 0.009325,
                        -0.001368};
  const double k[12] = {0.0003026, -0.000063, -0.0000075, -0.000021, 0.002843, -0.0000462, -0.000588, 0.0010565,
                        -0.0012012, -0.0000793, -0.000243, 0.00003569};
  const double n[12] = {-0.0038545, -0.00222, 0.000213, -0.0001424, 0.001492, -0.00229, -0.0424, 0.00156, -0.019058,
                        -0.0053766, -0.0038592, 0.0024195};
  for (int i = 0; i < 12; ++i) h.y[i] = y[i], h.k[i] = k[i], h.n[i] = n[i];
  h.kappa = 0.631, h.epsilon = 0.921, h.x_r = -0.5, h.w_p = 0.184, h.tau = 1.09, h.x_p = -0.526;
  h.gamma = 0.088, h.c_rr = -0.156, h.c_rrrr = -0.275, h.c_rrrv = 1.96, h.c_rx = 0.71, h.a_h = 0.237;
  h.z_r = 0.033, h.x_h = -0.48, h.k_t0 = 0.527, h.k_t1 = -0.455, h.thrust_deduction = 0.175;
  h.prop_diameter_m = 6.533, h.rudder_area_m2 = 33.0376, h.rudder_aspect_ratio = 1.8219;
  p.hull = h;
  p.steering = {35 * kDeg, 5 * kDeg};
  p.engine.max_rps = 160.0 / 60.0;
  return p;
}

inline ShipModel Build(const ShipParams& p) {
  auto m = BuildShipModel(p);
  EXPECT_TRUE(m.has_value()) << (m ? "" : m.error());
  return *m;
}

// A shipped ship file, loaded through the config loader.
inline ShipModel LoadShip(const std::string& file) {
  auto p = config::LoadShipFile(shipsim_test::SourcePath("config/ships/") + file);
  if (!p) {
    std::string all;
    for (const auto& d : p.error()) all += config::Format(d) + "\n";
    ADD_FAILURE() << all;
    return {};
  }
  return Build(*p);
}

}  // namespace shipsim::testing

// Validation: S-175 free heave and pitch decay at zero speed in the Rankine time domain, natural
// periods against ../shared/reference/s175_reference.md 5.2: heave T3 = 7.45 s and pitch T5 = 7.16 s, the
// uncoupled natural periods computed there [C] from the ShipX/VERES strip-theory added mass A(omega) (MSS
// HYDRO/vessels_shipx/s175, T = 9.5 m). Each decay holds the other mode, as that reference's definition does.
// The hull is the ShipX offsets file (config/hulls/), particulars from the same run: KG 9.55 m, kyy 42 m.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "config/hull_offsets.h"
#include "rt_core/panel/free_decay.h"
#include "rt_core/panel/mesh.h"

namespace shipsim::panel {
namespace {

struct S175 {
  Mesh body, fs;
  Hydrostatics h;
  Matrix6d mass, restoring;
};

const S175& Ship() {
  static const S175 ship = [] {
    S175 s;
    auto offsets = config::LoadShipxMgf(SHIPSIM_SOURCE_DIR "/config/hulls/s175_shipx_geometry.mgf");
    EXPECT_TRUE(offsets.has_value());
    s.body = MakeShipHull(*offsets, 9.5, 40, 8);
    const double z_g = 9.55 - 9.5;  // KG - T (S4 VCG 9.55 m)
    s.h = ComputeHydrostatics(s.body, 1025.0, 9.81, z_g);
    const double m = 1025.0 * s.h.volume_m3;  // in equilibrium with the mesh's own displacement
    const Eigen::Vector3d r_g(s.h.centre_of_buoyancy_m.x(), 0.0, z_g);
    const Eigen::Matrix3d inertia = m * Eigen::Vector3d(8.331 * 8.331, 42.0 * 42.0, 42.0 * 42.0).asDiagonal();
    s.mass = RigidBodyMassMatrix(m, r_g, inertia);
    s.restoring = RestoringMatrix(s.h);
    FreeSurfaceSpec spec;
    spec.outer_distance_m = 230;
    spec.beach_width_m = 90;
    spec.max_panel_m = 7.0;
    s.fs = MakeFreeSurface(s.body, spec);
    return s;
  }();
  return ship;
}

void Decay(int mode, double offset, double expected_s, const char* name) {
  const S175& s = Ship();
  FreeDecaySettings st;
  st.mode = mode;
  st.initial_offset = offset;
  st.free = {false, false, mode == 2, false, mode == 4, false};
  st.duration_s = 40;
  st.dt_s = 0.2;
  auto r = RunFreeDecay(s.body, s.fs, s.mass, s.restoring, st);
  ASSERT_TRUE(r.has_value()) << r.error();
  const double dry = 2 * std::numbers::pi * std::sqrt(s.mass(mode, mode) / s.restoring(mode, mode));
  std::printf("S-175 %s decay: natural period %.3f s (reference %.2f s, %+.1f %%), damped %.3f s, zeta %.3f, "
              "without added mass %.2f s, A_inf/M %.3f, N %d+%d\n",
              name, r->analysis.natural_period_s, expected_s, 100 * (r->analysis.natural_period_s / expected_s - 1),
              r->analysis.damped_period_s, r->analysis.damping_ratio, dry, r->a_inf(mode, mode) / s.mass(mode, mode),
              r->n_body, r->n_fs);
  EXPECT_NEAR(r->analysis.natural_period_s, expected_s, 0.05 * expected_s);
}

GTEST_TEST(S175DecayTest, HeaveNaturalPeriod) { Decay(2, 0.5, 7.45, "heave"); }
GTEST_TEST(S175DecayTest, PitchNaturalPeriod) { Decay(4, 0.01, 7.16, "pitch"); }

}  // namespace
}  // namespace shipsim::panel

// Validation: S-175 free heave and pitch decay at zero speed in the Rankine time domain, natural
// periods against ../shared/reference/s175_reference.md 5.2: heave T3 = 7.45 s and pitch T5 = 7.16 s, the
// uncoupled natural periods computed there [C] from the ShipX/VERES strip-theory added mass A(omega) (MSS
// HYDRO/vessels_shipx/s175, T = 9.5 m). Each decay holds the other mode, as that reference's definition does.
// The hull is the ShipX offsets file (config/hulls/), particulars from the same run: KG 9.55 m, kyy 42 m.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "rt_core/panel/free_decay.h"
#include "rt_core/panel/mesh.h"
#include "tests/support/s175_panel.h"

namespace shipsim::panel {
namespace {

struct S175 {
  testing::S175PanelShip ship;  // 40 x 8 a side, the Capytaine run's mass properties
  Mesh fs;
};

const S175& Ship() {
  static const S175 ship = [] {
    S175 s{testing::MakeS175PanelShip(40, 8), {}};
    FreeSurfaceSpec spec;
    spec.outer_distance_m = 230;
    spec.beach_width_m = 90;
    spec.max_panel_m = 7.0;
    s.fs = MakeFreeSurface(s.ship.body, spec);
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
  auto r = RunFreeDecay(s.ship.body, s.fs, s.ship.motion.mass, s.ship.motion.restoring, st);
  ASSERT_TRUE(r.has_value()) << r.error();
  const double dry = 2 * std::numbers::pi * std::sqrt(s.ship.motion.mass(mode, mode) / s.ship.motion.restoring(mode, mode));
  std::printf("S-175 %s decay: natural period %.3f s (reference %.2f s, %+.1f %%), damped %.3f s, zeta %.3f, "
              "without added mass %.2f s, A_inf/M %.3f, N %d+%d\n",
              name, r->analysis.natural_period_s, expected_s, 100 * (r->analysis.natural_period_s / expected_s - 1),
              r->analysis.damped_period_s, r->analysis.damping_ratio, dry, r->a_inf(mode, mode) / s.ship.motion.mass(mode, mode),
              r->n_body, r->n_fs);
  EXPECT_NEAR(r->analysis.natural_period_s, expected_s, 0.05 * expected_s);
}

GTEST_TEST(S175DecayTest, HeaveNaturalPeriod) { Decay(2, 0.5, 7.45, "heave"); }
GTEST_TEST(S175DecayTest, PitchNaturalPeriod) { Decay(4, 0.01, 7.16, "pitch"); }

}  // namespace
}  // namespace shipsim::panel

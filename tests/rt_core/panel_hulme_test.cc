// Validation: added mass and damping of a floating hemisphere in forced heave and surge from
// the time-domain Rankine panel solver, against Hulme (1982), J. Fluid Mech. 121:443-463, Tables 1 and 2, as
// transcribed in ../shared/reference/panel_method_reference.md 1a (heave: LHEEA/Hulme_Heaving_Sphere
// comparison/HulmeResult.dat [V]; surge: a partial third-party transcription [V-partial]). Goal: within 5 % for
// 0.3 <= ka <= 2.0. Surge damping for ka >= 1.6 is missing from the transcription: at ka = 2.0 it is compared with
// the HAMS value computed independently on this machine (reference 1a: 0.3412 [M]) and labelled so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>

#include "rt_core/panel/mesh.h"
#include "rt_core/panel/radiation.h"

namespace shipsim::panel {
namespace {

struct Case {
  int mode;
  double ka, a_nd, b_nd;
  const char* b_source;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << (c.mode == 2 ? "heave" : "surge") << " ka " << c.ka << " (A' " << c.a_nd << ", B' " << c.b_nd << " "
      << c.b_source << ")";
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_ka%03d", info.param.mode == 2 ? "heave" : "surge",
                static_cast<int>(std::lround(info.param.ka * 100)));
  return std::string(name);
}

// Hulme (1982) Table 1 (heave) and Table 2 (surge); one surge damping from HAMS where the table is cut.
constexpr Case kCases[] = {
    {2, 0.3, 0.7157, 0.3254, "Hulme"}, {2, 0.5, 0.5861, 0.3391, "Hulme"}, {2, 0.7, 0.4999, 0.3098, "Hulme"},
    {2, 1.0, 0.4284, 0.2484, "Hulme"}, {2, 1.4, 0.3924, 0.1756, "Hulme"}, {2, 2.0, 0.3884, 0.1031, "Hulme"},
    {0, 0.3, 0.5848, 0.0255, "Hulme"}, {0, 0.5, 0.6439, 0.0987, "Hulme"}, {0, 1.0, 0.5740, 0.3535, "Hulme"},
    {0, 1.4, 0.4038, 0.4060, "Hulme"}, {0, 2.0, 0.2493, 0.3412, "HAMS 384 panels (reference 1a) [M]"},
};

class HulmeTest : public ::testing::TestWithParam<Case> {};

TEST_P(HulmeTest, WithinFivePercent) {
  const Case& c = GetParam();
  const Mesh body = MakeHemisphere(1.0, 32, 12);
  RadiationSettings s;
  s.mode = c.mode;
  s.ka = c.ka;
  s.length_m = 1.0;
  s.volume_m3 = 2.0 / 3.0 * std::numbers::pi;  // Hulme's nondimensionalisation: the exact hemisphere volume
  auto r = RunRadiation(body, s);
  ASSERT_TRUE(r.has_value()) << r.error();
  std::printf("%s ka %.2f: A' %.4f (Hulme %.4f, %+.1f %%)  B' %.4f (%s %.4f, %+.1f %%)  N %d+%d\n",
              c.mode == 2 ? "heave" : "surge", c.ka, r->added_mass_nd, c.a_nd,
              100 * (r->added_mass_nd / c.a_nd - 1), r->damping_nd, c.b_source, c.b_nd,
              100 * (r->damping_nd / c.b_nd - 1), r->n_body, r->n_fs);
  EXPECT_NEAR(r->added_mass_nd, c.a_nd, 0.05 * c.a_nd);
  EXPECT_NEAR(r->damping_nd, c.b_nd, 0.05 * c.b_nd);
}

INSTANTIATE_TEST_SUITE_P(Hemisphere, HulmeTest, ::testing::ValuesIn(kCases), CaseName);

}  // namespace
}  // namespace shipsim::panel

namespace shipsim::panel {
namespace {

// The incident-wave path (Airy wave, Froude-Krylov, diffraction) against the Haskind relation: in deep water the
// damping of a body follows from its exciting force, B_jj = omega^3 / (4 pi rho g^3) int |X_j(beta)|^2 dbeta (Newman
// 1977, Marine Hydrodynamics, ch. 6), so for the axisymmetric hemisphere |X_3| = sqrt(2 rho g^3 B_33 / omega^3) and
// |X_1| = sqrt(4 rho g^3 B_11 / omega^3), B from Hulme (1982). The fixed hemisphere in a regular wave must carry that
// force, within the same 5 %.
class HaskindTest : public ::testing::TestWithParam<Case> {};

TEST_P(HaskindTest, ExcitingForceMatchesHulmeDamping) {
  const Case& c = GetParam();
  const Mesh body = MakeHemisphere(1.0, 32, 12);
  RadiationSettings s;
  s.ka = c.ka;
  s.amplitude = 0.01;
  auto r = RunExcitation(body, s, 0.0);
  ASSERT_TRUE(r.has_value()) << r.error();
  const double rho = s.rho_kgpm3, g = s.g_mps2, w = r->omega_radps;
  const double b = c.b_nd * rho * (2.0 / 3.0 * std::numbers::pi) * w;
  const double expected = std::sqrt((c.mode == 2 ? 2.0 : 4.0) * rho * g * g * g * b / (w * w * w));
  const double got = std::abs(r->force(c.mode));
  std::printf("%s ka %.2f: |X| %.1f N/m (Haskind from Hulme's B: %.1f N/m, %+.1f %%), Froude-Krylov alone %.1f N/m\n",
              c.mode == 2 ? "heave" : "surge", c.ka, got, expected, 100 * (got / expected - 1),
              std::abs(r->froude_krylov(c.mode)));
  EXPECT_NEAR(got, expected, 0.05 * expected);
  // head-on along x: no sway, roll or yaw excitation beyond rounding
  EXPECT_LT(std::abs(r->force(1)), 1e-6 * got);
}

constexpr Case kHaskindCases[] = {
    {2, 0.5, 0, 0.3391, "Hulme"}, {2, 1.0, 0, 0.2484, "Hulme"}, {2, 2.0, 0, 0.1031, "Hulme"},
    {0, 0.5, 0, 0.0987, "Hulme"}, {0, 1.0, 0, 0.3535, "Hulme"},
};

INSTANTIATE_TEST_SUITE_P(Hemisphere, HaskindTest, ::testing::ValuesIn(kHaskindCases), CaseName);

}  // namespace
}  // namespace shipsim::panel

// Validation of the mean drift force by direct pressure integration (rt_core/panel/drift.h, the source paper's eq. 9)
// from the time-domain Rankine solution in regular waves (rt_core/panel/wave_response.h), zero speed, deep water:
//  * a fixed vertical circular cylinder of draft 10 radii against the exact drift of a cylinder extending to infinite
//    depth (MacCamy-Fuchs / Havelock), ../shared/reference/panel_method_reference.md 1b(i) [C/M], total and its
//    waterline and velocity-squared parts;
//  * a freely floating hemisphere in head waves (surge and heave free; CG at the centre, m = rho 2/3 pi a^3, C33 =
//    rho g pi a^2) against the table of 1b(ii): drift and surge and heave amplitudes computed with Capytaine 2.0
//    and an exact far-field momentum flux on 1,536 panels [M] (a peer computation, not a literature value), the
//    drift on two levels of refinement and its Richardson estimate;
//  * near field = far field: the same run's drift from the momentum flux through a control surface (far_field.h),
//    also on a fixed Wigley I hull in head seas, a slender ship whose drift is a small difference of large terms.
// Label `slow`: each case assembles and factorises N = 3,000-6,000 and runs 500-2,400 time steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "rt_core/panel/free_decay.h"
#include "rt_core/panel/hydrostatics.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/wave_response.h"
#include "tests/rt_core/cylinder_analytic.h"

namespace shipsim::panel {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81;

double OmegaForKa(double ka, double a) { return std::sqrt(ka * kG / a); }

// Maruo's form of the far field on the contour `wavelengths` out (far_field.h), nullptr if that contour is missing.
const MaruoDrift* MaruoAt(const WaveResponseResult& r, double wavelengths) {
  for (const auto& [d, m] : r.far_field_maruo_contours)
    if (std::abs(d - wavelengths) < 1e-9) return &m;
  return nullptr;
}

void PrintTerms(const WaveResponseResult& r, double scale) {
  for (std::size_t i = 0; i < r.far_field_contours.size(); ++i) {
    const auto& [d, f] = r.far_field_contours[i];
    std::printf("    far field %.1f wavelengths out (ring %d, %.1f points per wavelength): momentum flux fx %+.4f, "
                "Maruo fx %+.4f\n",
                d, f.ring, f.ring_points_per_wavelength, f.fx_n / scale, r.far_field_maruo_contours[i].second.fx_n / scale);
  }
  for (int i = 0; i < DriftTerms::kCount; ++i)
    std::printf("    %-17s fx %+.4f fy %+.4f mz %+.4f\n", DriftTerms::Name(i), r.drift[i](0) / scale,
                r.drift[i](1) / scale, r.drift[i](5) / scale);
}

// ---- fixed deep cylinder ------------------------------------------------------------------------------------------

struct CylinderCase {
  double ka, fx_nd;
};
// panel_method_reference.md 1b(i): F/(rho g A^2 a), exact for infinite draft
// (ka 0.5, 1.5 and 2 pass as well: 0.2842, 0.5977, 0.6202 on 2026-12-18, -0.4 to -1.1 %; left out for the suite's
// time)
constexpr CylinderCase kCylinder[] = {{0.3, 0.07673}, {3.0, 0.63292}};  // ka 1: CylinderDriftSplitTest

class CylinderDriftTest : public ::testing::TestWithParam<CylinderCase> {};

WaveResponseSettings CylinderSettings(double ka) {
  WaveResponseSettings s;
  s.omega_radps = OmegaForKa(ka, 1.0);
  s.direction_rad = 0.0;  // waves travelling to +x
  s.min_domain_m = 6.0;
  return s;
}

Mesh DeepCylinder() { return MakeVerticalCylinder(1.0, 10.0, 32, 20, 4, 1.15); }

// one run per ka, shared by the tests that look at it
const std::expected<WaveResponseResult, std::string>& CylinderRun(double ka) {
  static std::map<double, std::expected<WaveResponseResult, std::string>> runs;
  auto it = runs.find(ka);
  if (it == runs.end()) it = runs.emplace(ka, RunWaveResponse(DeepCylinder(), CylinderSettings(ka))).first;
  return it->second;
}

TEST_P(CylinderDriftTest, NearFieldAgainstExactAndFarField) {
  const CylinderCase& c = GetParam();
  const auto& r = CylinderRun(c.ka);
  ASSERT_TRUE(r.has_value()) << r.error();
  const double scale = kRho * kG * 1.0;  // rho g A^2 a per A^2, a = 1
  const double fx = r->drift.total(0) / scale, far = r->far_field.fx_n / scale;
  std::printf("cylinder ka %.2f: drift fx %.4f (exact %.4f, %+.1f %%), far field %.4f (%+.1f %% of near), "
              "N %d+%d, %.1f s + %.1f s\n",
              c.ka, fx, c.fx_nd, 100 * (fx / c.fx_nd - 1), far, 100 * (far / fx - 1), r->n_body, r->n_fs,
              r->setup_s, r->stepping_s);
  PrintTerms(*r, scale);
  EXPECT_NEAR(fx, c.fx_nd, 0.05 * c.fx_nd);
  // The far field in Maruo's form, a wavelength out (4.6-9 centroids per wavelength on the ring): within 3 % at
  // every ka (measured 2026-12-18: ka 0.3 -0.3 %, 1 +1.8 %, 3 +2.3 %). The momentum flux's incident x disturbance
  // cross term is asserted where the free surface carries the scattered wave well enough (ka 0.5-2, 1.5
  // wavelengths out): at ka 0.3 the scattered wave is weak beside the incident one and the cross term turns the
  // beach's residual reflection into -7 ... -13 % (varying with the contour); at ka 3 the O-grid's 32 columns leave
  // 2.6 centroids per wavelength there. Both are reported (docs/seakeeping.md).
  const MaruoDrift* m = MaruoAt(*r, 1.0);
  ASSERT_NE(m, nullptr);
  std::printf("cylinder ka %.2f: Maruo's far field a wavelength out %.4f (%+.1f %% of near)\n", c.ka,
              m->fx_n / scale, 100 * (m->fx_n / scale / fx - 1));
  EXPECT_NEAR(m->fx_n / scale, fx, 0.03 * std::abs(fx));
  if (c.ka >= 0.5 && c.ka <= 2.0) {
    EXPECT_NEAR(far, fx, 0.03 * std::abs(fx));
  }
  // no side force or yaw moment on the symmetric body
  EXPECT_LT(std::abs(r->drift.total(1)), 1e-3 * std::abs(r->drift.total(0)));
  // a fixed body: the motion terms vanish
  EXPECT_EQ(r->drift.delta_grad.norm(), 0.0);
  EXPECT_EQ(r->drift.pressure_n1.norm(), 0.0);
  EXPECT_EQ(r->drift.hydrostatic_n2.norm(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(ExactCylinder, CylinderDriftTest, ::testing::ValuesIn(kCylinder),
                         [](const auto& info) {
                           return "ka" + std::to_string(static_cast<int>(std::lround(info.param.ka * 100)));
                         });

// The two Pinkster parts apart at ka = 1. The reference's split (1b(i): "waterline" 0.5102, "velocity-squared"
// 0.1547) groups the vertical-velocity half of the velocity-squared term with the waterline term (on an infinite
// wall-sided cylinder |phi_z|^2 = k^2 |phi|^2 integrates to half the waterline term with the opposite sign); the
// pure Pinkster terms are 2 x 0.5102 and 0.1547 - 0.5102 (tests/rt_core/cylinder_analytic.h derives both).
GTEST_TEST(CylinderDriftSplitTest, WaterlineAndVelocitySquaredAtKa1) {
  const auto& r = CylinderRun(1.0);
  ASSERT_TRUE(r.has_value()) << r.error();
  const double scale = kRho * kG;
  const testing::CylinderDriftSplit exact = testing::CylinderDrift(1.0);
  EXPECT_NEAR(exact.psi2, 0.5102, 1e-3);  // the reference's grouping, reproduced
  EXPECT_NEAR(exact.dpsi2, 0.1547, 1e-3);
  const double wl = r->drift.waterline(0) / scale, v2 = r->drift.velocity_squared(0) / scale;
  std::printf("cylinder ka 1 split: waterline %.4f (exact %.4f, %+.1f %%), velocity squared %.4f (exact %.4f, "
              "%+.1f %%); the reference's grouping: %.4f (0.5102) and %.4f (0.1547)\n",
              wl, exact.waterline, 100 * (wl / exact.waterline - 1), v2, exact.velocity_squared,
              100 * (v2 / exact.velocity_squared - 1), wl / 2, v2 + wl / 2);
  EXPECT_NEAR(wl, exact.waterline, 0.05 * std::abs(exact.waterline));
  EXPECT_NEAR(v2, exact.velocity_squared, 0.05 * std::abs(exact.velocity_squared));
  // and the total against the table (0.66493) and the far field (gtest runs each test in its own process here, so
  // the case is not repeated as a CylinderDriftTest)
  const double fx = r->drift.total(0) / scale, far = r->far_field.fx_n / scale;
  std::printf("cylinder ka 1: drift %.4f (exact 0.66493, %+.1f %%), far field %.4f (%+.1f %% of near)\n", fx,
              100 * (fx / 0.66493 - 1), far, 100 * (far / fx - 1));
  PrintTerms(*r, scale);
  EXPECT_NEAR(fx, 0.66493, 0.05 * 0.66493);
  EXPECT_NEAR(far, fx, 0.03 * fx);
  const MaruoDrift* m = MaruoAt(*r, 1.0);
  ASSERT_NE(m, nullptr);
  EXPECT_NEAR(m->fx_n / scale, fx, 0.03 * fx);
}

// ---- freely floating hemisphere -----------------------------------------------------------------------------------

struct HemisphereCase {
  double ka, fx_nd, surge, heave;
  double tolerance;  // 5 % away from the resonance peak, 10 % at it (ka 0.9-1.2)
};
// panel_method_reference.md 1b(ii), 1,536 panels [M]
// (ka 0.6, drift 0.0051, is left out for the suite's time: on 32 x 12 panels at 40 steps per period it gave 0.0041,
// |xi1| -0.4 %, |xi3| -1.1 %)
constexpr HemisphereCase kHemisphere[] = {{0.8, 0.0646, 0.596, 1.480, 0.05},
                                          {1.0, 0.5137, 0.507, 1.885, 0.10},
                                          {1.15, 0.8867, 0.447, 1.506, 0.10},
                                          {2.0, 0.6543, 0.219, 0.167, 0.05}};

// One refinement of body panels and time step together, each 1.5 times finer: 32 x 12 panels at 80 steps per
// period, then 48 x 18 at 120 (the free surface at 20 panels per wavelength, converged for this body: 30 moves the
// drift by -0.4 % at ka 0.8). Both discretisations are about second order here, measured (docs/seakeeping.md, the
// free hemisphere under "Validation"): the drift's change per halving of the step shrinks by 3.7-4.6 at ka 0.8 and
// 1.0, and over 24, 32, 48 and 64 panels around the observed order is 2.3-2.5 at ka 0.8 (3-5 at ka 1.0, nearly
// converged by 48 x 18). So the fine level's discretisation error is estimated by Richardson extrapolation with
// p = 2 (Roache 1998, Verification and Validation in Computational Science and Engineering, ch. 5):
// R = F_fine + (F_fine - F_coarse) / (1.5^2 - 1). Where the true order is higher, p = 2 overstates the correction:
// at ka 0.8 with p = 2.4, R is -3.7 % from the peer instead of -3.0 %, inside the 5 % as well.
struct HemisphereLevel {
  int n_azimuth, n_polar, steps_per_period;
};
constexpr HemisphereLevel kHemisphereCoarse{32, 12, 80}, kHemisphereFine{48, 18, 120};
constexpr double kRefinement = 1.5, kOrder = 2.0;

std::expected<WaveResponseResult, std::string> RunFreeHemisphere(double ka, const HemisphereLevel& level) {
  const double a = 1.0;
  const Mesh body = MakeHemisphere(a, level.n_azimuth, level.n_polar);
  WaveResponseSettings s;
  s.omega_radps = OmegaForKa(ka, a);
  s.direction_rad = 0.0;
  s.min_domain_m = 6.0;
  s.steps_per_period = level.steps_per_period;
  s.free = true;
  const double m = kRho * 2.0 / 3.0 * kPi * a * a * a;
  s.motion.mass = RigidBodyMassMatrix(m, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * (0.4 * m * a * a));
  s.motion.restoring.setZero();
  s.motion.restoring(2, 2) = kRho * kG * kPi * a * a;
  s.motion.free = {true, false, true, false, false, false};
  s.periods = 20;
  s.ramp_periods = 4;
  s.analysis_periods = 6;
  return RunWaveResponse(body, s);
}

class HemisphereDriftTest : public ::testing::TestWithParam<HemisphereCase> {};

TEST_P(HemisphereDriftTest, FreeInHeadWaves) {
  const HemisphereCase& c = GetParam();
  const double scale = kRho * kG * 1.0;  // rho g A^2 a per A^2, a = 1
  const auto coarse = RunFreeHemisphere(c.ka, kHemisphereCoarse);
  ASSERT_TRUE(coarse.has_value()) << coarse.error();
  const auto fine = RunFreeHemisphere(c.ka, kHemisphereFine);
  ASSERT_TRUE(fine.has_value()) << fine.error();
  const double f1 = coarse->drift.total(0) / scale, f2 = fine->drift.total(0) / scale;
  const double correction = (f2 - f1) / (std::pow(kRefinement, kOrder) - 1.0);
  const double extrapolated = f2 + correction;
  const double x1 = std::abs(fine->motion(0)), x3 = std::abs(fine->motion(2));
  std::printf("hemisphere free ka %.2f: drift %.4f (%d x %d, %d steps per period) -> %.4f (%d x %d, %d) -> "
              "extrapolated %.4f; reference %.4f: %+.1f %%, %+.1f %%, extrapolated %+.1f %%\n",
              c.ka, f1, kHemisphereCoarse.n_azimuth, kHemisphereCoarse.n_polar, kHemisphereCoarse.steps_per_period, f2,
              kHemisphereFine.n_azimuth, kHemisphereFine.n_polar, kHemisphereFine.steps_per_period, extrapolated,
              c.fx_nd, 100 * (f1 / c.fx_nd - 1), 100 * (f2 / c.fx_nd - 1), 100 * (extrapolated / c.fx_nd - 1));
  std::printf("hemisphere free ka %.2f: |xi1| %.3f (ref %.3f, %+.1f %%), |xi3| %.3f (ref %.3f, %+.1f %%), N %d+%d\n",
              c.ka, x1, c.surge, 100 * (x1 / c.surge - 1), x3, c.heave, 100 * (x3 / c.heave - 1), fine->n_body,
              fine->n_fs);
  PrintTerms(*fine, scale);
  EXPECT_NEAR(x1, c.surge, c.tolerance * c.surge);
  EXPECT_NEAR(x3, c.heave, c.tolerance * c.heave);
  // The drift, its discretisation error removed, against the peer (itself +1 ... 3 % high on the cylinder,
  // reference 1b(ii)); the correction must be a small one, or the extrapolation would be doing the work.
  EXPECT_NEAR(extrapolated, c.fx_nd, c.tolerance * c.fx_nd);
  EXPECT_LT(std::abs(correction), 0.05 * std::abs(f2));
  // Near field = far field on the fine level: Maruo's form half a wavelength out (12 centroids per wavelength on
  // the ring of 48 columns), the scattered and radiated waves' own momentum and energy, insensitive to the free
  // surface's phase error against the incident wave. The momentum flux with its incident x disturbance cross term
  // is reported: below ka 1 the drift is a near-cancellation (at ka 0.8 the waterline term 0.18 against -0.05 and
  // -0.06 of the velocity-squared and delta-grad terms), and the cross term's phase error is larger than the drift.
  const MaruoDrift* mf = MaruoAt(*fine, 0.5);
  ASSERT_NE(mf, nullptr);
  EXPECT_EQ(mf->dissipated_power_w, 0.0);  // no extra damping on this body
  const double maruo = mf->fx_n / scale, far = fine->far_field.fx_n / scale;
  std::printf("hemisphere free ka %.2f: Maruo's far field half a wavelength out %.4f (%+.1f %% of near), momentum "
              "flux 1.5 wavelengths out %.4f (%+.1f %%)\n",
              c.ka, maruo, 100 * (maruo / f2 - 1), far, 100 * (far / f2 - 1));
  EXPECT_NEAR(maruo, f2, 0.03 * std::abs(f2));
}

INSTANTIATE_TEST_SUITE_P(CapytaineFarField, HemisphereDriftTest, ::testing::ValuesIn(kHemisphere),
                         [](const auto& info) {
                           return "ka" + std::to_string(static_cast<int>(std::lround(info.param.ka * 100)));
                         });

// ---- Wigley I hulls at ship scale: head seas, held and free, and radiation alone ------------------------------

// The Wigley cases' ship scale and sea: L = 175 m, L/B 10, B/T 1.6, lambda = L in head seas, the free surface 3
// wavelengths out (1.5 of beach), the far field's contour half a wavelength out.
constexpr double kShipL = 175.0, kShipB = kShipL / 10, kShipT = kShipL / 16, kShipK = 2 * kPi / kShipL;

WaveResponseSettings ShipScaleHeadSeas() {
  WaveResponseSettings s;
  s.omega_radps = std::sqrt(kG * kShipK);
  s.direction_rad = kPi;
  s.min_domain_m = 1.2 * kShipL;
  s.domain_wavelengths = 3.0;
  s.beach_wavelengths = 1.5;
  s.far_field_wavelengths = 0.5;
  return s;
}

Mesh ShipScaleWigley() {
  WigleyForm form;  // Wigley I
  form.length_m = kShipL;
  form.beam_m = kShipB;
  form.draft_m = kShipT;
  return MakeWigley(form, 40, 8);
}

// Maruo's form on every contour within 3 % of the near field's sigma_X (sf: rho g B^2 / L)
void ExpectMaruoEqualsNear(const WaveResponseResult& r, double sf, double near, const char* label) {
  ASSERT_GE(r.far_field_maruo_contours.size(), 2u);
  for (const auto& [d, m] : r.far_field_maruo_contours) {
    const double maruo = -m.fx_n / sf;
    std::printf("%s: Maruo %.1f wavelengths out sigma_X %.4f (%+.1f %% of near)\n", label, d, maruo,
                100 * (maruo / near - 1));
    EXPECT_NEAR(maruo, near, 0.03 * near) << d << " wavelengths out";
  }
}

// A slender ship held fixed in head seas, lambda/L 1, where the drift is the small difference of the bow's waterline
// and velocity-squared shares (1.14 and -0.41 in sigma_X): near field = far field (Maruo's form on every contour) within
// the 3 %. Wigley I (panel_method_reference.md 1c: c = (0.2, 0, 1), wall-sided at the waterline, pointed
// ends) at ship scale, L = 175 m, L/B 10, B/T 1.6, 40 x 8 panels a side. The free surface needs 30 panels per
// wavelength and 60 steps per period for it (measured 2026-12-23, sigma_X, near / Maruo 0.5, 1, 1.5 lambda out):
//   40 x 8, 20 per lambda, 40 steps: 0.735 / 0.708 0.706 0.705 (-3.7 %)     80 x 16, 20, 40: 0.737 / 0.713 0.709
//   40 x 8, 30, 60 (this test):      0.733 / 0.719 0.718 0.715 (-1.8 ... -2.3 %)
//   60 x 12, 30, 60: 0.731 / 0.720 0.717 0.714                              80 x 16, 30, 60: 0.730 / 0.721 0.717 0.714
// The momentum flux (1.01-1.29 here) carries the free surface's phase error in its cross term (docs/seakeeping.md):
// reported. The S-175 in the same case keeps a 5-8 % gap (panel_s175_drift_test.cc).
GTEST_TEST(WigleyDriftTest, FixedInHeadSeasNearFieldEqualsFarField) {
  WaveResponseSettings s = ShipScaleHeadSeas();
  s.panels_per_wavelength = 30;
  s.steps_per_period = 60;
  auto r = RunWaveResponse(ShipScaleWigley(), s);
  ASSERT_TRUE(r.has_value()) << r.error();
  const double sf = kRho * kG * kShipB * kShipB / kShipL;
  const double near = -r->drift.total(0) / sf;
  std::printf("Wigley I fixed, head seas, lambda/L 1: sigma_X near %.4f; N %d+%d\n", near, r->n_body, r->n_fs);
  PrintTerms(*r, sf);
  EXPECT_GT(near, 0.0);  // added resistance
  ExpectMaruoEqualsNear(*r, sf, near, "Wigley I");
}

// The same hull free in surge, heave and pitch: the motion terms of eq. (9) (hydrostatic_n1, pressure_n1, delta_grad
// and the relative elevation in the waterline term) on a slender ship, where they are as large as the drift itself
// (measured 2026-12-24, sigma_X: waterline +1.05, hydrostatic_n1 -0.83, pressure_n1 +0.57, delta_grad -0.21,
// velocity squared -0.06, total 0.53). Mass rho V of the mesh with its centre on the waterplane above the centre of
// buoyancy, k_yy = L/4, restoring from the mesh hydrostatics. On this hull without flat end faces near and far field
// agree within 1.0 % at 20 free-surface panels per wavelength (-1.0, +0.3, +0.2 % on the three contours); the
// S-175's flat end faces are what this hull does not have (docs/seakeeping.md, "Flat end faces in motion").
GTEST_TEST(WigleyDriftTest, FreeInHeadSeasNearFieldEqualsFarField) {
  const Mesh body = ShipScaleWigley();
  WaveResponseSettings s = ShipScaleHeadSeas();
  s.steps_per_period = 80;
  const Hydrostatics h = ComputeHydrostatics(body, kRho, kG, 0.0);
  const double m = kRho * h.volume_m3;
  const Eigen::Vector3d r_g(h.centre_of_buoyancy_m.x(), 0.0, 0.0);
  const Eigen::Vector3d k_gyr(0.35 * kShipB, 0.25 * kShipL, 0.25 * kShipL);
  s.free = true;
  s.motion.mass = RigidBodyMassMatrix(m, r_g, m * k_gyr.cwiseProduct(k_gyr).asDiagonal().toDenseMatrix());
  s.motion.restoring = RestoringMatrix(h);
  s.motion.free = {true, false, true, false, true, false};
  s.periods = 18;
  s.ramp_periods = 4;
  s.analysis_periods = 6;
  auto r = RunWaveResponse(body, s);
  ASSERT_TRUE(r.has_value()) << r.error();
  const double sf = kRho * kG * kShipB * kShipB / kShipL;
  const double near = -r->drift.total(0) / sf;
  std::printf("Wigley I free, head seas, lambda/L 1: sigma_X near %.4f; |xi1| %.3f, |xi3| %.3f, |xi5|/k %.3f; "
              "N %d+%d\n",
              near, std::abs(r->motion(0)), std::abs(r->motion(2)), std::abs(r->motion(4)) / kShipK, r->n_body,
              r->n_fs);
  PrintTerms(*r, sf);
  EXPECT_GT(near, 0.0);
  // the motion terms are not small here: without them the sum would be another number
  EXPECT_GT(std::abs(r->drift.delta_grad(0) / sf), 0.25 * near);
  EXPECT_GT(std::abs(r->motion(4)) / kShipK, 0.3);  // it pitches
  ExpectMaruoEqualsNear(*r, sf, near, "Wigley I free");
}

// Radiation alone (WaveResponseSettings::radiation_mode): a hull pitching in calm water, so the far field is the
// radiated waves' own momentum flux, without the incident x disturbance cross term, and the near field's motion
// terms are checked on their own. The hull is Wigley I made fore-aft asymmetric (half-breadth x (1 + 0.4 xi),
// pointed ends, through the offsets mesher), so its radiation drift is not zero by symmetry. Measured 2026-12-24,
// per (k xi_5a)^2 in sigma_X: near -0.406, momentum flux -0.411 half a wavelength out (-0.423 a wavelength out,
// where the coarser outer rings carry it less well). The S-175 fails the same check (near 0.430 against 0.465,
// docs/seakeeping.md, "Flat end faces in motion, and the free S-175's head-sea gap"): reported there.
GTEST_TEST(RadiationDriftTest, AsymmetricWigleyPitchingNearFieldEqualsMomentumFlux) {
  const double L = kShipL, B = kShipB, T = kShipT;
  HullOffsets off;
  off.name = "asymmetric Wigley";
  off.lpp_m = L;
  for (int i = 0; i <= 60; ++i) {
    const double xi = -1.0 + 2.0 * i / 60.0;
    HullOffsets::Section sec;
    sec.x_m = xi * L / 2;
    sec.id = i + 1;
    for (int j = 0; j <= 20; ++j) {  // from the keel up; wall-sided above the waterline
      const double zeta = 1.0 - j / 20.0;
      sec.points.emplace_back(std::max(B / 2 * (1 - xi * xi) * (1 - zeta * zeta) * (1 + 0.4 * xi), 0.0),
                              T * (1 - zeta));
    }
    sec.points.emplace_back(sec.points.back().x(), 1.3 * T);
    off.sections.push_back(sec);
  }
  const Mesh body = MakeShipHull(off, T, 40, 8);
  WaveResponseSettings s = ShipScaleHeadSeas();  // the wave's frequency and domain; radiation alone: no wave
  s.steps_per_period = 60;
  s.radiation_mode = 4;
  s.radiation_amplitude = 0.01;
  auto r = RunWaveResponse(body, s);
  ASSERT_TRUE(r.has_value()) << r.error();
  const double sf = kRho * kG * B * B / L / (kShipK * kShipK);  // per (k xi_5a)^2
  const double near = r->drift.total(0) / sf;
  std::printf("asymmetric Wigley pitching, lambda/L 1: near field %.4f per (k xi5a)^2 in sigma_X units\n", near);
  PrintTerms(*r, sf);
  EXPECT_NE(r->drift.hydrostatic_n1(0), 0.0);  // the motion terms are there
  EXPECT_GT(std::abs(near), 0.1);              // not zero by symmetry
  EXPECT_EQ(r->far_field_maruo.ring, -1);      // no incident wave: no Maruo form
  ASSERT_FALSE(r->far_field_contours.empty());
  const FarFieldDrift& half = r->far_field_contours.front().second;
  ASSERT_NEAR(r->far_field_contours.front().first, 0.5, 1e-9);
  std::printf("asymmetric Wigley pitching: momentum flux half a wavelength out %.4f (%+.1f %% of near)\n",
              half.fx_n / sf, 100 * (half.fx_n / sf / near - 1));
  EXPECT_NEAR(half.fx_n / sf, near, 0.03 * std::abs(near));
}

}  // namespace
}  // namespace shipsim::panel

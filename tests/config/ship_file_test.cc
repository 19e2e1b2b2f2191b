// Ship files: the shipped S-175 converts to SI, and every validation rule reports file, line and dotted key.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <variant>

#include "config/config.h"
#include "tests/config/test_util.h"
#include "tests/support/source_dir.h"

namespace shipsim::config {
namespace {

using testing::Fixture;
using testing::HasDiagnostic;
using testing::IsSingleDiagnostic;
using testing::LineOf;
using testing::Replace;
using testing::TempDir;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(ShipFile, S175LoadsInSi) {
  const auto ship = LoadShipFile(shipsim_test::SourcePath("config/ships/s175.yaml"));
  ASSERT_TRUE(ship.has_value()) << testing::Dump(ship.error());
  EXPECT_EQ(ship->name, "S-175 container ship, condition A (T 9.5 m even keel)");
  EXPECT_DOUBLE_EQ(ship->env.rho_kgpm3, 1025.0);
  EXPECT_DOUBLE_EQ(ship->env.g_mps2, 9.81);
  const Particulars& p = ship->particulars;
  EXPECT_DOUBLE_EQ(p.lpp_m, 175.0);
  EXPECT_DOUBLE_EQ(p.breadth_m, 25.4);
  EXPECT_DOUBLE_EQ(p.draft_m, 9.5);
  EXPECT_DOUBLE_EQ(p.displacement_m3, 24009.4);
  EXPECT_DOUBLE_EQ(p.mass_kg, 2.461e7);  // 24610 t, given with a per-value source
  EXPECT_DOUBLE_EQ(p.x_g_m, -2.547);
  EXPECT_NEAR(p.z_g_m, 9.5 - 9.55, 1e-12);  // KG above base -> z below the waterline
  EXPECT_DOUBLE_EQ(p.gm_m, 0.996);
  EXPECT_DOUBLE_EQ(p.k_xx_m, 8.331);
  EXPECT_DOUBLE_EQ(p.k_zz_m, 42.0);
  EXPECT_NEAR(ship->steering.max_angle_rad, 35 * kDeg, 1e-15);
  EXPECT_NEAR(ship->steering.max_rate_radps, 2.32 * kDeg, 1e-15);
  EXPECT_NEAR(ship->engine.max_rps, 160.0 / 60.0, 1e-12);
  EXPECT_NEAR(ship->engine.max_rps, 2.6667, 1e-4);
  EXPECT_DOUBLE_EQ(ship->engine.time_constant_s, 18.83);
  EXPECT_DOUBLE_EQ(ship->engine.inverse_rps_coefficient, 5.65);
  EXPECT_DOUBLE_EQ(ship->engine.inverse_rps_threshold_rps, 0.3);

  ASSERT_TRUE(std::holds_alternative<MmgHull>(ship->hull));
  const auto& h = std::get<MmgHull>(ship->hull);
  EXPECT_DOUBLE_EQ(h.m_x_nd, 0.004384);
  EXPECT_DOUBLE_EQ(h.j_z_nd, 0.007718);
  EXPECT_DOUBLE_EQ(h.r0_nd, 0.007785);
  EXPECT_DOUBLE_EQ(h.x_vvvv, 0.0);
  EXPECT_DOUBLE_EQ(h.y_v, -0.28677);   // Kijima et al. (1990) estimate (tools/scripts/s175_coefficients.py)
  EXPECT_DOUBLE_EQ(h.n_rrr, -0.07071);
  EXPECT_DOUBLE_EQ(h.prop_diameter_m, 6.507);
  EXPECT_DOUBLE_EQ(h.t_p, 0.175);
  EXPECT_DOUBLE_EQ(h.w_p0, 0.184);
  EXPECT_DOUBLE_EQ(h.k_t[0], 0.32940);  // Wageningen B-series P/D 0.73 quadratic fit
  EXPECT_DOUBLE_EQ(h.k_t[1], -0.28780);
  EXPECT_DOUBLE_EQ(h.k_t[2], -0.17059);
  EXPECT_DOUBLE_EQ(h.k_q[0], 0.036923);
  EXPECT_DOUBLE_EQ(h.k_q[2], -0.020708);
  EXPECT_DOUBLE_EQ(ship->steering.time_constant_s, 0.0);  // no steering lag key: pure rate limit
  EXPECT_DOUBLE_EQ(h.x_p_nd, -0.526);
  EXPECT_EQ(h.wake_model, MmgHull::WakeModel::kSonNomoto1981);
  EXPECT_DOUBLE_EQ(h.wake_tau, 1.09);
  EXPECT_DOUBLE_EQ(h.rudder_area_m2, 32.46);
  EXPECT_DOUBLE_EQ(h.rudder_span_m, 7.707);
  EXPECT_DOUBLE_EQ(h.f_alpha, 2.7495);
  EXPECT_DOUBLE_EQ(h.t_r, 0.29);
  EXPECT_DOUBLE_EQ(h.x_h_nd, -0.48);
  EXPECT_DOUBLE_EQ(h.x_r_nd, -0.5);
  EXPECT_DOUBLE_EQ(h.l_r_nd, -1.7727);
  EXPECT_DOUBLE_EQ(h.gamma_r_neg, 0.088);
  EXPECT_TRUE(h.has_roll);
  EXPECT_DOUBLE_EQ(h.j_xx_kgm2, 3.2997e8);
  EXPECT_DOUBLE_EQ(h.roll_damping_ratio, 0.016);
  EXPECT_DOUBLE_EQ(h.roll_viscous_damping_ratio, 0.0156);
  EXPECT_DOUBLE_EQ(h.z_h_m, 4.515);
  EXPECT_DOUBLE_EQ(h.z_r_m, 5.725);
  EXPECT_DOUBLE_EQ(h.z_added_mass_m, 5.4275);
  EXPECT_EQ(h.rudder_inflow, MmgHull::RudderInflowModel::kSonNomoto1981);
}

TEST(ShipFile, SonNomotoFixtureLoads) {
  const auto ship = LoadShipFile(shipsim_test::SourcePath("tests/testdata/config/son_nomoto_ship.yaml"));
  ASSERT_TRUE(ship.has_value()) << testing::Dump(ship.error());
  ASSERT_TRUE(std::holds_alternative<SonNomotoHull>(ship->hull));
  const auto& h = std::get<SonNomotoHull>(ship->hull);
  EXPECT_DOUBLE_EQ(h.m, 0.00792);
  EXPECT_DOUBLE_EQ(h.l_y, 0.0313);
  EXPECT_DOUBLE_EQ(h.x_uu, -0.0004226);
  // arrays in the order v, r, p, phi, vvv, rrr, vvr, vrr, vvphi, vphiphi, rrphi, rphiphi
  EXPECT_DOUBLE_EQ(h.y[0], -0.0116);
  EXPECT_DOUBLE_EQ(h.y[11], -0.001368);
  EXPECT_DOUBLE_EQ(h.k[2], -0.0000075);
  EXPECT_DOUBLE_EQ(h.k[8], -0.0012012);
  EXPECT_DOUBLE_EQ(h.n[1], -0.00222);
  EXPECT_DOUBLE_EQ(h.n[10], -0.0038592);
  EXPECT_DOUBLE_EQ(h.k_t0, 0.527);
  EXPECT_DOUBLE_EQ(h.k_t1, -0.455);
  EXPECT_DOUBLE_EQ(h.thrust_deduction, 0.175);
  EXPECT_DOUBLE_EQ(h.prop_diameter_m, 6.533);
  EXPECT_DOUBLE_EQ(h.rudder_area_m2, 33.0376);
  EXPECT_TRUE(h.inflow_fix_2022);
  // mass absent: rho * displacement
  EXPECT_DOUBLE_EQ(ship->particulars.mass_kg, 1025.0 * 21222.0);
  EXPECT_DOUBLE_EQ(ship->engine.inverse_rps_coefficient, 0.0);
}

// Edits one line of the MMG fixture (a frozen copy of s175.yaml), writes it and loads it.
class ShipFileRule : public ::testing::Test {
 protected:
  ShipFileRule() : base_(Fixture("mmg_ship.yaml")) {}

  // Loads `text`; the load must fail.
  Diagnostics Fail(const std::string& text) {
    path_ = dir_.Write("ship.yaml", text);
    const auto r = LoadShipFile(path_);
    EXPECT_FALSE(r.has_value()) << "loaded although it should not";
    return r ? Diagnostics{} : r.error();
  }
  // Loads `text`; the load must succeed.
  ShipParams Load(const std::string& text) {
    path_ = dir_.Write("ship.yaml", text);
    const auto r = LoadShipFile(path_);
    EXPECT_TRUE(r.has_value()) << testing::Dump(r.error());
    return r.value_or(ShipParams{});
  }
  // Replaces `from` by `to`, loads, and expects exactly one diagnostic on the line of `to` (or of `at`).
  void ExpectOne(std::string_view from, std::string_view to, const std::string& key, std::string_view message,
                 std::string_view at = {}) {
    const std::string text = Replace(base_, from, to);
    const int line = LineOf(text, at.empty() ? to : at);
    EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, line, key, message));
  }

  TempDir dir_;
  std::string base_;
  std::string path_;
};

TEST_F(ShipFileRule, FixtureIsValid) { Load(base_); }

TEST_F(ShipFileRule, UnknownKey) {
  ExpectOne("  breadth: 25.4 m\n", "  breadth: 25.4 m\n  bredth: 25.4 m\n", "particulars.bredth",
            "unknown key 'bredth'; did you mean 'breadth'?", "bredth");
}

TEST_F(ShipFileRule, UnknownKeyListsTheAcceptedKeys) {
  ExpectOne("  max_rate: 2.32 deg/s\n", "  max_rate: 2.32 deg/s\n  hydraulics: 2\n", "steering.hydraulics",
            "expected one of: source, max_angle, max_rate", "hydraulics");
}

TEST_F(ShipFileRule, UnknownTopLevelSection) {
  const std::string text = base_ + "seakeeping:\n  source: x\n";
  EXPECT_TRUE(
      IsSingleDiagnostic(Fail(text), path_, LineOf(text, "seakeeping:"), "seakeeping", "unknown key 'seakeeping'"));
}

TEST_F(ShipFileRule, DuplicateKey) {
  ExpectOne("  draft: 9.5 m\n", "  draft: 9.5 m\n  draft: 9.6 m\n", "particulars.draft", "duplicate key 'draft'",
            "draft: 9.6 m");
}

TEST_F(ShipFileRule, MissingKeyIsReportedOnTheSectionLine) {
  const std::string text = Replace(base_, "  breadth: 25.4 m\n", "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "particulars:"), "particulars.breadth",
                                 "missing required key 'breadth' (a length such as '175 m')"));
}

TEST_F(ShipFileRule, MissingSectionIsReportedForTheFile) {
  const std::string steering = base_.substr(base_.find("steering:"), base_.find("engine:") - base_.find("steering:"));
  const std::string text = Replace(base_, steering, "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, 0, "steering", "missing required key 'steering'"));
}

TEST_F(ShipFileRule, MissingUnit) {
  ExpectOne("lpp: 175.0 m", "lpp: 175.0", "particulars.lpp", "missing unit, expected a length such as '175 m'");
}

TEST_F(ShipFileRule, UnitOfTheWrongDimension) {
  ExpectOne("lpp: 175.0 m", "lpp: 175.0 kg", "particulars.lpp",
            "'kg' is a mass unit, expected a length such as '175 m'; accepted units: m, cm, mm, km");
}

TEST_F(ShipFileRule, UnknownUnit) {
  ExpectOne("max_rate: 160 rpm", "max_rate: 160 rpmm", "engine.max_rate",
            "unknown unit 'rpmm', expected a propeller rate such as '160 rpm'; accepted units: rps, rpm");
}

TEST_F(ShipFileRule, UnitOnADimensionlessCoefficient) {
  ExpectOne("t_p: 0.175", "t_p: 0.175 m", "mmg.propeller.t_p",
            "dimensionless coefficient: expected a plain number without unit, got '0.175 m'");
}

TEST_F(ShipFileRule, UnitsConvertToSi) {
  std::string text = Replace(base_, "lpp: 175.0 m", "lpp: 0.175 km");
  text = Replace(text, "breadth: 25.4 m", "breadth: 2540 cm");
  text = Replace(text, "max_angle: 35 deg", "max_angle: 0.5 rad");
  text = Replace(text, "max_rate: 2.32 deg/s", "max_rate: 0.04 rad/s");
  text = Replace(text, "time_constant: 18.83 s", "time_constant: 0.5 min");
  text = Replace(text, "inverse_rps_threshold: 0.3 rps", "inverse_rps_threshold: 18 rpm");
  text = Replace(text, "j_xx: {value: 3.2997e8 kg*m^2", "j_xx: {value: 3.2997e5 t m^2");
  const ShipParams ship = Load(text);
  EXPECT_DOUBLE_EQ(ship.particulars.lpp_m, 175.0);
  EXPECT_DOUBLE_EQ(ship.particulars.breadth_m, 25.4);
  EXPECT_DOUBLE_EQ(ship.steering.max_angle_rad, 0.5);
  EXPECT_DOUBLE_EQ(ship.steering.max_rate_radps, 0.04);
  EXPECT_DOUBLE_EQ(ship.engine.time_constant_s, 30.0);
  EXPECT_DOUBLE_EQ(ship.engine.inverse_rps_threshold_rps, 0.3);
  EXPECT_DOUBLE_EQ(std::get<MmgHull>(ship.hull).j_xx_kgm2, 3.2997e8);
}

TEST_F(ShipFileRule, WrongYamlTypeForAQuantity) {
  ExpectOne("draft: 9.5 m", "draft: [9.5, m]", "particulars.draft",
            "expected a length such as '175 m', got a sequence");
}

TEST_F(ShipFileRule, WrongYamlTypeForASection) {
  ExpectOne("ship:\n  name: S-175 container ship, condition A (T 9.5 m even keel)\n  model: mmg\n",
            "ship: [s175, mmg]\n", "ship", "'ship' must be a map of keys, got a sequence");
}

TEST_F(ShipFileRule, NotANumber) {
  ExpectOne("y_v: -0.213684", "y_v: minus0.2", "mmg.hull.y_v", "expected a plain number, got 'minus0.2'");
}

TEST_F(ShipFileRule, QuotedNumberIsAString) {
  ExpectOne("y_v: -0.213684", "y_v: \"-0.213684\"", "mmg.hull.y_v",
            "expected a plain number, got the quoted string \"-0.213684\"");
}

TEST_F(ShipFileRule, NanCoefficient) {
  ExpectOne("y_v: -0.213684", "y_v: .nan", "mmg.hull.y_v", "must be a finite number (got '.nan')");
}

TEST_F(ShipFileRule, InfiniteQuantity) {
  ExpectOne("kzz: 42.0 m", "kzz: .inf m", "particulars.kzz", "must be a finite number (got '.inf m')");
}

TEST_F(ShipFileRule, NanQuantity) {
  ExpectOne("kxx: 8.331 m", "kxx: nan m", "particulars.kxx", "must be a finite number (got 'nan m')");
}

TEST_F(ShipFileRule, MissingValue) {
  ExpectOne("gm: 0.996 m", "gm:", "particulars.gm", "missing value, expected a length such as '175 m'");
}

TEST_F(ShipFileRule, NonPositiveMass) {
  ExpectOne("mass: {value: 24610 t,", "mass: {value: 0 t,", "particulars.mass", "must be > 0 (got '0 t')");
}

TEST_F(ShipFileRule, NonPositiveLpp) {
  ExpectOne("lpp: 175.0 m", "lpp: -175.0 m", "particulars.lpp", "must be > 0 (got '-175.0 m')");
}

TEST_F(ShipFileRule, NonPositiveDensity) {
  ExpectOne("water_density: 1025 kg/m^3", "water_density: 0 kg/m^3", "environment.water_density", "must be > 0");
}

TEST_F(ShipFileRule, RudderLimitAbove90Deg) {
  ExpectOne("max_angle: 35 deg", "max_angle: 95 deg", "steering.max_angle", "must be in (0, 90] deg (got '95 deg')");
}

TEST_F(ShipFileRule, RudderLimitZero) {
  ExpectOne("max_angle: 35 deg", "max_angle: 0 deg", "steering.max_angle", "must be in (0, 90] deg (got '0 deg')");
}

TEST_F(ShipFileRule, RudderLimitOf90DegIsAccepted) {
  const ShipParams ship = Load(Replace(base_, "max_angle: 35 deg", "max_angle: 90 deg"));
  EXPECT_DOUBLE_EQ(ship.steering.max_angle_rad, std::numbers::pi / 2);
}

TEST_F(ShipFileRule, SteeringRateZero) {
  ExpectOne("max_rate: 2.32 deg/s", "max_rate: 0 deg/s", "steering.max_rate", "must be > 0");
}

TEST_F(ShipFileRule, SteeringTimeConstantIsOptional) {
  EXPECT_DOUBLE_EQ(Load(base_).steering.time_constant_s, 0.0);
  const ShipParams ship = Load(Replace(base_, "max_rate: 2.32 deg/s", "max_rate: 2.32 deg/s\n  time_constant: 1.5 s"));
  EXPECT_DOUBLE_EQ(ship.steering.time_constant_s, 1.5);
  const ShipParams ms = Load(Replace(base_, "max_rate: 2.32 deg/s", "max_rate: 2.32 deg/s\n  time_constant: 0.01 min"));
  EXPECT_DOUBLE_EQ(ms.steering.time_constant_s, 0.6);
}

TEST_F(ShipFileRule, SteeringTimeConstantNegative) {
  ExpectOne("max_rate: 2.32 deg/s", "max_rate: 2.32 deg/s\n  time_constant: -1 s", "steering.time_constant",
            "must be >= 0", "time_constant: -1 s");
}

TEST_F(ShipFileRule, SteeringTimeConstantNeedsATimeUnit) {
  ExpectOne("max_rate: 2.32 deg/s", "max_rate: 2.32 deg/s\n  time_constant: 1 m", "steering.time_constant",
            "'m' is a length unit, expected a time", "time_constant: 1 m");
  ExpectOne("max_rate: 2.32 deg/s", "max_rate: 2.32 deg/s\n  time_constant: 1", "steering.time_constant",
            "missing unit, expected a time", "time_constant: 1");
}

TEST_F(ShipFileRule, TorqueCurveIsOptionalAndNeedsThreeNumbers) {
  EXPECT_EQ(std::get<MmgHull>(Load(base_).hull).k_q[0], 0.0);
  const ShipParams ship = Load(Replace(base_, "k_t: [0.527, -0.455, 0.0]",
                                       "k_t: [0.527, -0.455, 0.0]\n    k_q: [0.0369, -0.0241, -0.0207]"));
  EXPECT_DOUBLE_EQ(std::get<MmgHull>(ship.hull).k_q[1], -0.0241);
  ExpectOne("k_t: [0.527, -0.455, 0.0]", "k_t: [0.527, -0.455, 0.0]\n    k_q: [0.0369, -0.0241]",
            "mmg.propeller.k_q", "expected exactly 3 numbers [q0, q1, q2], got 2", "k_q: [0.0369, -0.0241]");
}

TEST_F(ShipFileRule, ViscousRollDampingIsOptionalAndNonNegative) {
  EXPECT_EQ(std::get<MmgHull>(Load(base_).hull).roll_viscous_damping_ratio, 0.0);
  const std::string line = "    viscous_damping_ratio: {value: 0.0156, source: \"Ikeda (test)\"}\n";
  const size_t at = base_.find("    z_h:");
  ASSERT_NE(at, std::string::npos);
  const ShipParams ship = Load(base_.substr(0, at) + line + base_.substr(at));
  EXPECT_DOUBLE_EQ(std::get<MmgHull>(ship.hull).roll_viscous_damping_ratio, 0.0156);
  const std::string bad = base_.substr(0, at) + "    viscous_damping_ratio: -0.01\n" + base_.substr(at);
  EXPECT_TRUE(IsSingleDiagnostic(Fail(bad), path_, LineOf(bad, "viscous_damping_ratio: -0.01"),
                                 "mmg.roll.viscous_damping_ratio", "must be >= 0"));
}

TEST_F(ShipFileRule, EngineRateZero) {
  ExpectOne("max_rate: 160 rpm", "max_rate: 0 rpm", "engine.max_rate", "must be > 0");
}

TEST_F(ShipFileRule, WakeFractionOutOfRange) {
  ExpectOne("w_p0: 0.184", "w_p0: 1.0", "mmg.propeller.w_p0", "must be in [0, 1) (got '1.0')");
}

TEST_F(ShipFileRule, ThrustDeductionNegative) {
  ExpectOne("t_p: 0.175", "t_p: -0.1", "mmg.propeller.t_p", "must be in [0, 1)");
}

TEST_F(ShipFileRule, NegativeRollDamping) {
  ExpectOne("damping_ratio: {value: 0.0160,", "damping_ratio: {value: -0.0160,", "mmg.roll.damping_ratio",
            "must be >= 0");
}

TEST_F(ShipFileRule, CentreOfGravityOutsideTheShip) {
  ExpectOne("lcg: -2.547 m", "lcg: -100 m", "particulars.lcg", "puts G outside the ship");
}

TEST_F(ShipFileRule, DisplacementLargerThanTheBox) {
  ExpectOne("displacement: 24009.4 m^3", "displacement: 50000 m^3", "particulars.displacement", "block coefficient");
}

TEST_F(ShipFileRule, NegativeGmWithRoll) {
  ExpectOne("gm: 0.996 m", "gm: -0.5 m", "particulars.gm", "must be > 0 when roll is modelled");
}

TEST_F(ShipFileRule, RollSectionIsOptional) {
  const size_t begin = base_.find("  roll:");
  const std::string text = base_.substr(0, begin) + base_.substr(base_.find("steering:") - 1);
  // Without roll the model is 3-DOF, and a non-positive GM no longer matters.
  const ShipParams ship = Load(Replace(text, "gm: 0.996 m", "gm: -0.5 m"));
  EXPECT_FALSE(std::get<MmgHull>(ship.hull).has_roll);
}

TEST_F(ShipFileRule, MassDefaultsToRhoTimesDisplacement) {
  const std::string mass_line = base_.substr(base_.find("  mass:"), base_.find("  lcg:") - base_.find("  mass:"));
  const ShipParams ship = Load(Replace(base_, mass_line, ""));
  EXPECT_DOUBLE_EQ(ship.particulars.mass_kg, 1025.0 * 24009.4);
}

TEST_F(ShipFileRule, MissingSource) {
  const std::string text =
      Replace(base_, "    source: \"S1 container.m roll terms [V], transcribed [C]; docs/ship_data.md\"\n", "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "  roll:"), "mmg.roll.source",
                                 "missing required key 'source'"));
}

TEST_F(ShipFileRule, EmptySource) {
  ExpectOne(
      "source: \"SOLAS II-1 reg. 29.3.2: 35 deg one side to 30 deg the other in 28 s (65 deg / 28 s = 2.32 deg/s)\"",
      "source: \"\"", "steering.source", "must be a non-empty string");
}

TEST_F(ShipFileRule, PerValueSourceMapNeedsASource) {
  ExpectOne("x_vvvv: {value: 0.0, source: \"no v'^4 term in S1\"}", "x_vvvv: {value: 0.0}", "mmg.hull.x_vvvv.source",
            "needs a non-empty source");
}

TEST_F(ShipFileRule, PerValueSourceMapUnknownKey) {
  ExpectOne("x_vvvv: {value: 0.0, source: \"no v'^4 term in S1\"}", "x_vvvv: {value: 0.0, source: x, note: y}",
            "mmg.hull.x_vvvv.note", "unknown key 'note' in a per-value source map");
}

TEST_F(ShipFileRule, PerValueSourceMapOnPlainNumber) {
  const ShipParams ship = Load(Replace(base_, "y_v: -0.213684", "y_v: {value: -0.3, source: \"test\"}"));
  EXPECT_DOUBLE_EQ(std::get<MmgHull>(ship.hull).y_v, -0.3);
}

TEST_F(ShipFileRule, PerValueSourceMapOnSeveralLines) {
  const std::string text = Replace(base_, "  kzz: 42.0 m\n", "  kzz:\n    source: \"test\"\n    value: 42.0\n");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "value: 42.0"), "particulars.kzz", "missing unit"));
}

TEST_F(ShipFileRule, BadModelEnum) {
  ExpectOne("model: mmg", "model: mmgx", "ship.model", "unknown value 'mmgx', expected one of: mmg, son_nomoto");
}

TEST_F(ShipFileRule, BadWakeModelEnum) {
  ExpectOne("model: son_nomoto_1981", "model: son_nomoto_1982", "mmg.propeller.wake.model",
            "expected one of: yasukawa_2015, son_nomoto_1981");
}

TEST_F(ShipFileRule, YasukawaWakeModel) {
  const std::string text = Replace(base_, "      model: son_nomoto_1981\n      tau: 1.09\n",
                                   "      model: yasukawa_2015\n      c1: 2.0\n      c2_pos: 1.6\n      c2_neg: 1.1\n");
  const auto h = std::get<MmgHull>(Load(text).hull);
  EXPECT_EQ(h.wake_model, MmgHull::WakeModel::kYasukawa2015);
  EXPECT_DOUBLE_EQ(h.wake_c1, 2.0);
  EXPECT_DOUBLE_EQ(h.wake_c2_pos, 1.6);
  EXPECT_DOUBLE_EQ(h.wake_c2_neg, 1.1);
}

TEST_F(ShipFileRule, RudderInflowModelIsOptional) {
  EXPECT_EQ(std::get<MmgHull>(Load(base_).hull).rudder_inflow, MmgHull::RudderInflowModel::kYasukawa2015);
  const std::string text =
      Replace(base_, "    kappa: 0.631\n", "    kappa: 0.631\n    inflow_model: son_nomoto_1981\n");
  EXPECT_EQ(std::get<MmgHull>(Load(text).hull).rudder_inflow, MmgHull::RudderInflowModel::kSonNomoto1981);
}

TEST_F(ShipFileRule, BadRudderInflowModel) {
  ExpectOne("    kappa: 0.631\n", "    kappa: 0.631\n    inflow_model: mss\n", "mmg.rudder.inflow_model",
            "unknown value 'mss', expected one of: yasukawa_2015, son_nomoto_1981", "inflow_model");
}

TEST_F(ShipFileRule, WakeKeyOfTheOtherModel) {
  ExpectOne("model: son_nomoto_1981", "model: yasukawa_2015\n      c1: 2.0\n      c2_pos: 1.6\n      c2_neg: 1.1",
            "mmg.propeller.wake.tau", "unknown key 'tau'", "tau: 1.09");
}

TEST_F(ShipFileRule, PropellerCurveNeedsThreeNumbers) {
  ExpectOne("k_t: [0.527, -0.455, 0.0]", "k_t: [0.527, -0.455]", "mmg.propeller.k_t",
            "expected exactly 3 numbers [k0, k1, k2], got 2");
}

TEST_F(ShipFileRule, PropellerCurveElementType) {
  ExpectOne("k_t: [0.527, -0.455, 0.0]", "k_t: [0.527, x, 0.0]", "mmg.propeller.k_t[1]",
            "expected a plain number, got 'x'");
}

TEST_F(ShipFileRule, HullSectionOfTheOtherModel) {
  const std::string text = Replace(base_, "model: mmg", "model: son_nomoto");
  const auto diags = Fail(text);
  EXPECT_EQ(diags.size(), 2u) << testing::Dump(diags);
  EXPECT_TRUE(
      HasDiagnostic(diags, path_, LineOf(text, "mmg:"), "mmg", "section 'mmg' given, but ship.model is son_nomoto"));
  EXPECT_TRUE(HasDiagnostic(diags, path_, 0, "son_nomoto", "missing required section 'son_nomoto'"));
}

TEST_F(ShipFileRule, SonNomotoMissingLateralTerm) {
  const std::string sn = Fixture("son_nomoto_ship.yaml");
  const std::string text = Replace(sn, "    vvphi: -0.0012012\n", "");
  const auto diags = Fail(text);
  EXPECT_TRUE(IsSingleDiagnostic(diags, path_, LineOf(text, "  roll:"), "son_nomoto.roll.vvphi",
                                 "missing required key 'vvphi'"));
}

TEST_F(ShipFileRule, SonNomotoBoolType) {
  const std::string text = Replace(Fixture("son_nomoto_ship.yaml"), "inflow_fix_2022: true", "inflow_fix_2022: yes");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "inflow_fix_2022"),
                                 "son_nomoto.propulsion.inflow_fix_2022", "expected true or false, got 'yes'"));
}

TEST_F(ShipFileRule, SonNomotoNeedsPositiveGm) {
  const std::string text = Replace(Fixture("son_nomoto_ship.yaml"), "gm: 0.3 m", "gm: 0 m");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(text), path_, LineOf(text, "gm: 0 m"), "particulars.gm",
                                 "must be > 0 when roll is modelled"));
}

TEST_F(ShipFileRule, YamlSyntaxError) {
  const std::string text = Replace(base_, "  gm: 0.996 m\n", "  gm: [0.996 m\n");
  const auto diags = Fail(text);
  ASSERT_EQ(diags.size(), 1u) << testing::Dump(diags);
  EXPECT_EQ(diags[0].file, path_);
  EXPECT_GE(diags[0].line, LineOf(text, "gm: [0.996"));  // the parser notices at the first token it cannot take
  EXPECT_LE(diags[0].line, LineOf(text, "gm: [0.996") + 1);
  EXPECT_NE(Format(diags[0]).find("YAML syntax error"), std::string::npos) << Format(diags[0]);
}

TEST_F(ShipFileRule, YamlSyntaxErrorLine) {
  const std::string text = "ship:\n  name: x\n  model: mmg\nenvironment: {a: 1\n";
  const auto diags = Fail(text);
  ASSERT_EQ(diags.size(), 1u) << testing::Dump(diags);
  EXPECT_TRUE(HasDiagnostic(diags, path_, 5, "", "YAML syntax error")) << "unterminated flow map: end of file";
  const auto bad_indent = Fail("ship:\n  name: x\n   model: mmg\n");
  EXPECT_TRUE(IsSingleDiagnostic(bad_indent, path_, 3, "", "YAML syntax error"));
}

TEST_F(ShipFileRule, MissingFile) {
  const std::string path = (dir_.path() / "no_such_ship.yaml").string();
  const auto r = LoadShipFile(path);
  ASSERT_FALSE(r.has_value());
  EXPECT_TRUE(IsSingleDiagnostic(r.error(), path, 0, "", "cannot open file"));
  EXPECT_EQ(Format(r.error()[0]), path + ":0: cannot open file: no such file");
}

TEST_F(ShipFileRule, EmptyFile) { EXPECT_TRUE(IsSingleDiagnostic(Fail(""), path_, 0, "", "the file is empty")); }

TEST_F(ShipFileRule, DirectoryInsteadOfAFile) {
  const auto r = LoadShipFile(dir_.path().string());
  ASSERT_FALSE(r.has_value());
  EXPECT_TRUE(IsSingleDiagnostic(r.error(), dir_.path().string(), 0, "", "directory"));
}

TEST_F(ShipFileRule, TopLevelNotAMap) {
  EXPECT_TRUE(IsSingleDiagnostic(Fail("- a\n- b\n"), path_, 1, "", "the file must be a map of keys"));
}

TEST_F(ShipFileRule, ScenarioGivenAsShip) {
  EXPECT_TRUE(IsSingleDiagnostic(Fail("scenario:\n  name: x\n"), path_, 0, "", "this is a scenario file"));
}

TEST_F(ShipFileRule, AllErrorsAreReportedAtOnce) {
  std::string text = Replace(base_, "lpp: 175.0 m", "lpp: 175.0");
  text = Replace(text, "y_v: -0.213684", "y_v: .nan");
  text = Replace(text, "max_angle: 35 deg", "max_angle: 95 deg");
  text = Replace(text, "  kzz: 42.0 m\n", "  kzz: 42.0 m\n  kyy: 42.0 m\n");
  const auto diags = Fail(text);
  EXPECT_EQ(diags.size(), 4u) << testing::Dump(diags);
  EXPECT_TRUE(HasDiagnostic(diags, path_, LineOf(text, "lpp: 175.0"), "particulars.lpp", "missing unit"));
  EXPECT_TRUE(HasDiagnostic(diags, path_, LineOf(text, "y_v: .nan"), "mmg.hull.y_v", "finite"));
  EXPECT_TRUE(HasDiagnostic(diags, path_, LineOf(text, "max_angle: 95"), "steering.max_angle", "(0, 90]"));
  EXPECT_TRUE(HasDiagnostic(diags, path_, LineOf(text, "kyy"), "particulars.kyy", "unknown key"));
}

TEST(Format, FileLineKeyMessage) {
  EXPECT_EQ(Format(Diagnostic{"a.yaml", 12, "particulars.lpp", "must be > 0"}),
            "a.yaml:12: particulars.lpp: must be > 0");
  EXPECT_EQ(Format(Diagnostic{"a.yaml", 0, "", "cannot open file"}), "a.yaml:0: cannot open file");
}

}  // namespace
}  // namespace shipsim::config

namespace shipsim::config {
namespace {

// KG only enters the roll equation: a 3-DOF ship may omit it, a ship with roll may not.
TEST_F(ShipFileRule, KgRequiredOnlyWithRoll) {
  const std::string no_kg = Replace(base_, "  kg: 9.55 m             # above base; S4 VCG\n", "");
  EXPECT_TRUE(IsSingleDiagnostic(Fail(no_kg), path_, LineOf(no_kg, "particulars:"), "particulars.kg",
                                 "the roll model needs it"));
  const size_t roll = no_kg.find("  roll:\n"), steering = no_kg.find("\nsteering:");
  ASSERT_NE(roll, std::string::npos);
  std::string three_dof = no_kg;
  three_dof.erase(roll, steering + 1 - roll);
  const ShipParams p = Load(three_dof);
  EXPECT_FALSE(std::get<MmgHull>(p.hull).has_roll);
  EXPECT_EQ(p.particulars.z_g_m, 0.0);
}

}  // namespace
}  // namespace shipsim::config

// Ship files (top-level `ship:`): environment, particulars, the MMG or Son & Nomoto hull model, steering, engine
// and the optional hull geometry. The format is in docs/config.md.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include "config/config.h"
#include "config/hull_offsets.h"
#include "config/ship_file.h"
#include "config/units.h"
#include "config/yaml_section.h"

namespace shipsim::config {

using namespace detail;

namespace {

namespace fs = std::filesystem;

constexpr Bound kFraction{0, 1, false, true, "must be in [0, 1)"};
constexpr Bound kPosition{-1, 1, false, false, "must be in [-1, 1] (a position as a fraction of lpp)"};

constexpr std::string_view kModels[] = {"mmg", "son_nomoto"};
constexpr std::string_view kWakeModels[] = {"yasukawa_2015", "son_nomoto_1981"};
constexpr std::string_view kRudderInflowModels[] = {"yasukawa_2015", "son_nomoto_1981"};
constexpr std::string_view kLateralTerms[] = {"v",   "r",   "p",     "phi",     "vvv",   "rrr",
                                              "vvr", "vrr", "vvphi", "vphiphi", "rrphi", "rphiphi"};

void ReadEnvironment(Section& s, Environment* env) {
  s.RequireSource();
  s.Quantity("water_density", Dim::kDensity, &env->rho_kgpm3, kPositive);
  s.Quantity("gravity", Dim::kAcceleration, &env->g_mps2, kPositive);
  s.Finish();
}

// Returns the line of `gm` (0 if it is missing or invalid) for the roll check made once the hull model is known.
int ReadParticulars(Section& s, const Environment& env, bool env_ok, Particulars* p, bool* kg_given,
                    int* section_line) {
  Reporter& rep = s.reporter();
  s.RequireSource();
  const bool lpp = s.Quantity("lpp", Dim::kLength, &p->lpp_m, kPositive);
  const bool breadth = s.Quantity("breadth", Dim::kLength, &p->breadth_m, kPositive);
  const bool draft = s.Quantity("draft", Dim::kLength, &p->draft_m, kPositive);
  const bool disp = s.Quantity("displacement", Dim::kVolume, &p->displacement_m3, kPositive);
  p->mass_kg = 0;
  s.OptionalQuantity("mass", Dim::kMass, &p->mass_kg, kPositive);
  if (!s.Has("mass") && disp && env_ok) p->mass_kg = env.rho_kgpm3 * p->displacement_m3;
  const bool lcg = s.Quantity("lcg", Dim::kLength, &p->x_g_m);
  // KG only enters the roll equation: optional for a 3-DOF model, required with roll (checked by the caller)
  double kg = 0;
  const bool kg_ok = s.OptionalQuantity("kg", Dim::kLength, &kg, kPositive) && s.Has("kg");
  p->z_g_m = kg_ok && draft ? p->draft_m - kg : 0.0;
  *kg_given = s.Has("kg");
  *section_line = s.line();
  const bool gm_ok = s.Quantity("gm", Dim::kLength, &p->gm_m);
  s.Quantity("kxx", Dim::kLength, &p->k_xx_m, kPositive);
  s.Quantity("kzz", Dim::kLength, &p->k_zz_m, kPositive);

  if (lpp && lcg && std::abs(p->x_g_m) > 0.5 * p->lpp_m) {
    const auto e = s.Find("lcg");
    rep.Error(e->line, e->path,
              fmt::format("|lcg| = {:g} m puts G outside the ship (must be <= lpp/2 = {:g} m)", std::abs(p->x_g_m),
                          0.5 * p->lpp_m));
  }
  if (lpp && breadth && draft && disp) {
    const double cb = p->displacement_m3 / (p->lpp_m * p->breadth_m * p->draft_m);
    if (cb > 1.0) {
      const auto e = s.Find("displacement");
      rep.Error(e->line, e->path,
                fmt::format("displacement exceeds lpp * breadth * draft (block coefficient {:.3f} > 1)", cb));
    }
  }
  s.Finish();
  const auto gm = s.Find("gm");
  return gm && gm_ok ? gm->line : 0;
}

void ReadMmg(Reporter& rep, const Entry& entry, MmgHull* h) {
  Section mmg(rep, entry);
  if (!mmg.valid()) return;
  if (const auto e = mmg.Require("added_mass", "section with m_x, m_y, j_z")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Number("m_x", &h->m_x_nd, kNonNegative);
      s.Number("m_y", &h->m_y_nd, kNonNegative);
      s.Number("j_z", &h->j_z_nd, kNonNegative);
      s.Finish();
    }
  }
  if (const auto e = mmg.Require("hull", "section with the hull force derivatives")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Number("r0", &h->r0_nd, kPositive);
      const std::pair<std::string_view, double*> coefs[] = {
          {"x_vv", &h->x_vv},   {"x_vr", &h->x_vr},   {"x_rr", &h->x_rr},   {"x_vvvv", &h->x_vvvv},
          {"y_v", &h->y_v},     {"y_r", &h->y_r},     {"y_vvv", &h->y_vvv}, {"y_vvr", &h->y_vvr},
          {"y_vrr", &h->y_vrr}, {"y_rrr", &h->y_rrr}, {"n_v", &h->n_v},     {"n_r", &h->n_r},
          {"n_vvv", &h->n_vvv}, {"n_vvr", &h->n_vvr}, {"n_vrr", &h->n_vrr}, {"n_rrr", &h->n_rrr},
      };
      for (const auto& [key, out] : coefs) s.Number(key, out);
      s.Finish();
    }
  }
  if (const auto e = mmg.Require("propeller", "section with the propeller data")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Quantity("diameter", Dim::kLength, &h->prop_diameter_m, kPositive);
      s.Number("t_p", &h->t_p, kFraction);
      s.Number("w_p0", &h->w_p0, kFraction);
      s.NumberList("k_t", 3, "[k0, k1, k2]", h->k_t);
      if (s.Has("k_q")) s.NumberList("k_q", 3, "[q0, q1, q2]", h->k_q);  // optional: for an engine model
      s.Number("x_p", &h->x_p_nd, kPosition);
      if (const auto w = s.Require("wake", "map with model: yasukawa_2015 or son_nomoto_1981")) {
        Section wake(rep, *w);
        if (wake.valid()) {
          // `source` is optional here: the propeller section's source covers the wake.
          if (const auto src = wake.Find("source")) ReadStringNode(rep, *src);
          const auto model = wake.Enum("model", kWakeModels);
          if (model == 0u) {
            h->wake_model = MmgHull::WakeModel::kYasukawa2015;
            wake.Number("c1", &h->wake_c1, kNonNegative);
            wake.Number("c2_pos", &h->wake_c2_pos, kPositive);
            wake.Number("c2_neg", &h->wake_c2_neg, kPositive);
          } else if (model == 1u) {
            h->wake_model = MmgHull::WakeModel::kSonNomoto1981;
            wake.Number("tau", &h->wake_tau);
          }
          if (model) wake.Finish();  // with an unknown model, the other keys cannot be judged
        }
      }
      s.Finish();
    }
  }
  if (const auto e = mmg.Require("rudder", "section with the rudder data")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Quantity("area", Dim::kArea, &h->rudder_area_m2, kPositive);
      s.Quantity("span", Dim::kLength, &h->rudder_span_m, kPositive);
      s.Number("f_alpha", &h->f_alpha, kPositive);
      s.Number("t_r", &h->t_r, kFraction);
      s.Number("a_h", &h->a_h);
      s.Number("x_h", &h->x_h_nd, kPosition);
      s.Number("x_r", &h->x_r_nd, kPosition);
      s.Number("epsilon", &h->epsilon, kPositive);
      s.Number("kappa", &h->kappa, kNonNegative);
      if (const auto inflow = s.Find("inflow_model")) {  // optional; MmgHull's default is yasukawa_2015
        if (const auto m = ReadEnumNode(rep, *inflow, kRudderInflowModels)) {
          h->rudder_inflow =
              *m == 0 ? MmgHull::RudderInflowModel::kYasukawa2015 : MmgHull::RudderInflowModel::kSonNomoto1981;
        }
      }
      s.Number("l_r", &h->l_r_nd);
      s.Number("gamma_r_pos", &h->gamma_r_pos, kNonNegative);
      s.Number("gamma_r_neg", &h->gamma_r_neg, kNonNegative);
      s.Finish();
    }
  }
  h->has_roll = false;
  if (const auto e = mmg.Find("roll")) {
    h->has_roll = true;
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Quantity("j_xx", Dim::kInertia, &h->j_xx_kgm2, kNonNegative);
      s.Number("damping_ratio", &h->roll_damping_ratio, kNonNegative);
      s.OptionalNumber("viscous_damping_ratio", &h->roll_viscous_damping_ratio, kNonNegative);
      s.Quantity("z_h", Dim::kLength, &h->z_h_m);
      s.Quantity("z_r", Dim::kLength, &h->z_r_m);
      s.Quantity("z_added_mass", Dim::kLength, &h->z_added_mass_m);
      s.Finish();
    }
  }
  mmg.Finish();
}

void ReadSonNomoto(Reporter& rep, const Entry& entry, SonNomotoHull* h) {
  Section sn(rep, entry);
  if (!sn.valid()) return;
  if (const auto e = sn.Require("masses", "section with the prime masses and inertias")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Number("m", &h->m, kPositive);
      s.Number("m_x", &h->m_x, kNonNegative);
      s.Number("m_y", &h->m_y, kNonNegative);
      s.Number("i_x", &h->i_x, kPositive);
      s.Number("i_z", &h->i_z, kPositive);
      s.Number("j_x", &h->j_x, kNonNegative);
      s.Number("j_z", &h->j_z, kNonNegative);
      s.Number("alpha_y", &h->alpha_y);
      s.Number("l_x", &h->l_x);
      s.Number("l_y", &h->l_y);
      s.Finish();
    }
  }
  if (const auto e = sn.Require("surge", "section with the surge derivatives")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Number("x_uu", &h->x_uu);
      s.Number("x_vr", &h->x_vr);
      s.Number("x_rr", &h->x_rr);
      s.Number("x_phiphi", &h->x_phiphi);
      s.Number("x_vv", &h->x_vv);
      s.Finish();
    }
  }
  const std::pair<std::string_view, double*> lateral[] = {{"sway", h->y}, {"roll", h->k}, {"yaw", h->n}};
  for (const auto& [name, out] : lateral) {
    if (const auto e = sn.Require(name, "section with the 12 lateral polynomial terms")) {
      Section s(rep, *e);
      if (!s.valid()) continue;
      s.RequireSource();
      for (size_t i = 0; i < std::size(kLateralTerms); ++i) s.Number(kLateralTerms[i], &out[i]);
      s.Finish();
    }
  }
  if (const auto e = sn.Require("propulsion", "section with the propeller and rudder data")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Number("kappa", &h->kappa, kNonNegative);
      s.Number("epsilon", &h->epsilon, kPositive);
      s.Number("x_r", &h->x_r, kPosition);
      s.Number("w_p", &h->w_p, kFraction);
      s.Number("tau", &h->tau);
      s.Number("x_p", &h->x_p, kPosition);
      s.Number("c_pv", &h->c_pv);
      s.Number("c_pr", &h->c_pr);
      s.Number("gamma", &h->gamma, kNonNegative);
      s.Number("c_rr", &h->c_rr);
      s.Number("c_rrrr", &h->c_rrrr);
      s.Number("c_rrrv", &h->c_rrrv);
      s.Number("c_rx", &h->c_rx);
      s.Number("a_h", &h->a_h);
      s.Number("z_r", &h->z_r);
      s.Number("x_h", &h->x_h, kPosition);
      double k_t[2] = {0, 0};
      if (s.NumberList("k_t", 2, "[k0, k1]", k_t)) {
        h->k_t0 = k_t[0];
        h->k_t1 = k_t[1];
      }
      s.Number("thrust_deduction", &h->thrust_deduction, kFraction);
      s.Quantity("propeller_diameter", Dim::kLength, &h->prop_diameter_m, kPositive);
      s.Quantity("rudder_area", Dim::kArea, &h->rudder_area_m2, kPositive);
      s.Number("rudder_aspect_ratio", &h->rudder_aspect_ratio, kPositive);
      s.Bool("inflow_fix_2022", &h->inflow_fix_2022);
      s.Finish();
    }
  }
  sn.Finish();
}

constexpr std::string_view kHullFormats[] = {"shipx_mgf"};

// `hull_geometry:` (optional): the hull offsets for the panel mesher, a file relative to the ship file. The file is
// read here too, so that check-config reports a broken one (its errors name the offsets file).
void ReadHullGeometry(Reporter& rep, const Entry& entry, std::optional<HullGeometrySpec>* out) {
  Section s(rep, entry);
  if (!s.valid()) return;
  const size_t before = rep.count();
  HullGeometrySpec h;
  if (const auto e = s.Require("source", "where the offsets come from")) {
    if (auto v = ReadStringNode(rep, *e)) h.source = std::move(*v);
  }
  const auto format = s.Enum("format", kHullFormats);
  if (format) h.format = std::string(kHullFormats[*format]);
  std::string file;
  int file_line = entry.line;
  if (s.String("offsets_file", &file)) {
    const auto e = s.Find("offsets_file");
    file_line = e->line;
    fs::path p(file);
    if (p.is_relative()) p = fs::path(rep.file()).parent_path() / p;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      rep.Error(e->line, e->path, fmt::format("no such hull offsets file: {}", p.lexically_normal().string()));
    } else {
      h.offsets_file = fs::absolute(p, ec).lexically_normal().string();
    }
  }
  s.Finish();
  if (rep.count() != before) return;
  if (auto offsets = LoadShipxMgf(h.offsets_file); !offsets) {
    rep.Error(file_line, JoinPath(entry.path, "offsets_file"),
              fmt::format("the hull offsets file {} has errors", h.offsets_file));
    rep.Append(offsets.error());
    return;
  }
  *out = std::move(h);
}

void ReadShipDocument(Reporter& rep, const YAML::Node& root, ShipParams* p,
                      std::optional<HullGeometrySpec>* hull_geometry) {
  Section top(rep, root, "", 0);
  if (!top.valid()) return;
  if (top.Has("scenario") && !top.Has("ship")) {
    rep.Error(0, "", "this is a scenario file (top-level 'scenario:'), not a ship file");
    return;
  }
  std::optional<size_t> model;
  if (const auto e = top.Require("ship", "section with name and model")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.String("name", &p->name);
      model = s.Enum("model", kModels);
      s.Finish();
    }
  }
  bool env_ok = false;
  if (const auto e = top.Require("environment", "section with water_density and gravity")) {
    Section s(rep, *e);
    if (s.valid()) {
      const size_t before = rep.count();
      ReadEnvironment(s, &p->env);
      env_ok = rep.count() == before;
    }
  }
  int gm_line = 0, particulars_line = 0;
  bool kg_given = true;
  if (const auto e = top.Require("particulars", "section with the principal particulars")) {
    Section s(rep, *e);
    if (s.valid()) gm_line = ReadParticulars(s, p->env, env_ok, &p->particulars, &kg_given, &particulars_line);
  }
  const auto mmg = top.Find("mmg");
  const auto sn = top.Find("son_nomoto");
  bool has_roll = false;
  if (model == 0u || (!model && mmg)) {
    if (sn) rep.Error(sn->line, sn->path, "section 'son_nomoto' given, but ship.model is mmg");
    if (!mmg) {
      rep.Error(0, "mmg", "missing required section 'mmg' (ship.model is mmg)");
    } else {
      MmgHull h;
      ReadMmg(rep, *mmg, &h);
      has_roll = h.has_roll;
      p->hull = h;
    }
  }
  if (model == 1u || (!model && sn)) {
    if (mmg && model) rep.Error(mmg->line, mmg->path, "section 'mmg' given, but ship.model is son_nomoto");
    if (!sn) {
      rep.Error(0, "son_nomoto", "missing required section 'son_nomoto' (ship.model is son_nomoto)");
    } else {
      SonNomotoHull h;
      ReadSonNomoto(rep, *sn, &h);
      has_roll = true;
      p->hull = h;
    }
  }
  if (has_roll && !kg_given) {
    rep.Error(particulars_line, "particulars.kg",
              "missing required key 'kg' (height of G above base): the roll model needs it");
  }
  if (has_roll && gm_line > 0 && !(p->particulars.gm_m > 0)) {
    rep.Error(
        gm_line, "particulars.gm",
        fmt::format("must be > 0 when roll is modelled (got {:g} m): the ship would capsize", p->particulars.gm_m));
  }
  if (const auto e = top.Require("steering", "section with max_angle and max_rate")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Quantity("max_angle", Dim::kAngle, &p->steering.max_angle_rad, kRudderLimit);
      s.Quantity("max_rate", Dim::kAngularRate, &p->steering.max_rate_radps, kPositive);
      s.OptionalQuantity("time_constant", Dim::kTime, &p->steering.time_constant_s, kNonNegative);
      s.Finish();
    }
  }
  if (const auto e = top.Require("engine", "section with max_rate and time_constant")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Quantity("max_rate", Dim::kRotationRate, &p->engine.max_rps, kPositive);
      s.Quantity("time_constant", Dim::kTime, &p->engine.time_constant_s, kNonNegative);
      s.OptionalNumber("inverse_rps_coefficient", &p->engine.inverse_rps_coefficient, kNonNegative);
      s.OptionalQuantity("inverse_rps_threshold", Dim::kRotationRate, &p->engine.inverse_rps_threshold_rps,
                         kNonNegative);
      s.Finish();
    }
  }
  if (const auto e = top.Find("hull_geometry")) ReadHullGeometry(rep, *e, hull_geometry);
  top.Finish();
}

}  // namespace

namespace detail {

std::expected<ShipParams, Diagnostics> LoadShip(const std::string& path,
                                                std::optional<HullGeometrySpec>* hull_geometry) {
  Reporter rep(path);
  ShipParams p;
  std::optional<HullGeometrySpec> hull;
  if (const auto root = ParseFile(rep, path)) ReadShipDocument(rep, *root, &p, &hull);
  if (!rep.ok()) return std::unexpected(rep.Take());
  if (hull_geometry != nullptr) *hull_geometry = std::move(hull);
  return p;
}

}  // namespace detail

std::expected<ShipParams, Diagnostics> LoadShipFile(const std::string& path) {
  return Guarded(path, [&] { return LoadShip(path); });
}

std::expected<std::optional<HullGeometrySpec>, Diagnostics> LoadHullGeometry(const std::string& ship_file) {
  return Guarded(ship_file, [&]() -> std::expected<std::optional<HullGeometrySpec>, Diagnostics> {
    std::optional<HullGeometrySpec> hull;
    if (auto ship = LoadShip(ship_file, &hull); !ship) return std::unexpected(std::move(ship.error()));
    return hull;
  });
}

}  // namespace shipsim::config

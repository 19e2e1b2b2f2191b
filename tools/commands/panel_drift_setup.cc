#include "tools/commands/panel_drift_setup.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include <fmt/format.h>

#include "config/config.h"
#include "rt_core/panel/free_decay.h"

namespace shipsim::tools {
namespace {

constexpr double kPi = std::numbers::pi;
const std::vector<std::string>& kModeNames = PanelDriftModeNames();

std::unexpected<std::pair<int, std::string>> Err(int code, std::string msg) {
  return std::unexpected(std::pair<int, std::string>(code, std::move(msg)));
}

// C about the mesh origin -> about the point r (a rigid displacement: xi_O = T xi_r, T = [I S(r); 0 I]).
panel::Matrix6d MoveRestoring(const panel::Matrix6d& c_origin, const Eigen::Vector3d& r) {
  panel::Matrix6d t = panel::Matrix6d::Identity();
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  t.topRightCorner<3, 3>() = s;
  return t.transpose() * c_origin * t;
}

// The infinite-frequency added mass about `ref` on a coarse free surface (psi = 0 on z = 0 out to lc): for the
// viscous roll damping's critical value, before the runs (RunWaveResponse builds its own solver per frequency).
std::expected<panel::Matrix6d, std::string> InfiniteFrequencyAddedMass(const panel::Mesh& body, double lc,
                                                                      const Eigen::Vector3d& ref, double rho,
                                                                      double g) {
  panel::FreeSurfaceSpec spec;
  spec.outer_distance_m = lc;
  spec.beach_width_m = lc / 3;
  spec.max_panel_m = lc / 12;
  panel::Mesh fs;
  try {
    fs = panel::MakeFreeSurface(body, spec);
  } catch (const std::exception& e) {
    return std::unexpected(fmt::format("the free surface for A_inf: {}", e.what()));
  }
  auto sys = panel::BoundarySystem::Build(body, fs);
  if (!sys) return std::unexpected(sys.error());
  panel::TimeDomainOptions o;
  o.dt_s = 1e-4;  // no time stepping: only Create's A_inf (and its stability check, which a tiny step passes)
  o.rho_kgpm3 = rho;
  o.g_mps2 = g;
  o.reference_point = ref;
  auto td = panel::RankineTimeDomain::Create(body, fs, std::move(*sys), o);
  if (!td) return std::unexpected(td.error());
  return td->infinite_frequency_added_mass();
}

}  // namespace

std::expected<DriftSetup, std::pair<int, std::string>> BuildDriftSetup(
    const PanelDriftOptions& opt, const PanelMeshResult& body, const std::function<void(const std::string&)>& say) {
  const panel::Hydrostatics& h = body.hydrostatics;
  const double rho = body.rho_kgpm3, g = body.g_mps2;
  DriftSetup s;
  s.rho_kgpm3 = rho;
  s.g_mps2 = g;
  s.ship = body.kind == "ship";
  s.radiation_mode = opt.radiation ? static_cast<int>(std::find(kModeNames.begin(), kModeNames.end(), *opt.radiation) -
                                                       kModeNames.begin())
                                   : -1;
  s.free = s.radiation_mode < 0 && (s.ship ? !opt.fixed : opt.free);
  std::vector<std::string> dof = opt.dof;
  // At speed a hull free in yaw has no yaw stiffness in potential flow but the stream's destabilising (Munk)
  // moment; the rudder's and the hull's lift give it one, in the maneuvering model (docs/forward_speed.md)
  if (dof.empty() && s.ship && opt.froude_number != 0) {
    dof = {"surge", "sway", "heave", "roll", "pitch"};
    say("at speed the ship is held in yaw (its yaw stiffness is the rudder's and the hull's lift, not in the "
             "panel solver): free in surge, sway, heave, roll, pitch; --dof to choose");
  } else if (opt.froude_number != 0 && std::find(dof.begin(), dof.end(), "yaw") != dof.end()) {
    say("warning: free in yaw at speed: the hull has no yaw stiffness in potential flow, and a slowly "
             "growing yaw corrupts the RAOs and the drift (watch periodicity_error; docs/forward_speed.md)");
  }
  if (dof.empty()) dof = s.ship ? kModeNames : std::vector<std::string>{"surge", "sway", "heave"};
  for (const auto& d : dof)
    s.modes[static_cast<std::size_t>(std::find(kModeNames.begin(), kModeNames.end(), d) - kModeNames.begin())] = true;
  s.ref = Eigen::Vector3d(h.centre_of_buoyancy_m.x(), 0.0, body.z_g_m);  // G
  s.mass_kg = rho * h.volume_m3;
  {
    double xmin = 1e300, xmax = -1e300;
    for (const auto& v : body.body.vertices)
      if (std::abs(v.z()) < 1e-9) xmin = std::min(xmin, v.x()), xmax = std::max(xmax, v.x());
    s.waterline_length_m = xmax > xmin ? xmax - xmin : 0.0;
  }

  if (opt.froude_number != 0) {
    const double l = FroudeLength(body);
    if (!(l > 0)) return Err(2, "--froude-number: the body has no waterline to take the Froude number's length from");
    s.speed_mps = opt.froude_number * std::sqrt(g * l);
  }

  // ship file facts: Lpp, B, radii of gyration, viscous roll damping
  std::optional<ShipParams> ship;
  if (s.ship) {
    auto p = config::LoadShipFile(opt.body.body);
    if (!p) return Err(2, opt.body.body + ": cannot read the ship file");  // BuildPanelMesh read it already
    ship = std::move(*p);
    s.lc = ship->particulars.lpp_m;
    s.beam_m = ship->particulars.breadth_m;
    s.force_scale = rho * g * s.beam_m * s.beam_m / s.lc;
    s.moment_scale = rho * g * s.beam_m * s.beam_m;
  } else {
    s.lc = CharacteristicLength(body);
    s.force_scale = rho * g * s.lc;
    s.moment_scale = rho * g * s.lc * s.lc;
  }

  const bool rotations = s.free && (s.modes[3] || s.modes[4] || s.modes[5]);
  if (s.free) {
    if (opt.gyration_m) {
      s.gyration = Eigen::Vector3d((*opt.gyration_m)[0], (*opt.gyration_m)[1], (*opt.gyration_m)[2]);
    } else if (s.ship) {
      const double kzz = ship->particulars.k_zz_m, kxx = ship->particulars.k_xx_m;
      if (rotations && !(kxx > 0 && kzz > 0))
        return Err(2, fmt::format("{}: particulars kxx and kzz are needed for the free rotations (or give "
                                   "--gyration kxx,kyy,kzz)", opt.body.body));
      s.gyration = Eigen::Vector3d(kxx, kzz, kzz);  // no kyy in the ship file: kyy = kzz (the ShipX run's 42 m)
    } else if (rotations) {
      return Err(2, "--dof with roll, pitch or yaw on an analytic body needs --gyration kxx,kyy,kzz [m] (and --kg "
                     "for a positive GM)");
    }
    const Eigen::Matrix3d inertia =
        s.mass_kg * Eigen::Vector3d(s.gyration.cwiseProduct(s.gyration)).asDiagonal().toDenseMatrix();
    s.mass = panel::RigidBodyMassMatrix(s.mass_kg, Eigen::Vector3d::Zero(), inertia);
    s.restoring = MoveRestoring(panel::RestoringMatrix(h), s.ref);
    if ((s.modes[3] && !(s.restoring(3, 3) > 0)) || (s.modes[4] && !(s.restoring(4, 4) > 0)))
      return Err(2, fmt::format("free roll or pitch needs a positive GM: GM_T {:.4g} m, GM_L {:.4g} m (set --kg or "
                                 "--dof)", h.gm_t_m, h.gm_l_m));
    // viscous roll damping
    if (s.modes[3]) {
      if (opt.roll_damping_ratio) {
        s.roll_zeta = *opt.roll_damping_ratio;
        s.roll_zeta_source = "--roll-damping-ratio";
      } else if (ship) {
        if (const auto* mmg = std::get_if<MmgHull>(&ship->hull)) {
          s.roll_zeta = mmg->roll_viscous_damping_ratio;
          s.roll_zeta_source = opt.body.body + ": mmg.roll.viscous_damping_ratio";
        } else {
          s.roll_zeta_source = "none (the ship file's hull model has no viscous_damping_ratio)";
        }
      } else {
        s.roll_zeta_source = "none (give --roll-damping-ratio)";
      }
      if (s.roll_zeta > 0) {
        say("the infinite-frequency roll inertia for the viscous roll damping (a coarse free surface out to " +
                 fmt::format("{:.4g} m)", s.lc));
        auto a_inf = InfiniteFrequencyAddedMass(body.body, s.ship ? s.lc : 6 * s.lc, s.ref, rho, g);
        if (!a_inf) return Err(1, "A_inf: " + a_inf.error());
        s.a44_inf = (*a_inf)(3, 3);
        s.b44 = 2 * s.roll_zeta * std::sqrt(s.restoring(3, 3) * (s.mass(3, 3) + s.a44_inf));
        s.damping(3, 3) = s.b44;
        say(fmt::format("roll: zeta {} ({}), C44 {:.4g} N m/rad, I44 {:.4g} + A44_inf {:.4g} kg m^2 -> B44 "
                             "{:.4g} N m s/rad",
                             s.roll_zeta, s.roll_zeta_source, s.restoring(3, 3), s.mass(3, 3), s.a44_inf, s.b44));
      }
    }
  }
  s.facts = {{"body", body.name},
             {"kind", body.kind},
             {"title", body.title},
             {"free", s.free},
             {"radiation", opt.radiation ? nlohmann::json(*opt.radiation) : nlohmann::json(nullptr)},
             {"heading_deg", opt.heading_deg},
             {"direction_rad", opt.heading_deg * kPi / 180},
             {"reference_point_m", {s.ref.x(), s.ref.y(), s.ref.z()}},
             {"volume_m3", h.volume_m3},
             {"mass_kg", s.mass_kg},
             {"gm_t_m", h.gm_t_m},
             {"gm_l_m", h.gm_l_m},
             {"restoring_about_g", {{"c33_n_per_m", s.restoring(2, 2)}, {"c35_n", s.restoring(2, 4)},
                                    {"c44_nm_per_rad", s.restoring(3, 3)}, {"c55_nm_per_rad", s.restoring(4, 4)}}},
             {"gyration_m", {s.gyration.x(), s.gyration.y(), s.gyration.z()}},
             {"free_modes", [&] {
                nlohmann::json a = nlohmann::json::array();
                for (int i = 0; i < 6; ++i)
                  if (s.free && s.modes[static_cast<std::size_t>(i)]) a.push_back(kModeNames[static_cast<std::size_t>(i)]);
                return a;
              }()}};
  return s;
}

panel::WaveResponseSettings DriftCaseSettings(const DriftSetup& s, const PanelDriftOptions& opt, double omega_radps,
                                              double heading_deg, double speed_mps) {
  panel::WaveResponseSettings w;
  w.omega_radps = omega_radps;
  w.direction_rad = heading_deg * kPi / 180;
  w.rho_kgpm3 = s.rho_kgpm3;
  w.g_mps2 = s.g_mps2;
  w.reference_point = s.ref;
  w.free = s.free;
  w.radiation_mode = s.radiation_mode;  // (amplitude 1 m or rad: the results are per its square)
  if (s.free) {
    w.motion.mass = s.mass;
    w.motion.restoring = s.restoring;
    w.motion.extra_damping = s.damping;
    w.motion.free = s.modes;
  }
  w.panels_per_wavelength = opt.panels_per_wavelength;
  w.domain_wavelengths = opt.domain_wavelengths;
  w.min_domain_m = opt.min_domain_m.value_or(s.ship ? 1.2 * s.lc : 6.0 * s.lc);
  w.beach_wavelengths = opt.beach_wavelengths;
  w.beach_strength = opt.beach_strength;
  if (opt.max_fs_panel_m) w.max_fs_panel_m = *opt.max_fs_panel_m;
  w.steps_per_period = opt.steps_per_period;
  w.periods = opt.periods;
  w.ramp_periods = opt.ramp_periods;
  w.analysis_periods = opt.analysis_periods;
  w.far_field_wavelengths = opt.far_field_wavelengths;
  w.system.mode = opt.solve_mode == "lu" ? panel::SolveMode::kLu : panel::SolveMode::kOperator;
  w.system.deterministic = opt.deterministic;
  w.forward_speed_mps = speed_mps;
  w.speed_in_free_surface = !opt.zero_speed_free_surface;
  w.panels_per_short_wavelength = opt.panels_per_short_wavelength;
  w.downstream_wavelengths = opt.downstream_wavelengths;
  w.downstream_column_density = opt.downstream_column_density;
  w.drift.delta_grad_by_parts = opt.delta_grad_by_parts;
  return w;
}

}  // namespace shipsim::tools

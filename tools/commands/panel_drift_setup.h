// The set-up of `shipsim panel drift` and `shipsim panel hydro-db` for one body: its mass, restoring and viscous
// roll damping, the free modes, the drift's normalisation and the facts reported with every row
// (panel_drift_command.h has what they mean), and the RunWaveResponse settings of one case.
#pragma once

#include <array>
#include <expected>
#include <functional>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "rt_core/panel/wave_response.h"
#include "tools/commands/panel_drift_command.h"
#include "tools/commands/panel_mesh_command.h"

namespace shipsim::tools {

struct DriftSetup {
  bool ship = false, free = false;
  std::array<bool, 6> modes{};
  double lc = 1;                  // a (analytic) or Lpp (ship)
  double beam_m = 0;              // ship: B for the sigma normalisation
  double force_scale = 1, moment_scale = 1;  // per A^2
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  panel::Matrix6d mass = panel::Matrix6d::Zero(), restoring = panel::Matrix6d::Zero(),
                  damping = panel::Matrix6d::Zero();
  Eigen::Vector3d gyration = Eigen::Vector3d::Zero();
  double mass_kg = 0, roll_zeta = 0, a44_inf = 0, b44 = 0;
  double waterline_length_m = 0;  // x extent of the mesh's waterline
  double speed_mps = 0;           // forward speed (--froude-number)
  double rho_kgpm3 = 1025, g_mps2 = 9.81;
  std::string roll_zeta_source;
  int radiation_mode = -1;  // --radiation: the mode oscillated (0..5), -1 waves
  nlohmann::json facts = nlohmann::json::object();
};

// The set-up for `opt` on the built body (its mesh and hydrostatics); progress and notes through `say`. Errors:
// (exit code, message): 2 bad input (the flag or the ship file's key named), 1 a computation that failed.
std::expected<DriftSetup, std::pair<int, std::string>> BuildDriftSetup(
    const PanelDriftOptions& opt, const PanelMeshResult& body, const std::function<void(const std::string&)>& say);

// The settings of one case: wave frequency omega_radps, heading (deg, panel_drift_command.h), forward speed.
panel::WaveResponseSettings DriftCaseSettings(const DriftSetup& s, const PanelDriftOptions& opt, double omega_radps,
                                              double heading_deg, double speed_mps);

}  // namespace shipsim::tools

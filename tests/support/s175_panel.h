// The S-175 on the panel solver as the validation tests and the drift benchmark set it up, written once: the ShipX
// offsets (config/hulls/s175_shipx_geometry.mgf), draft 9.5 m, and the mass properties of the Capytaine run these
// cases are compared with (../shared/data/s175_bem/README.md): KG 9.55 m (ShipX run S4), kxx 8.331 m
// (config/ships/s175.yaml), kyy = kzz = 42 m (ShipX run S4), and its added roll damping of 5 % of critical as the
// absolute B44 = 6.8411e7 N m s/rad it used (`shipsim panel drift config/ships/s175.yaml` derives B44 from the ship
// file's damping ratio and its own A44_inf instead, which lands within a few per cent of that). The mass is in
// equilibrium with the mesh's own displacement.
//
// No gtest here: the benchmark includes it too. A missing offsets file throws std::runtime_error naming the file.
#pragma once

#include <Eigen/Core>
#include <numbers>
#include <stdexcept>
#include <string>

#include "config/hull_offsets.h"
#include "rt_core/panel/free_decay.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/wave_response.h"
#include "tests/support/source_dir.h"

namespace shipsim::panel::testing {

inline constexpr double kS175RhoKgpm3 = 1025.0, kS175GMps2 = 9.81;
inline constexpr double kS175LppM = 175.0, kS175BeamM = 25.4, kS175DraftM = 9.5, kS175KgM = 9.55;
inline constexpr double kS175KxxM = 8.331, kS175KyyM = 42.0, kS175KzzM = 42.0;
inline constexpr double kS175RollDampingNmsPerRad = 6.8411e7;  // the Capytaine run's 5 % of critical

inline const HullOffsets& S175Offsets() {
  static const HullOffsets offsets = [] {
    const std::string path = shipsim_test::SourcePath("config/hulls/s175_shipx_geometry.mgf");
    auto o = config::LoadShipxMgf(path);
    if (!o) throw std::runtime_error(path + ": cannot read the S-175 offsets");
    return *o;
  }();
  return offsets;
}

struct S175PanelShip {
  Mesh body;
  Hydrostatics h;
  FreeMotion motion;  // mass about the mesh origin, restoring, the roll damping; all six modes free
};

// n_length x n_girth panels a side (MakeShipHull), end_columns across the bulb's flat face at the FP.
inline S175PanelShip MakeS175PanelShip(int n_length = 40, int n_girth = 8, int end_columns = 1) {
  S175PanelShip s;
  s.body = MakeShipHull(S175Offsets(), kS175DraftM, n_length, n_girth, end_columns);
  const double z_g = kS175KgM - kS175DraftM;  // G above the waterline is negative z: KG - T, z down
  s.h = ComputeHydrostatics(s.body, kS175RhoKgpm3, kS175GMps2, z_g);
  const double m = kS175RhoKgpm3 * s.h.volume_m3;
  const Eigen::Vector3d r_g(s.h.centre_of_buoyancy_m.x(), 0.0, z_g);
  const Eigen::Matrix3d inertia =
      m * Eigen::Vector3d(kS175KxxM * kS175KxxM, kS175KyyM * kS175KyyM, kS175KzzM * kS175KzzM).asDiagonal();
  s.motion.mass = RigidBodyMassMatrix(m, r_g, inertia);
  s.motion.restoring = RestoringMatrix(s.h);
  s.motion.extra_damping(3, 3) = kS175RollDampingNmsPerRad;
  s.motion.free = {true, true, true, true, true, true};
  return s;
}

// Regular waves of length lambda_over_l * Lpp from heading_deg (180: head seas) on the free surface the S-175 cases
// use: at least 1.2 Lpp and 3 wavelengths out, 1.5 of them beach. Free: the ship's motion, 18 periods (4 of them
// ramp, the last 6 analysed), as the Capytaine comparison runs it. Everything else stays at its default.
inline WaveResponseSettings S175WaveSettings(const S175PanelShip& ship, double lambda_over_l, double heading_deg,
                                             bool free) {
  WaveResponseSettings st;
  const double k = 2 * std::numbers::pi / (lambda_over_l * kS175LppM);
  st.omega_radps = std::sqrt(kS175GMps2 * k);
  st.direction_rad = heading_deg * std::numbers::pi / 180.0;
  st.rho_kgpm3 = kS175RhoKgpm3;
  st.g_mps2 = kS175GMps2;
  st.min_domain_m = 1.2 * kS175LppM;
  st.domain_wavelengths = 3.0;
  st.beach_wavelengths = 1.5;
  st.free = free;
  if (free) {
    st.motion = ship.motion;
    st.periods = 18;
    st.ramp_periods = 4;
    st.analysis_periods = 6;
  }
  return st;
}

}  // namespace shipsim::panel::testing

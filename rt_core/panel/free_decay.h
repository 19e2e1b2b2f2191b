// Free-decay tests in the time domain: release a floating body from a displaced position in
// calm water, march the 6-DOF equation of motion (source paper eq. 7) with the Rankine free surface, and read the
// natural period off the decaying oscillation.
#pragma once

#include <expected>
#include <string>
#include <vector>

#include "rt_core/panel/bvp.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/time_domain.h"

namespace shipsim::panel {

// M_RB about the reference point o for mass m, centre of gravity r_g (relative to o) and the inertia tensor about
// the centre of gravity: [m I, -m S(r_g); m S(r_g), I_g - m S(r_g)^2] (Fossen 2021, eq. 3.44).
Matrix6d RigidBodyMassMatrix(double mass_kg, const Eigen::Vector3d& r_g, const Eigen::Matrix3d& inertia_g);

// Hydrostatic restoring about the origin of the mesh frame for the 6 modes (surge .. yaw), from ComputeHydrostatics.
Matrix6d RestoringMatrix(const Hydrostatics& h);

struct DecayAnalysis {
  double damped_period_s = 0;    // mean spacing of same-sign extrema (first n_cycles)
  double damping_ratio = 0;      // from the logarithmic decrement of the first two peaks
  double natural_period_s = 0;   // damped period * sqrt(1 - zeta^2)
  int extrema = 0;
};
// Extrema of x(t) after the release; fails when fewer than three extrema are found.
std::expected<DecayAnalysis, std::string> AnalyseDecay(const std::vector<double>& t, const std::vector<double>& x);

struct FreeDecaySettings {
  int mode = 2;                     // the displaced mode
  double initial_offset = 0.5;      // m or rad
  std::array<bool, 6> free{false, false, true, false, true, false};
  double duration_s = 60;
  double dt_s = 0.2;
  double nu_max_1ps = 0.8;          // beach
  double rho_kgpm3 = 1025, g_mps2 = 9.81;
  BoundarySystemOptions system;
};

struct FreeDecayResult {
  std::vector<double> time_s;
  std::vector<Vector6d> position;
  DecayAnalysis analysis;
  Matrix6d a_inf = Matrix6d::Zero();
  int n_body = 0, n_fs = 0;
  BoundarySystem::Timings timings;
  double stepping_s = 0;
};

// mass: the rigid-body mass matrix about the mesh origin (RigidBodyMassMatrix); restoring about the same point.
std::expected<FreeDecayResult, std::string> RunFreeDecay(const Mesh& body, const Mesh& free_surface,
                                                         const Matrix6d& mass, const Matrix6d& restoring,
                                                         const FreeDecaySettings& s, const ProgressFn& progress = {});

}  // namespace shipsim::panel

// The time step of the free surface as a linear map, and its eigenvalues: the check on stability that holds with
// any discretisation of the U d/dx terms (time_domain.h, convection.h), where the zero-speed estimate from the
// Dirichlet-to-Neumann map's largest eigenvalue no longer suffices (the step is not symmetric at speed).
//
// The state of the scheme is (zeta^{n-1/2}, phi^n) on the free surface (2 n_fs numbers); with the body held and no
// incident wave one Step() is linear in it: x^{n+1} = M x^n. M is built column by column (2 n_fs steps, each one
// boundary-value solve) and its eigenvalues come from a dense nonsymmetric eigensolver: O(n_fs^3), for meshes of a
// few thousand free-surface panels (the analysis of a scheme, not a check for every run). The scheme is stable iff
// the spectral radius is at most 1 (with eigenvalues on the unit circle simple).
#pragma once

#include <Eigen/Core>
#include <expected>
#include <string>

#include "rt_core/panel/time_domain.h"

namespace shipsim::panel {

struct StepSpectrum {
  Eigen::VectorXcd eigenvalues;   // of M, all 2 n_fs
  double spectral_radius = 0;     // max |lambda|
  int unstable_count = 0;         // |lambda| > 1 + 1e-9
  double build_s = 0, eigen_s = 0;
};

// td: body fixed (no prescribed or free motion), no incident wave; its free-surface state is overwritten (and left
// at the last column's). Errors: a moving body or an active wave, more than max_fs free-surface panels, a failed
// eigen-decomposition.
std::expected<StepSpectrum, std::string> ComputeStepSpectrum(RankineTimeDomain& td, int max_fs = 3000);

}  // namespace shipsim::panel

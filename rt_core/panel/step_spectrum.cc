#include "rt_core/panel/step_spectrum.h"

#include <Eigen/Eigenvalues>
#include <chrono>

namespace shipsim::panel {

std::expected<StepSpectrum, std::string> ComputeStepSpectrum(RankineTimeDomain& td, int max_fs) {
  if (td.moving() || td.incident_wave().active())
    return std::unexpected(std::string("step spectrum: the body must be held fixed with no incident wave (the step "
                                       "is then linear in the free surface's state)"));
  const int nf = td.system().n_fs();
  if (nf == 0) return std::unexpected(std::string("step spectrum: no free surface"));
  if (nf > max_fs)
    return std::unexpected("step spectrum: " + std::to_string(nf) + " free-surface panels, more than the " +
                           std::to_string(max_fs) + " a dense eigen-decomposition is allowed here");
  const auto t0 = std::chrono::steady_clock::now();
  const int n = 2 * nf;
  Eigen::MatrixXd m(n, n);
  Eigen::VectorXd zeta = Eigen::VectorXd::Zero(nf), phi = Eigen::VectorXd::Zero(nf);
  for (int k = 0; k < n; ++k) {
    zeta.setZero();
    phi.setZero();
    if (k < nf) zeta(k) = 1.0;
    else phi(k - nf) = 1.0;
    if (auto st = td.SetFreeSurfaceState(zeta, phi); !st) return std::unexpected(st.error());
    td.Step();
    m.col(k).head(nf) = td.fs_elevation_half();
    m.col(k).tail(nf) = td.fs_potential();
  }
  const auto t1 = std::chrono::steady_clock::now();
  Eigen::EigenSolver<Eigen::MatrixXd> es(m, /*computeEigenvectors=*/false);
  if (es.info() != Eigen::Success) return std::unexpected(std::string("step spectrum: the eigensolver failed"));
  StepSpectrum r;
  r.eigenvalues = es.eigenvalues();
  for (int k = 0; k < n; ++k) {
    const double a = std::abs(r.eigenvalues(k));
    r.spectral_radius = std::max(r.spectral_radius, a);
    if (a > 1.0 + 1e-9) ++r.unstable_count;
  }
  r.build_s = std::chrono::duration<double>(t1 - t0).count();
  r.eigen_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  return r;
}

}  // namespace shipsim::panel

#include "rt_core/panel/free_decay.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace shipsim::panel {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

}  // namespace

Matrix6d RigidBodyMassMatrix(double mass_kg, const Eigen::Vector3d& r_g, const Eigen::Matrix3d& inertia_g) {
  const Eigen::Matrix3d s = Skew(r_g);
  Matrix6d m;
  m.topLeftCorner<3, 3>() = mass_kg * Eigen::Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -mass_kg * s;
  m.bottomLeftCorner<3, 3>() = mass_kg * s;
  m.bottomRightCorner<3, 3>() = inertia_g - mass_kg * s * s;
  return m;
}

Matrix6d RestoringMatrix(const Hydrostatics& h) {
  Matrix6d c = Matrix6d::Zero();
  c(2, 2) = h.c33;
  c(2, 4) = c(4, 2) = h.c35;
  c(3, 3) = h.c44;
  c(4, 4) = h.c55;
  return c;
}

std::expected<DecayAnalysis, std::string> AnalyseDecay(const std::vector<double>& t, const std::vector<double>& x) {
  // extrema by sign changes of the first difference, refined by a parabola through the three samples
  std::vector<double> te, xe;
  for (std::size_t k = 1; k + 1 < x.size(); ++k) {
    const double d0 = x[k] - x[k - 1], d1 = x[k + 1] - x[k];
    if ((d0 > 0 && d1 <= 0) || (d0 < 0 && d1 >= 0)) {
      const double denom = x[k - 1] - 2 * x[k] + x[k + 1];
      const double off = denom != 0 ? 0.5 * (x[k - 1] - x[k + 1]) / denom : 0.0;
      const double h = t[k + 1] - t[k];
      te.push_back(t[k] + off * h);
      xe.push_back(x[k] - 0.25 * (x[k - 1] - x[k + 1]) * off);
    }
  }
  // the release is an extremum of its own: the first sample
  if (!x.empty()) {
    te.insert(te.begin(), t.front());
    xe.insert(xe.begin(), x.front());
  }
  if (te.size() < 3) return std::unexpected("fewer than three extrema: the motion does not oscillate");
  DecayAnalysis a;
  a.extrema = static_cast<int>(te.size());
  // damped period from the first two full cycles where available (later ones are small and noisier)
  const std::size_t last = std::min<std::size_t>(te.size() - 1, 4);
  a.damped_period_s = 2.0 * (te[last] - te[0]) / static_cast<double>(last);
  if (xe[2] == 0) return std::unexpected("the second peak is zero: no decay to measure");
  const double ratio = std::abs(xe[0] / xe[2]);
  const double delta = std::log(ratio);
  a.damping_ratio = delta / std::sqrt(4 * std::numbers::pi * std::numbers::pi + delta * delta);
  a.natural_period_s = a.damped_period_s * std::sqrt(std::max(0.0, 1 - a.damping_ratio * a.damping_ratio));
  return a;
}

std::expected<FreeDecayResult, std::string> RunFreeDecay(const Mesh& body, const Mesh& fs, const Matrix6d& mass,
                                                         const Matrix6d& restoring, const FreeDecaySettings& s,
                                                         const ProgressFn& progress) {
  if (s.mode < 0 || s.mode > 5) return std::unexpected("mode must be 0..5");
  if (!s.free[static_cast<std::size_t>(s.mode)]) return std::unexpected("the displaced mode must be free");
  TimeDomainOptions o;
  o.dt_s = s.dt_s;
  o.rho_kgpm3 = s.rho_kgpm3;
  o.g_mps2 = s.g_mps2;
  o.beach_nu_max_1ps = s.nu_max_1ps;
  auto system = BoundarySystem::Build(body, fs, s.system, progress);
  if (!system) return std::unexpected(system.error());
  FreeDecayResult r;
  r.timings = system->timings();
  r.n_body = body.size();
  r.n_fs = fs.size();
  auto td = RankineTimeDomain::Create(body, fs, std::move(*system), o);
  if (!td) return std::unexpected(td.error());
  r.a_inf = td->infinite_frequency_added_mass();
  FreeMotion m;
  m.mass = mass;
  m.restoring = restoring;
  m.free = s.free;
  m.initial_position(s.mode) = s.initial_offset;
  if (auto st = td->SetFreeMotion(m); !st) return std::unexpected(st.error());
  const long steps = std::lround(s.duration_s / s.dt_s);
  r.time_s.push_back(td->time_s());
  r.position.push_back(td->position());
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    td->Step();
    r.time_s.push_back(td->time_s());
    r.position.push_back(td->position());
    if (progress && (k % 50 == 0 || k + 1 == steps))
      progress("time stepping", static_cast<double>(k + 1) / static_cast<double>(steps));
  }
  r.stepping_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<double> x;
  x.reserve(r.position.size());
  for (const auto& p : r.position) x.push_back(p(s.mode));
  auto a = AnalyseDecay(r.time_s, x);
  if (!a) return std::unexpected(a.error());
  r.analysis = *a;
  return r;
}

}  // namespace shipsim::panel

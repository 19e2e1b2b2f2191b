#include "rt_core/panel/time_domain.h"

#include "rt_core/det_math.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <numbers>

#include <cstdio>

namespace shipsim::panel {
namespace {
constexpr double kPi = std::numbers::pi;
}

std::array<double, 3> Ramp::Eval(double t) const {
  if (duration_s <= 0 || t >= duration_s) return {1.0, 0.0, 0.0};
  if (t <= 0) return {0.0, 0.0, 0.0};
  const double a = kPi / duration_s;
  double sn = 0, cs = 0;
  dmath::SinCos(a * t, &sn, &cs);
  return {0.5 * (1.0 - cs), 0.5 * a * sn, 0.5 * a * a * cs};
}

namespace {

// Smallest edge of the free-surface panels (and which panel).
std::pair<double, int> SmallestEdge(const Mesh& fs) {
  double dx_min = std::numeric_limits<double>::infinity();
  int which = -1;
  for (int k = 0; k < fs.size(); ++k) {
    const Panel& p = fs.panels[static_cast<std::size_t>(k)];
    const int nv = p.v[3] == p.v[2] ? 3 : 4;
    for (int e = 0; e < nv; ++e) {
      const double l = (fs.vertices[static_cast<std::size_t>(p.v[static_cast<std::size_t>(e)])] -
                        fs.vertices[static_cast<std::size_t>(p.v[static_cast<std::size_t>((e + 1) % nv)])])
                           .norm();
      if (l > 0 && l < dx_min) {
        dx_min = l;
        which = k;
      }
    }
  }
  return {dx_min, which};
}

}  // namespace

std::expected<void, std::string> CheckStability(const Mesh& fs, double dt_s, double g) {
  char buf[400];
  if (!(dt_s > 0)) {
    std::snprintf(buf, sizeof buf, "time step %g s: must be positive", dt_s);
    return std::unexpected(std::string(buf));
  }
  const auto [dx_min, which] = SmallestEdge(fs);
  if (which < 0) return {};
  const double limit = 2.0 * std::sqrt(dx_min / (kPi * g));
  if (dt_s > limit) {
    std::snprintf(buf, sizeof buf,
                  "time step %.4g s exceeds the free-surface stability limit 2 sqrt(dx/(pi g)) = %.4g s set by the "
                  "smallest free-surface panel edge dx = %.4g m (panel %d); use a smaller time step or larger panels",
                  dt_s, limit, dx_min, which);
    return std::unexpected(std::string(buf));
  }
  return {};
}

std::expected<RankineTimeDomain, std::string> RankineTimeDomain::Create(const Mesh& body, const Mesh& fs,
                                                                        BoundarySystem system,
                                                                        const TimeDomainOptions& o) {
  if (system.n_body() != body.size() || system.n_fs() != fs.size())
    return std::unexpected("the boundary system was built for " + std::to_string(system.n_body()) + " body + " +
                           std::to_string(system.n_fs()) + " free-surface panels, the meshes have " +
                           std::to_string(body.size()) + " + " + std::to_string(fs.size()));
  if (!(o.dt_s > 0) || !std::isfinite(o.dt_s))
    return std::unexpected("time step " + std::to_string(o.dt_s) + " s: must be positive");
  RankineTimeDomain s;
  s.o_ = o;
  s.system_ = std::move(system);
  s.nb_ = body.size();
  s.nf_ = fs.size();
  s.body_centroids_.resize(3, s.nb_);
  s.body_normals_.resize(3, s.nb_);
  s.body_area_.resize(s.nb_);
  s.normals_.resize(6, s.nb_);
  for (int i = 0; i < s.nb_; ++i) {
    const Panel& p = body.panels[static_cast<std::size_t>(i)];
    s.body_centroids_.col(i) = p.centroid;
    s.body_normals_.col(i) = p.normal;
    s.body_area_(i) = p.area_m2;
    s.normals_.col(i).head<3>() = p.normal;
    s.normals_.col(i).tail<3>() = (p.centroid - o.reference_point).cross(p.normal);
  }
  s.normals_area_ = s.normals_ * s.body_area_.asDiagonal();
  s.fs_centroids_.resize(3, s.nf_);
  s.nu_.resize(s.nf_);
  for (int i = 0; i < s.nf_; ++i) {
    const Panel& p = fs.panels[static_cast<std::size_t>(i)];
    s.fs_centroids_.col(i) = p.centroid;
    s.nu_(i) = o.beach_nu_max_1ps * p.beach_weight;
  }
  const int n = s.nb_ + s.nf_;
  s.zeta_.setZero(s.nf_);
  s.zeta_prev_.setZero(s.nf_);
  s.zeta_now_.setZero(s.nf_);
  s.phi_fs_.setZero(s.nf_);
  s.phiz_fs_.setZero(s.nf_);
  s.phi_body_.setZero(s.nb_);
  s.phit_body_.setZero(s.nb_);
  s.dphiI_dn_.setZero(s.nb_);
  s.dphiIt_dn_.setZero(s.nb_);
  s.phiIt_body_.setZero(s.nb_);
  s.known_.setZero(n, 2);
  s.unknown_.setZero(n, 2);
  // A_inf: psi_j with dpsi/dn = n_j on the body and psi = 0 on z = 0; A_jk = -rho int psi_k n_j dS
  Eigen::MatrixXd known = Eigen::MatrixXd::Zero(n, 6), psi(n, 6);
  known.topRows(s.nb_) = s.normals_.transpose();
  s.system_.Solve(known, psi);
  s.psi_body_ = psi.topRows(s.nb_);
  for (int k = 0; k < 6; ++k) s.a_inf_.col(k) = -o.rho_kgpm3 * s.Integrate(s.psi_body_.col(k));

  // Stability: power iteration on the free-surface Dirichlet-to-Neumann map K (phi_fs -> phi_z, body held).
  if (s.nf_ > 0) {
    Eigen::MatrixXd k(n, 1), out(n, 1);
    k.setZero();
    for (int i = 0; i < s.nf_; ++i) k(s.nb_ + i) = 1.0 + 0.5 * dmath::Sin(12.9898 * i);  // deterministic start
    // Converged when the Rayleigh quotient moved by <= 0.1 % over the last 10 iterations. Clustered top
    // eigenvalues (a fine O-grid has many nearly equal short waves) converge slowly in the vector but fast in the
    // value; after 400 iterations the estimate is taken with a further 5 % margin and reported as unconverged.
    constexpr int kMaxIterations = 400, kWindow = 10;
    double history[kWindow] = {};
    double lambda = 0;
    int it = 0;
    bool converged = false;
    for (; it < kMaxIterations; ++it) {
      k.topRows(s.nb_).setZero();
      k /= k.norm();
      s.system_.Solve(k, out);
      out.topRows(s.nb_).setZero();
      lambda = k.col(0).dot(out.col(0));  // Rayleigh quotient of the normalised iterate
      k = out;
      const double old = history[it % kWindow];
      history[it % kWindow] = lambda;
      if (it >= 3 * kWindow && std::abs(lambda - old) <= 1e-3 * std::abs(lambda)) {
        converged = true;
        break;
      }
    }
    StabilityReport& r = s.stability_;
    r.iterations = converged ? it + 1 : it;
    r.converged = converged;
    if (!converged) lambda *= 1.05;
    r.k_max_1pm = lambda;
    r.omega_max_radps = std::sqrt(std::max(0.0, lambda) * o.g_mps2);
    // 5 % margin: the iteration converges from below, and eigenvalues next to the largest converge slowly
    r.dt_limit_s = r.omega_max_radps > 0 ? 1.9 / r.omega_max_radps : std::numeric_limits<double>::infinity();
    const auto [dx_min, which] = SmallestEdge(fs);
    r.dt_estimate_s = 2.0 * std::sqrt(dx_min / (kPi * o.g_mps2));
    char buf[600];
    if (!(lambda > 0)) {
      std::snprintf(buf, sizeof buf,
                    "the free-surface operator's dominant eigenvalue is %.4g (not positive): the discretisation "
                    "is unstable for any time step (check the meshes)",
                    lambda);
      return std::unexpected(std::string(buf));
    }
    if (o.dt_s > r.dt_limit_s) {
      std::snprintf(buf, sizeof buf,
                    "time step %.4g s exceeds the free-surface stability limit %.4g s: the discrete free surface "
                    "carries waves up to omega_max = %.4g rad/s (k_max = %.4g 1/m) and the scheme needs "
                    "omega_max dt <= 2 (checked with a 5 %% margin); the smallest free-surface panel edge is %.4g m (panel %d; the panel-size "
                    "estimate 2 sqrt(dx/(pi g)) is %.4g s); use a smaller time step or larger panels",
                    o.dt_s, r.dt_limit_s, r.omega_max_radps, lambda, dx_min, which, r.dt_estimate_s);
      return std::unexpected(std::string(buf));
    }
    const double nu_max = o.beach_nu_max_1ps;
    if (nu_max * o.dt_s > 1.0) {
      std::snprintf(buf, sizeof buf,
                    "beach damping %.4g 1/s times the time step %.4g s exceeds 1: the explicit beach is unstable",
                    nu_max, o.dt_s);
      return std::unexpected(std::string(buf));
    }
  }
  return s;
}

std::expected<void, std::string> RankineTimeDomain::SetPrescribedMotion(const PrescribedMotion& m) {
  if (m.mode < 0 || m.mode > 5) return std::unexpected("prescribed motion: mode " + std::to_string(m.mode) + " not 0..5");
  if (!std::isfinite(m.amplitude) || !std::isfinite(m.omega_radps) || !std::isfinite(m.ramp_s))
    return std::unexpected("prescribed motion: amplitude, frequency and ramp must be finite");
  kind_ = MotionKind::kPrescribed;
  prescribed_ = m;
  Motion(t_, xi_, xi_dot_, xi_ddot_);
  return {};
}

std::expected<void, std::string> RankineTimeDomain::SetFreeMotion(const FreeMotion& m) {
  Matrix6d mask = Matrix6d::Zero();
  for (int j = 0; j < 6; ++j) mask(j, j) = m.free[static_cast<std::size_t>(j)] ? 1.0 : 0.0;
  if (mask.trace() == 0) return std::unexpected("free motion: no mode is free");
  // held modes: identity rows so their acceleration solves to 0
  const Matrix6d lhs = mask * (m.mass + a_inf_) * mask + (Matrix6d::Identity() - mask);
  Eigen::PartialPivLU<Matrix6d> lu(lhs);
  const Eigen::Vector<double, 6> d = lu.matrixLU().diagonal().cwiseAbs();
  static const char* kNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int j = 0; j < 6; ++j)
    if (!(d(j) > 1e-12 * d.maxCoeff()))
      return std::unexpected(std::string("free motion: M + A_inf is singular on the free modes (near ") + kNames[j] +
                             "): give every free mode its mass or inertia");
  kind_ = MotionKind::kFree;
  free_ = m;
  free_mask_ = mask;
  free_lu_ = lu;
  xi_ = free_mask_ * m.initial_position;
  xi_dot_ = free_mask_ * m.initial_velocity;
  half_step_started_ = false;
  SolveAndForces();
  return {};
}

void RankineTimeDomain::Motion(double t, Vector6d& xi, Vector6d& xi_dot, Vector6d& xi_ddot) const {
  xi.setZero();
  xi_dot.setZero();
  xi_ddot.setZero();
  if (kind_ != MotionKind::kPrescribed) return;
  const auto [r, r1, r2] = Ramp{prescribed_.ramp_s}.Eval(t);
  const double w = prescribed_.omega_radps, a = prescribed_.amplitude;
  double s = 0, c = 0;
  dmath::SinCos(w * t, &s, &c);
  const int j = prescribed_.mode;
  xi(j) = a * r * s;
  xi_dot(j) = a * (r1 * s + r * w * c);
  xi_ddot(j) = a * (r2 * s + 2.0 * r1 * w * c - r * w * w * s);
}

waves::PlaneWave RankineTimeDomain::IncidentPlaneWave() const {
  waves::PlaneWave w;
  w.amplitude_m = wave_.amplitude_m;
  w.omega_radps = wave_.omega_radps;
  w.k_1pm = waves::DeepWaterWavenumber(wave_.omega_radps, o_.g_mps2);
  w.to_rad = wave_.direction_rad;
  w.phase_rad = wave_.phase_rad;
  return w;
}

double RankineTimeDomain::IncidentElevation(const Eigen::Vector3d& x, double t) const {
  if (!wave_.active()) return 0;
  return Ramp{wave_.ramp_s}.Eval(t)[0] * waves::Elevation(IncidentPlaneWave(), x.x(), x.y(), t);
}

void RankineTimeDomain::IncidentOnBody(double t) {
  if (!wave_.active()) {
    dphiI_dn_.setZero();
    dphiIt_dn_.setZero();
    phiIt_body_.setZero();
    return;
  }
  const waves::PlaneWave w = IncidentPlaneWave();
  const auto [r, r1, r2] = Ramp{wave_.ramp_s}.Eval(t);
  (void)r2;
  for (int i = 0; i < nb_; ++i) {
    // the ramped potential r(t) phi_I: its gradient r grad phi_I, and d/dt of both (r' phi_I + r phi_I,t)
    const waves::WavePoint p = waves::AtPoint(w, o_.rho_kgpm3, o_.g_mps2, body_centroids_(0, i),
                                              body_centroids_(1, i), -body_centroids_(2, i), t);
    const Eigen::Vector3d grad(p.vx_mps, p.vy_mps, p.w_up_mps);
    const Eigen::Vector3d grad_t(p.ax_mps2, p.ay_mps2, p.a_up_mps2);
    const Eigen::Vector3d n = body_normals_.col(i);
    dphiI_dn_(i) = r * grad.dot(n);
    dphiIt_dn_(i) = (r1 * grad + r * grad_t).dot(n);
    phiIt_body_(i) = r1 * p.potential_m2ps + r * p.phi_t_m2ps2;
  }
}

// The 6 x n_body products of the step as plain loops summed in panel order: through Eigen they would go to BLAS
// gemv (EIGEN_USE_BLAS), whose kernel, and so the last bits, depend on the CPU.
void RankineTimeDomain::NormalComponent(const Vector6d& v, Eigen::Ref<Eigen::VectorXd> out) const {
  for (int i = 0; i < nb_; ++i) {
    double a = 0;
    for (int j = 0; j < 6; ++j) a += normals_(j, i) * v(j);
    out(i) = a;
  }
}

Vector6d RankineTimeDomain::Integrate(const Eigen::Ref<const Eigen::VectorXd>& f) const {
  Vector6d sum = Vector6d::Zero();
  for (int i = 0; i < nb_; ++i)
    for (int j = 0; j < 6; ++j) sum(j) += normals_area_(j, i) * f(i);
  return sum;
}

void RankineTimeDomain::SolveAndForces() {
  IncidentOnBody(t_);
  // k1: phi (body Neumann, free-surface Dirichlet); k2: phi_t (free motion: without the A_inf part)
  auto k1 = known_.col(0), k2 = known_.col(1);
  NormalComponent(xi_dot_, k1.head(nb_));
  k1.head(nb_) -= dphiI_dn_;
  k1.tail(nf_) = phi_fs_;
  if (kind_ == MotionKind::kPrescribed) {
    NormalComponent(xi_ddot_, k2.head(nb_));
    k2.head(nb_) -= dphiIt_dn_;
  } else {
    k2.head(nb_) = -dphiIt_dn_;
  }
  k2.tail(nf_) = -o_.g_mps2 * zeta_now_;
  auto x1 = unknown_.col(0);
  system_.SolveStep(k1, k2, x1, phit_body_);
  phi_body_ = x1.head(nb_);
  phiz_fs_ = x1.tail(nf_);
  f_dist_ = o_.rho_kgpm3 * Integrate(phit_body_);
  f_fk_ = o_.rho_kgpm3 * Integrate(phiIt_body_);
  if (kind_ == MotionKind::kFree) {
    f_rest_.noalias() = -free_.restoring * xi_;
    Vector6d rhs = f_dist_ + f_fk_ + f_rest_ - free_.extra_damping * xi_dot_;
    rhs = free_mask_ * rhs;
    xi_ddot_ = free_lu_.solve(rhs);
  } else {
    f_rest_.setZero();
  }
}

void RankineTimeDomain::Step() {
  const double dt = o_.dt_s, g = o_.g_mps2;
  zeta_prev_ = zeta_;
  // kinematic condition, explicit in phi_z^n, with the beach
  zeta_.array() += dt * (phiz_fs_.array() - 2.0 * nu_.array() * zeta_.array() +
                         nu_.array().square() / g * phi_fs_.array());
  // dynamic condition, implicit in the new zeta
  phi_fs_ -= (dt * g) * zeta_;
  // zeta is the half-step value zeta^{n+1/2} of the leapfrog reading of the scheme; phi_t = -g zeta at t^{n+1}
  // needs zeta at t^{n+1}: second-order extrapolation from the last two half steps
  zeta_now_ = 1.5 * zeta_ - 0.5 * zeta_prev_;
  t_ += dt;
  ++steps_;
  if (kind_ == MotionKind::kFree) {
    // leapfrog: velocities at half steps, positions at whole steps; the body condition at t^{n+1} takes the
    // velocity extrapolated from the half step with the last acceleration (second-order; symplectic Euler's
    // half-step lag cost 1.2 % of the S-175 heave period at dt = 0.2 s)
    if (!half_step_started_) xi_dot_half_ = xi_dot_ + (0.5 * dt) * xi_ddot_;
    else xi_dot_half_ += dt * xi_ddot_;
    half_step_started_ = true;
    xi_dot_half_ = free_mask_ * xi_dot_half_;
    xi_ += dt * xi_dot_half_;
    xi_dot_ = xi_dot_half_ + (0.5 * dt) * xi_ddot_;
  } else {
    Motion(t_, xi_, xi_dot_, xi_ddot_);
  }
  SolveAndForces();
}

}  // namespace shipsim::panel

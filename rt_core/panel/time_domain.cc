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

// Smallest edge of the free-surface panels (and which panel); the largest in *dx_max.
std::pair<double, int> SmallestEdge(const Mesh& fs, double* dx_max = nullptr) {
  double dx_min = std::numeric_limits<double>::infinity();
  int which = -1;
  if (dx_max) *dx_max = 0;
  for (int k = 0; k < fs.size(); ++k) {
    const Panel& p = fs.panels[static_cast<std::size_t>(k)];
    const int nv = p.v[3] == p.v[2] ? 3 : 4;
    for (int e = 0; e < nv; ++e) {
      const double l = (fs.vertices[static_cast<std::size_t>(p.v[static_cast<std::size_t>(e)])] -
                        fs.vertices[static_cast<std::size_t>(p.v[static_cast<std::size_t>((e + 1) % nv)])])
                           .norm();
      if (dx_max && l > *dx_max) *dx_max = l;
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
  if (o.maneuvering && o.convection != Convection::kSemiLagrangian && o.speed_in_free_surface)
    return std::unexpected(std::string("maneuvering: the free surface is carried by the semi-Lagrangian march only "
                                       "(the explicit one is unstable at any time step: docs/forward_speed.md)"));
  s.basis_.u0_mps = o.forward_speed_mps;
  if (o.forward_speed_mps != 0 || o.maneuvering) {
    if (!std::isfinite(o.forward_speed_mps))
      return std::unexpected(std::string("forward speed: must be finite"));
    if (fs.rows <= 0 || s.nf_ == 0)
      return std::unexpected(std::string("forward speed needs a structured free surface (the O-grid of "
                                         "free_surface_mesh.h): the U d/dx terms are taken on its spline"));
    if (o.speed_in_free_surface) {
      // deterministic: the spline's separable solve, whose bits do not depend on the CPU (UMFPACK's go through BLAS)
      auto conv = UniformStreamConvection::Build(
          fs, o.forward_speed_mps, o.dt_s,
          s.system_.deterministic() ? SplineSolver::kSeparable : SplineSolver::kUmfpack);
      if (!conv) return std::unexpected("forward speed: " + conv.error());
      s.convection_.emplace(std::move(*conv));
    }
    auto grad = SurfaceGradient::Build(body);
    if (!grad) return std::unexpected("forward speed: the body's surface gradient (for U dphi/dx): " + grad.error());
    s.body_gradient_.emplace(std::move(*grad));
    s.zeta_foot_.setZero(s.nf_);
    s.phi_foot_.setZero(s.nf_);
    s.phiz_foot_.setZero(s.nf_);
    s.fs_dx_.setZero(s.nf_);
    s.pt_body_.setZero(s.nb_);
    s.body_grad_.setZero(3, s.nb_);
    s.fs_dy_.setZero(s.nf_);
    s.rot_body_.setZero(s.nb_);
  }
  s.phix_body_.setZero(s.nb_);
  s.phiy_body_.setZero(s.nb_);
  for (int i = 0; i < s.nf_; ++i) s.fs_r_max_m_ = std::max(s.fs_r_max_m_, s.fs_centroids_.col(i).head<2>().norm());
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
    double dx_max = 0;
    const auto [dx_min, which] = SmallestEdge(fs, &dx_max);
    r.dt_estimate_s = 2.0 * std::sqrt(dx_min / (kPi * o.g_mps2));
    s.fs_dx_min_m_ = dx_min;
    if (o.forward_speed_mps != 0 || o.maneuvering) {
      const double u = std::abs(o.forward_speed_mps);
      r.courant_smallest_panel = u * o.dt_s / dx_min;
      r.courant_largest_panel = dx_max > 0 ? u * o.dt_s / dx_max : 0;
      r.panel_froude_smallest_panel = u / std::sqrt(o.g_mps2 * dx_min);
      r.panel_froude_largest_panel = dx_max > 0 ? u / std::sqrt(o.g_mps2 * dx_max) : 0;
      // the filter scales with the Courant number up to 0.1: the interpolation's growth is of the order of the
      // shift (it is the identity at U = 0), and U -> 0 must give the zero-speed step
      s.filter_eps_ = o.speed_filter * std::min(1.0, r.courant_smallest_panel / 0.1);
      if (s.convection_) {
        r.inflow_panels = s.convection_->inflow_count(UniformStreamConvection::kFull);
        r.clamped_panels = s.convection_->clamped_count(UniformStreamConvection::kFull);
      }
    }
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

std::expected<void, std::string> RankineTimeDomain::SetFreeSurfaceState(const Eigen::VectorXd& zeta_half,
                                                                         const Eigen::VectorXd& phi) {
  if (zeta_half.size() != nf_ || phi.size() != nf_)
    return std::unexpected("free-surface state: " + std::to_string(zeta_half.size()) + " elevations and " +
                           std::to_string(phi.size()) + " potentials for " + std::to_string(nf_) + " panels");
  zeta_ = zeta_half;
  zeta_prev_ = zeta_half;
  zeta_now_ = zeta_half;
  phi_fs_ = phi;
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

Eigen::Vector2d RankineTimeDomain::EarthPoint(const Eigen::Vector3d& x) const {
  if (!o_.maneuvering) return {x.x() + o_.forward_speed_mps * t_, x.y()};
  double sn = 0, cs = 1;
  if (pose_.heading_rad != 0) dmath::SinCos(pose_.heading_rad, &sn, &cs);
  return {pose_.x_m + (cs * x.x() - sn * x.y()), pose_.y_m + (sn * x.x() + cs * x.y())};
}

bool RankineTimeDomain::SetBasisFlow(const BasisFlow& b) noexcept {
  if (!o_.maneuvering || !std::isfinite(b.u0_mps) || !std::isfinite(b.v0_mps) || !std::isfinite(b.r0_radps))
    return false;
  if (b == basis_) return true;
  segment_pose_ = pose_;
  segment_t_ = t_;
  basis_ = b;
  feet_stale_ = true;
  UpdateFilter();
  return true;
}

bool RankineTimeDomain::SetFramePose(const FramePose& pose) noexcept {
  if (!o_.maneuvering || !std::isfinite(pose.x_m) || !std::isfinite(pose.y_m) || !std::isfinite(pose.heading_rad))
    return false;
  pose_ = segment_pose_ = pose;
  segment_t_ = t_;
  return true;
}

void RankineTimeDomain::Restart() noexcept {
  t_ = 0;
  steps_ = 0;
  for (Eigen::VectorXd* v : {&zeta_, &zeta_prev_, &zeta_now_, &phi_fs_, &phiz_fs_, &phi_body_, &phit_body_})
    v->setZero();
  known_.setZero();
  unknown_.setZero();
  if (convection_) {
    convection_->ResetFeet();
    zeta_foot_.setZero();
    phi_foot_.setZero();
    phiz_foot_.setZero();
  }
  pose_ = segment_pose_ = FramePose{};
  segment_t_ = 0;
  if (o_.maneuvering) {
    basis_ = BasisFlow{o_.forward_speed_mps, 0, 0};
    feet_stale_ = false;  // the feet are Build()'s again, which are this basis flow's (as after Create)
    UpdateFilter();
  }
  xi_.setZero();
  xi_dot_.setZero();
  xi_ddot_.setZero();
  xi_dot_half_.setZero();
  half_step_started_ = false;
  if (kind_ == MotionKind::kFree) {
    xi_ = free_mask_ * free_.initial_position;
    xi_dot_ = free_mask_ * free_.initial_velocity;
  } else {
    Motion(t_, xi_, xi_dot_, xi_ddot_);
  }
  SolveAndForces();
}

// The filter scales with the Courant number of the fastest free-surface point (the filter's comment in Create).
void RankineTimeDomain::UpdateFilter() {
  if (!(fs_dx_min_m_ > 0)) return;
  const double speed = std::hypot(basis_.u0_mps, basis_.v0_mps) + std::abs(basis_.r0_radps) * fs_r_max_m_;
  filter_eps_ = o_.speed_filter * std::min(1.0, speed * o_.dt_s / fs_dx_min_m_ / 0.1);
}

double RankineTimeDomain::IncidentElevation(const Eigen::Vector3d& x, double t) const {
  if (!wave_.active()) return 0;
  if (o_.maneuvering) {
    const Eigen::Vector2d e = EarthPoint(x);
    return Ramp{wave_.ramp_s}.Eval(t)[0] * waves::Elevation(IncidentPlaneWave(), e.x(), e.y(), t);
  }
  // the wave is fixed in space: body point x is at x + U t there (exactly x at zero speed)
  const double xs = forward_speed() ? x.x() + o_.forward_speed_mps * t : x.x();
  return Ramp{wave_.ramp_s}.Eval(t)[0] * waves::Elevation(IncidentPlaneWave(), xs, x.y(), t);
}

void RankineTimeDomain::IncidentOnBody(double t) {
  if (!wave_.active()) {
    dphiI_dn_.setZero();
    dphiIt_dn_.setZero();
    phiIt_body_.setZero();
    return;
  }
  if (o_.maneuvering) {
    IncidentOnBodyManeuvering(t);
    return;
  }
  const waves::PlaneWave w = IncidentPlaneWave();
  const auto [r, r1, r2] = Ramp{wave_.ramp_s}.Eval(t);
  (void)r2;
  // At forward speed the body point x is at x + U t in the wave's frame, and the body condition needs the time
  // derivative in the moving frame, d/dt + U d/dx of the fixed frame's; for a plane wave d/dx = -(k cos b / omega)
  // d/dt, so that is (omega_e / omega) d/dt, omega_e the encounter frequency. The pressure's -rho (d/dt - U d/dx)
  // phi_I is the fixed frame's d/dt: phiIt_body_ as at zero speed.
  const double u = o_.forward_speed_mps;
  const double encounter = forward_speed() ? 1.0 - u * w.k_1pm * dmath::Cos(w.to_rad) / w.omega_radps : 1.0;
  for (int i = 0; i < nb_; ++i) {
    // the ramped potential r(t) phi_I: its gradient r grad phi_I, and d/dt of both (r' phi_I + r phi_I,t)
    const double xs = forward_speed() ? body_centroids_(0, i) + u * t : body_centroids_(0, i);
    const waves::WavePoint p =
        waves::AtPoint(w, o_.rho_kgpm3, o_.g_mps2, xs, body_centroids_(1, i), -body_centroids_(2, i), t);
    const Eigen::Vector3d grad(p.vx_mps, p.vy_mps, p.w_up_mps);
    const Eigen::Vector3d grad_t = encounter * Eigen::Vector3d(p.ax_mps2, p.ay_mps2, p.a_up_mps2);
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

void RankineTimeDomain::AddMTerms(const Vector6d& v, Eigen::Ref<Eigen::VectorXd> out) const {
  if (o_.maneuvering) {
    for (int i = 0; i < nb_; ++i) {
      const Eigen::Vector3d x = body_centroids_.col(i);
      out(i) += MTermDot(basis_, x, x - o_.reference_point, body_normals_.col(i), v, o_.rotation_m_terms);
    }
    return;
  }
  const double u = o_.forward_speed_mps;
  for (int i = 0; i < nb_; ++i) out(i) += u * (v(4) * body_normals_(2, i) - v(5) * body_normals_(1, i));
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
  if (forward_speed()) AddMTerms(xi_, k1.head(nb_));
  k1.head(nb_) -= dphiI_dn_;
  k1.tail(nf_) = phi_fs_;
  if (kind_ == MotionKind::kPrescribed) {
    NormalComponent(xi_ddot_, k2.head(nb_));
    if (forward_speed()) AddMTerms(xi_dot_, k2.head(nb_));
    k2.head(nb_) -= dphiIt_dn_;
  } else if (forward_speed()) {
    k2.head(nb_).setZero();
    AddMTerms(xi_dot_, k2.head(nb_));  // free: the xi_ddot part is A_inf's
    k2.head(nb_) -= dphiIt_dn_;
  } else {
    k2.head(nb_) = -dphiIt_dn_;
  }
  k2.tail(nf_) = -o_.g_mps2 * zeta_now_;
  if (o_.maneuvering && o_.speed_in_free_surface) {
    convection_->Gradient(phi_fs_, fs_dx_, fs_dy_);  // phi_t = W . grad phi - g zeta on z = 0
    for (int i = 0; i < nf_; ++i) {
      const Eigen::Vector2d w = FrameVelocity(basis_, fs_centroids_(0, i), fs_centroids_(1, i));
      k2(nb_ + i) += w.x() * fs_dx_(i) + w.y() * fs_dy_(i);
    }
  } else if (forward_speed() && o_.speed_in_free_surface) {
    convection_->Dx(phi_fs_, fs_dx_);
    k2.tail(nf_) += o_.forward_speed_mps * fs_dx_;  // phi_t = U phi_x - g zeta on z = 0
  }
  auto x1 = unknown_.col(0);
  system_.SolveStep(k1, k2, x1, phit_body_);
  phi_body_ = x1.head(nb_);
  phiz_fs_ = x1.tail(nf_);
  if (forward_speed()) DisturbanceForceAtSpeed();
  else f_dist_ = o_.rho_kgpm3 * Integrate(phit_body_);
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
  if (forward_speed() && o_.speed_in_free_surface) {
    StepFreeSurfaceAtSpeed();
  } else {
    // kinematic condition, explicit in phi_z^n, with the beach
    zeta_.array() += dt * (phiz_fs_.array() - 2.0 * nu_.array() * zeta_.array() +
                           nu_.array().square() / g * phi_fs_.array());
    // dynamic condition, implicit in the new zeta
    phi_fs_ -= (dt * g) * zeta_;
  }
  // zeta is the half-step value zeta^{n+1/2} of the leapfrog reading of the scheme; phi_t = -g zeta at t^{n+1}
  // needs zeta at t^{n+1}: second-order extrapolation from the last two half steps
  zeta_now_ = 1.5 * zeta_ - 0.5 * zeta_prev_;
  t_ += dt;
  ++steps_;
  if (o_.maneuvering) pose_ = AdvancePose(segment_pose_, basis_, t_ - segment_t_);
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

// The body's dphi/dx and pressure (for output and the drift to come) and the disturbance force at speed.
void RankineTimeDomain::DisturbanceForceAtSpeed() {
  // dphi/dx = the tangential gradient's x + n_x dphi/dn (the body condition's, column 0 of the knowns); the
  // pressure's phi_t - U phi_x
  const auto phin = known_.col(0);
  body_gradient_->Tangential(phi_body_, body_grad_);
  for (int i = 0; i < nb_; ++i) phix_body_(i) = body_grad_(0, i) + body_normals_(0, i) * phin(i);
  if (o_.maneuvering) {
    DisturbanceForceManeuvering();
    return;
  }
  pt_body_ = phit_body_ - o_.forward_speed_mps * phix_body_;
  // The forces in the m-term form (Tuck's theorem: int n_j U dphi/dx dS = int m_j phi dS for a flow tangent to the
  // hull): F_j = rho int (phi_t n_j - m_j phi) dS. With the free surface at zero speed this keeps the
  // Timman-Newman reciprocity exactly; with the Neumann-Kelvin free surface a waterline integral remains. The direct
  // integral of U phi_x differs from it by what the uniform stream's flow through the hull makes
  // (docs/forward_speed.md measures all three).
  f_dist_ = o_.rho_kgpm3 * Integrate(phit_body_);
  double s5 = 0, s6 = 0;
  for (int i = 0; i < nb_; ++i) {
    s5 += body_area_(i) * body_normals_(2, i) * phi_body_(i);
    s6 += body_area_(i) * body_normals_(1, i) * phi_body_(i);
  }
  const double u = o_.forward_speed_mps;
  f_dist_(4) -= o_.rho_kgpm3 * u * s5;  // m_5 = U n_3
  f_dist_(5) += o_.rho_kgpm3 * u * s6;  // m_6 = -U n_2
}

// The free-surface conditions at forward speed (convection.h has the derivation of both schemes).
void RankineTimeDomain::StepFreeSurfaceAtSpeed() {
  const double dt = o_.dt_s, g = o_.g_mps2, u = o_.forward_speed_mps;
  UniformStreamConvection& c = *convection_;
  if (o_.maneuvering && feet_stale_) {
    convection_misses_ += c.SetFrameMotion(basis_.u0_mps, basis_.v0_mps, basis_.r0_radps, dt);
    feet_stale_ = false;
  }
  if (o_.convection == Convection::kSemiLagrangian) {
    // along the water's paths: the old values at the foot x + U dt, phi_z^n at the path's midpoint in time
    c.Shift(zeta_, UniformStreamConvection::kFull, zeta_foot_);
    c.Shift(phi_fs_, UniformStreamConvection::kFull, phi_foot_);
    c.Shift(phiz_fs_, UniformStreamConvection::kHalf, phiz_foot_);
    zeta_.array() = zeta_foot_.array() + dt * (phiz_foot_.array() - 2.0 * nu_.array() * zeta_foot_.array() +
                                               nu_.array().square() / g * phi_foot_.array());
    c.Shift(zeta_, UniformStreamConvection::kHalf, zeta_foot_);  // zeta^{n+1/2} at the midpoint
    phi_fs_ = phi_foot_ - (dt * g) * zeta_foot_;
    // the spline's interpolation on the O-grid is not a contraction: without this weak fourth-difference filter
    // the step matrix has eigenvalues up to 1.01 (docs/forward_speed.md, the spectrum test)
    c.Filter(zeta_, filter_eps_);
    c.Filter(phi_fs_, filter_eps_);
  } else {
    c.Dx(zeta_, fs_dx_);
    zeta_.array() += dt * (phiz_fs_.array() + u * fs_dx_.array() - 2.0 * nu_.array() * zeta_.array() +
                           nu_.array().square() / g * phi_fs_.array());
    c.Dx(phi_fs_, fs_dx_);
    phi_fs_ += (dt * u) * fs_dx_ - (dt * g) * zeta_;
  }
}

}  // namespace shipsim::panel

#include "rt_core/panel/drift.h"

#include <algorithm>

#include "rt_core/panel/mesh_internal.h"
#include "rt_core/waves.h"

namespace shipsim::panel {

namespace {
constexpr const char* kTermNames[DriftTerms::kCount] = {"waterline",      "hydrostatic_n2", "velocity_squared",
                                                        "hydrostatic_n1", "pressure_n1",    "delta_grad",
                                                        "displacement_2", "total"};

// The paper's H (eq. 9): the second-order part of the body-to-earth rotation of a vector
Eigen::Matrix3d SecondOrderRotation(const Eigen::Vector3d& a) {
  Eigen::Matrix3d h;
  h << -(a(1) * a(1) + a(2) * a(2)), 0, 0,  //
      2 * a(0) * a(1), -(a(0) * a(0) + a(2) * a(2)), 0,  //
      2 * a(0) * a(2), 2 * a(1) * a(2), -(a(0) * a(0) + a(1) * a(1));
  return 0.5 * h;
}
}  // namespace

const char* DriftTerms::Name(int i) { return i >= 0 && i < kCount ? kTermNames[i] : "?"; }

Vector6d& DriftTerms::operator[](int i) {
  switch (i) {
    case 0: return waterline;
    case 1: return hydrostatic_n2;
    case 2: return velocity_squared;
    case 3: return hydrostatic_n1;
    case 4: return pressure_n1;
    case 5: return delta_grad;
    case 6: return displacement_2;
    default: return total;
  }
}

const Vector6d& DriftTerms::operator[](int i) const { return const_cast<DriftTerms&>(*this)[i]; }

void DriftTerms::SetZero() {
  for (int i = 0; i < kCount; ++i) (*this)[i].setZero();
}

std::expected<DriftIntegrator, std::string> DriftIntegrator::Create(const Mesh& body, const RankineTimeDomain& solver,
                                                                    const DriftOptions& o) {
  if (body.size() != solver.system().n_body())
    return std::unexpected("drift: the body mesh has " + std::to_string(body.size()) +
                           " panels, the solver was built for " + std::to_string(solver.system().n_body()));
  auto grad = SurfaceGradient::Build(body, o.gradient);
  if (!grad) return std::unexpected("drift: body surface gradient: " + grad.error());
  auto wl = WaterlineOperator::Build(body, o.waterline_order);
  if (!wl) return std::unexpected("drift: waterline: " + wl.error());
  DriftIntegrator d;
  d.gradient_ = std::move(*grad);
  d.waterline_ = std::move(*wl);
  const int nb = body.size();
  const Eigen::Vector3d xr = solver.options().reference_point;
  d.centroids_.resize(3, nb);
  d.normals_.resize(3, nb);
  d.area_.resize(nb);
  d.gen_normals_.resize(6, nb);
  for (int i = 0; i < nb; ++i) {
    const Panel& p = body.panels[static_cast<std::size_t>(i)];
    d.centroids_.col(i) = p.centroid;
    d.normals_.col(i) = p.normal;
    d.area_(i) = p.area_m2;
    d.gen_normals_.col(i).head<3>() = p.normal;
    d.gen_normals_.col(i).tail<3>() = (p.centroid - xr).cross(p.normal);
  }
  d.by_parts_ = o.delta_grad_by_parts;
  if (d.by_parts_) d.BuildEdges(body);
  d.phit_d_.setZero(nb);
  d.zeta_wl_.setZero(d.waterline_.size());
  d.zeta_r_.setZero(d.waterline_.size());
  d.grad_phi_.setZero(3, nb);
  d.grad_phit_.setZero(3, nb);
  if (solver.forward_speed()) {
    d.grad_phi_d_.setZero(3, nb);
    d.dn_phix_.setZero(nb);
    d.dn_phiy_.setZero(nb);
    d.component_.setZero(nb);
    for (auto& m : d.hessian_work_) m.setZero(3, nb);
  }
  return d;
}

void DriftIntegrator::BuildEdges(const Mesh& body) {
  edges_.clear();
  open_edges_ = 0;
  for (const auto& [ends, use] : mesh_detail::Edges(body)) {
    BodyEdge& e = edges_.emplace_back();
    open_edges_ += std::max(0, use.count - 2);  // a third panel on one edge: its part is left out, counted as open
    for (const int i : use.first) {
      if (i < 0) break;
      const Panel& p = body.panels[static_cast<std::size_t>(i)];
      EdgeSide& sd = e.side[static_cast<std::size_t>(e.sides++)];
      sd.panel = i;
      const Eigen::Vector3d n = p.normal, c = p.centroid;
      const Eigen::Vector3d a = body.vertices[static_cast<std::size_t>(ends.first)];
      const Eigen::Vector3d b = body.vertices[static_cast<std::size_t>(ends.second)];
      sd.a = a - (a - c).dot(n) * n;
      sd.b = b - (b - c).dot(n) * n;
      sd.length_m = (sd.b - sd.a).norm();
      Eigen::Vector3d nu = (sd.b - sd.a).cross(n);
      if (nu.norm() > 0) nu.normalize();
      if (nu.dot(0.5 * (sd.a + sd.b) - c) < 0) nu = -nu;
      sd.nu = nu;
    }
  }
  const std::vector<WaterlineEdge>& wl = waterline_.edges();
  for (BodyEdge& e : edges_) {
    if (e.sides == 2) {
      const Eigen::Vector3d m = 0.5 * (e.side[0].a + e.side[0].b);
      const double d0 = (m - body.panels[static_cast<std::size_t>(e.side[0].panel)].centroid).norm();
      const double d1 = (m - body.panels[static_cast<std::size_t>(e.side[1].panel)].centroid).norm();
      e.w0 = d1 / (d0 + d1);
      e.w1 = d0 / (d0 + d1);
      continue;
    }
    // one panel: the waterline edge it is, by its owning panel and midpoint
    const Eigen::Vector3d m = 0.5 * (e.side[0].a + e.side[0].b);
    double best = 1e300;
    for (int j = 0; j < static_cast<int>(wl.size()); ++j) {
      if (wl[static_cast<std::size_t>(j)].panel != e.side[0].panel) continue;
      const double dist = (wl[static_cast<std::size_t>(j)].midpoint - m).norm();
      if (dist < best) {
        best = dist;
        e.waterline = j;
      }
    }
    if (e.waterline < 0 || best > 1e-3 * e.side[0].length_m + 1e-9) {
      e.waterline = -1;
      ++open_edges_;
    }
  }
}

void DriftIntegrator::Evaluate(const RankineTimeDomain& solver, DriftTerms& out) {
  out.SetZero();
  // another solver than the one this was created for: nothing rather than reading past the workspace
  if (solver.system().n_body() != static_cast<int>(area_.size())) return;
  const TimeDomainOptions& o = solver.options();
  const double rho = o.rho_kgpm3, g = o.g_mps2, t = solver.time_s();
  const Eigen::Vector3d xr = o.reference_point;
  const int nb = static_cast<int>(area_.size());
  const Vector6d& xi = solver.position();
  const Vector6d& xi_ddot = solver.acceleration();
  const Eigen::Vector3d xt = xi.head<3>(), alpha = xi.tail<3>();
  const Eigen::Matrix3d h = SecondOrderRotation(alpha);

  // the disturbance's pressure phi_t (at speed phi_t - U phi_x) on the body (free motion: with the A_inf part
  // psi xi_ddot of phi_t)
  const double u = o.forward_speed_mps;
  const bool speed = solver.forward_speed();
  if (speed && dn_phix_.size() != nb) return;  // created for a solver at zero speed
  phit_d_ = solver.body_pressure_phi_t();
  if (solver.free_motion()) {
    const Eigen::MatrixXd& psi = solver.body_psi();
    for (int i = 0; i < nb; ++i) {
      double a = 0;
      for (int j = 0; j < 6; ++j) a += psi(i, j) * xi_ddot(j);
      phit_d_(i) += a;
    }
  }
  // tangential gradients of the disturbance by the surface fit
  gradient_.Tangential(solver.body_potential(), grad_phi_);
  if (!by_parts_) gradient_.Tangential(phit_d_, grad_phit_);  // (by parts delta_grad needs no gradient of phi_t)

  const AiryWave& aw = solver.incident_wave();
  const bool incident = aw.active();
  const waves::PlaneWave w = solver.IncidentPlaneWave();
  const auto [r0, r1, r2] = solver.incident_ramp(t);
  (void)r2;
  const Eigen::Ref<const Eigen::VectorXd> dphi_dn = solver.body_dphi_dn();
  const Eigen::VectorXd& dphiit_dn = solver.incident_dphit_dn();
  if (speed) {  // d/dn phi_x of the disturbance, for the normal part of grad (phi_t - U phi_x)
    for (int i = 0; i < nb; ++i) grad_phi_d_.col(i) = grad_phi_.col(i) + normals_.col(i) * dphi_dn(i);
    if (solver.maneuvering())
      NormalDerivativeOfDxDy(gradient_, normals_, grad_phi_d_, component_, hessian_work_, dn_phix_, dn_phiy_);
    else
      NormalDerivativeOfDx(gradient_, normals_, grad_phi_d_, component_, hessian_work_, dn_phix_);
  }
  const bool maneuvering = solver.maneuvering();
  const BasisFlow& basis = solver.basis_flow();
  double head_sin = 0, head_cos = 1;  // the frame's heading, to turn the incident wave's vectors into its axes
  if (maneuvering && solver.frame_pose().heading_rad != 0)
    dmath::SinCos(solver.frame_pose().heading_rad, &head_sin, &head_cos);
  const auto to_frame = [&](double ex, double ey, double ez) {
    return Eigen::Vector3d(head_cos * ex + head_sin * ey, -head_sin * ex + head_cos * ey, ez);
  };
  // the incident wave is fixed in space: a body point x is at x + U t in its frame (time_domain.h)
  const double x_shift = speed ? u * t : 0.0;

  for (int i = 0; i < nb; ++i) {
    const Eigen::Vector3d x = centroids_.col(i), n = normals_.col(i);
    const Eigen::Vector3d rel = x - xr;
    // incident potential's time derivative and gradients (ramped as the solver ramps them)
    Eigen::Vector3d gi = Eigen::Vector3d::Zero(), git = Eigen::Vector3d::Zero();
    double phiit = 0;
    if (incident) {
      const Eigen::Vector2d e = maneuvering ? solver.EarthPoint(x) : Eigen::Vector2d(x.x() + x_shift, x.y());
      const waves::WavePoint p = waves::AtPoint(w, rho, g, e.x(), e.y(), -x.z(), t);
      const Eigen::Vector3d v = to_frame(p.vx_mps, p.vy_mps, p.w_up_mps);
      const Eigen::Vector3d a = to_frame(p.ax_mps2, p.ay_mps2, p.a_up_mps2);
      gi = r0 * v;
      git = r1 * v + r0 * a;
      phiit = r1 * p.potential_m2ps + r0 * p.phi_t_m2ps2;
    }
    // generalised normal times xi_ddot: the total dPhi_t/dn; the disturbance's is that minus the incident's. At
    // speed the body condition's m-terms add m . xi_dot (m_5 = U n_3, m_6 = -U n_2), the pressure's -U phi_x
    // its -U d/dn phi_x, and the incident's (fixed-frame) pressure gradient is exact in git.
    const Vector6d gn = gen_normals_.col(i);
    double dphidt_dn = gn.dot(xi_ddot) - dphiit_dn(i);
    if (maneuvering) {
      // the m-terms of W and -d/dn (W . grad phi) = -(W_x d/dn phi_x + W_y d/dn phi_y + (d/dn W) . grad phi),
      // d/dn W = r0 (-n_y, n_x)
      const Eigen::Vector2d wv = FrameVelocity(basis, x.x(), x.y());
      const Eigen::Vector3d gd = grad_phi_d_.col(i);
      dphidt_dn += MTermDot(basis, x, rel, n, solver.velocity(), o.rotation_m_terms) -
                   (wv.x() * dn_phix_(i) + wv.y() * dn_phiy_(i) + basis.r0_radps * (-n.y() * gd.x() + n.x() * gd.y()));
    } else if (speed) {
      dphidt_dn += u * (solver.velocity()(4) * n.z() - solver.velocity()(5) * n.y()) - u * dn_phix_(i);
    }
    const Eigen::Vector3d grad_phi = gi + grad_phi_.col(i) + n * dphi_dn(i);
    const Eigen::Vector3d grad_phit =
        by_parts_ ? Eigen::Vector3d(git + n * dphidt_dn) : Eigen::Vector3d(git + grad_phit_.col(i) + n * dphidt_dn);
    const double phit = phiit + phit_d_(i);
    const double area = area_(i);
    const Eigen::Vector3d delta = xt + alpha.cross(rel);
    // first- and second-order changes of the generalised normal
    Vector6d n1, n2;
    n1.head<3>() = alpha.cross(n);
    n1.tail<3>() = xt.cross(n) + alpha.cross(rel.cross(n));
    n2.head<3>() = h * n;
    n2.tail<3>() = h * rel.cross(n) + xt.cross(alpha.cross(n));
    const double z_static = x.z();  // + Z0 = 0: the frame's origin is on the calm waterplane
    out.velocity_squared += (0.5 * rho * grad_phi.squaredNorm() * area) * gn;
    out.delta_grad += (rho * delta.dot(grad_phit) * area) * gn;
    out.hydrostatic_n1 += (rho * g * delta.z() * area) * n1;
    out.pressure_n1 += (rho * phit * area) * n1;
    out.hydrostatic_n2 += (rho * g * z_static * area) * n2;
    out.displacement_2 += (rho * g * (h * rel).z() * area) * gn;
    if (by_parts_)  // the panel's own part of the tangential term by parts: -int f (delta_t . grad_s N) dS
      out.delta_grad.tail<3>() -= (rho * phit_d_(i) * area) * delta.cross(n);
  }
  // the disturbance's phi_t extrapolated to the waterline edges (the waterline term's, below, and by parts the
  // waterline edges')
  waterline_.Extrapolate(phit_d_, zeta_wl_);
  // ... and by parts the edges' part: int_dP f N (delta . nu) dl, f interpolated to the edge (on the waterline the
  // extrapolated value)
  if (by_parts_) {
    constexpr double kGauss = 0.28867513459481287;  // 1 / (2 sqrt 3)
    for (const BodyEdge& e : edges_) {
      double f = 0;
      if (e.sides == 2)
        f = e.w0 * phit_d_(e.side[0].panel) + e.w1 * phit_d_(e.side[1].panel);
      else
        f = e.waterline >= 0 ? zeta_wl_(e.waterline) : phit_d_(e.side[0].panel);
      for (int k = 0; k < e.sides; ++k) {
        const EdgeSide& sd = e.side[static_cast<std::size_t>(k)];
        const Eigen::Vector3d n = normals_.col(sd.panel);
        for (const double s : {0.5 - kGauss, 0.5 + kGauss}) {
          const Eigen::Vector3d x = sd.a + s * (sd.b - sd.a);
          const Eigen::Vector3d rel = x - xr;
          const double dnu = (xt + alpha.cross(rel)).dot(sd.nu);
          Vector6d nn;
          nn.head<3>() = n;
          nn.tail<3>() = rel.cross(n);
          out.delta_grad += (rho * f * dnu * 0.5 * sd.length_m) * nn;
        }
      }
    }
  }

  // waterline: zeta = -Phi_t / g at z = 0, the disturbance's extrapolated from the body's top panels
  const std::vector<WaterlineEdge>& edges = waterline_.edges();
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    const WaterlineEdge& we = edges[static_cast<std::size_t>(e)];
    double phiit = 0;
    if (incident) {
      const Eigen::Vector2d e = maneuvering ? solver.EarthPoint(we.midpoint)
                                            : Eigen::Vector2d(we.midpoint.x() + x_shift, we.midpoint.y());
      const waves::WavePoint p = waves::AtPoint(w, rho, g, e.x(), e.y(), 0.0, t);
      phiit = r1 * p.potential_m2ps + r0 * p.phi_t_m2ps2;
    }
    const double zeta = -(phiit + zeta_wl_(e)) / g;
    const Eigen::Vector3d rel = we.midpoint - xr;
    const double zr = zeta - (xt.z() + alpha.x() * rel.y() - alpha.y() * rel.x());
    zeta_r_(e) = zr;
    Vector6d nw;
    nw.head<3>() = we.normal;
    nw.tail<3>() = rel.cross(we.normal);
    out.waterline += (-0.5 * rho * g * zr * zr * we.length_m) * nw;
  }
  out.total = out.waterline + out.hydrostatic_n2 + out.velocity_squared + out.hydrostatic_n1 + out.pressure_n1 +
              out.delta_grad + out.displacement_2;
}

namespace {

// work[k]'s column i: P H e_k on panel i, the tangential gradient of d phi / dx_k
void TangentialHessian(const SurfaceGradient& gradient, const Eigen::Matrix3Xd& grad_phi, Eigen::VectorXd& component,
                       std::array<Eigen::Matrix3Xd, 3>& work) {
  const Eigen::Index nb = grad_phi.cols();
  if (component.size() != nb) component.resize(nb);
  for (int k = 0; k < 3; ++k) {
    if (work[static_cast<std::size_t>(k)].cols() != nb) work[static_cast<std::size_t>(k)].resize(3, nb);
    component = grad_phi.row(k).transpose();
    gradient.Tangential(component, work[static_cast<std::size_t>(k)]);
  }
}

// H n = T n - (trace T) n on panel i
Eigen::Vector3d HessianTimesNormal(const std::array<Eigen::Matrix3Xd, 3>& work, const Eigen::Vector3d& n,
                                   Eigen::Index i) {
  Eigen::Matrix3d t;
  for (int k = 0; k < 3; ++k) t.col(k) = work[static_cast<std::size_t>(k)].col(i);
  return t * n - t.trace() * n;
}

}  // namespace

void NormalDerivativeOfDx(const SurfaceGradient& gradient, const Eigen::Matrix3Xd& normals,
                          const Eigen::Matrix3Xd& grad_phi, Eigen::VectorXd& component,
                          std::array<Eigen::Matrix3Xd, 3>& work, Eigen::Ref<Eigen::VectorXd> out) {
  TangentialHessian(gradient, grad_phi, component, work);
  for (Eigen::Index i = 0; i < normals.cols(); ++i) out(i) = HessianTimesNormal(work, normals.col(i), i).x();
}

void NormalDerivativeOfDxDy(const SurfaceGradient& gradient, const Eigen::Matrix3Xd& normals,
                            const Eigen::Matrix3Xd& grad_phi, Eigen::VectorXd& component,
                            std::array<Eigen::Matrix3Xd, 3>& work, Eigen::Ref<Eigen::VectorXd> out_x,
                            Eigen::Ref<Eigen::VectorXd> out_y) {
  TangentialHessian(gradient, grad_phi, component, work);
  for (Eigen::Index i = 0; i < normals.cols(); ++i) {
    const Eigen::Vector3d hn = HessianTimesNormal(work, normals.col(i), i);
    out_x(i) = hn.x();
    out_y(i) = hn.y();
  }
}

void DriftRunningMean::Resize(int window) {
  window_ = window > 0 ? window : 1;
  ring_.assign(static_cast<std::size_t>(window_), DriftTerms{});
  count_ = head_ = 0;
  sum_.SetZero();
  mean_.SetZero();
}

void DriftRunningMean::Push(const DriftTerms& sample) {
  if (ring_.empty()) return;
  DriftTerms& slot = ring_[static_cast<std::size_t>(head_)];
  const bool evict = count_ >= window_;
  for (int i = 0; i < DriftTerms::kCount; ++i) {
    if (evict) sum_[i] -= slot[i];
    sum_[i] += sample[i];
  }
  slot = sample;
  head_ = (head_ + 1) % window_;
  if (count_ < window_) ++count_;
  // every full turn of the ring the sum is recomputed from the samples, so that rounding cannot accumulate
  if (head_ == 0 && count_ == window_) {
    sum_.SetZero();
    for (const DriftTerms& s : ring_)
      for (int i = 0; i < DriftTerms::kCount; ++i) sum_[i] += s[i];
  }
  const double inv = 1.0 / count_;
  for (int i = 0; i < DriftTerms::kCount; ++i) mean_[i] = sum_[i] * inv;
}

}  // namespace shipsim::panel

// The mean (second-order) wave drift force by direct pressure integration: the source paper's eq. (9) (Seo & Kim,
// IWWWFB 2011), evaluated each time step on the first-order time-domain solution of time_domain.h and averaged over
// the encounter period with a running window.
//
// Terms, in the seakeeping frame (x fwd, y port, z up), about the solver's reference point x_r, with n the normal
// OUT of the body (the code's; the paper's n points into the body, which flips the sign of every term as printed),
// N = (n, (x - x_r) x n) the generalised normal, delta = xi_T + alpha x (x - x_r) the first-order displacement of a
// body point, Phi the total first-order potential (incident + disturbance):
//   waterline          -1/2 rho g oint_WL zeta_r^2 N dl,  zeta_r = zeta - (xi_3 + alpha_1 y - alpha_2 x)  (the
//                      relative elevation; zeta = -Phi_t / g on z = 0, extrapolated from the body's top panels)
//   hydrostatic_n2     rho g int_SB (z + Z0) N2 dS: the second-order normal in the static pressure; Z0 is the height
//                      of the body frame's origin above the calm waterplane (undefined in the paper; shipsim's frame
//                      has its origin on the waterplane, so Z0 = 0 and z + Z0 is the panel's depth coordinate)
//   velocity_squared   1/2 rho int_SB |grad Phi|^2 N dS
//   hydrostatic_n1     rho g int_SB (xi_3 + alpha_1 y - alpha_2 x) N1 dS
//   pressure_n1        rho int_SB Phi_t N1 dS
//   delta_grad         rho int_SB (delta . grad Phi_t) N dS
// with N1 = (alpha x n, xi_T x n + alpha x ((x - x_r) x n)), N2 = (H n, H ((x - x_r) x n) + xi_T x (alpha x n)) and
// the paper's H = 1/2 [-(a5^2+a6^2) 0 0; 2 a4 a5 -(a4^2+a6^2) 0; 2 a4 a6 2 a5 a6 -(a4^2+a5^2)].
// Beside them, one term the paper does not list:
//   displacement_2     rho g int_SB (H (x - x_r))_z N dS: the static pressure at the point's second-order vertical
//                      displacement. Its horizontal part is rho g V (a4 a6, a5 a6): the mean of alpha x (alpha x
//                      buoyancy), Pinkster's (1980) rotation term; it needs yaw together with roll or pitch.
// total = the sum of all seven.
//
// At forward speed (the solver's Neumann-Kelvin basis, time_domain.h: the uniform stream -U along x in the frame
// moving with the body) the paper's pressure (d/dt - U . grad) Phi replaces Phi_t in pressure_n1, delta_grad and the
// waterline's zeta = -(d/dt - U . grad) Phi / g, with d/dt the moving frame's. For the incident wave that is the fixed
// frame's d/dt at x + U t (exact); for the disturbance it is the solver's body_pressure_phi_t(). The uniform stream
// has no gradient and no steady pressure beyond the hydrostatic, so eq. (9) has no other speed terms in this basis
// (a double-body basis would add its m-terms' second derivatives). The gradient of the disturbance's pressure
// needs d/dn (phi_x): from phi's Hessian H on the body, whose tangential rows come from the tangential gradients of
// grad phi's three components, the rest from H's symmetry and Laplace's trace H = 0 (NormalDerivativeOfDx below).
//
// In the maneuvering frame (TimeDomainOptions::maneuvering, basis_flow.h) the pressure is (d/dt - W . grad) Phi
// with the paper's W(x, y) = (u0 - y r0, v0 + x r0): the incident wave's is the fixed frame's d/dt at the body
// point's place in the earth frame (its vectors turned into the frame's axes), the disturbance's the solver's
// body_pressure_phi_t(), and the normal part of its gradient needs d/dn (W . grad phi) = W_x d/dn phi_x + W_y d/dn
// phi_y + r0 (-n_y, n_x) . grad phi. With DriftRunningMean over an encounter period this is the drift force as it
// varies during a turn.
//
// Gradients: grad Phi = grad phi_I (exact) + the tangential gradient of phi_d on the body (surface_gradient.h) + n
// (dphi_d/dn from the body boundary condition); the same for Phi_t, whose normal derivative is xi_ddot . N - dphi_I,t/dn.
// DriftOptions::delta_grad_by_parts takes delta_grad's tangential part of the disturbance by parts on each flat panel
// instead (grad_s . delta_t = 0 there for a rigid delta): rho sum over the panel edges of phi_t at the edge times
// int N (delta . nu) dl on both its panels (nu the edge's in-plane normal out of the panel), minus rho int phi_t
// (delta x n) dS in the moments; phi_t at an edge interpolated between the two centroids, on the waterline the
// waterline term's extrapolated value. No derivative of phi_t: a check on the fit (docs/seakeeping.md).
// Evaluate() allocates nothing, takes no locks and throws nothing (it can run on the worker with the time step).
#pragma once

#include <Eigen/Core>
#include <array>
#include <expected>
#include <string>
#include <vector>

#include "rt_core/panel/mesh.h"
#include "rt_core/panel/surface_gradient.h"
#include "rt_core/panel/time_domain.h"

namespace shipsim::panel {

struct DriftTerms {
  Vector6d waterline = Vector6d::Zero();
  Vector6d hydrostatic_n2 = Vector6d::Zero();
  Vector6d velocity_squared = Vector6d::Zero();
  Vector6d hydrostatic_n1 = Vector6d::Zero();
  Vector6d pressure_n1 = Vector6d::Zero();
  Vector6d delta_grad = Vector6d::Zero();
  Vector6d displacement_2 = Vector6d::Zero();
  Vector6d total = Vector6d::Zero();

  static constexpr int kCount = 8;  // including total
  static const char* Name(int i);   // "waterline", ..., "total"
  Vector6d& operator[](int i);
  const Vector6d& operator[](int i) const;
  void SetZero();
};

struct DriftOptions {
  int waterline_order = 2;  // extrapolation of Phi_t to the waterline: 1 linear, 2 quadratic (surface_gradient.h)
  SurfaceGradientOptions gradient;
  // delta_grad's tangential part of the disturbance, rho int (delta_t . grad_s phi_d,t) N dS, integrated by parts on
  // each flat panel (below) instead of from the fitted tangential gradient
  bool delta_grad_by_parts = false;
};

// The instantaneous second-order force of eq. (9) on a RankineTimeDomain's current state.
class DriftIntegrator {
 public:
  // body: the mesh the solver was built on. Errors: the operators' (no closed waterline, ...).
  static std::expected<DriftIntegrator, std::string> Create(const Mesh& body, const RankineTimeDomain& solver,
                                                            const DriftOptions& o = {});
  // out = the instantaneous terms (N, N m). No allocation. A solver with another number of body panels than the
  // one given to Create(), or at forward speed when the one given to Create() was not, gives zeros.
  void Evaluate(const RankineTimeDomain& solver, DriftTerms& out);

  const WaterlineOperator& waterline() const { return waterline_; }
  const SurfaceGradient& gradient() const { return gradient_; }
  // the last Evaluate()'s relative wave elevation at the waterline edges (m)
  const Eigen::VectorXd& relative_elevation() const { return zeta_r_; }
  // delta_grad_by_parts: edges bounding one panel off the waterline, or a third one (0 on a welded hull)
  int open_edges() const { return open_edges_; }

 private:
  SurfaceGradient gradient_;
  WaterlineOperator waterline_;
  Eigen::Matrix3Xd centroids_, normals_;  // 3 x nb
  Eigen::VectorXd area_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> gen_normals_;
  // delta_grad by parts: the body's panel edges, each with the one or two panels it bounds (the edge projected on
  // each panel's plane, its in-plane normal out of that panel), the weights that interpolate a centroid field to it
  // and, on the waterline, the waterline edge whose extrapolated value it takes
  struct EdgeSide {
    int panel = -1;
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero(), nu = Eigen::Vector3d::Zero();
    double length_m = 0;
  };
  struct BodyEdge {
    std::array<EdgeSide, 2> side;
    int sides = 0;
    double w0 = 1, w1 = 0;
    int waterline = -1;
  };
  void BuildEdges(const Mesh& body);
  bool by_parts_ = false;
  std::vector<BodyEdge> edges_;
  int open_edges_ = 0;  // see open_edges()
  // workspace
  Eigen::VectorXd phit_d_, zeta_wl_, zeta_r_;
  Eigen::Matrix3Xd grad_phi_, grad_phit_;
  // forward speed only: grad phi of the disturbance, d/dn phi_x, NormalDerivativeOfDx's workspace
  Eigen::Matrix3Xd grad_phi_d_;
  Eigen::VectorXd dn_phix_, dn_phiy_, component_;  // dn_phiy_: maneuvering only
  std::array<Eigen::Matrix3Xd, 3> hessian_work_;
};

// d/dn (d phi / dx) on each panel from grad phi (3 x nb, on the panels of `gradient`'s mesh) and the normals n (3 x
// nb): with T = P H (P = I - n n^T, H the Hessian of phi), whose column k is the tangential gradient of d phi / dx_k,
// H n = T n - (trace T) n (symmetry, and trace H = 0), so d/dn (phi_x) = (T n)_x - n_x trace T. work: 3 x nb
// matrices, three of them (resized here if they do not fit: size them once off the real-time path). Exact to the
// fit's order for a harmonic phi.
void NormalDerivativeOfDx(const SurfaceGradient& gradient, const Eigen::Matrix3Xd& normals,
                          const Eigen::Matrix3Xd& grad_phi, Eigen::VectorXd& component,
                          std::array<Eigen::Matrix3Xd, 3>& work, Eigen::Ref<Eigen::VectorXd> out);

// The same for d/dn (d phi / dx) and d/dn (d phi / dy) (the maneuvering frame's W . grad phi needs both).
void NormalDerivativeOfDxDy(const SurfaceGradient& gradient, const Eigen::Matrix3Xd& normals,
                            const Eigen::Matrix3Xd& grad_phi, Eigen::VectorXd& component,
                            std::array<Eigen::Matrix3Xd, 3>& work, Eigen::Ref<Eigen::VectorXd> out_x,
                            Eigen::Ref<Eigen::VectorXd> out_y);

// Running mean of DriftTerms over the last `window` samples (an encounter period of time steps, or several):
// the mean of a periodic signal over a whole period, and a mean that follows a slowly changing heading and
// frequency (the maneuvering case). Before `window` samples have arrived it holds the mean of those there are and
// full() is false. Resize() allocates; Push() does not.
class DriftRunningMean {
 public:
  void Resize(int window);  // clears
  void Push(const DriftTerms& sample);
  const DriftTerms& mean() const { return mean_; }
  bool full() const { return count_ >= window_; }
  int window() const { return window_; }

 private:
  int window_ = 0, count_ = 0, head_ = 0;
  std::vector<DriftTerms> ring_;
  DriftTerms sum_, mean_;
};

}  // namespace shipsim::panel

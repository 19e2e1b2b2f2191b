// The free surface carried by the uniform stream at forward speed: the U d/dx terms of the Neumann-Kelvin
// free-surface conditions, for the time-domain solver (time_domain.h).
//
// In the frame moving with the body at +U along x the linearised free surface obeys
//   (d/dt - U d/dx) zeta = phi_z,     (d/dt - U d/dx) phi = -g zeta      (source paper eqs. 5-6, uniform stream),
// i.e. the zero-speed conditions along the paths of the water, which passes the body at -U: the water at x at t
// was at x + U dt at t - dt. Two ways to march the U d/dx part (derivation and eigenvalues: docs/forward_speed.md):
//  * semi-Lagrangian (the default): the zero-speed step taken along those paths, each term at the point of the
//    path at its own time level: zeta^{n+1/2}(x) = zeta^{n-1/2}(x + U dt) + dt phi_z^n(x + U dt / 2), then
//    phi^{n+1}(x) = phi^n(x + U dt) - g dt zeta^{n+1/2}(x + U dt / 2). For one Fourier mode the step matrix is
//    S^2 times the zero-speed one (S the half-step shift), so its eigenvalues are those of the zero-speed scheme
//    (on the unit circle for omega_max dt <= 2) times |S|^2 <= 1: no Courant limit in the Fourier analysis. On a
//    graded O-grid the spline's interpolation is not a contraction, and Filter() is what keeps the step stable
//    (measured: docs/forward_speed.md).
//  * explicit: zeta += dt (phi_z + U zeta_x), phi += dt (U phi_x - g zeta_new). Its determinant is
//    |1 + i U k dt|^2 > 1 per mode: it grows for every time step (kept for the comparison the eigenvalue test makes).
// The values off the centroids come from the free surface's bi-quadratic B-spline (spline_gradient.h), whose
// interpolation damps the shortest waves (|S| < 1 there) and is exact at the centroids, so U -> 0 recovers the
// zero-speed step. Paths that start outside the outer edge bring undisturbed water (value 0: the inflow); paths
// that start inside the body's waterline (the water just astern of a transom, when U dt is more than the first ring's
// width) take the value on ring 0's centroid line (s clamped to 1/2), as do paths whose foot the inverse mapping
// cannot reach inside the body.
//
// A maneuvering frame (time_domain.h, TimeDomainOptions::maneuvering) moves with the basis flow of the source paper,
// W(x, y) = (u0 - y r0, v0 + x r0), the velocity of the frame's point (x, y) in the earth-fixed frame: the water, at
// rest there, passes the point at -W. SetFrameMotion() moves the feet: with (u0, v0, r0) constant over the step, the
// earth point that is at frame point x at t + dt was at frame point R(r0 dt) x + D(dt) (u0, v0) at t, with R the
// rotation and D(dt) = int_0^dt R(r0 s) ds (exact for a constant twist; x + W(x) dt to first order); the half-step
// feet take dt / 2. At r0 = v0 = 0 that is Build()'s x + U dt.
//
// Build() allocates (off the real-time path); Shift(), Dx(), Gradient() and SetFrameMotion() allocate nothing, take
// no locks, throw nothing. One instance serves one thread at a time (the spline's workspace).
#pragma once

#include <Eigen/Core>
#include <expected>
#include <optional>
#include <string>
#include <vector>

#include "rt_core/panel/mesh.h"
#include "rt_core/panel/spline_gradient.h"

namespace shipsim::panel {

enum class Convection { kSemiLagrangian, kExplicit };

class UniformStreamConvection {
 public:
  // From the structured free-surface mesh, the forward speed (either sign; the stream is -U) and the time step.
  // Errors: a mesh the spline cannot take (named), a path whose foot the inverse mapping cannot find (named).
  // `solver`: the spline's (spline_gradient.h; kSeparable for CPU-independent bits, the deterministic mode's).
  static std::expected<UniformStreamConvection, std::string> Build(const Mesh& free_surface, double speed_mps,
                                                                   double dt_s,
                                                                   SplineSolver solver = SplineSolver::kUmfpack);

  enum Foot { kFull = 0, kHalf = 1 };  // x + U dt, x + U dt / 2
  // out_i = f at the foot of the path through centroid i (f given at the centroids). False only for a moved-from
  // instance or sizes that do not match.
  bool Shift(Eigen::Ref<const Eigen::VectorXd> f, Foot foot, Eigen::Ref<Eigen::VectorXd> out) noexcept;
  // df/dx at the centroids (from the same spline).
  bool Dx(Eigen::Ref<const Eigen::VectorXd> f, Eigen::Ref<Eigen::VectorXd> dfdx) noexcept;
  // df/dx and df/dy at the centroids.
  bool Gradient(Eigen::Ref<const Eigen::VectorXd> f, Eigen::Ref<Eigen::VectorXd> dfdx,
                Eigen::Ref<Eigen::VectorXd> dfdy) noexcept;

  // Moves the feet for a frame moving at (u0, v0) along its own axes and turning at r0 (rad/s, counter-clockwise
  // seen from above) over a step dt (see the file comment). Returns the number of paths whose foot the inverse
  // mapping did not find inside the grid (they take the value at their own centroid for this step; Build() refuses
  // those, a moving frame cannot stop to refuse). No allocation.
  int SetFrameMotion(double u0_mps, double v0_mps, double r0_radps, double dt_s) noexcept;
  // Back to the feet Build() placed (the uniform stream's), which SetFrameMotion's searches then start from again:
  // a restarted solver is a fresh one to the bit (RankineTimeDomain::Restart). No allocation.
  void ResetFeet() noexcept;

  // f -= eps/16 (delta_s^4 + delta_t^4) f: the fourth differences in the grid's index directions (t periodic;
  // along s the rows with two neighbours on each side), a damping of the grid-scale waves that leaves
  // resolved ones alone to fourth order (per direction the factor 1 - eps (1 - cos theta)^2 / 4 on a mode
  // theta = k h). eps 1 is Longuet-Higgins & Cokelet's five-point smoothing.
  void Filter(Eigen::Ref<Eigen::VectorXd> f, double eps) noexcept;

  int size() const noexcept { return n_; }
  int inflow_count(Foot foot) const noexcept { return inflow_count_[foot]; }  // paths from outside the outer edge
  int clamped_count(Foot foot) const noexcept { return clamped_count_[foot]; }  // paths from inside the waterline

 private:
  UniformStreamConvection() = default;
  // the foot of the path through centroid k at `target`: s, t and weight into slot (foot, k); false: not found
  // inside the grid (the slot then holds the centroid's own parameters)
  bool PlaceFoot(int foot, int k, const Eigen::Vector2d& target, double s0, double t0) noexcept;

  std::optional<SplineGradient> spline_;
  std::vector<Eigen::Vector2d> centroids_;  // (x, y) of the free-surface centroids
  int n_ = 0;
  std::vector<double> s_[2], t_[2];
  std::vector<double> weight_[2];  // 1 inside, 0 from outside the outer edge, between them next to it
  int inflow_count_[2] = {0, 0}, clamped_count_[2] = {0, 0};
  // the feet as Build() left them (ResetFeet)
  std::vector<double> s0_[2], t0_[2], weight0_[2];
  int inflow0_[2] = {0, 0}, clamped0_[2] = {0, 0};
  std::vector<double> coefficients_;
  Eigen::VectorXd dfdy_, work_;
  int rows_ = 0, cols_ = 0;
};

}  // namespace shipsim::panel

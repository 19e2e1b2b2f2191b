// Time-domain linear seakeeping at zero speed with the Rankine panel method.
//
// Potentials: total = incident (linear Airy, deep water) + disturbance. The disturbance obeys, on z = 0,
//   d zeta/dt = d phi/dz - 2 nu zeta + (nu^2 / g) phi,     d phi/dt = -g zeta      (source paper eqs. 5-6 at U = 0,
// with the numerical beach of panel_method_reference.md 3.4: nu = nu_max * beach_weight, non-dispersive), marched
// with the mixed explicit-implicit ("emplicit", symplectic) Euler scheme: zeta explicitly, then phi implicitly in
// the new zeta, then the boundary-value problem (bvp.h) for the new phi_z. For a real, positive spectrum of the
// discrete free-surface operator it is neutrally stable iff omega_max dt <= 2 (Create checks it with a margin on
// the operator's largest eigenvalue; CheckStability is the reference's panel-size estimate). Read as leapfrog (zeta at half steps,
// phi at whole steps) the scheme is second-order; the pressure's phi_t = -g zeta at whole steps uses zeta
// extrapolated from the last two half steps, which keeps the forces second-order in dt (first-order without it;
// docs/seakeeping.md shows the difference).
//
// Body condition on the mean wetted surface: dphi/dn = sum_j xi_dot_j n_j - dphi_I/dn (n out of the body,
// generalised normals n_4..6 = (x - x_ref) x n). The pressure needs d phi/dt on the body; it is not differenced in
// time but solved for as a second right-hand side of the same system: d(phi_t)/dn = sum_j xi_ddot_j n_j -
// d(phi_I,t)/dn on the body, phi_t = -g zeta on z = 0. For free motions the xi_ddot part is split off as the
// infinite-frequency added mass A_inf (psi_j: dpsi_j/dn = n_j on the body, psi_j = 0 on z = 0), so the equation
// of motion (source paper eq. 7)
//   (M + A_inf) xi_ddot = F_memory + F_diffraction + F_Froude-Krylov - C xi - B_extra xi_dot
// is explicit. Linear pressure p = -rho phi_t - rho g z; forces F_j = rho int phi_t n_j dS.
//
// Forward speed (TimeDomainOptions::forward_speed_mps = U, Neumann-Kelvin: the free surface linearised about the
// uniform stream -U in the frame moving with the body at +U along x): the free-surface conditions gain U d/dx,
//   (d/dt - U d/dx) zeta = phi_z (+ beach),     (d/dt - U d/dx) phi = -g zeta,
// marched along the water's paths (convection.h: semi-Lagrangian, with its derivation); the body condition gains the
// m-terms of the uniform stream (Timman & Newman 1962; source paper eq. 4): dphi/dn = sum_j (xi_dot_j n_j + xi_j
// m_j) - dphi_I/dn with m_5 = U n_3, m_6 = -U n_2 (the others 0); the pressure is p = -rho (d/dt - U d/dx) phi, so
// the forces take rho int (phi_t - U phi_x) n_j dS with phi_x = the tangential gradient (surface_gradient.h) plus
// n_x dphi/dn. phi_t is the time derivative in the moving frame throughout; on z = 0 its Dirichlet value is
// U phi_x - g zeta. The incident wave is fixed in space: at body point x and time t it is evaluated at x + U t, so
// the body meets it at the encounter frequency omega - k U cos(b). With U = 0 nothing of this runs and the
// zero-speed step is unchanged to the bit. Derivation, eigenvalues and validation: docs/forward_speed.md.
//
// Maneuvering (TimeDomainOptions::maneuvering): the frame follows the ship's slow motion, set before each step by
// SetBasisFlow() (u0, v0, r0; basis_flow.h has the derivation): the free surface is carried by the paper's
// W(x, y) = (u0 - y r0, v0 + x r0) (the semi-Lagrangian feet move with the frame), phi_t on z = 0 is W . grad phi -
// g zeta, the body condition takes the m-terms in W (with the rotation terms the paper drops, unless
// rotation_m_terms is false), the forces take the translation's m-terms (Tuck) and the rotation's
// -rho int (r0 (x phi_y - y phi_x)) N dS directly, and the incident wave is evaluated at the body point's place in
// the earth frame (frame_pose()), with the moving frame's time derivative of its gradient (the local encounter
// frequency omega - k . W and the turning of the axes). With maneuvering false none of this runs and the
// straight-course step above is unchanged to the bit.
//
// Step() allocates nothing (through operator new; tested in both solve modes), throws nothing and takes no locks of
// its own; the products run in OpenBLAS, whose threaded kernels synchronise their own worker threads (set
// OPENBLAS_NUM_THREADS=1 for a worker that must not). It can run on the seakeeping worker.
#pragma once

#include <Eigen/Core>
#include <array>
#include <expected>
#include <optional>
#include <string>

#include "rt_core/panel/basis_flow.h"
#include "rt_core/panel/bvp.h"
#include "rt_core/panel/convection.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/surface_gradient.h"
#include "rt_core/waves.h"

namespace shipsim::panel {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// Smooth start: 0.5 (1 - cos(pi t / T)) for t < T, then 1; and its first two derivatives.
struct Ramp {
  double duration_s = 0;
  std::array<double, 3> Eval(double t) const;
};

// Linear deep-water incident wave in the seakeeping frame: zeta_I = A r(t) cos(k (x cos b + y sin b) - omega t +
// phase), b the direction the wave travels to, counter-clockwise from +x seen from above (b = pi: head seas, b =
// pi/2: waves from starboard). rt_core/waves.h evaluates it; an earth-frame sea state (from, clockwise from north)
// becomes one through seakeeping::SeakeepingWave (rt_core/seakeeping/frames.h), the only conversion.
struct AiryWave {
  double amplitude_m = 0;
  double omega_radps = 0;
  double direction_rad = 0;
  double phase_rad = 0;
  double ramp_s = 0;
  bool active() const { return amplitude_m != 0 && omega_radps > 0; }
};

struct PrescribedMotion {  // xi_mode(t) = amplitude r(t) sin(omega t)
  int mode = 2;            // 0..5: surge, sway, heave, roll, pitch, yaw
  double amplitude = 0;    // m or rad
  double omega_radps = 0;
  double ramp_s = 0;
};

struct FreeMotion {
  Matrix6d mass = Matrix6d::Zero();        // rigid-body mass matrix about the reference point
  Matrix6d restoring = Matrix6d::Zero();   // C (hydrostatics.h / mesh.h ComputeHydrostatics)
  Matrix6d extra_damping = Matrix6d::Zero();
  Vector6d initial_position = Vector6d::Zero();
  Vector6d initial_velocity = Vector6d::Zero();
  std::array<bool, 6> free{false, false, true, false, true, false};  // modes not free are held at 0
};

struct TimeDomainOptions {
  double dt_s = 0.05;
  double rho_kgpm3 = 1025.0;
  double g_mps2 = 9.81;
  Eigen::Vector3d reference_point = Eigen::Vector3d::Zero();  // rotations and moments about this point
  double beach_nu_max_1ps = 0;  // damping rate at the outer edge of the beach
  // U: the body moves at this speed along +x (m/s; negative: astern). 0: zero speed. See the file comment.
  double forward_speed_mps = 0;
  Convection convection = Convection::kSemiLagrangian;  // how U d/dx is marched (convection.h)
  // false: the free surface keeps its zero-speed conditions (the body still meets the waves at the encounter
  // frequency, with the m-terms and the U-terms of the forces): the approximation of strip theory and of the
  // zero-speed Green function codes, and the check that the m-terms reproduce Salvesen, Tuck & Faltinsen's speed
  // corrections (docs/forward_speed.md).
  bool speed_in_free_surface = true;
  // eps of UniformStreamConvection::Filter, applied to zeta and phi after each semi-Lagrangian step at speed
  // (0.02 made every mesh tried stable; the default has a margin and damps a wave of 20 panels per wavelength by
  // 3e-5 of its amplitude per step), scaled by min(1, Courant / 0.1) with the Courant number U dt / dx of the
  // smallest free-surface panel. 0: no filter.
  double speed_filter = 0.05;
  // The frame may sway and turn: SetBasisFlow() before a step sets (u0, v0, r0) for it; the initial basis flow is
  // (forward_speed_mps, 0, 0). Needs the semi-Lagrangian convection. See the file comment.
  bool maneuvering = false;
  // With maneuvering: the body condition's r0 (e_z x delta) . n terms, which the source paper drops (basis_flow.h).
  bool rotation_m_terms = true;
};

// The reference's estimate of the limit, dt <= 2 sqrt(dx/(pi g)) with dx the smallest free-surface panel edge
// (panel_method_reference.md 3.3): cheap, before any assembly, but conservative for slivers (a 0.2 m wide panel at
// a ship's stem next to 4 m ones). The error names the panel, its size, the limit and dt.
std::expected<void, std::string> CheckStability(const Mesh& free_surface, double dt_s, double g_mps2);

// The check Create() applies: the largest eigenvalue k_max (1/m) of the discrete Dirichlet-to-Neumann map on the
// free surface (phi_fs -> phi_z with the body held), by power iteration through the factorised system, gives
// omega_max = sqrt(g k_max); the scheme is stable iff omega_max dt <= 2 (and the beach's explicit damping
// nu_max dt <= 1).
struct StabilityReport {
  double k_max_1pm = 0;
  double omega_max_radps = 0;
  double dt_limit_s = 0;          // 1.9 / omega_max (5 % margin on the neutral limit 2 / omega_max)
  double dt_estimate_s = 0;       // CheckStability's panel-size estimate, for comparison
  int iterations = 0;
  bool converged = true;          // false: k_max after the iteration limit, times 1.05
  // At forward speed, for the record: the Courant number U dt / dx and the panel Froude number U / sqrt(g dx), for
  // the smallest and the largest free-surface panel edge dx (the semi-Lagrangian march has no Courant limit in the
  // Fourier analysis; on the O-grid it is stable with its filter as measured: docs/forward_speed.md).
  double courant_smallest_panel = 0, courant_largest_panel = 0;
  double panel_froude_smallest_panel = 0, panel_froude_largest_panel = 0;
  int inflow_panels = 0;          // free-surface panels whose path starts outside the outer edge (value 0 there)
  int clamped_panels = 0;         // ... inside the body's waterline (the waterline's value; convection.h)
};

class RankineTimeDomain {
 public:
  static std::expected<RankineTimeDomain, std::string> Create(const Mesh& body, const Mesh& free_surface,
                                                              BoundarySystem system, const TimeDomainOptions& o);

  void SetIncidentWave(const AiryWave& w) { wave_ = w; }
  // Errors: a mode outside 0..5, a non-finite amplitude or frequency.
  std::expected<void, std::string> SetPrescribedMotion(const PrescribedMotion& m);
  // Starts from its initial state at the current time. Errors: no free mode, or (M + A_inf) singular on the free
  // modes (named).
  std::expected<void, std::string> SetFreeMotion(const FreeMotion& m);

  void Step();

  // Maneuvering only: the frame's motion over the next steps (until the next call). A basis flow that is not finite
  // is refused (returns false, the last one stays). No allocation.
  bool SetBasisFlow(const BasisFlow& b) noexcept;
  const BasisFlow& basis_flow() const { return basis_; }
  const FramePose& frame_pose() const { return pose_; }  // at time_s()
  // Maneuvering only: places the frame at `pose` (earth frame) now, without changing the basis flow: the live
  // coupling (live_worker.h) keeps the frame on the maneuvering model's track, which the basis flow's own
  // integration follows only between two snapshots. Only the incident wave sees the pose. Non-finite: refused.
  bool SetFramePose(const FramePose& pose) noexcept;
  // Back to the state Create() left: calm free surface, body at rest (free motion: its initial state), t = 0, the
  // frame at the origin with the straight course's basis flow. The incident wave and the motion kind stay as set.
  // For a restart of the live coupling after a gap (its new ramp starts at t = 0). No allocation.
  void Restart() noexcept;
  // Semi-Lagrangian paths whose foot could not be found after the frame's motion changed (each took its own value
  // for that step); 0 on a well-sized free surface.
  long convection_misses() const { return convection_misses_; }
  // The earth-frame (x, y) of frame point x at time_s().
  Eigen::Vector2d EarthPoint(const Eigen::Vector3d& x) const;

  // Sets the free surface's state, zeta at the last half step (zeta^{n-1/2} of the leapfrog reading) and phi at
  // time_s(), and solves for the rest (phi_z, the body's phi and the forces) with the body's state as it is. For
  // the analysis of the step as a linear map (step_spectrum.h) and for restarts. Errors: sizes that do not match.
  std::expected<void, std::string> SetFreeSurfaceState(const Eigen::VectorXd& zeta_half, const Eigen::VectorXd& phi);

  double time_s() const { return t_; }
  long steps() const { return steps_; }
  const Matrix6d& infinite_frequency_added_mass() const { return a_inf_; }
  const StabilityReport& stability() const { return stability_; }
  const Vector6d& position() const { return xi_; }
  const Vector6d& velocity() const { return xi_dot_; }
  const Vector6d& acceleration() const { return xi_ddot_; }
  // rho int phi_t n dS of the disturbance (radiation + diffraction). With a prescribed motion it includes the
  // A_inf xi_ddot part; with free motion it is the memory + diffraction part only (total = this - A_inf xi_ddot).
  const Vector6d& disturbance_force() const { return f_dist_; }
  const Vector6d& froude_krylov_force() const { return f_fk_; }
  const Vector6d& restoring_force() const { return f_rest_; }
  // wave elevation of the disturbance at time_s() (extrapolated from the half steps, see Step())
  const Eigen::VectorXd& fs_elevation() const { return zeta_now_; }
  const Eigen::VectorXd& fs_elevation_half() const { return zeta_; }  // zeta at the last half step
  const Eigen::VectorXd& fs_potential() const { return phi_fs_; }
  const Eigen::VectorXd& fs_phi_z() const { return phiz_fs_; }
  const Eigen::VectorXd& body_potential() const { return phi_body_; }
  const Eigen::VectorXd& body_phi_t() const { return phit_body_; }
  // At forward speed: dphi/dx on the body (tangential gradient + n_x dphi/dn) and the pressure's
  // phi_t - U phi_x (= body_phi_t() at zero speed, where body_phi_x() is not computed and stays 0).
  const Eigen::VectorXd& body_phi_x() const { return phix_body_; }
  const Eigen::VectorXd& body_phi_y() const { return phiy_body_; }  // maneuvering only (else 0)
  const Eigen::VectorXd& body_pressure_phi_t() const { return forward_speed() ? pt_body_ : phit_body_; }
  // The frame moves: a forward speed, or maneuvering.
  bool forward_speed() const { return o_.forward_speed_mps != 0 || o_.maneuvering; }
  bool maneuvering() const { return o_.maneuvering; }
  const Matrix6Xd& generalised_normals() const { return normals_; }
  BoundarySystem& system() { return system_; }
  const BoundarySystem& system() const { return system_; }
  const TimeDomainOptions& options() const { return o_; }
  const AiryWave& incident_wave() const { return wave_; }
  bool free_motion() const { return kind_ == MotionKind::kFree; }
  bool moving() const { return kind_ != MotionKind::kFixed; }  // a prescribed or free motion is set
  // The infinite-frequency potentials psi_j on the body (n_body x 6: dpsi_j/dn = n_j, psi_j = 0 on z = 0). With free
  // motion the disturbance's total phi_t on the body is body_phi_t() + body_psi() * acceleration().
  const Eigen::MatrixXd& body_psi() const { return psi_body_; }
  // The disturbance's dphi/dn on the body at time_s() (the body condition: xi_dot . N - dphi_I/dn)
  Eigen::Ref<const Eigen::VectorXd> body_dphi_dn() const { return known_.col(0).head(nb_); }
  const Eigen::VectorXd& incident_dphi_dn() const { return dphiI_dn_; }
  const Eigen::VectorXd& incident_dphit_dn() const { return dphiIt_dn_; }
  // The incident wave's ramp factor r(t) and its derivatives at t (IncidentOnBody uses them).
  std::array<double, 3> incident_ramp(double t) const { return Ramp{wave_.ramp_s}.Eval(t); }

  // Incident wave elevation at frame point x at time t (for tests and output; maneuvering: t must be time_s(), the
  // frame's pose is the current one).
  double IncidentElevation(const Eigen::Vector3d& x, double t) const;
  waves::PlaneWave IncidentPlaneWave() const;  // the incident wave without its ramp

 private:
  void Motion(double t, Vector6d& xi, Vector6d& xi_dot, Vector6d& xi_ddot) const;
  void IncidentOnBody(double t);  // fills dphiI_dn_, dphiIt_dn_, phiIt_body_
  void SolveAndForces();
  void NormalComponent(const Vector6d& v, Eigen::Ref<Eigen::VectorXd> out) const;  // out_i = N_i . v
  void AddMTerms(const Vector6d& v, Eigen::Ref<Eigen::VectorXd> out) const;        // out_i += U (v_5 n3 - v_6 n2)
  void StepFreeSurfaceAtSpeed();
  void IncidentOnBodyManeuvering(double t);
  void DisturbanceForceManeuvering();
  void DisturbanceForceAtSpeed();
  Vector6d Integrate(const Eigen::Ref<const Eigen::VectorXd>& f) const;                           // sum_i N_i A_i f_i

  TimeDomainOptions o_;
  BoundarySystem system_;
  int nb_ = 0, nf_ = 0;
  Eigen::MatrixXd body_centroids_;   // 3 x nb
  Eigen::MatrixXd body_normals_;     // 3 x nb
  Eigen::VectorXd body_area_;
  Eigen::MatrixXd fs_centroids_;     // 3 x nf
  Eigen::VectorXd nu_;               // beach damping per free-surface panel
  Matrix6Xd normals_;                // 6 x nb generalised normals
  Matrix6Xd normals_area_;           // 6 x nb, times panel area
  Matrix6d a_inf_ = Matrix6d::Zero();
  Eigen::MatrixXd psi_body_;         // nb x 6
  StabilityReport stability_;

  AiryWave wave_;
  enum class MotionKind { kFixed, kPrescribed, kFree } kind_ = MotionKind::kFixed;
  PrescribedMotion prescribed_;
  FreeMotion free_;
  Eigen::PartialPivLU<Matrix6d> free_lu_;
  Matrix6d free_mask_ = Matrix6d::Zero();

  double t_ = 0;
  long steps_ = 0;
  Vector6d xi_ = Vector6d::Zero(), xi_dot_ = Vector6d::Zero(), xi_ddot_ = Vector6d::Zero();
  Vector6d xi_dot_half_ = Vector6d::Zero();
  bool half_step_started_ = false;
  Vector6d f_dist_ = Vector6d::Zero(), f_fk_ = Vector6d::Zero(), f_rest_ = Vector6d::Zero();
  Eigen::VectorXd zeta_, zeta_prev_, zeta_now_, phi_fs_, phiz_fs_, phi_body_, phit_body_;
  Eigen::VectorXd dphiI_dn_, dphiIt_dn_, phiIt_body_;
  Eigen::MatrixXd known_, unknown_;  // N x 2
  // forward speed only
  std::optional<UniformStreamConvection> convection_;
  std::optional<SurfaceGradient> body_gradient_;
  Eigen::VectorXd zeta_foot_, phi_foot_, phiz_foot_, fs_dx_, phix_body_, pt_body_;
  Eigen::Matrix3Xd body_grad_;
  double filter_eps_ = 0;  // speed_filter scaled with the Courant number (Create)
  // maneuvering only
  BasisFlow basis_;
  FramePose pose_, segment_pose_;  // now, and when the basis flow last changed
  double segment_t_ = 0;
  bool feet_stale_ = false;
  long convection_misses_ = 0;
  double fs_dx_min_m_ = 0, fs_r_max_m_ = 0;
  Eigen::VectorXd fs_dy_, phiy_body_, rot_body_;  // the last: r0 (x phi_y - y phi_x) on the body
  void UpdateFilter();
};

}  // namespace shipsim::panel

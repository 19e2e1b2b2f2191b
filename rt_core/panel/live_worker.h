// The panel solver as the fixed-rate loop's seakeeping worker (the source paper's section 2.3 coupling, live): every
// M ticks the loop sends a snapshot of the maneuvering state (loop/worker.h); the worker advances its
// RankineTimeDomain in the maneuvering frame (time_domain.h, basis_flow.h) at its own fixed step from the last
// snapshot's time to this one's, and answers with the running mean of the source paper's eq. (9) (X_W, Y_W, K_W, N_W)
// and the first-order motions for the snapshot they belong to.
//
// Between two snapshots a and b the basis flow of each panel step is the linear interpolation of theirs at the
// step's middle (u0 = u, v0 = -v, r0 = -r: the panel frame has y to port, z up), and the frame is placed before
// each step on the straight line between their positions and headings (the loop's RK4 track, which the basis
// flow's own integration would leave by millimetres a step). The frame's origin is the body origin of the
// maneuvering model (midship on the waterline: the hull mesh's); the panel solver's earth frame is the loop's
// turned to z up (x north, y west): x_panel = x, y_panel = -y, heading_panel = -psi, and the wave's direction of
// travel -to. This is the one seam: what comes back is in maneuvering axes (seakeeping/frames.h), about the body
// origin.
//
// What comes back, and what does not (docs/live_coupling.md has the whole table): only what the MMG model does not
// already contain. The mean second-order force and moment of the waves (eq. 9, running mean over the local
// encounter period) for the MMG's wave port, and the first-order motions (reported, not fed back, as the table
// model's). The first-order wave forces are not returned: they are balanced by the first-order motions inside the
// seakeeping solution; the maneuvering model keeps its own added mass, damping and restoring.
//
// Starts and restarts. The time-domain solution carries state (the free surface's waves, the body's motion); it is
// started from calm water with the incident wave ramped in over ramp_periods encounter periods, and its answers are
// marked kWorkerNotReady until the ramp is over and the running mean's window is full (the loop then runs on the
// table model). It restarts - a new ramp - when the snapshots stop making a continuous history:
//  - the first snapshot, and the first after a sea the worker does not take (calm, irregular, another frequency);
//  - a snapshot earlier than the last (the loop was reset);
//  - a snapshot more than restart_gap_s after the last (the loop skipped requests while the worker was busy, or a
//    restart is cheaper than catching up);
//  - a change of the sea state (height, period or direction).
//  - the first snapshot after Compute was left by an exception (the solution may be half-stepped).
// Each restart is counted (restarts()) and flagged in the answer's status (kLiveRestarted and the loop's generic
// kWorkerRestarted; a divergence also sets kWorkerDiverged: the loop counts both, LoopTelemetry and SimStatus).
//
// Seas: a regular wave whose frequency is within frequency_tolerance of the design wave the free surface was
// sized for (LiveWorkerSettings::wave); any height and direction. Anything else is answered kLiveUnsupportedSea |
// kWorkerNotReady with zeros.
//
// Where the solver has no answer, it does not pretend to one (the loop covers these with the table model):
//  - tau = U omega_e / g near 1/4 (NearCriticalTau, wave_response.h: U the snapshot's speed over ground in the
//    water, omega_e its local encounter frequency): the waves sent upstream keep pace with the ship and pile up,
//    the linear problem has no periodic solution. A turning ship slowing down from head to following seas passes
//    through it in every turn. The snapshot is answered kLiveCriticalTau | kWorkerNotReady with zeros and nothing
//    is stepped; the first snapshot outside the band restarts (a new ramp).
//  - the solution diverging: first-order motions beyond max_angle_rad or max_translation_lengths of the body, or
//    a non-finite force: answered kLiveDiverged | kWorkerNotReady with zeros, counted (divergences()), and the next
//    snapshot restarts.
//
// Determinism: the answers are a function of the sequence of snapshots alone (no clock, no thread count in the
// arithmetic; with BoundarySystemOptions::deterministic the same bits on every x86-64: detla and the spline's
// separable solve instead of OpenBLAS and UMFPACK).
// In the loop's deterministic mode every snapshot is sent, so the run is bit-identical whatever the worker's
// timing.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <expected>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "rt_core/loop/worker.h"
#include "rt_core/panel/drift.h"
#include "rt_core/panel/time_domain.h"
#include "rt_core/panel/turning_response.h"
#include "rt_core/panel/wave_response.h"
#include "rt_core/seakeeping/disturbance_field.h"

namespace shipsim::panel {

// Status bits of a WorkerResult from the live worker (beside kWorkerNotReady; the loop ignores them).
inline constexpr uint32_t kLiveRestarted = 1u << 0;        // this answer's snapshot started a new ramp
inline constexpr uint32_t kLiveWarmingUp = 1u << 1;        // ramp or first window not over yet
inline constexpr uint32_t kLiveUnsupportedSea = 1u << 2;   // calm, irregular or another frequency
inline constexpr uint32_t kLiveWindowClamped = 1u << 3;    // the local encounter period exceeds the mean's buffer
inline constexpr uint32_t kLiveBadSnapshot = 1u << 4;      // a non-finite velocity (refused, nothing stepped)
inline constexpr uint32_t kLiveCriticalTau = 1u << 5;      // tau near 1/4 at the snapshot (nothing stepped)
inline constexpr uint32_t kLiveDiverged = 1u << 6;         // the solver's motions beyond first order (restarts)

struct LiveWorkerSettings {
  // The body (free or held), the free surface (sized for `wave.omega_radps` at `wave.forward_speed_mps`), the
  // system and drift options; its omega_radps, direction_rad and forward_speed_mps are the design case the free
  // surface is built for (the direction only through the downstream stretch, which follows the ship's x).
  WaveResponseSettings wave;
  double dt_s = 0.1;               // the panel solver's own step (a multiple of the loop's snapshot interval is best)
  int ramp_periods = 4;            // the incident wave's ramp after a (re)start, in design encounter periods
  double restart_gap_s = 5.0;      // a snapshot this much after the last restarts instead of catching up
  double frequency_tolerance = 0.05;  // the live sea's frequency within this fraction of the design's
  int window_capacity_periods = 4;    // the running mean's buffer, in design encounter periods
  // The solution's own health: first-order motions beyond these (an angle, a translation as a fraction of the
  // body's length) are a diverging solver, not a response; it is restarted.
  double max_angle_rad = 0.7853981633974483;  // 45 degrees
  double max_translation_lengths = 0.25;
  // Loop times (s) at which to keep the free surface's elevation (the wave pattern round the maneuvering ship,
  // like the source paper's Fig. 3): at the first panel step at or after each, while the solver is ramped (a
  // snapshot during a warm-up is taken at the first step after it). snapshots() holds them, per A.
  std::vector<double> snapshot_times_s;
  // How the meshes' system is built: BoundarySystem::Build when empty; tools/session/panel_cache.h passes one that
  // keeps the operator on disk, so that the second start of a scenario skips the assembly and factorisation.
  std::function<std::expected<BoundarySystem, std::string>(const Mesh& body, const Mesh& free_surface,
                                                           const BoundarySystemOptions& options,
                                                           const ProgressFn& progress)>
      build_system;
};

class LiveWorker final : public SeakeepingWorker, public seakeeping::DisturbanceWaveSource {
 public:
  // Builds the meshes' system (the slow part: assembly and factorisation, with `progress`) and the solver. Errors:
  // the settings' and the solver's (named).
  static std::expected<std::unique_ptr<LiveWorker>, std::string> Create(const Mesh& body,
                                                                        const LiveWorkerSettings& s,
                                                                        const ProgressFn& progress = {});

  void Compute(const WorkerSnapshot& snapshot, WorkerResult* result) override;

  // The disturbance (diffracted and radiated waves) on the WaveField's grid (seakeeping/disturbance_field.h):
  // n x n points spacing_m apart round the ship, computed every interval_s of loop time while the solver is past its
  // ramp (none while it warms up, restarts, or has no answer: then LatestDisturbance is false). Call before the
  // worker thread starts. The grid is read under a mutex (the worker's thread, not the loop's, takes it).
  void EnableDisturbanceGrid(int n, double spacing_m, double interval_s);
  bool LatestDisturbance(seakeeping::DisturbanceGrid* out) const override;
  // The disturbance elevation (m, z up) now at a point of the loop's earth frame (x north, y east): that of the
  // free-surface panel the point falls in, 0 off the free surface (beyond its domain, inside the waterline).
  double DisturbanceAt(double x_m, double y_m) const;

  const RankineTimeDomain& solver() const { return *td_; }
  const Mesh& free_surface() const { return fs_; }
  long restarts() const { return restarts_; }
  long panel_steps() const { return panel_steps_; }   // since Create
  long critical_tau_snapshots() const { return critical_tau_snapshots_; }  // answered kLiveCriticalTau
  long divergences() const { return divergences_; }                        // answered kLiveDiverged
  // tau = U omega_e / g of a snapshot (its speed and local encounter frequency in the loop's sea).
  double SnapshotTau(const WorkerSnapshot& s) const;
  double design_encounter_omega_radps() const { return we_design_; }
  double setup_s() const { return setup_s_; }
  // The time (loop time, s) the last answer's panel state belongs to, and the loop time of the current ramp's start.
  double solver_time_s() const { return t0_ + td_->time_s(); }
  double ramp_start_s() const { return t0_; }
  // The snapshots taken (LiveWorkerSettings::snapshot_times_s): t_s and requested_t_s in loop time, the frame's
  // pose in the seakeeping earth frame (x north, y west), elevations per A on free_surface()'s panels.
  const std::vector<FreeSurfaceSnapshot>& snapshots() const { return snapshots_; }

 private:
  LiveWorker() = default;
  void Restart(const WorkerSnapshot& s, const waves::PlaneWave& earth);
  double LocalEncounter() const;  // omega - k . (u0, v0) at the frame's origin, in the frame's axes

  LiveWorkerSettings s_;
  Mesh fs_;
  std::unique_ptr<RankineTimeDomain> td_;
  std::unique_ptr<DriftIntegrator> drift_;
  DriftTerms terms_;
  double we_design_ = 0, k_design_ = 0, setup_s_ = 0;
  Eigen::Vector3d ref_ = Eigen::Vector3d::Zero();

  bool started_ = false;
  WaveEnvironment sea_;       // the sea the current ramp started in
  waves::PlaneWave earth_;    // ... as an earth-frame wave (the loop's frame)
  double t0_ = 0;             // loop time of the ramp's start (panel time 0)
  WorkerSnapshot last_;       // the last snapshot stepped to
  long restarts_ = 0, panel_steps_ = 0, critical_tau_snapshots_ = 0, divergences_ = 0;
  double body_length_m_ = 0;
  // the running mean: a ring of the instantaneous totals (frame axes, about the reference point)
  std::vector<Vector6d> ring_;
  long pushed_ = 0;
  // the free surface's panels by centroid in frame-fixed cells (DisturbanceAt): CSR, cell (i, j) at i * cells_y_ + j
  double cell_m_ = 1, cell_x0_ = 0, cell_y0_ = 0;
  int cells_x_ = 0, cells_y_ = 0;
  std::vector<int> cell_start_, cell_panels_;
  // the disturbance grid: computed into work_grid_, published into grid_ under grid_mu_
  int grid_n_ = 0;
  double grid_spacing_m_ = 0, grid_interval_s_ = 0, next_grid_t_ = 0;
  seakeeping::DisturbanceGrid work_grid_;
  mutable std::mutex grid_mu_;
  seakeeping::DisturbanceGrid grid_;
  bool grid_ready_ = false;
  void UpdateGrid(bool solver_usable);
  std::vector<double> pending_snapshots_;  // sorted, not yet taken
  std::vector<FreeSurfaceSnapshot> snapshots_;
  void TakeSnapshots();
};

}  // namespace shipsim::panel

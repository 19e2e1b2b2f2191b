#include "rt_core/panel/live_worker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "rt_core/det_math.h"
#include "rt_core/seakeeping/frames.h"
#include "rt_core/waves.h"

namespace shipsim::panel {
namespace {
constexpr double kPi = std::numbers::pi;

BasisFlow FromSnapshot(const WorkerSnapshot& s) { return {s.u_mps, -s.v_mps, -s.r_radps}; }

// a to b at fraction f, the heading along the shorter way
FramePose Between(const seakeeping::Pose& a, const seakeeping::Pose& b, double f) {
  const double dpsi = std::remainder(b.psi_rad - a.psi_rad, 2 * kPi);
  return {a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m), a.psi_rad + f * dpsi};
}

seakeeping::Pose PoseOf(const WorkerSnapshot& s) { return seakeeping::SeakeepingEarthPose(s.x_m, s.y_m, s.psi_rad); }

bool SameSea(const WaveEnvironment& a, const WaveEnvironment& b) {
  return a.height_m == b.height_m && a.period_s == b.period_s && a.direction_rad == b.direction_rad &&
         a.spectrum == b.spectrum;
}

// A force and moment about `ref` (frame axes) as about the frame's origin.
Vector6d AboutOrigin(const Vector6d& f, const Eigen::Vector3d& ref) {
  Vector6d out = f;
  out.tail<3>() += ref.cross(f.head<3>());
  return out;
}
// First-order motions of the reference point as those of the origin (small rotations).
Vector6d MotionAtOrigin(const Vector6d& xi, const Eigen::Vector3d& ref) {
  Vector6d out = xi;
  out.head<3>() += Eigen::Vector3d(xi.tail<3>()).cross(-ref);
  return out;
}
}  // namespace

std::expected<std::unique_ptr<LiveWorker>, std::string> LiveWorker::Create(const Mesh& body,
                                                                            const LiveWorkerSettings& s,
                                                                            const ProgressFn& progress) {
  const auto t_setup = std::chrono::steady_clock::now();
  const WaveResponseSettings& w = s.wave;
  if (!(s.dt_s > 0) || !std::isfinite(s.dt_s)) return std::unexpected("live worker: the time step must be positive");
  if (s.ramp_periods < 1) return std::unexpected("live worker: the ramp must last at least one encounter period");
  if (!(s.restart_gap_s > 0)) return std::unexpected("live worker: the restart gap must be positive");
  if (!(s.frequency_tolerance >= 0)) return std::unexpected("live worker: the frequency tolerance must be >= 0");
  if (s.window_capacity_periods < 2) return std::unexpected("live worker: the mean's buffer needs >= 2 periods");
  if (!(s.max_angle_rad > 0) || !(s.max_translation_lengths > 0))
    return std::unexpected("live worker: the divergence bounds (angle, translation) must be positive");
  if (!(w.omega_radps > 0) || !std::isfinite(w.omega_radps) || !std::isfinite(w.forward_speed_mps))
    return std::unexpected("live worker: the design wave needs a positive frequency and a finite speed");
  if (w.radiation_mode >= 0) return std::unexpected("live worker: waves, not radiation");
  auto worker = std::unique_ptr<LiveWorker>(new LiveWorker());
  LiveWorker& lw = *worker;
  lw.s_ = s;
  lw.ref_ = w.reference_point;
  if (!body.vertices.empty()) {
    double lo = body.vertices.front().x(), hi = lo;
    for (const Eigen::Vector3d& v : body.vertices) {
      lo = std::min(lo, v.x());
      hi = std::max(hi, v.x());
    }
    lw.body_length_m_ = hi - lo;
  }
  lw.k_design_ = waves::DeepWaterWavenumber(w.omega_radps, w.g_mps2);
  lw.we_design_ = EncounterFrequency(w.omega_radps, w.direction_rad, w.forward_speed_mps, w.g_mps2);
  if (!(lw.we_design_ > 1e-3 * w.omega_radps))
    return std::unexpected("live worker: the design encounter frequency is not positive (following seas the ship "
                           "outruns)");
  if (s.dt_s > 2 * kPi / lw.we_design_ / 8)
    return std::unexpected("live worker: time step " + std::to_string(s.dt_s) +
                           " s is more than an eighth of the design encounter period " +
                           std::to_string(2 * kPi / lw.we_design_) + " s");
  auto fs = MakeWaveResponseFreeSurface(body, w);
  if (!fs) return std::unexpected("live worker: " + fs.error());
  lw.fs_ = std::move(*fs);
  // the free surface's panels in cells of about a panel's size, for DisturbanceAt
  if (lw.fs_.size() > 0) {
    std::vector<double> diam;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const Panel& p : lw.fs_.panels) {
      diam.push_back(p.diameter_m);
      x0 = std::min(x0, p.centroid.x()), x1 = std::max(x1, p.centroid.x());
      y0 = std::min(y0, p.centroid.y()), y1 = std::max(y1, p.centroid.y());
    }
    std::nth_element(diam.begin(), diam.begin() + static_cast<long>(diam.size() / 2), diam.end());
    lw.cell_m_ = std::max(diam[diam.size() / 2], 1e-6);
    lw.cell_x0_ = x0, lw.cell_y0_ = y0;
    lw.cells_x_ = static_cast<int>((x1 - x0) / lw.cell_m_) + 1;
    lw.cells_y_ = static_cast<int>((y1 - y0) / lw.cell_m_) + 1;
    std::vector<int> count(static_cast<std::size_t>(lw.cells_x_) * lw.cells_y_ + 1, 0);
    auto cell = [&](const Panel& p) {
      const int i = std::min(lw.cells_x_ - 1, static_cast<int>((p.centroid.x() - x0) / lw.cell_m_));
      const int j = std::min(lw.cells_y_ - 1, static_cast<int>((p.centroid.y() - y0) / lw.cell_m_));
      return static_cast<std::size_t>(i) * lw.cells_y_ + j;
    };
    for (const Panel& p : lw.fs_.panels) ++count[cell(p) + 1];
    for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
    lw.cell_start_ = count;
    lw.cell_panels_.resize(lw.fs_.panels.size());
    for (int k = 0; k < lw.fs_.size(); ++k)
      lw.cell_panels_[static_cast<std::size_t>(count[cell(lw.fs_.panels[static_cast<std::size_t>(k)])]++)] = k;
  }
  TimeDomainOptions o = WaveResponseTimeDomain(w, s.dt_s, lw.we_design_);
  o.maneuvering = true;
  auto system = s.build_system ? s.build_system(body, lw.fs_, w.system, progress)
                               : BoundarySystem::Build(body, lw.fs_, w.system, progress);
  lw.s_.build_system = nullptr;  // used once; what it refers to need not outlive Create
  if (!system) return std::unexpected("live worker: " + system.error());
  auto td = RankineTimeDomain::Create(body, lw.fs_, std::move(*system), o);
  if (!td) return std::unexpected("live worker: " + td.error());
  lw.td_ = std::make_unique<RankineTimeDomain>(std::move(*td));
  if (w.free) {
    if (auto st = lw.td_->SetFreeMotion(w.motion); !st) return std::unexpected("live worker: " + st.error());
  }
  auto drift = DriftIntegrator::Create(body, *lw.td_, w.drift);
  if (!drift) return std::unexpected("live worker: " + drift.error());
  lw.drift_ = std::make_unique<DriftIntegrator>(std::move(*drift));
  const long capacity = std::lround(std::ceil(s.window_capacity_periods * 2 * kPi / lw.we_design_ / s.dt_s));
  lw.ring_.assign(static_cast<std::size_t>(capacity), Vector6d::Zero());
  lw.pending_snapshots_ = s.snapshot_times_s;
  std::sort(lw.pending_snapshots_.begin(), lw.pending_snapshots_.end());
  lw.setup_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_setup).count();
  return worker;
}

void LiveWorker::TakeSnapshots() {
  const double t = t0_ + td_->time_s();
  if (td_->time_s() < td_->incident_wave().ramp_s) return;  // not while the wave ramps in
  while (!pending_snapshots_.empty() && t >= pending_snapshots_.front() - 0.5 * s_.dt_s) {
    snapshots_.push_back(SnapshotFreeSurface(*td_, fs_, pending_snapshots_.front(), t));
    pending_snapshots_.erase(pending_snapshots_.begin());
  }
}

double LiveWorker::LocalEncounter() const {
  const BasisFlow& b = td_->basis_flow();
  const waves::PlaneWave w = td_->IncidentPlaneWave();
  double sn = 0, cs = 1;
  dmath::SinCos(w.to_rad - td_->frame_pose().heading_rad, &sn, &cs);
  return w.omega_radps - w.k_1pm * (b.u0_mps * cs + b.v0_mps * sn);
}

void LiveWorker::EnableDisturbanceGrid(int n, double spacing_m, double interval_s) {
  grid_n_ = std::max(0, n);
  grid_spacing_m_ = spacing_m;
  grid_interval_s_ = std::max(0.0, interval_s);
  work_grid_.n = grid_n_;
  work_grid_.spacing_m = spacing_m;
  work_grid_.elevation_m.assign(static_cast<std::size_t>(grid_n_) * grid_n_, 0.0f);
  next_grid_t_ = -1e300;
}

bool LiveWorker::LatestDisturbance(seakeeping::DisturbanceGrid* out) const {
  std::lock_guard<std::mutex> lock(grid_mu_);
  if (!grid_ready_) return false;
  out->t_s = grid_.t_s;
  out->center_x_m = grid_.center_x_m, out->center_y_m = grid_.center_y_m, out->spacing_m = grid_.spacing_m;
  out->n = grid_.n;
  out->elevation_m.assign(grid_.elevation_m.begin(), grid_.elevation_m.end());
  return true;
}

double LiveWorker::DisturbanceAt(double x_m, double y_m) const {
  if (cells_x_ == 0) return 0;
  // the loop's earth frame -> the seakeeping earth frame (y west) -> the frame's axes
  const FramePose f = td_->frame_pose();
  double sn = 0, cs = 1;
  dmath::SinCos(f.heading_rad, &sn, &cs);
  const double dx = x_m - f.x_m, dy = -y_m - f.y_m;
  const double xf = cs * dx + sn * dy, yf = -sn * dx + cs * dy;
  const int ci = static_cast<int>(std::floor((xf - cell_x0_) / cell_m_));
  const int cj = static_cast<int>(std::floor((yf - cell_y0_) / cell_m_));
  int best = -1;
  double best_d2 = 1e300;
  for (int i = std::max(0, ci - 1); i <= std::min(cells_x_ - 1, ci + 1); ++i) {
    for (int j = std::max(0, cj - 1); j <= std::min(cells_y_ - 1, cj + 1); ++j) {
      const std::size_t c = static_cast<std::size_t>(i) * cells_y_ + j;
      for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const Panel& p = fs_.panels[static_cast<std::size_t>(cell_panels_[static_cast<std::size_t>(k)])];
        const double d2 = (p.centroid.x() - xf) * (p.centroid.x() - xf) + (p.centroid.y() - yf) * (p.centroid.y() - yf);
        if (d2 < best_d2) best_d2 = d2, best = cell_panels_[static_cast<std::size_t>(k)];
      }
    }
  }
  // within the nearest panel (to about its half-diameter): else off the free surface
  if (best < 0) return 0;
  const double r = 0.5 * fs_.panels[static_cast<std::size_t>(best)].diameter_m;
  if (best_d2 > r * r) return 0;
  return td_->fs_elevation()(best);
}

void LiveWorker::UpdateGrid(bool solver_usable) {
  if (grid_n_ == 0) return;
  if (!solver_usable || td_->time_s() < td_->incident_wave().ramp_s) {
    std::lock_guard<std::mutex> lock(grid_mu_);
    grid_ready_ = false;
    return;
  }
  const double t = t0_ + td_->time_s();
  if (t < next_grid_t_) return;
  next_grid_t_ = t + grid_interval_s_ - 1e-9;
  const FramePose f = td_->frame_pose();
  work_grid_.t_s = t;
  work_grid_.center_x_m = f.x_m, work_grid_.center_y_m = -f.y_m;
  const double half = 0.5 * (grid_n_ - 1);
  for (int i = 0; i < grid_n_; ++i) {
    for (int j = 0; j < grid_n_; ++j) {
      work_grid_.elevation_m[static_cast<std::size_t>(i) * grid_n_ + j] =
          static_cast<float>(DisturbanceAt(work_grid_.center_x_m + (i - half) * grid_spacing_m_,
                                           work_grid_.center_y_m + (j - half) * grid_spacing_m_));
    }
  }
  std::lock_guard<std::mutex> lock(grid_mu_);
  std::swap(grid_, work_grid_);
  if (work_grid_.elevation_m.size() != grid_.elevation_m.size()) work_grid_ = grid_;
  grid_ready_ = true;
}

double LiveWorker::SnapshotTau(const WorkerSnapshot& s) const {
  const waves::PlaneWave earth = waves::EarthWave(s.waves, s_.wave.g_mps2);
  if (!earth.active()) return 0;
  // the wave's travel direction relative to the heading, both clockwise from north: the velocity over it
  double sn = 0, cs = 1;
  dmath::SinCos(earth.to_rad - s.psi_rad, &sn, &cs);
  const double we = earth.omega_radps - earth.k_1pm * (s.u_mps * cs + s.v_mps * sn);
  return std::sqrt(s.u_mps * s.u_mps + s.v_mps * s.v_mps) * std::abs(we) / s_.wave.g_mps2;  // sqrt: exact on every CPU
}

void LiveWorker::Restart(const WorkerSnapshot& s, const waves::PlaneWave& earth) {
  const waves::PlaneWave p = seakeeping::SeakeepingEarthWave(earth, s.t_s);
  AiryWave wave;
  wave.amplitude_m = p.amplitude_m;
  wave.omega_radps = p.omega_radps;
  wave.direction_rad = p.to_rad;
  wave.phase_rad = p.phase_rad;
  wave.ramp_s = s_.ramp_periods * 2 * kPi / we_design_;
  td_->SetIncidentWave(wave);
  td_->Restart();
  td_->SetBasisFlow(FromSnapshot(s));
  const seakeeping::Pose pose = PoseOf(s);
  td_->SetFramePose({pose.x_m, pose.y_m, pose.psi_rad});
  t0_ = s.t_s;
  sea_ = s.waves;
  earth_ = earth;
  last_ = s;
  pushed_ = 0;
  ++restarts_;
}

void LiveWorker::Compute(const WorkerSnapshot& s, WorkerResult* r) {
  r->status = 0;
  r->wave_forces.setZero();
  r->motions = {};
  const double g = s_.wave.g_mps2;
  const waves::PlaneWave earth = waves::EarthWave(s.waves, g);
  const bool supported = s.waves.regular() && earth.active() &&
                         std::abs(earth.omega_radps - s_.wave.omega_radps) <=
                             s_.frequency_tolerance * s_.wave.omega_radps;
  if (!supported) {
    started_ = false;  // the next supported sea starts a new ramp
    r->status = kWorkerNotReady | kLiveUnsupportedSea;
    UpdateGrid(false);
    return;
  }
  if (!std::isfinite(s.u_mps) || !std::isfinite(s.v_mps) || !std::isfinite(s.r_radps) || !std::isfinite(s.t_s) ||
      !std::isfinite(s.x_m) || !std::isfinite(s.y_m) || !std::isfinite(s.psi_rad)) {
    r->status = kWorkerNotReady | kLiveBadSnapshot;
    return;
  }
  if (NearCriticalTau(SnapshotTau(s))) {
    started_ = false;  // the first snapshot out of the band starts a new ramp
    ++critical_tau_snapshots_;
    r->status = kWorkerNotReady | kLiveCriticalTau;
    UpdateGrid(false);
    return;
  }
  const bool restart =
      !started_ || !SameSea(s.waves, sea_) || s.t_s < last_.t_s || s.t_s - last_.t_s > s_.restart_gap_s;
  // Compute runs on the worker thread and may throw (an allocation): an exception in Restart or while stepping
  // leaves the solution between two snapshots, so it counts as not started until the steps are done; the next
  // snapshot then restarts it instead of stepping on from a half-advanced state.
  started_ = false;
  if (restart) {
    Restart(s, earth);
    r->status |= kLiveRestarted | kWorkerRestarted;
  }
  // step from the last snapshot's time to this one's, on the line between the two
  const double dt = s_.dt_s;
  const double ta = last_.t_s, tb = s.t_s, span = tb - ta;
  const BasisFlow ba = FromSnapshot(last_), bb = FromSnapshot(s);
  const seakeeping::Pose pa = PoseOf(last_), pb = PoseOf(s);
  auto fraction = [&](double t) { return span > 0 ? std::clamp((t - ta) / span, 0.0, 1.0) : 1.0; };
  const long capacity = static_cast<long>(ring_.size());
  bool clamped = false;
  while (t0_ + td_->time_s() + dt <= tb + 1e-9 * dt) {
    const double t_start = t0_ + td_->time_s();
    const double fm = fraction(t_start + 0.5 * dt);
    td_->SetBasisFlow({ba.u0_mps + fm * (bb.u0_mps - ba.u0_mps), ba.v0_mps + fm * (bb.v0_mps - ba.v0_mps),
                       ba.r0_radps + fm * (bb.r0_radps - ba.r0_radps)});
    td_->SetFramePose(Between(pa, pb, fraction(t_start)));
    td_->Step();
    ++panel_steps_;
    drift_->Evaluate(*td_, terms_);
    ring_[static_cast<std::size_t>(pushed_ % capacity)] = terms_.total;
    ++pushed_;
    if (!pending_snapshots_.empty()) TakeSnapshots();
  }
  last_ = s;
  started_ = true;
  // the running mean over the local encounter period ending at the last step
  const double we = LocalEncounter();
  long n = std::lround(2 * kPi / std::max(std::abs(we), 1e-3 * s_.wave.omega_radps) / dt);
  if (n > capacity) {
    n = capacity;
    clamped = true;
  }
  n = std::max(1L, n);
  // ready once the ramp is over and a whole window after it is in the mean
  const bool ready = td_->time_s() >= td_->incident_wave().ramp_s + static_cast<double>(n) * dt - 1e-9 * dt;
  if (!ready || pushed_ < n) {
    r->status |= kWorkerNotReady | kLiveWarmingUp;
  }
  Vector6d mean = Vector6d::Zero();
  const long have = std::min(n, pushed_);
  for (long i = pushed_ - have; i < pushed_; ++i) mean += ring_[static_cast<std::size_t>(i % capacity)];
  if (have > 0) mean /= static_cast<double>(have);
  if (clamped) r->status |= kLiveWindowClamped;
  // the solution's health: a diverging solver is restarted, its answer dropped
  const Vector6d& x = td_->position();
  const bool diverged = !mean.allFinite() || !x.allFinite() ||
                        x.head<3>().cwiseAbs().maxCoeff() > s_.max_translation_lengths * body_length_m_ ||
                        x.tail<3>().cwiseAbs().maxCoeff() > s_.max_angle_rad;
  if (diverged) {
    started_ = false;
    ++divergences_;
    r->status = (r->status & (kLiveRestarted | kWorkerRestarted)) | kWorkerNotReady | kLiveDiverged | kWorkerDiverged;
    UpdateGrid(false);
    return;
  }
  // to maneuvering axes about the body origin (the seam: seakeeping/frames.h)
  r->wave_forces = seakeeping::ManeuveringForces(AboutOrigin(mean, ref_));
  const Vector6d xi = seakeeping::ManeuveringFromSeakeeping(MotionAtOrigin(x, ref_));
  for (int i = 0; i < 6; ++i) r->motions[static_cast<std::size_t>(i)] = xi(i);
  UpdateGrid(true);
}

}  // namespace shipsim::panel

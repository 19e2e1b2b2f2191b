// A body maneuvering in regular waves in the time-domain panel solver (time_domain.h's maneuvering frame,
// basis_flow.h): first a straight course at the maneuver's first (u0, v0) until the response has settled, then
// the maneuver, a basis flow (u0, v0, r0) given as a time series and interpolated linearly, each step's held over
// the step. Recorded at every step: the frame's pose and basis flow, the body's motions, the instantaneous drift of
// eq. (9) and its mean over the local encounter period ending there (the running mean of the source paper's
// section 2.3, with a window that follows the encounter frequency as the heading and the speed change), and
// free-surface snapshots at the times asked for.
//
// The maneuver is prescribed here (one-way: the maneuvering model's trajectory drives the seakeeping); feeding the
// drift back into the maneuvering model each step is the live coupling of the loop (issue #15). Frame and units as
// wave_response.h: panel axes (x forward, y to port, z up), the wave's direction from the frame's initial x axis;
// drift per A^2.
#pragma once

#include <Eigen/Core>
#include <expected>
#include <string>
#include <vector>

#include "rt_core/panel/basis_flow.h"
#include "rt_core/panel/wave_response.h"

namespace shipsim::panel {

struct ManeuverSample {
  double t_s = 0;  // from the maneuver's start
  BasisFlow basis;
};

struct TurningSettings {
  // The wave, the body (free or held), the free surface and the time step, as for a straight course at the
  // maneuver's first basis flow (forward_speed_mps is taken from it; its periods, ramp and analysis windows are
  // replaced by settle_periods below).
  WaveResponseSettings wave;
  int settle_periods = 10;  // encounter periods of the straight course before the maneuver (the ramp is its first 4)
  std::vector<ManeuverSample> maneuver;  // at least one sample, times increasing from 0; its span is the duration
  bool rotation_m_terms = true;          // TimeDomainOptions::rotation_m_terms
  std::vector<double> snapshot_times_s;  // from the maneuver's start: the free surface's elevation at those steps
};

struct FreeSurfaceSnapshot {
  double requested_t_s = 0;  // the snapshot time asked for
  double t_s = 0;            // the step's time taken for it, from the maneuver's start
  FramePose pose;
  Eigen::VectorXd elevation_m, incident_elevation_m;  // per A, on TurningResult::free_surface's panels
};

struct TurningResult {
  double dt_s = 0, settle_s = 0, initial_encounter_omega_radps = 0;
  std::vector<double> time_s;          // from the maneuver's start (negative while settling)
  std::vector<FramePose> pose;
  std::vector<BasisFlow> basis;
  std::vector<double> encounter_omega_radps;  // omega - k (u0, v0) . e_wave at the frame's origin
  std::vector<double> tau;                    // |U| omega_e / g at the frame's origin
  std::vector<Vector6d> position;             // the body's first-order motions (m, rad) per A
  std::vector<Vector6d> drift;                // instantaneous eq. (9) total per A^2, frame axes
  std::vector<Vector6d> drift_mean;           // its mean over the local encounter period (NaN before one)
  std::vector<FreeSurfaceSnapshot> snapshots;
  Mesh free_surface;
  StabilityReport stability;
  long convection_misses = 0;
  int n_body = 0, n_fs = 0;
  double setup_s = 0, stepping_s = 0;
};

std::expected<TurningResult, std::string> RunTurningResponse(const Mesh& body, const TurningSettings& s,
                                                             const ProgressFn& progress = {});

// The free surface of `td` now (its elevation and the incident wave's, per A, on `fs`, the free surface it was built
// on; the frame's pose), for a snapshot asked for at requested_t_s and taken at t_s (the caller's clock).
FreeSurfaceSnapshot SnapshotFreeSurface(const RankineTimeDomain& td, const Mesh& fs, double requested_t_s,
                                        double t_s);

// The basis flow of `maneuver` at time t (linear between samples, held outside them).
BasisFlow InterpolateManeuver(const std::vector<ManeuverSample>& maneuver, double t_s);

}  // namespace shipsim::panel

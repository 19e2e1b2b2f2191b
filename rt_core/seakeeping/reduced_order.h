// The reduced-order seakeeping of the tick: from a hydrodynamic database (hydro_db.h) and a sea state
// (rt_core/sea_state.h), per tick,
//  - the mean (second-order) drift force and moment X_W, Y_W, N_W (K_W when the database has roll drift) in the
//    MANEUVERING body axes (x fwd, y starboard, z down), about the body origin (midship, calm waterline): what the
//    loop and RunManeuver feed into StepInput::wave_forces, the MMG wave port;
//  - the first-order motions by RAO superposition, at the body origin, in the MANEUVERING body axes: surge, sway
//    (+ starboard), heave (+ DOWN), roll (+ starboard down), pitch (+ bow up), yaw (+ bow to starboard); metres and
//    radians. Reported only (TickRecord, DDS): they are not fed back into the maneuvering equations.
// The conversion from the database's seakeeping frame (x fwd, y port, z up) is frames.h's FlipYZ, the one seam.
//
// Interpolation (docs/seakeeping.md, "Reduced-order seakeeping"):
//  - forward speed: the ship's surge velocity u (the speed of the steady stream along the hull's x axis that strip
//    theory and a forward-speed BEM linearise about); linear between the table's speeds, clamped outside (counted);
//    a turn's drift angle has no axis in the tables: the hull sees the wave at its heading, at speed u;
//  - relative heading: beta = psi - to_earth (the wave's travel direction counter-clockwise from the bow, frames.h's
//    SeakeepingWave: pi = head seas, pi/2 = waves from starboard), linear and periodic over the table's circle;
//  - wave frequency: linear; clamped to the table's first/last frequency outside its range (counted, per sea state).
// Irregular drift: sum over components of A_i^2 d(u, beta_i, omega_i) (A_i^2 = 2 S(omega_i, theta_i) d omega
// d theta): the tables are on the WAVE frequency axis, so no Jacobian appears; the encounter-frequency mapping is in
// the tables' forward-speed axis. It is collapsed once per sea state over the frequencies (per table speed and
// direction node), so that the tick interpolates in speed and, per direction of the sea, in heading: a few hundred
// operations whatever the number of frequencies.
// First-order motions: Re(RAO(u, beta_i, omega_i) A_i e^{i theta_i}), theta_i the phase of the earth-fixed
// component at the body origin's earth position at time t (waves::Phase), the database's e^{-i omega t} convention
// (q = Re(Q e^{-i omega t}) for an elevation cos(omega t) at the origin; the ship's own motion turns -omega t into
// the encounter phase). The RAOs are moved from the database's motion reference to the body origin at set-up
// (xi_origin = xi_ref + theta x (origin - ref)); the drift moments likewise (M_origin = M_ref + ref x F).
//
// Everything per tick is allocation-free and det_math (no <cmath> transcendental). Set-up (Build, PreparedSea's
// constructor) allocates.
#pragma once

#include <array>
#include <complex>
#include <cstdint>
#include <expected>
#include <string>
#include <vector>

#include "rt_core/kinematics.h"
#include "rt_core/sea_state.h"
#include "rt_core/seakeeping/frames.h"
#include "rt_core/seakeeping/hydro_db.h"
#include "rt_core/ship_model.h"

namespace shipsim::seakeeping {

// What one evaluation gives.
struct SeakeepingOutput {
  Vector4d drift = Vector4d::Zero();    // X_W, Y_W, K_W, N_W: maneuvering body axes, N and N m (K 0 without roll drift)
  Vector6d motions = Vector6d::Zero();  // maneuvering body axes at the body origin: m (surge, sway, heave + down),
                                        // rad (roll + stbd down, pitch + bow up, yaw + bow to stbd)
  // regular sea (else 0): the encounter frequency (the true one: omega - k (V_earth . e_to), V_earth from u, v and
  // psi) and the relative heading beta in [0, 2 pi) (wave travel direction ccw from the bow; pi head seas)
  double encounter_frequency_radps = 0;
  double relative_heading_rad = 0;
  bool speed_clamped = false;           // u outside the table's speeds (clamped)
  // the surface elevation at the body origin (scaled like the motions; computed with the motions, else 0): what
  // the wave-trough execute of a maneuver watches
  double elevation_m = 0;
};

class ReducedOrderSeakeeping;

// What the reduced-order model precomputes for one sea state: per frequency of the sea its place on the table's
// frequency axis; the drift summed over the sea's frequencies per table speed and direction; scratch for the
// motions. Constructed (allocating) once per database; Prepare() refills it for any SeaState allocation-free.
class PreparedSea {
 public:
  PreparedSea() = default;
  explicit PreparedSea(const ReducedOrderSeakeeping& rom);
  bool ready() const noexcept { return ready_; }
  // frequencies of the sea outside the table's frequency range (clamped): a count per sea state
  uint32_t frequency_clamps() const noexcept { return frequency_clamps_; }

 private:
  friend class ReducedOrderSeakeeping;
  std::vector<double> drift_sum_;           // [s][b][4] sum_j A_j^2 d_seakeeping(s, b, omega_j), XYKN seakeeping
  std::vector<int32_t> iw_;                 // per sea frequency j: lower table index
  std::vector<double> ww_;                  // per sea frequency j: weight of the upper node
  std::vector<double> pr_, pi_;             // scratch: per table frequency node, the gathered phasors (re, im)
  std::vector<double> cos_, sin_;           // scratch: per sea frequency, the phasor of one direction
  int32_t iw_lo_ = 0, iw_hi_ = 0;           // table frequency nodes the sea touches
  uint32_t frequency_clamps_ = 0;
  bool ready_ = false;
};

class ReducedOrderSeakeeping {
 public:
  // From a database with drift and/or RAOs (at least one); checks the axes (ascending, the direction axis within
  // [0, 2 pi)) and the array sizes; the error says what is wrong. Allocates.
  // Refuses a database whose directions leave a gap wider than kMaxDirectionGapRad anywhere around the circle.
  static std::expected<ReducedOrderSeakeeping, std::string> Build(const HydroDatabase& db);
  static constexpr double kMaxDirectionGapRad = 0.5 * 3.14159265358979323846;  // 90 deg

  // Precomputes what Evaluate needs for `sea` (allocation-free; `out` constructed for this model).
  void Prepare(const SeaState& sea, PreparedSea* out) const noexcept;

  // One tick: the drift (scaled by amplitude_scale^2) and the first-order motions (scaled by amplitude_scale) of
  // `sea` for a ship at `k` (position, heading, u, v, time k.t_s). `motions = false` skips the superposition.
  // Calm sea or an unprepared `prepared`: zeros.
  SeakeepingOutput Evaluate(const SeaState& sea, PreparedSea& prepared, const Kinematics& k,
                            double amplitude_scale = 1.0, bool motions = true) const noexcept;

  bool has_drift() const noexcept { return has_drift_; }
  bool has_roll_drift() const noexcept { return has_roll_drift_; }
  bool has_rao() const noexcept { return has_rao_; }
  size_t ns() const noexcept { return speed_.size(); }
  size_t nb() const noexcept { return beta_.size(); }
  size_t nw() const noexcept { return omega_.size(); }

  // The drift of one regular component of unit amplitude in the seakeeping frame (Fx, Fy, Mx, Mz about the body
  // origin; Mx 0 without roll drift) at speed u, relative heading beta (travel direction ccw from bow) and wave
  // frequency omega: the interpolation itself, for tests. Allocation-free.
  std::array<double, 4> DriftSeakeeping(double u_mps, double beta_rad, double omega_radps) const noexcept;
  // The RAO (seakeeping frame, about the body origin) interpolated likewise.
  std::array<std::complex<double>, 6> Rao(double u_mps, double beta_rad, double omega_radps) const noexcept;

 private:
  friend class PreparedSea;
  ReducedOrderSeakeeping() = default;
  struct Bracket {
    int32_t i = 0;      // lower node
    int32_t j = 0;      // upper node (periodic axes: may wrap to 0)
    double w = 0;       // weight of the upper node
    bool clamped = false;
  };
  Bracket SpeedBracket(double u) const noexcept;
  Bracket HeadingBracket(double beta) const noexcept;
  static Bracket AxisBracket(const std::vector<double>& axis, double x) noexcept;
  Bracket FrequencyBracket(double omega) const noexcept;

  std::vector<double> speed_, beta_, omega_;
  std::vector<int32_t> beta_lookup_;   // uniform bins over [0, 2 pi) -> the last node <= the bin's start
  double beta_lookup_scale_ = 0;
  // [s][b][w][4]: Fx, Fy, Mx, Mz (seakeeping frame, about the body origin), NaN -> 0
  std::vector<double> drift_;
  // [s][b][w][6] complex RAO about the body origin (seakeeping frame)
  std::vector<std::complex<double>> rao_;
  bool has_drift_ = false, has_roll_drift_ = false, has_rao_ = false;
};

}  // namespace shipsim::seakeeping

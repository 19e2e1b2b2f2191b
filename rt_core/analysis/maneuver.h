// Standard maneuvers (turning circle, zig-zag) and their indices, as IMO MSC.137(76) and MSC/Circ.1053 define
// them. Pure computation, offline: these functions allocate (the time series) and are not on the real-time path.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rt_core/rudder_program.h"
#include "rt_core/sea_state.h"
#include "rt_core/seakeeping/reduced_order.h"
#include "rt_core/ship_model.h"
#include "rt_core/ship_state.h"

namespace shipsim {

// One sample of the maneuver time series (the CSV columns).
using ManeuverSample = Kinematics;

// The sea of a maneuver: the reduced-order seakeeping of the ship (its database) and the sea state, there from
// t = 0 (no ramp: the approach runs in the sea). No model or a calm sea: calm water, bit for bit.
struct ManeuverSea {
  const seakeeping::ReducedOrderSeakeeping* rom = nullptr;
  WaveEnvironment waves;
  double g_mps2 = 9.81;  // the ship file's gravity (builds the sea state)
};

// A maneuver's per-sample wave outputs (when a sea is given): the drift fed to the step and the first-order motions.
struct ManeuverWaveSample {
  Vector4d drift = Vector4d::Zero();
  std::array<double, 6> motions{};
  double elevation_m = 0;  // at the body origin
};

// Runs the maneuver from a steady straight approach. Samples at every step. With `sea`, the reduced-order
// seakeeping's drift is fed into StepInput::wave_forces at every step (Evaluate at the state before the step);
// `wave_samples` (if given) gets one ManeuverWaveSample per sample. Spec::Execute::kWaveTroughMidship: the first
// rudder order at the first step at or after execute_time_s at which a wave trough passed the body origin (regular
// sea: the phase at the origin crossed pi; irregular: a local minimum of the elevation there); without a sea it
// degenerates to kAtTime. The execute time is execute_times_s->front().
std::vector<ManeuverSample> RunManeuver(const ShipModel& model, const ManeuverSpec& spec,
                                        std::vector<double>* execute_times_s = nullptr,
                                        StepCounters* counters = nullptr, const ManeuverSea& sea = {},
                                        std::vector<ManeuverWaveSample>* wave_samples = nullptr);

struct TurningIndices {
  double advance_m = 0, transfer_m = 0, tactical_diameter_m = 0;
  double time_to_90_s = 0, time_to_180_s = 0;
  // steady turning, over the last full 360 deg of heading change (needs >= 720 deg in the run)
  std::optional<double> steady_diameter_m, steady_speed_mps, drift_angle_deg, steady_heel_deg, steady_rate_degps;
  double max_heel_deg = 0;  // largest |heel| in the run, signed
  // drift per turn: the displacement between the positions at 360 and 720 deg of heading change after the execute
  // (interpolated between samples): its length and direction (clockwise from north in [0, 360), as a current's set)
  std::optional<double> drift_distance_m, drift_direction_deg;
};

struct ZigzagIndices {
  double overshoot1_deg = 0, overshoot2_deg = 0;
  double time_to_second_execute_s = 0;      // first execute -> first reversal
  double initial_turning_reach_m = 0;       // track length from the first execute to a heading change of spec angle
  std::optional<double> period_s;           // between the 2nd and 4th executes, if reached
};

// The execute is the first sample at or after `execute_time_s` (pass execute_times_s->front() for a
// kWaveTroughMidship run; default: spec.execute_time_s).
std::optional<TurningIndices> AnalyzeTurning(const std::vector<ManeuverSample>& s, const ManeuverSpec& spec,
                                             std::string* why, std::optional<double> execute_time_s = std::nullopt);
std::optional<ZigzagIndices> AnalyzeZigzag(const std::vector<ManeuverSample>& s, const ManeuverSpec& spec,
                                           const std::vector<double>& execute_times_s, std::string* why);

// IMO MSC.137(76) "Standards for ship manoeuvrability", section 5.
struct ImoCriterion {
  std::string name;     // e.g. "advance <= 4.5 L"
  double value = 0;     // what the ship achieved
  double limit = 0;     // the criterion's bound (value <= limit passes)
  std::string unit;     // "L" or "deg"
  bool pass = false;
};
std::vector<ImoCriterion> ImoTurningCriteria(const TurningIndices& t, double lpp_m);
// Zig-zag criteria depend on L/V (V: approach speed); `angle_deg` is 10 or 20 (others get none).
std::vector<ImoCriterion> ImoZigzagCriteria(const ZigzagIndices& z, double angle_deg, double heading_deg,
                                            double lpp_m, double approach_speed_mps);

}  // namespace shipsim

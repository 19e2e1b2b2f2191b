// The mutable ship state advanced by Step(): everything that changes during a run. Plain data, fixed size,
// copyable; no heap memory, so a state can be snapshotted, compared and hashed bit for bit.
#pragma once

#include <cstdint>

#include "rt_core/kinematics.h"
#include "rt_core/ship_model.h"

namespace shipsim {

// Force breakdown at the start of the last step (body frame, about the body origin). For telemetry and tests.
struct ForceBreakdown {
  Vector4d hull = Vector4d::Zero();       // X_H, Y_H, K_H, N_H (incl. roll damping and restoring)
  Vector4d propeller = Vector4d::Zero();  // X_P, 0, 0, 0
  Vector4d rudder = Vector4d::Zero();     // X_R, Y_R, K_R, N_R
  Vector4d wave = Vector4d::Zero();       // X_W, Y_W, K_W, N_W (input)
  double thrust_N = 0;
  double advance_ratio = 0;               // J_P
  double wake_fraction = 0;               // w_P
  double rudder_inflow_mps = 0;           // U_R
  double rudder_angle_of_attack_rad = 0;  // alpha_R
  double rudder_normal_force_N = 0;       // F_N
};

// Counters instead of exceptions or logs (the real-time path never throws or prints).
struct StepCounters {
  uint64_t steps = 0;
  uint64_t non_finite = 0;          // steps rejected because the new state was not finite (state kept)
  uint64_t low_speed = 0;           // steps with U below the model's normalisation floor
  uint64_t astern = 0;              // steps with n < 0 (outside the models' validated range)
  uint64_t rudder_order_clipped = 0;  // orders beyond the steering gear's limit
  uint64_t rps_order_clipped = 0;     // orders beyond the engine's limit
};

// Kinematics (time, position, attitude, velocities, actuators) and what the last step produced.
struct ShipState : Kinematics {
  ForceBreakdown forces;  // at the start of the last step
  StepCounters counters;
};

// Inputs held constant over one step.
struct StepInput {
  double rudder_order_rad = 0;   // ordered rudder angle, + to starboard
  double rps_order = 0;          // ordered propeller rate (the engine telegraph's order), rev/s
  Vector4d wave_forces = Vector4d::Zero();  // X_W, Y_W, K_W, N_W in body axes (zero in calm water)
};

}  // namespace shipsim

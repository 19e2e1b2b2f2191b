// One fixed RK4 step of the 4-DOF maneuvering model. The real-time path: no allocation, no exceptions, no I/O.
#pragma once

#include "rt_core/ship_model.h"
#include "rt_core/ship_state.h"

namespace shipsim {

enum class StepStatus { kOk, kNonFinite };

// Kinematic state seen by the force models.
struct BodyMotion {
  double u_mps = 0, v_mps = 0, p_radps = 0, r_radps = 0, phi_rad = 0;
};

// The sines and cosines a force evaluation needs: of the heel (BodyMotion::phi_rad) and of the rudder angle, as
// dmath::SinCos gives them. Step() computes each once per distinct angle and shares it between the kinematics and
// the force models and between RK4 stages with the same rudder angle; the values are the same bits as computing
// them where they are used.
struct AngleTrig {
  double sin_phi = 0, cos_phi = 1;
  double sin_rudder = 0, cos_rudder = 1;
};
AngleTrig AngleTrigOf(double phi_rad, double rudder_rad) noexcept;

// Advances `state` by dt_s with classical RK4. The rudder and shaft follow their orders through the steering
// gear and engine models (exact rate limit / exact first-order lag over the step, linear in between for the RK4
// stages). A non-finite result leaves the state unchanged and counts it. Same inputs, bit-identical results.
StepStatus Step(const ShipModel& model, const StepInput& input, double dt_s, ShipState* state) noexcept;

// Generalised forces on the right-hand side of M * nu_dot = tau (incl. Coriolis/centripetal and restoring terms),
// and their breakdown. Pure; exposed for tests and for the self-propulsion search.
Vector4d ComputeForces(const ShipModel& model, const BodyMotion& k, double rudder_rad, double rps,
                       const Vector4d& wave_forces, ForceBreakdown* breakdown) noexcept;
// The same with the angles' sines and cosines given (trig must be AngleTrigOf(k.phi_rad, rudder_rad)).
Vector4d ComputeForces(const ShipModel& model, const BodyMotion& k, double rudder_rad, const AngleTrig& trig,
                       double rps, const Vector4d& wave_forces, ForceBreakdown* breakdown) noexcept;

// Propeller rate at which the ship runs straight at u_mps with the rudder amidships (X = 0), by bisection over
// (0, max_rps]. Returns a negative value if no such rate exists in that range.
double SelfPropulsionRps(const ShipModel& model, double u_mps) noexcept;

// Steering gear: the rudder angle after dt_s, moving towards the (limited) order at the limited rate; with a time
// constant (SteeringGear::time_constant_s > 0) through a first-order lag capped by that rate, solved exactly over
// the step.
double AdvanceRudder(const SteeringGear& gear, double rudder_rad, double order_rad, double dt_s) noexcept;

// Engine: the propeller rate after dt_s through the first-order lag.
double AdvanceShaft(const Engine& engine, double rps, double order_rps, double dt_s) noexcept;

}  // namespace shipsim

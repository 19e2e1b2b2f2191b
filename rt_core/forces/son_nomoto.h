// Son & Nomoto (1981) 4-DOF container-ship (SR108) model, as coded in MSS container.m (with the 2022 fix).
#pragma once

#include "rt_core/ship_model.h"
#include "rt_core/ship_state.h"
#include "rt_core/step.h"

namespace shipsim {

// Hull (incl. roll restoring), propeller and rudder forces, dimensional, body axes. Returns the model's own
// Coriolis/centripetal terms ((m + m_y) v r, -(m + m_x) u r, m_x l_x u r, 0), dimensional, separately.
Vector4d SonNomotoForces(const ShipModel& model, const SonNomotoHull& hull, const BodyMotion& k, double rudder_rad,
                         double rps, ForceBreakdown* out, bool details = true) noexcept;
// The same with the angles' sines and cosines given (trig must be AngleTrigOf(k.phi_rad, rudder_rad), step.h).
Vector4d SonNomotoForces(const ShipModel& model, const SonNomotoHull& hull, const BodyMotion& k, double rudder_rad,
                         const AngleTrig& trig, double rps, ForceBreakdown* out, bool details) noexcept;

inline constexpr double kSonNomotoMinSpeedMps = 1e-3;

}  // namespace shipsim

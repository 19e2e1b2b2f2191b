// MMG standard hull, propeller and rudder forces (Yasukawa & Yoshimura 2015), extended to roll.
#pragma once

#include "rt_core/ship_model.h"
#include "rt_core/ship_state.h"
#include "rt_core/step.h"

namespace shipsim {

// Hull + propeller + rudder forces of the MMG model about the body origin (body axes), without the
// rigid-body/added-mass Coriolis terms. Fills `out` (must not be null).
// With details = false the diagnostic-only fields (rudder angle of attack) are skipped.
void MmgForces(const ShipModel& model, const MmgHull& hull, const BodyMotion& k, double rudder_rad, double rps,
               ForceBreakdown* out, bool details = true) noexcept;
// The same with the angles' sines and cosines given (trig must be AngleTrigOf(k.phi_rad, rudder_rad), step.h).
void MmgForces(const ShipModel& model, const MmgHull& hull, const BodyMotion& k, double rudder_rad,
               const AngleTrig& trig, double rps, ForceBreakdown* out, bool details) noexcept;

// Speed floor of the nondimensionalisation (the MMG polynomials divide by U).
inline constexpr double kMmgMinSpeedMps = 1e-3;

}  // namespace shipsim

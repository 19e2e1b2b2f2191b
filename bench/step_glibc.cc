// rt_core's step (step.cc, forces/mmg.cc, forces/son_nomoto.cc, kinematics.h) compiled a second time with
// SHIPSIM_DMATH_IS_GLIBC, which puts glibc's functions behind the dmath names (rt_core/det_math.h), and every
// function with external or inline linkage renamed so that nothing clashes with shipsim_rt_core's own. For
// bench_step only: it measures the cost of the CPU-independent functions against glibc's in one binary and one run.

// the system and Eigen headers first, so that the renaming macros below cannot reach into them
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <expected>
#include <limits>
#include <numbers>
#include <string>
#include <variant>

#include <Eigen/Core>

#define SHIPSIM_DMATH_IS_GLIBC 1
#define Step StepGlibcImpl
#define ComputeForces ComputeForcesGlibc
#define AngleTrigOf AngleTrigOfGlibc
#define SelfPropulsionRps SelfPropulsionRpsGlibc
#define AdvanceRudder AdvanceRudderGlibc
#define AdvanceShaft AdvanceShaftGlibc
#define MmgForces MmgForcesGlibc
#define SonNomotoForces SonNomotoForcesGlibc
#define PlaneVelocityFrom PlaneVelocityFromGlibc
#define GroundTrackFrom GroundTrackFromGlibc
#define WrapTwoPi WrapTwoPiGlibc

#include "rt_core/step.cc"              // NOLINT(bugprone-suspicious-include)
#include "rt_core/forces/mmg.cc"        // NOLINT(bugprone-suspicious-include)
#include "rt_core/forces/son_nomoto.cc" // NOLINT(bugprone-suspicious-include)

#include "bench/step_glibc.h"

namespace shipsim::bench {

StepStatus StepGlibc(const ShipModel& model, const StepInput& input, double dt_s, ShipState* state) noexcept {
  return StepGlibcImpl(model, input, dt_s, state);
}

}  // namespace shipsim::bench

// The step compiled a second time with glibc's sin, cos, sincos, exp and atan2 behind the dmath names
// (bench/step_glibc.cc), for bench_step's side-by-side figures only. Same source, same operations otherwise; its
// results are NOT the simulator's (glibc's last bits depend on the CPU).
#pragma once

#include "rt_core/ship_model.h"
#include "rt_core/ship_state.h"
#include "rt_core/step.h"

namespace shipsim::bench {

StepStatus StepGlibc(const ShipModel& model, const StepInput& input, double dt_s, ShipState* state) noexcept;

}  // namespace shipsim::bench

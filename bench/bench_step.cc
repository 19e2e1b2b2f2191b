// Benchmarks (not tests): one RK4 step of the 4-DOF model, and a 1,000 s turning maneuver at dt = 0.01 s.
// Goal: <= 2 us per step and >= 20,000x faster than real time.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "config/config.h"
#include "rt_core/analysis/maneuver.h"
#include "rt_core/step.h"

namespace {

shipsim::ShipModel Load(const char* ship) {
  auto p = shipsim::config::LoadShipFile(std::string(SHIPSIM_SOURCE_DIR) + "/config/ships/" + ship);
  if (!p) {
    for (const auto& d : p.error()) std::fprintf(stderr, "%s\n", shipsim::config::Format(d).c_str());
    std::abort();
  }
  auto m = shipsim::BuildShipModel(*p);
  if (!m) std::abort();
  return *m;
}

void BM_Step(benchmark::State& state, const char* ship) {
  const shipsim::ShipModel model = Load(ship);
  shipsim::ShipState st;
  st.u_mps = 6.2;
  st.rps = shipsim::SelfPropulsionRps(model, st.u_mps);
  shipsim::StepInput in;
  in.rps_order = st.rps;
  in.rudder_order_rad = 35 * std::numbers::pi / 180;
  for (auto _ : state) {
    shipsim::Step(model, in, 0.01, &st);
    benchmark::DoNotOptimize(st);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(0.01 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Step, s175_mmg_4dof, "s175.yaml");
BENCHMARK_CAPTURE(BM_Step, sr108_son_nomoto, "sr108.yaml");

void BM_Turning1000s(benchmark::State& state) {
  const shipsim::ShipModel model = Load("s175.yaml");
  shipsim::ManeuverSpec spec;
  spec.rudder_angle_rad = 35 * std::numbers::pi / 180;
  spec.approach_speed_mps = 6.215;
  spec.rps_order = shipsim::SelfPropulsionRps(model, spec.approach_speed_mps);
  spec.duration_s = 1000;
  spec.dt_s = 0.01;
  for (auto _ : state) {
    auto s = shipsim::RunManeuver(model, spec);
    benchmark::DoNotOptimize(s.data());
  }
  state.counters["x_real_time"] = benchmark::Counter(1000.0 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Turning1000s)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

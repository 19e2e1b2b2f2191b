// Benchmarks (not tests): one RK4 step of the 4-DOF model, and a 1,000 s turning maneuver at dt = 0.01 s.
// Goal: <= 2 us per step and >= 20,000x faster than real time.
// BM_Step runs the simulator's step (rt_core/det_math.h functions); BM_StepGlibc the same source compiled with
// glibc's sin/cos/exp/atan2 instead (bench/step_glibc.cc), in the same run, so that the ratio of the two is the
// cost of the CPU-independent functions on this machine whatever the load. BM_Math_* time the functions alone.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "bench/step_glibc.h"
#include "config/config.h"
#include "rt_core/analysis/maneuver.h"
#include "rt_core/det_math.h"
#include "rt_core/step.h"
#include "tests/support/source_dir.h"

namespace {

shipsim::ShipModel Load(const char* ship) {
  auto p = shipsim::config::LoadShipFile(shipsim_test::SourcePath("config/ships/") + ship);
  if (!p) {
    for (const auto& d : p.error()) std::fprintf(stderr, "%s\n", shipsim::config::Format(d).c_str());
    std::abort();
  }
  auto m = shipsim::BuildShipModel(*p);
  if (!m) std::abort();
  return *m;
}

using StepFn = shipsim::StepStatus (*)(const shipsim::ShipModel&, const shipsim::StepInput&, double,
                                       shipsim::ShipState*) noexcept;

void RunStep(benchmark::State& state, const char* ship, StepFn step) {
  const shipsim::ShipModel model = Load(ship);
  shipsim::ShipState st;
  st.u_mps = 6.2;
  st.rps = shipsim::SelfPropulsionRps(model, st.u_mps);
  shipsim::StepInput in;
  in.rps_order = st.rps;
  in.rudder_order_rad = 35 * std::numbers::pi / 180;
  for (auto _ : state) {
    step(model, in, 0.01, &st);
    benchmark::DoNotOptimize(st);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(0.01 * state.iterations(), benchmark::Counter::kIsRate);
}
void BM_Step(benchmark::State& state, const char* ship) { RunStep(state, ship, &shipsim::Step); }
void BM_StepGlibc(benchmark::State& state, const char* ship) { RunStep(state, ship, &shipsim::bench::StepGlibc); }
BENCHMARK_CAPTURE(BM_Step, s175_mmg_4dof, "s175.yaml");
BENCHMARK_CAPTURE(BM_StepGlibc, s175_mmg_4dof, "s175.yaml");
BENCHMARK_CAPTURE(BM_Step, sr108_son_nomoto, "sr108.yaml");
BENCHMARK_CAPTURE(BM_StepGlibc, sr108_son_nomoto, "sr108.yaml");

// The elementary functions alone, over arguments like the step's (angles of a few tenths of a radian, drift
// angles, exponents of a few units); each iteration feeds its result into the next argument so that the calls
// cannot overlap: latency, not throughput.
template <typename F>
void RunMath(benchmark::State& state, F f) {
  double x = 0.3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);  // opaque to the compiler: no hoisting or folding of f(x)
    const double y = f(x);
    benchmark::DoNotOptimize(y);
    x = 0.3 + 1e-17 * y;  // depends on y, stays 0.3 (or the next double)
  }
}
void BM_Math_Sin(benchmark::State& s) { RunMath(s, [](double x) { return shipsim::dmath::Sin(x); }); }
void BM_Math_SinGlibc(benchmark::State& s) { RunMath(s, [](double x) { return std::sin(x); }); }
void BM_Math_SinCos(benchmark::State& s) {
  RunMath(s, [](double x) { double a, b; shipsim::dmath::SinCos(x, &a, &b); return a + b; });
}
void BM_Math_SinCosGlibc(benchmark::State& s) {
  RunMath(s, [](double x) { double a, b; ::sincos(x, &a, &b); return a + b; });
}
void BM_Math_Exp(benchmark::State& s) { RunMath(s, [](double x) { return shipsim::dmath::Exp(-x); }); }
void BM_Math_ExpGlibc(benchmark::State& s) { RunMath(s, [](double x) { return std::exp(-x); }); }
void BM_Math_Atan2(benchmark::State& s) { RunMath(s, [](double x) { return shipsim::dmath::Atan2(-0.1 * x, 6.0); }); }
void BM_Math_Atan2Glibc(benchmark::State& s) { RunMath(s, [](double x) { return std::atan2(-0.1 * x, 6.0); }); }
BENCHMARK(BM_Math_Sin);
BENCHMARK(BM_Math_SinGlibc);
BENCHMARK(BM_Math_SinCos);
BENCHMARK(BM_Math_SinCosGlibc);
BENCHMARK(BM_Math_Exp);
BENCHMARK(BM_Math_ExpGlibc);
BENCHMARK(BM_Math_Atan2);
BENCHMARK(BM_Math_Atan2Glibc);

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

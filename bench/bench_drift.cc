// The S-175's mean drift at one frequency and heading (zero speed, free in 6 DOF, rt_core/panel/wave_response.h):
// wall time of the set-up (meshes, assembly, LU, operator, A_inf, stability check), the time stepping to periodic
// (ramp and transient) and through the analysis window, beside two floors measured in the same run on the same N:
// the LU of a random matrix (the factorisation floor) and one product with a random N x N operator (the step
// floor), and beside the frequency-domain BEM's time per frequency on this machine (Capytaine 2.3.1, 2.2-3 s for 6
// radiation + 3 diffraction problems on 1,830 panels: ../shared/data/s175_bem/README.md). Not a test; figures in
// docs/seakeeping.md ("Benchmark: the drift at one frequency").
// Usage: bench_drift [LAMBDA_OVER_L [HEADING_DEG]]   (defaults 1.0, 180)
#include <Eigen/Core>
#include <Eigen/LU>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <numbers>

#include "rt_core/panel/wave_response.h"
#include "tests/support/s175_panel.h"

using namespace shipsim::panel;
using Clock = std::chrono::steady_clock;

namespace {
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

int main(int argc, char** argv) {
  const double lol = argc > 1 ? std::atof(argv[1]) : 1.0, heading = argc > 2 ? std::atof(argv[2]) : 180.0;
  namespace t = shipsim::panel::testing;
  t::S175PanelShip ship;
  try {
    ship = t::MakeS175PanelShip(40, 8);  // the Capytaine run's mass properties, as tests/rt_core/panel_s175_drift_test
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_drift: %s\n", e.what());
    return 1;
  }
  const Mesh& body = ship.body;
  const WaveResponseSettings s = t::S175WaveSettings(ship, lol, heading, true);
  const auto t0 = Clock::now();
  auto r = RunWaveResponse(body, s);
  const double total = Since(t0);
  if (!r) {
    std::fprintf(stderr, "bench_drift: %s\n", r.error().c_str());
    return 1;
  }
  const int n = r->n_body + r->n_fs;
  // floors on the same N, same run
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n);
  a.diagonal().array() += n;
  auto t1 = Clock::now();
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  const double lu_s = Since(t1);
  Eigen::VectorXd x = Eigen::VectorXd::Random(n), y(n);
  t1 = Clock::now();
  const int reps = 20;
  for (int i = 0; i < reps; ++i) y.noalias() = a * x;
  const double gemv_s = Since(t1) / reps;
  const long steps = static_cast<long>(s.periods) * s.steps_per_period;
  const long to_periodic = static_cast<long>(s.periods - s.analysis_periods) * s.steps_per_period;
  const double per_step = r->stepping_s / steps;
  std::printf("S-175 lambda/L %.2f heading %.0f: N = %d + %d = %d, %ld steps (%d per period, %d periods, of them %d "
              "ramp and %d analysed)\n",
              lol, heading, r->n_body, r->n_fs, n, steps, s.steps_per_period, s.periods, s.ramp_periods,
              s.analysis_periods);
  std::printf("| stage | wall time | against |\n|---|---|---|\n");
  std::printf("| set-up: assembly | %.2f s | |\n", r->timings.assembly_s);
  std::printf("| set-up: LU | %.2f s | random-matrix LU of the same N %.2f s (x %.2f) |\n", r->timings.factor_s, lu_s,
              r->timings.factor_s / lu_s);
  std::printf("| set-up: operator A^-1 R | %.2f s | %.1f LUs |\n", r->timings.operator_s, r->timings.operator_s / lu_s);
  std::printf("| set-up in all (meshes, A_inf, stability, drift operators) | %.2f s | |\n", r->setup_s);
  std::printf("| time stepping to periodic (%ld steps) | %.2f s | |\n", to_periodic, per_step * to_periodic);
  std::printf("| analysis window (%ld steps) | %.2f s | |\n", steps - to_periodic, per_step * (steps - to_periodic));
  std::printf("| one step (solve, forces, drift of eq. 9) | %.2f ms | one N x N gemv %.2f ms (x %.2f) |\n",
              1e3 * per_step, 1e3 * gemv_s, per_step / gemv_s);
  std::printf("| the frequency in all | %.1f s | Capytaine 2.3.1, 1,830 panels: 2.2-3 s per frequency (x %.0f-%.0f) |\n",
              total, total / 3.0, total / 2.2);
  return 0;
}

// Benchmark (not a test) of the panel solver at forward speed, issue #14 part 5: wall time per simulated second
// for the S-175 at Fn 0.15 in head seas of lambda/L 0.7, free (held in yaw) with the drift of eq. (9) evaluated every
// step, at one panel step per 0.1 s of simulated time, against the step floor measured in the same run: the time
// to stream the solution operator's N x N doubles once (the products of a step are one pass over it: the two
// right-hand sides phi and phi_t go through together) and twice (two separate matrix-vector products, the issue's
// figure), at the read bandwidth measured now with as many readers as OpenBLAS has threads.
//
//   bench_speed [--panels 40,60] [--steps 200]
//
// --panels: the hull's panels per side lengthwise (MakeS175PanelShip(n, n / 5); 40: 820 hull panels with the free
// surface of the S-175 study's base settings, docs/forward_speed.md). Prints a Markdown table: N, set-up, ms per
// step (the step alone, and with the drift), the floors, the ratio, real-time factor (simulated s per wall s), and
// the largest N the measured ratio allows at 5x real time. Figures in docs/forward_speed.md ("Benchmark").
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/read_bandwidth.h"
#include "rt_core/panel/drift.h"
#include "rt_core/panel/time_domain.h"
#include "rt_core/panel/wave_response.h"
#include "tests/support/s175_panel.h"

using namespace shipsim::panel;
using Clock = std::chrono::steady_clock;
using shipsim::bench::ReadBandwidth;

namespace {
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::vector<int> ParseList(const char* s) {
  std::vector<int> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::atoi(item.c_str()));
  return v;
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<int> panels = {40, 60};
  int steps = 200;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--panels")) panels = ParseList(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--steps")) steps = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: bench_speed [--panels 40,60] [--steps 200]\n");
      return 2;
    }
  }
  namespace t = shipsim::panel::testing;
  const double lpp = t::kS175LppM, g = t::kS175GMps2;
  const double u = 0.15 * std::sqrt(g * lpp), lambda = 0.7 * lpp, k = 2 * std::numbers::pi / lambda;
  const double w = std::sqrt(g * k), we = EncounterFrequency(w, std::numbers::pi, u, g);
  const double dt = 0.1;  // one panel step per 0.1 s of simulated time
  const int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const char* env = std::getenv("OPENBLAS_NUM_THREADS");
  const int readers = env ? std::max(1, std::atoi(env)) : threads;
  std::printf("S-175, Fn 0.15 (U %.3f m/s), head seas lambda/L 0.7 (omega %.4f, omega_e %.4f rad/s), dt %.2f s; free "
              "surface 2 wavelengths out, beach 1, 2 panels per shortest wave (%.1f m); %d steps timed; %d "
              "bandwidth readers\n\n",
              u, w, we, dt, ShortestWavelengthAtSpeed(we, u, g), steps, readers);
  std::printf("| hull panels | N (body + free surface) | set-up [s] | step [ms] | step + drift [ms] | floor, one pass "
              "[ms] | two passes [ms] | step / one pass | real-time factor | N at 5x real time |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n_length : panels) {
    t::S175PanelShip ship;
    try {
      ship = t::MakeS175PanelShip(n_length, std::max(4, n_length / 5));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_speed: %s\n", e.what());
      return 1;
    }
    WaveResponseSettings s = t::S175WaveSettings(ship, 0.7, 180.0, true);
    s.forward_speed_mps = u;
    s.domain_wavelengths = 2;
    s.beach_wavelengths = 1;
    s.panels_per_short_wavelength = 2;
    const auto t0 = Clock::now();
    const FreeSurfaceSpec spec = WaveResponseFreeSurface(s);
    const Mesh fs = MakeFreeSurface(ship.body, spec);
    auto sys = BoundarySystem::Build(ship.body, fs, s.system);
    if (!sys) {
      std::fprintf(stderr, "bench_speed: %s\n", sys.error().c_str());
      return 1;
    }
    TimeDomainOptions o;
    o.dt_s = dt;
    o.rho_kgpm3 = s.rho_kgpm3;
    o.g_mps2 = g;
    o.reference_point = s.reference_point;
    o.beach_nu_max_1ps = s.beach_strength * we;
    o.forward_speed_mps = u;
    auto td = RankineTimeDomain::Create(ship.body, fs, std::move(*sys), o);
    if (!td) {
      std::fprintf(stderr, "bench_speed: %s\n", td.error().c_str());
      return 1;
    }
    td->SetIncidentWave({1.0, w, std::numbers::pi, 0.0, 4 * 2 * std::numbers::pi / we});
    FreeMotion fm = s.motion;
    fm.free[5] = false;  // held in yaw at speed (panel_drift_command.h)
    if (auto st = td->SetFreeMotion(fm); !st) {
      std::fprintf(stderr, "bench_speed: %s\n", st.error().c_str());
      return 1;
    }
    auto drift = DriftIntegrator::Create(ship.body, *td);
    if (!drift) {
      std::fprintf(stderr, "bench_speed: %s\n", drift.error().c_str());
      return 1;
    }
    const double setup_s = Since(t0);
    for (int i = 0; i < 10; ++i) td->Step();  // warm-up
    auto t1 = Clock::now();
    for (int i = 0; i < steps; ++i) td->Step();
    const double step_s = Since(t1) / steps;
    DriftTerms terms;
    t1 = Clock::now();
    for (int i = 0; i < steps; ++i) {
      td->Step();
      drift->Evaluate(*td, terms);
    }
    const double step_drift_s = Since(t1) / steps;
    const double n = ship.body.size() + fs.size();
    const double bytes = 8.0 * n * n;
    const double bw = ReadBandwidth(static_cast<std::size_t>(std::max(bytes, 4e8)), readers, 5);
    const double floor1 = bytes / bw, floor2 = 2 * floor1;
    const double ratio = step_drift_s / floor1;
    // the N whose one-pass floor times the measured ratio is 20 ms (5x real time at 0.1 s per step)
    const double n5 = std::sqrt(0.02 / ratio * bw / 8.0);
    std::printf("| %d | %d + %d = %.0f | %.1f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f | %.0f |\n", ship.body.size(),
                ship.body.size(), fs.size(), n, setup_s, 1e3 * step_s, 1e3 * step_drift_s, 1e3 * floor1, 1e3 * floor2,
                ratio, dt / step_drift_s, n5);
    std::fflush(stdout);
  }
  std::printf("\nread bandwidth measured per row; the set-up is meshes, assembly, LU, operator, A_inf and the "
              "stability check\n");
  return 0;
}

// Benchmarks (not tests): the tick cost of the reduced-order seakeeping (rt_core/seakeeping/reduced_order.h)
// against the bare S-175 MMG step in the same run. Goal (issue #11): <= 5 us for a regular wave and <= 20 us for a
// short-crested sea of 200 components x 20 directions. Figures: docs/seakeeping.md, "Reduced-order seakeeping".
//
// The database: config/hydro/s175_veres.nc when it exists (and the loader is built), else the raw VERES files
// through config::ImportVeres, else a synthetic one of a
// typical size (4 speeds x 36 directions x 40 frequencies, drift and RAOs): the per-tick cost depends on the sizes,
// not on the numbers.
#include <benchmark/benchmark.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>

#include "config/config.h"
#include "rt_core/sea_state.h"
#include "rt_core/seakeeping/reduced_order.h"
#include "rt_core/step.h"
#if __has_include("config/hydro_db_file.cc")
#include "config/hydro_db_file.h"
#include "tests/support/source_dir.h"
#endif

namespace {

using namespace shipsim;

ShipModel Load(const char* ship) {
  auto p = config::LoadShipFile(shipsim_test::SourcePath("config/ships/") + ship);
  if (!p) std::abort();
  auto m = BuildShipModel(*p);
  if (!m) std::abort();
  return *m;
}

seakeeping::HydroDatabase Database() {
#if __has_include("config/hydro_db_file.cc")
  const std::string nc = shipsim_test::SourcePath("config/hydro/s175_veres.nc");
  if (std::filesystem::exists(nc)) {
    auto db = config::LoadHydroDatabase(nc);
    if (db) {
      std::fprintf(stderr, "database: %s (%zu speeds x %zu directions x %zu frequencies)\n", nc.c_str(), db->ns(),
                   db->nb(), db->nw());
      return *db;
    }
  }
  const std::string base = shipsim_test::SourcePath("config/hydro/s175_veres");
  if (std::filesystem::exists(base + ".re1")) {
    auto db = config::ImportVeres(base + ".re1", base + ".re2", base + ".re8");
    if (db) {
      std::fprintf(stderr, "database: ImportVeres(%s.re*) (%zu speeds x %zu directions x %zu frequencies)\n",
                   base.c_str(), db->ns(), db->nb(), db->nw());
      return *db;
    }
  }
#endif
  seakeeping::HydroDatabase db;
  db.rho_kgpm3 = 1025, db.g_mps2 = 9.81;
  db.forward_speed_mps = {0, 2.6, 5.1, 7.7};
  for (int b = 0; b < 36; ++b) db.wave_direction_rad.push_back(b * 10 * std::numbers::pi / 180);
  for (int w = 0; w < 40; ++w) db.omega_radps.push_back(0.2 + 0.04 * w);
  const size_t n = db.ns() * db.nb() * db.nw() * 6;
  db.drift.resize(n);
  db.rao.resize(n);
  for (size_t i = 0; i < n; ++i) {
    db.drift[i] = 1e4 * std::sin(0.37 * static_cast<double>(i));
    db.rao[i] = std::polar(0.5 + 0.4 * std::cos(0.11 * static_cast<double>(i)), 0.7 * static_cast<double>(i));
  }
  std::fprintf(stderr, "database: synthetic, 4 speeds x 36 directions x 40 frequencies\n");
  return db;
}

struct Setup {
  ShipModel model = Load("s175.yaml");
  seakeeping::ReducedOrderSeakeeping rom = *seakeeping::ReducedOrderSeakeeping::Build(Database());
};
Setup& S() {
  static Setup s;
  return s;
}

WaveEnvironment Sea(bool regular) {
  WaveEnvironment e;
  if (regular) return {3.5, 8.86, 0.0};
  e.spectrum = WaveSpectrum::kJonswap, e.height_m = 4, e.period_s = 10, e.spreading_s = 2;
  e.n_frequencies = 200, e.n_directions = 20;
  return e;
}

void BM_Step(benchmark::State& state) {
  const ShipModel& model = S().model;
  ShipState st;
  st.u_mps = 6.2;
  st.rps = SelfPropulsionRps(model, st.u_mps);
  StepInput in;
  in.rps_order = st.rps;
  in.rudder_order_rad = 35 * std::numbers::pi / 180;
  for (auto _ : state) {
    Step(model, in, 0.01, &st);
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(BM_Step);

// Evaluate alone, along a turning ship's states (so that the heading and position change as in a run)
void RunRom(benchmark::State& state, bool regular, bool motions, bool with_step) {
  const ShipModel& model = S().model;
  const auto& rom = S().rom;
  auto sea = std::make_unique<SeaState>();
  BuildSeaState(Sea(regular), 9.81, sea.get());
  seakeeping::PreparedSea prep(rom);
  rom.Prepare(*sea, &prep);
  ShipState st;
  st.u_mps = 6.2;
  st.rps = SelfPropulsionRps(model, st.u_mps);
  StepInput in;
  in.rps_order = st.rps;
  in.rudder_order_rad = 35 * std::numbers::pi / 180;
  for (auto _ : state) {
    const seakeeping::SeakeepingOutput o = rom.Evaluate(*sea, prep, st, 1.0, motions);
    benchmark::DoNotOptimize(o);
    if (with_step) {
      in.wave_forces = o.drift;
      Step(model, in, 0.01, &st);
    } else {
      st.t_s += 0.01, st.psi_rad += 0.001, st.x_m += 0.06;
    }
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK_CAPTURE(RunRom, regular_drift_and_motions, true, true, false);
BENCHMARK_CAPTURE(RunRom, regular_drift_only, true, false, false);
BENCHMARK_CAPTURE(RunRom, short_crested_200x20_drift_and_motions, false, true, false);
BENCHMARK_CAPTURE(RunRom, short_crested_200x20_drift_only, false, false, false);
BENCHMARK_CAPTURE(RunRom, step_plus_regular, true, true, true);
BENCHMARK_CAPTURE(RunRom, step_plus_short_crested_200x20, false, true, true);

// What a live `waves` command costs inside the tick: BuildSeaState + Prepare
void BM_SetSea(benchmark::State& state, bool regular) {
  const auto& rom = S().rom;
  auto sea = std::make_unique<SeaState>();
  seakeeping::PreparedSea prep(rom);
  WaveEnvironment e = Sea(regular);
  for (auto _ : state) {
    ++e.seed;
    BuildSeaState(e, 9.81, sea.get());
    rom.Prepare(*sea, &prep);
    benchmark::DoNotOptimize(prep);
  }
}
BENCHMARK_CAPTURE(BM_SetSea, regular, true);
BENCHMARK_CAPTURE(BM_SetSea, short_crested_200x20, false);

}  // namespace

BENCHMARK_MAIN();

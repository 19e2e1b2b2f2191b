// Proves the real-time rule for Step(): no heap allocation (counting operator new: counting_allocator.h).
#include <gtest/gtest.h>

#include <memory>

#include "rt_core/sea_state.h"
#include "rt_core/seakeeping/reduced_order.h"
#include "rt_core/step.h"
#include "tests/rt_core/counting_allocator.h"
#include "tests/rt_core/synthetic_hydro_db.h"
#include "tests/rt_core/test_ships.h"

namespace shipsim {
namespace {

void ExpectNoAllocation(const ShipModel& model, double u0, double rps) {
  ShipState st;
  st.u_mps = u0;
  st.rps = rps;
  StepInput in{30 * testing::kDeg, rps, Vector4d(1e4, 2e4, 3e4, 4e5)};
  Step(model, in, 0.01, &st);  // warm-up
  testing::AllocationCounter counter;
  for (int i = 0; i < 10000; ++i) {
    in.rudder_order_rad = (i / 2000) % 2 ? -30 * testing::kDeg : 30 * testing::kDeg;
    Step(model, in, 0.01, &st);
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(st.counters.steps, 10001u);
}

GTEST_TEST(NoAllocationTest, CountingAllocatorSeesAllocations) {
  // the counter itself works: otherwise the tests below could not fail
  testing::AllocationCounter counter;
  void* p = ::operator new(16);  // an explicit call cannot be elided
  ::operator delete(p);
  EXPECT_EQ(counter.count(), 1);
}

GTEST_TEST(NoAllocationTest, MmgStepAllocatesNothing) {
  ShipParams p = testing::Kvlcc2Params();
  auto& h = std::get<MmgHull>(p.hull);
  h.has_roll = true, h.z_h_m = 10, h.z_r_m = 12, h.j_xx_kgm2 = 1e10, h.roll_damping_ratio = 0.05;
  ExpectNoAllocation(testing::Build(p), 7.97, 2.5);
}

GTEST_TEST(NoAllocationTest, SonNomotoStepAllocatesNothing) {
  ExpectNoAllocation(testing::Build(testing::Sr108Params()), 7.3, 70.0 / 60);
}

// The reduced-order seakeeping's per-tick work and its per-sea-state preparation (what a live `waves` command
// does inside the loop's tick): a short-crested JONSWAP sea of 200 x 20 components, drift and RAOs.
GTEST_TEST(NoAllocationTest, SeaStateAndReducedOrderSeakeepingAllocateNothing) {
  auto drift = [](double u, double b, double w, int d) { return (d + 1) * (1 + u) * std::cos(b) * w; };
  auto rao = [](double, double b, double w, int d) { return std::polar(0.1 * (d + 1), b - w); };
  const auto rom = *seakeeping::ReducedOrderSeakeeping::Build(testing::SyntheticDb({0, 4, 8}, 15, 0.2, 0.05, 2.5,
                                                                                   drift, rao));
  auto sea = std::make_unique<SeaState>();
  seakeeping::PreparedSea prep(rom);
  WaveEnvironment e;
  e.spectrum = WaveSpectrum::kJonswap, e.height_m = 4, e.period_s = 10, e.spreading_s = 2;
  e.n_frequencies = 200, e.n_directions = 20, e.seed = 3;
  Kinematics k;
  k.u_mps = 5, k.psi_rad = 0.4;
  double sum = 0;
  testing::AllocationCounter counter;
  for (int i = 0; i < 3; ++i) {
    e.seed = static_cast<uint64_t>(i + 1);
    e.spectrum = i == 1 ? WaveSpectrum::kRegular : WaveSpectrum::kJonswap;
    BuildSeaState(e, 9.81, sea.get());
    rom.Prepare(*sea, &prep);
    for (int j = 0; j < 50; ++j) {
      k.t_s = 0.1 * j, k.x_m = 0.5 * j;
      const auto o = rom.Evaluate(*sea, prep, k, 0.7);
      sum += o.drift(0) + o.motions(2) + SeaElevation(*sea, k.x_m, 3.0, k.t_s);
    }
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(std::isfinite(sum));
  EXPECT_NE(sum, 0.0);
}

}  // namespace
}  // namespace shipsim

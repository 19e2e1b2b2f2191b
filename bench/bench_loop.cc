// Benchmarks (not tests): the cost of one loop tick, and what attaching a CAN node adds to it (one more inbox to
// drain, with an order every 10 ticks, and one more state outbox to write). Goal: <= 2 us added.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <atomic>
#include <numbers>
#include <thread>
#include <string>

#include "config/config.h"
#include "rt_core/loop/loop.h"
#include "rt_core/step.h"
#include "tests/support/source_dir.h"

namespace {

shipsim::ShipModel Model() {
  auto p = shipsim::config::LoadShipFile(shipsim_test::SourcePath("config/ships/s175.yaml"));
  if (!p) std::abort();
  auto m = shipsim::BuildShipModel(*p);
  if (!m) std::abort();
  return *m;
}

// range(0): 0 bare loop; 1 + a CAN node's inbox and outbox; 2 + a DDS bridge's inbox, outbox, telemetry out and
// tick notifier, with a thread sleeping on the notifier as the publisher does (woken by every tick).
void BM_Tick(benchmark::State& state) {
  const bool can = state.range(0) >= 1;
  const bool dds = state.range(0) >= 2;
  static const shipsim::ShipModel model = Model();
  shipsim::ShipState s0;
  s0.u_mps = 6.215;
  s0.rps = shipsim::SelfPropulsionRps(model, s0.u_mps);
  shipsim::StepInput in;
  in.rps_order = s0.rps;
  shipsim::LoopConfig lc;
  lc.mode = shipsim::LoopMode::kRealTime;
  if (can) lc.rudder_watchdog_s = 2.0;
  auto loop = std::make_unique<shipsim::Loop>(model, lc, s0, in, shipsim::WaveEnvironment{});
  auto inbox = std::make_unique<shipsim::CommandInbox>();
  auto outbox = std::make_unique<shipsim::TripleBuffer<shipsim::TickRecord>>();
  if (can) {
    loop->AttachInbox(inbox.get(), /*watchdog=*/true);  // the bus's inbox: the watchdog runs
    loop->AttachOutbox(outbox.get());
  }
  auto dds_inbox = std::make_unique<shipsim::CommandInbox>();
  auto dds_state = std::make_unique<shipsim::TripleBuffer<shipsim::TickRecord>>();
  auto dds_tel = std::make_unique<shipsim::TripleBuffer<shipsim::LoopTelemetry>>();
  std::atomic<uint32_t> ticks{0};
  std::atomic<bool> quit{false};
  std::thread publisher;
  if (dds) {
    loop->AttachInbox(dds_inbox.get());
    loop->AttachOutbox(dds_state.get());
    loop->AttachTelemetryOut(dds_tel.get());
    loop->AttachTickNotifier(&ticks);
    publisher = std::thread([&] {
      while (!quit.load()) {
        const uint32_t seen = ticks.load();
        dds_state->Update();
        ticks.wait(seen);
      }
    });
  }
  uint64_t k = 0;
  for (auto _ : state) {
    if (can && k % 10 == 0) {
      inbox->Push(shipsim::Command{shipsim::CommandKind::kRudderOrder, shipsim::CommandSource::kCan,
                                   (k / 1000 % 2 ? -20.0 : 20.0) * std::numbers::pi / 180, {}});
      outbox->Update();  // the CAN thread reading its state
    }
    loop->Tick(0);
    ++k;
  }
  if (dds) {
    quit = true;
    ticks.fetch_add(1);
    ticks.notify_all();
    publisher.join();
  }
}
BENCHMARK(BM_Tick)->ArgName("attached")->Arg(0)->Arg(1)->Arg(2);

}  // namespace

BENCHMARK_MAIN();

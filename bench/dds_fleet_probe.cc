// dds_fleet_probe: the simulated peers and the measuring console of bench/dds_fleet.sh (docs/dds.md "A 20-ship
// exercise"). Not a test: figures only.
//   pub  a lightweight peer: the real bridge::DdsBridge (the simulator's own topics, QoS, rates and sample sizes:
//        ShipState 50 Hz, SimStatus 1 Hz, WaveField 21 x 21 at 1 Hz, ShipInfo once) fed by a thread that writes a
//        TickRecord at 100 Hz of wall time (a ship steaming north at 6 m/s, `--index` * 500 m east of the origin)
//        instead of the physics, and wakes the publisher on the tick notifier as the loop does.
//   sub  a console that subscribes to all four topics for every ship and reports, per ship, ShipState samples
//        received and lost (against the 50 Hz grid of simulated time the bridge publishes on) and the latency receipt CLOCK_REALTIME - ShipState.utc_time_s (one machine, one clock), as
//        one JSON object on stdout.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "bridge/dds_bridge.h"
#include "bridge/dds_client.h"
#include "bridge/dds_config.h"

namespace {

using namespace shipsim;
using Clock = std::chrono::steady_clock;

void Usage() {
  std::fprintf(stderr,
               "Usage: dds_fleet_probe pub --ship-id ID --index K --dds-config FILE [--dds-domain N] [--duration S]\n"
               "       dds_fleet_probe sub --dds-config FILE [--dds-domain N] [--duration S] [--warmup S]\n");
}

double RealtimeS() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double Percentile(std::vector<double> v, double p) {  // nearest rank
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t k = static_cast<size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

int Pub(const bridge::DdsConfig& cfg, int index, double duration_s) {
  bridge::StaticInfo info;
  info.name = "fleet peer " + cfg.ship_id;
  info.scenario = "bench/dds_fleet.sh";
  info.hull_model = "none (dds_fleet_probe)";
  info.lpp_m = 175, info.breadth_m = 25.4, info.draft_m = 9.5, info.displacement_m3 = 24000, info.mass_kg = 2.46e7;
  info.gm_m = 1, info.max_rudder_rad = 0.61, info.max_rudder_rate_radps = 0.04, info.max_rps = 2.67;
  info.origin_lat_deg = 59.9, info.origin_lon_deg = 10.7, info.g_mps2 = 9.81;
  CommandInbox inbox;
  TripleBuffer<TickRecord> state;
  TripleBuffer<LoopTelemetry> telemetry;
  auto b = bridge::DdsBridge::Create(cfg, info, LoopMode::kRealTime, 100, &inbox, &state, &telemetry);
  if (!b) {
    std::fprintf(stderr, "dds_fleet_probe pub: %s\n", b.error().c_str());
    return 1;
  }
  std::atomic<uint32_t>* notify = (*b)->TickNotifier();
  (*b)->Start();
  const auto t0 = Clock::now();
  const auto dt = std::chrono::milliseconds(10);
  LoopTelemetry tel;
  for (uint64_t k = 1;; ++k) {
    std::this_thread::sleep_until(t0 + k * dt);
    TickRecord r;
    r.tick = k;
    r.t_s = 0.01 * static_cast<double>(k);
    r.x_m = 6 * r.t_s, r.y_m = 500.0 * index;
    r.u_mps = 6, r.rps = 1.3, r.rps_order = 1.3;
    r.wall_utc_s = RealtimeS();
    state.Write(r);
    if (k % 100 == 0) {
      tel.ticks = k;
      telemetry.Write(tel);
    }
    notify->fetch_add(1, std::memory_order_release);
    notify->notify_all();
    if (r.t_s >= duration_s) break;
  }
  (*b)->Stop();
  const auto c = (*b)->counters();
  std::fprintf(stderr, "dds_fleet_probe pub %s: ShipState %llu, write errors %llu\n", cfg.ship_id.c_str(),
               static_cast<unsigned long long>(c.state_published), static_cast<unsigned long long>(c.write_errors));
  return c.write_errors == 0 ? 0 : 1;
}

struct PerShip {
  uint64_t samples = 0;
  double t_first = 0, t_last = 0;  // sim time of the first and last ShipState
  std::vector<double> latency_ms;
};

// ShipState is published on the grid k/rate of simulated time, the first tick at or after each grid point: at
// 50 Hz of a 100 Hz loop, one sample per grid interval. Expected = grid intervals from the first to the last
// sample received, lost = expected - received (not tick differences: 0.01 k may fall just short of a grid point,
// so the tick step alternates 1 and 3 now and then).
constexpr double kStateRateHz = 50;
uint64_t Expected(const PerShip& p) {
  const auto g = [](double t) { return static_cast<int64_t>(std::floor(t * kStateRateHz + 1e-6)); };
  return static_cast<uint64_t>(g(p.t_last) - g(p.t_first) + 1);
}

int Sub(const bridge::DdsConfig& cfg, double duration_s, double warmup_s) {
  using bridge::Topic;
  auto c = bridge::DdsClient::Create(cfg, {Topic::kShipState, Topic::kShipInfo, Topic::kSimStatus, Topic::kWaveField});
  if (!c) {
    std::fprintf(stderr, "dds_fleet_probe sub: %s\n", c.error().c_str());
    return 1;
  }
  std::map<std::string, PerShip> ships;
  std::map<std::string, uint64_t> others;  // ship_info/sim_status/wave_field samples
  const auto t0 = Clock::now();
  const auto start = t0 + std::chrono::duration<double>(warmup_s);
  const auto end = start + std::chrono::duration<double>(duration_s);
  while (Clock::now() < end) {
    for (const auto& s : (*c)->Poll(20)) {
      if (Clock::now() < start) continue;
      if (s.topic != Topic::kShipState) {
        ++others[bridge::TopicName(s.topic)];
        continue;
      }
      PerShip& p = ships[s.data.value("ship_id", std::string("?"))];
      const double t = s.data.value("sim_time_s", 0.0);
      if (p.samples == 0) p.t_first = t;
      p.t_last = std::max(p.t_last, t);
      ++p.samples;
      p.latency_ms.push_back(1e3 * (s.received_utc_s - s.data.value("utc_time_s", 0.0)));
    }
  }
  nlohmann::json out, per = nlohmann::json::object();
  std::vector<double> all;
  uint64_t n = 0, lost = 0;
  for (auto& [id, p] : ships) {
    const uint64_t lost_here = Expected(p) > p.samples ? Expected(p) - p.samples : 0;
    n += p.samples, lost += lost_here;
    all.insert(all.end(), p.latency_ms.begin(), p.latency_ms.end());
    per[id] = {{"samples", p.samples}, {"lost", lost_here}, {"latency_ms_p50", Percentile(p.latency_ms, 50)},
               {"latency_ms_p99", Percentile(p.latency_ms, 99)}};
  }
  out["duration_s"] = duration_s;
  out["ships"] = ships.size();
  out["ship_state_samples"] = n;
  out["ship_state_lost"] = lost;
  out["ship_state_per_s"] = static_cast<double>(n) / duration_s;
  out["other_samples"] = others;
  out["latency_ms"] = {{"p50", Percentile(all, 50)}, {"p90", Percentile(all, 90)}, {"p99", Percentile(all, 99)},
                       {"p999", Percentile(all, 99.9)},
                       {"max", all.empty() ? std::nan("") : *std::max_element(all.begin(), all.end())}};
  out["per_ship"] = per;
  std::printf("%s\n", out.dump(1).c_str());
  return n > 0 ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return Usage(), 2;
  const std::string mode = argv[1];
  bridge::DdsConfig cfg;
  double duration_s = 30, warmup_s = 3;
  int index = 0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return Usage(), 2;
    const char* v = argv[++i];
    char* e = nullptr;
    if (a == "--ship-id") {
      cfg.ship_id = v;
    } else if (a == "--dds-config") {
      cfg.config_file = v;
    } else if (a == "--dds-domain") {
      cfg.domain_id = static_cast<uint32_t>(std::strtoul(v, &e, 10));
    } else if (a == "--index") {
      index = static_cast<int>(std::strtol(v, &e, 10));
    } else if (a == "--duration") {
      duration_s = std::strtod(v, &e);
    } else if (a == "--warmup") {
      warmup_s = std::strtod(v, &e);
    } else {
      std::fprintf(stderr, "dds_fleet_probe: unknown option %s\n", a.c_str());
      return Usage(), 2;
    }
    if (e != nullptr && *e != '\0') {
      std::fprintf(stderr, "dds_fleet_probe: %s: '%s' is not a number\n", a.c_str(), v);
      return 2;
    }
  }
  if (cfg.config_file.empty()) return Usage(), 2;
  if (mode == "pub") return Pub(cfg, index, duration_s);
  if (mode == "sub") return Sub(cfg, duration_s, warmup_s);
  return Usage(), 2;
}

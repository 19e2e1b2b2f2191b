// The DDS bridge tests' rig (bridge_test.cc, wave_field_test.cc: one executable, each case its own process in its
// own network namespace, netns_main.cc): a loopback-only config per domain id, a ship's static info, the bridge with
// its inbox and buffers, a client, a record, and polling for a matching sample.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "bridge/dds_bridge.h"
#include "bridge/dds_client.h"
#include "tests/support/source_dir.h"

namespace shipsim::bridge::testing {

using nlohmann::json;

inline constexpr double kPi = std::numbers::pi;
inline const std::string kLoopbackXml = shipsim_test::SourcePath("config/dds/loopback.xml");

inline DdsConfig Cfg(uint32_t domain) {
  DdsConfig c;
  c.domain_id = domain;
  c.config_file = kLoopbackXml;
  c.ship_id = "ship1";
  c.state_rate_hz = 50;
  c.status_rate_hz = 20;
  c.wavefield_rate_hz = 10;
  c.wavefield_n = 5;
  c.wavefield_spacing_m = 10;
  return c;
}

inline StaticInfo Info() {
  StaticInfo i;
  i.name = "KCS test";
  i.scenario = "bridge_test";
  i.hull_model = "mmg";
  i.ship_file = "ships/kcs.yaml";
  i.lpp_m = 230, i.breadth_m = 32.2, i.draft_m = 10.8, i.displacement_m3 = 52030, i.mass_kg = 5.3e7, i.gm_m = 0.6;
  i.max_rudder_rad = 35 * kPi / 180, i.max_rudder_rate_radps = 2.32 * kPi / 180, i.max_rps = 2.0;
  i.origin_lat_deg = 60.1, i.origin_lon_deg = 24.9;
  i.g_mps2 = 9.81;
  return i;
}

struct Rig {
  CommandInbox inbox;
  TripleBuffer<TickRecord> state;
  TripleBuffer<LoopTelemetry> telemetry;
  std::unique_ptr<DdsBridge> bridge;

  explicit Rig(const DdsConfig& cfg, LoopMode mode = LoopMode::kRealTime, double rate = 100) {
    auto b = DdsBridge::Create(cfg, Info(), mode, rate, &inbox, &state, &telemetry);
    if (!b) {
      ADD_FAILURE() << b.error();
    } else {
      bridge = std::move(*b);
    }
  }
  ~Rig() {
    if (bridge) bridge->Stop();
  }
};

inline std::unique_ptr<DdsClient> Client(const DdsConfig& cfg, std::vector<Topic> topics) {
  auto c = DdsClient::Create(cfg, topics);
  if (!c) {
    ADD_FAILURE() << c.error();
    return nullptr;
  }
  return std::move(*c);
}

inline TickRecord Record(uint64_t tick, double dt) {
  TickRecord r;
  r.tick = tick;
  r.t_s = static_cast<double>(tick) * dt;
  r.x_m = 1200 + 5 * r.t_s, r.y_m = -340;
  r.psi_rad = -0.5;  // heading 2 pi - 0.5
  r.u_mps = 7.5, r.v_mps = -0.4, r.r_radps = 0.01, r.p_radps = 0.002, r.phi_rad = 0.05;
  r.rudder_rad = 0.1, r.rps = 1.5, r.rudder_order_rad = 0.2, r.rps_order = 1.6;
  r.wave_forces = Vector4d(1e4, -2e4, 3e5, -4e5);
  r.wave_motions = {0.11, -0.22, 0.33, 0.044, -0.055, 0.0066};  // first-order surge ... yaw
  r.flags = kFlagRudderWatchdog | kFlagNonFinite | kFlagRudderProgram;
  return r;
}

// Polls until pred(sample) holds or the time is up; returns the matching sample's data.
inline std::optional<json> PollFor(DdsClient& c, Topic t, double timeout_s, const std::function<bool(const json&)>& pred,
                            const std::function<void()>& each = {}) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (each) each();
    for (const Sample& s : c.Poll(10))
      if (s.topic == t && pred(s.data)) return s.data;
  }
  return std::nullopt;
}


}  // namespace shipsim::bridge::testing

// The console side of the bridge: subscribe to shipsim's topics and send instructor commands. Used by
// `shipsim dds-echo`, `shipsim console` and `shipsim instructor`, and by tests. Not real-time.
#pragma once

#include <cstdint>
#include <expected>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bridge/dds_config.h"

namespace shipsim::bridge {

enum class Topic { kShipState, kShipInfo, kSimStatus, kWaveField };
const char* TopicName(Topic t);                      // e.g. "rt/shipsim/ship_state"
std::expected<Topic, std::string> ParseTopic(const std::string& s);  // "ship_state", "ShipState" or the DDS name

struct Sample {
  Topic topic;
  nlohmann::json data;    // the sample's fields, SI names as in the IDL
  double received_utc_s;  // wall time of receipt
};

struct InstructorRequest {
  enum class Action { kPause, kResume, kReset, kSetWaves, kSetRudder, kSetTelegraph } action = Action::kPause;
  std::string ship_id = "ship1";
  double wave_height_m = 0, wave_period_s = 0, wave_direction_rad = 0;
  double rudder_rad = 0;
  double rps = 0;
  // SET_WAVES of an irregular sea (InstructorCommand_'s appended fields): spectrum 0 regular, 1 JONSWAP, 2
  // Pierson-Moskowitz (height = Hs, period = Tp); gamma; cos-2s spreading exponent; components (0: default);
  // directions; seed
  int wave_spectrum = 0;
  double wave_gamma = 3.3, wave_spreading_s = 0;
  int wave_components = 0, wave_directions = 1;
  uint64_t wave_seed = 1;
};

class DdsClient {
 public:
  // Joins the domain with the given config (same XML rules as the bridge) and subscribes to `topics` with QoS
  // matching the bridge's writers (ShipInfo transient-local, so a late joiner gets it).
  static std::expected<std::unique_ptr<DdsClient>, std::string> Create(const DdsConfig& cfg,
                                                                       const std::vector<Topic>& topics);
  ~DdsClient();
  // Waits up to timeout_ms for data; returns every sample taken.
  std::vector<Sample> Poll(int timeout_ms);
  // Publishes one instructor command (reliable). Message on failure.
  std::expected<void, std::string> Send(const InstructorRequest& r);
  // Waits until the command writer has matched a reader (the simulator) or the timeout passes.
  bool WaitForSimulator(int timeout_ms);

 private:
  DdsClient() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shipsim::bridge

// The DDS bridge: bridge consoles subscribe to the simulated ship over Cyclone DDS (C API, types from idlc).
// A publisher thread drains its own outboxes of the loop (state, telemetry) and publishes ShipState, ShipInfo,
// SimStatus and WaveField; InstructorCommand samples are validated as strictly as CAN input and go to the loop's
// DDS inbox, rejected ones are reported with their reason in SimStatus. Publishing never blocks the tick.
// Topics, types and QoS, with the reasons: docs/dds.md.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <expected>
#include <memory>
#include <string>
#include <thread>

#include "bridge/dds_config.h"
#include "rt_core/loop/inbox.h"
#include "rt_core/loop/loop_config.h"
#include "rt_core/loop/mailbox.h"
#include "rt_core/loop/records.h"
#include "rt_core/seakeeping/disturbance_field.h"

namespace shipsim::bridge {

// DDS topic names (ROS 2 style: rt/ prefix) and the type names idlc gives them.
inline constexpr const char* kTopicShipState = "rt/shipsim/ship_state";
inline constexpr const char* kTopicShipInfo = "rt/shipsim/ship_info";
inline constexpr const char* kTopicSimStatus = "rt/shipsim/sim_status";
inline constexpr const char* kTopicWaveField = "rt/shipsim/wave_field";
inline constexpr const char* kTopicInstructorCommand = "rt/shipsim/instructor_command";
// A live solver's disturbance grid older than this (loop time) is not added to WaveField: the sea state alone.
inline constexpr double kDisturbanceMaxAgeS = 2.0;

struct StaticInfo {
  std::string name, scenario, hull_model, ship_file;
  double lpp_m = 0, breadth_m = 0, draft_m = 0, displacement_m3 = 0, mass_kg = 0, gm_m = 0;
  double max_rudder_rad = 0, max_rudder_rate_radps = 0, max_rps = 0;
  double origin_lat_deg = 0, origin_lon_deg = 0;
  double g_mps2 = 0;  // the ship file's gravity: the wave field and the SET_WAVES check use it (must be > 0)
};

// CAN figures for SimStatus; tools fill them (bridge never depends on io).
// The faults (docs/can.md "Faults"): bus status from error frames, interface losses, a flood's traces, the
// rejected commands by reason (names: io::RejectReasonName, static strings) and the rejected sources per command PGN.
struct CanSummary {
  uint64_t rx_frames = 0, tx_frames = 0, commands_accepted = 0, rejected = 0;
  uint64_t error_frames = 0, bus_off = 0, error_passive = 0, error_warning = 0, restarted = 0, tx_timeout = 0;
  uint64_t interface_down = 0, reopened = 0, rx_kernel_dropped = 0, rx_backlogged = 0, inbox_full = 0,
           tx_queue_full = 0;
  struct NamedCount {
    const char* name = "";
    uint64_t count = 0;
  };
  struct PgnCount {
    uint32_t pgn = 0;
    uint64_t count = 0;
  };
  std::array<NamedCount, 16> rejected_by_reason{};
  size_t n_reasons = 0;
  std::array<PgnCount, 4> source_rejected{};
  size_t n_source_pgns = 0;
};

struct DdsCounters {
  uint64_t state_published = 0, status_published = 0, wavefield_published = 0;
  uint64_t wavefield_with_disturbance = 0;  // of those, with the live panel solver's waves (AttachDisturbance)
  uint64_t commands_accepted = 0, commands_rejected = 0, inbox_full = 0, write_errors = 0;
  uint64_t commands_ignored = 0;  // addressed to another ship (the command topic is shared): not rejections
  // other DDS writers seen publishing ShipInfo under our own ship_id (another simulator with the same id), each
  // counted once by its publication handle; never decremented when one leaves
  uint64_t ship_id_clashes = 0;
};

class DdsBridge {
 public:
  // Creates the participant (domain and XML from cfg), topics, writers and the command reader, and publishes
  // ShipInfo. The message names the failing call and Cyclone's return code text.
  static std::expected<std::unique_ptr<DdsBridge>, std::string> Create(const DdsConfig& cfg, const StaticInfo& info,
                                                                       LoopMode mode, double rate_hz,
                                                                       CommandInbox* inbox,
                                                                       TripleBuffer<TickRecord>* state,
                                                                       TripleBuffer<LoopTelemetry>* telemetry);
  ~DdsBridge();
  void Start();
  void Stop();
  void SetCanSummary(const CanSummary& c);  // any thread (single writer)
  // Before Start: WaveField then adds this source's disturbance (the live panel solver's diffracted and radiated
  // waves, seakeeping/disturbance_field.h) when it has a grid of the bridge's size and spacing at most
  // kDisturbanceMaxAgeS old, and says so (WaveField_::disturbance = 1); the sea state alone otherwise.
  void AttachDisturbance(const seakeeping::DisturbanceWaveSource* source);
  // For Loop::AttachTickNotifier: the publisher then sleeps until the next tick instead of polling every 2 ms.
  std::atomic<uint32_t>* TickNotifier();
  DdsCounters counters();                   // one reader
  // Empty while the bridge watches ShipInfo for another writer of its ship id (DdsCounters::ship_id_clashes);
  // else why it cannot (its ShipInfo reader could not be created, e.g. a DDS Security grant without subscribe
  // rights on ship_info): the bridge runs on without the check. Set by Create, constant afterwards (any thread).
  const std::string& ship_id_check_error() const;

 private:
  DdsBridge() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shipsim::bridge

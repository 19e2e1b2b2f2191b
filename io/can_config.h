// CAN / NMEA 2000 configuration (filled by config/ from a scenario's `can:` section, or defaults).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rt_core/loop/loop_config.h"

namespace shipsim::io {

// PGNs we send and receive (NMEA 2000; layouts in docs/can.md).
inline constexpr uint32_t kPgnRudder = 127245;             // in: angle order; out: position
inline constexpr uint32_t kPgnHeadingTrackControl = 127237;  // in (fast packet): commanded rudder angle
inline constexpr uint32_t kPgnEngineRapid = 127488;        // out: engine speed (rpm)
inline constexpr uint32_t kPgnVesselHeading = 127250;      // out
inline constexpr uint32_t kPgnRateOfTurn = 127251;         // out
inline constexpr uint32_t kPgnAttitude = 127257;           // out
inline constexpr uint32_t kPgnPositionRapid = 129025;      // out
inline constexpr uint32_t kPgnCogSogRapid = 129026;        // out
inline constexpr uint32_t kPgnSpeed = 128259;              // out: speed through water
// Engine telegraph order: no standard PGN exists. A proprietary single-frame broadcast PGN (PDU2, range
// 65280-65535) with the mandatory manufacturer code / industry code header; config/can/shipsim_n2k.dbc.
inline constexpr uint32_t kPgnTelegraphOrder = 65305;
// The PGNs shipsim obeys, in the order of the per-PGN counters (CanCounters::source_rejected).
inline constexpr std::array<uint32_t, 3> kCommandPgns = {kPgnRudder, kPgnHeadingTrackControl, kPgnTelegraphOrder};
// Index of a command PGN in kCommandPgns (the per-PGN counters), -1 for any other PGN.
constexpr int CommandPgnIndex(uint32_t pgn) noexcept {
  for (size_t i = 0; i < kCommandPgns.size(); ++i) {
    if (kCommandPgns[i] == pgn) return static_cast<int>(i);
  }
  return -1;
}

struct OutputRate {
  uint32_t pgn = 0;
  double interval_s = 0.1;  // 0 disables
  uint8_t priority = 2;
};

// `can.allow_sources`: the only sources whose frames of this command PGN are obeyed (for this PGN it replaces
// accepted_sources); frames of the PGN from any other source are dropped as source_not_accepted and counted per PGN.
struct PgnSources {
  uint32_t pgn = 0;              // one of kCommandPgns
  std::vector<uint8_t> sources;  // non-empty, distinct, never our own address
};

struct CanConfig {
  std::string interface;                   // "vcan0", "can0"
  uint8_t source_address = 0x40;           // our address on the bus
  uint8_t rudder_instance = 0;             // instance field of 127245
  uint8_t engine_instance = 0;             // instance field of 127488
  std::vector<uint8_t> accepted_sources = {0x23};  // command sources we obey (helm, autopilot)
  std::vector<PgnSources> allow_sources;   // per-PGN allow-lists (empty: accepted_sources for every PGN)
  uint16_t manufacturer_code = 2046;       // proprietary PGN header: 11-bit manufacturer code (2046: unassigned)
  uint8_t industry_code = 4;               // marine
  double watchdog_timeout_s = 2.0;         // no valid rudder order for this long -> policy
  WatchdogPolicy watchdog_policy = WatchdogPolicy::kHoldLast;
  double origin_lat_deg = 0, origin_lon_deg = 0;  // geodetic origin of the local x (north) / y (east) frame
  std::vector<OutputRate> outputs = {
      {kPgnRudder, 0.1, 2},        {kPgnEngineRapid, 0.1, 2}, {kPgnVesselHeading, 0.1, 2},
      {kPgnRateOfTurn, 0.1, 2},    {kPgnAttitude, 1.0, 3},    {kPgnPositionRapid, 0.1, 2},
      {kPgnCogSogRapid, 0.25, 2},  {kPgnSpeed, 1.0, 2},
  };
};

}  // namespace shipsim::io

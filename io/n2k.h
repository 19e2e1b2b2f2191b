// NMEA 2000 over CAN: 29-bit identifiers, field encoding, the PGNs shipsim sends and receives, fast-packet
// (dis)assembly, and the command safety checks. Pure functions and plain state: no sockets, unit-testable, no
// allocation in Encode*/Decode*/FastPacketAssembler::Feed (the I/O thread calls them for every frame).
#pragma once

#include <linux/can.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "io/can_config.h"

namespace shipsim::io {

// ---- identifiers (ISO 11783 / J1939 / NMEA 2000) --------------------------------------------------------------
struct N2kId {
  uint8_t priority = 6;   // 0..7, 0 highest
  uint32_t pgn = 0;       // 18 bits
  uint8_t source = 0;     // source address
  uint8_t destination = 0xFF;  // PDU1 only (PF < 240); 0xFF = global
};
// can_id with CAN_EFF_FLAG set.
canid_t MakeCanId(const N2kId& id) noexcept;
// nullopt for a standard (11-bit), RTR or error frame.
std::optional<N2kId> ParseCanId(canid_t can_id) noexcept;

// ---- what the simulator publishes -----------------------------------------------------------------------------
struct SensorValues {
  double rudder_angle_rad = 0;       // actual rudder, + starboard
  double rudder_order_rad = 0;       // echoed as the 127245 angle order field (n/a if !rudder_order_valid)
  bool rudder_order_valid = false;
  double engine_rpm = 0;             // |shaft speed|
  double heading_rad = 0;            // true heading, [0, 2 pi)
  double rate_of_turn_radps = 0;     // + turning to starboard
  double yaw_rad = 0, pitch_rad = 0, roll_rad = 0;
  double lat_deg = 0, lon_deg = 0;
  double cog_rad = 0, sog_mps = 0;   // course / speed over ground
  double stw_mps = 0;                // speed through water
  uint8_t sid = 0;                   // sequence id tying 127250/127251/127257/129026 of one instant
};

// Encodes one single-frame PGN of the output set (127245, 127488, 127250, 127251, 127257, 129025, 129026,
// 128259) into `frame` (8 data bytes). False for a PGN outside that set. Out-of-range values are sent as the
// field's "error/out of range" code; values that cannot be represented are never wrapped.
bool EncodeSensorFrame(uint32_t pgn, const SensorValues& v, const CanConfig& cfg, uint8_t priority,
                       can_frame* frame) noexcept;

// ---- commands the simulator accepts ----------------------------------------------------------------------------
enum class RejectReason : uint8_t {
  kNone = 0,
  kNotN2k,            // standard/RTR/error frame, or not an extended id
  kUnknownPgn,
  kSourceNotAccepted,
  kWrongLength,       // DLC not 8 for a single-frame PGN
  kNotAvailable,      // the order field says "not available"
  kOutOfRange,        // outside the steering gear / engine limits, or the field's error code
  kWrongInstance,
  kWrongManufacturer, // proprietary PGN with another manufacturer/industry code
  kMalformedFastPacket,
  kInterleavedFastPacket,
  kCount
};
const char* RejectReasonName(RejectReason r) noexcept;

struct DecodedCommand {
  enum class Kind : uint8_t { kRudderOrder, kRpsOrder } kind = Kind::kRudderOrder;
  double value = 0;        // rad (+ starboard) or rev/s (+ ahead)
  uint8_t source = 0;
  uint32_t pgn = 0;
};

// Limits a command must respect (from the ship's steering gear and engine).
struct CommandLimits {
  double max_rudder_rad = 0;
  double max_rps = 0;
};

// 127237 steering modes (bits 8:3) whose Commanded Rudder Angle is an order we obey: only 2 "Follow-Up
// Device". 0 Main Steering, 1 Non-Follow-Up (a direction, no angle), 3-5 heading/track control (the field then
// reports the autopilot's own computed rudder) and 6/7 are rejected as kNotAvailable. docs/can.md.
inline constexpr uint8_t kSteeringModeFollowUp = 2;
bool SteeringModeCarriesOrder(uint8_t steering_mode) noexcept;

// Decodes a complete N2K message (single frame, or a fast packet after reassembly): 127245 (angle order),
// 127237 (commanded rudder angle, if its steering mode carries an order), the telegraph PGN. Applies every
// safety check; on rejection returns nullopt and sets *why (why may be null). Checks, in this order: PGN
// (kUnknownPgn), source (kSourceNotAccepted: CommandSourceAccepted), length (kWrongLength: 8 for single frames,
// >= 21 for 127237), manufacturer/industry (telegraph), instance, n/a (kNotAvailable), error code / limits
// (kOutOfRange).
std::optional<DecodedCommand> DecodeCommand(const N2kId& id, const uint8_t* payload, size_t len,
                                            const CanConfig& cfg, const CommandLimits& limits,
                                            RejectReason* why) noexcept;

// The source check of a command PGN: the PGN's `can.allow_sources` list if it has one, else accepted_sources.
bool CommandSourceAccepted(const CanConfig& cfg, uint32_t pgn, uint8_t source) noexcept;

class FastPacketAssembler;
// The whole receive path for one CAN frame: ParseCanId (kNotN2k), PGN and source filters before any
// reassembly, fast-packet PGNs through `fp` (kMalformedFastPacket / kInterleavedFastPacket; while a message is
// still incomplete: nullopt with *why = kNone), then DecodeCommand.
std::optional<DecodedCommand> DecodeCommandFrame(const can_frame& frame, FastPacketAssembler* fp,
                                                 const CanConfig& cfg, const CommandLimits& limits,
                                                 RejectReason* why) noexcept;

// Command frames as a helm or autopilot sends them (for `shipsim helm`, tests and the VM check). Priority 2.
// 127245: instance cfg.rudder_instance, direction order 0, angle order, position n/a. Telegraph: shaft speed
// rps * 60 in 0.25 rpm, lever n/a. False (frame still filled, field = n/a or error code) for a value that is not
// finite or does not fit the field.
bool EncodeRudderOrderFrame(double angle_rad, const CanConfig& cfg, uint8_t source, can_frame* frame) noexcept;
bool EncodeTelegraphOrderFrame(double rps, const CanConfig& cfg, uint8_t source, can_frame* frame) noexcept;

// Decodes our own sensor frames back (for `shipsim helm`'s feedback display and tests): every PGN of the output
// set (127245 position and angle order, 127250 heading, 127251 rate of turn, 127488 engine speed, 127257,
// 129025, 129026, 128259). Only the fields of that PGN are written; a field that is n/a or an error code is set
// to NaN (rudder_order_valid = false). False for other PGNs or a DLC other than 8.
bool DecodeSensorFrame(const N2kId& id, const can_frame& frame, SensorValues* v) noexcept;

// ---- fast packet ----------------------------------------------------------------------------------------------
inline constexpr size_t kFastPacketMax = 223;

// Splits a payload into fast-packet frames (sequence counter `seq` 0..7, masked). Every frame has DLC 8, the
// last is padded with 0xFF. Returns the frame count (0 if len is 0 or > kFastPacketMax).
size_t EncodeFastPacket(const N2kId& id, const uint8_t* payload, size_t len, uint8_t seq,
                        std::array<can_frame, 32>* frames) noexcept;

// Reassembles fast packets keyed on (PGN, source); a bounded number of concurrent streams (the oldest is evicted
// when all are busy). Feed every frame of a fast-packet PGN; when a message completes, returns kComplete and
// fills `out` (room for kFastPacketMax bytes) and `out_len`. Frame 0 must come first; the others may come in any
// order. Any inconsistency abandons the partial message:
//   frame 0 while a stream with the same key is active -> kInterleaved (the old one is dropped, the new one
//     starts; kComplete instead if the new frame 0 alone completes a message of <= 6 bytes);
//   another sequence counter than the stream's -> kInterleaved; no active stream, index >= the expected frame
//     count, duplicate index, length byte outside 1..223, frame too short -> kMalformed.
class FastPacketAssembler {
 public:
  enum class Result { kIncomplete, kComplete, kMalformed, kInterleaved };
  Result Feed(const N2kId& id, const can_frame& frame, uint8_t* out, size_t* out_len) noexcept;
  void Reset() noexcept { streams_ = {}; }
  size_t ActiveStreams() const noexcept;

 private:
  struct Stream {
    bool active = false;
    uint32_t pgn = 0;
    uint8_t source = 0, seq = 0, expected_frames = 0, len = 0;
    uint32_t received_mask = 0;
    uint32_t started = 0;  // clock_ when frame 0 arrived, for evicting the oldest
    std::array<uint8_t, kFastPacketMax + 7> data{};
  };
  std::array<Stream, 16> streams_{};
  uint32_t clock_ = 0;
};

// True for the PGNs we treat as fast packets (127237).
bool IsFastPacketPgn(uint32_t pgn) noexcept;

}  // namespace shipsim::io

// NMEA 2000 codec: field layouts from the canboat database v6.2.0 (docs/can.md). No allocation, no exceptions.
#include "io/n2k.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

namespace shipsim::io {
namespace {

// ---- bit fields (little endian, LSB first) --------------------------------------------------------------------
void PutBits(uint8_t* p, unsigned offset, unsigned bits, uint64_t raw) noexcept {
  for (unsigned i = 0; i < bits; ++i) {
    const unsigned b = offset + i;
    const uint8_t mask = static_cast<uint8_t>(1u << (b % 8));
    if ((raw >> i) & 1u) {
      p[b / 8] |= mask;
    } else {
      p[b / 8] &= static_cast<uint8_t>(~mask);
    }
  }
}

uint64_t GetBits(const uint8_t* p, unsigned offset, unsigned bits) noexcept {
  uint64_t raw = 0;
  for (unsigned i = 0; i < bits; ++i) {
    const unsigned b = offset + i;
    raw |= static_cast<uint64_t>((p[b / 8] >> (b % 8)) & 1u) << i;
  }
  return raw;
}

int64_t SignExtend(uint64_t raw, unsigned bits) noexcept {
  const uint64_t sign = uint64_t{1} << (bits - 1);
  return static_cast<int64_t>((raw ^ sign) - sign);
}

// A number field. canboat: the highest positive value = n/a, minus one = error, minus two = reserved; valid raw
// values are [0, max-3] unsigned and [-max, max-3] signed (the RangeMin/RangeMax of canboat.json).
struct Field {
  unsigned offset, bits;
  double per_unit;  // raw counts per physical unit (1 / resolution; exact for the decimal resolutions)
  bool is_signed;
  double min_phys, max_phys;  // the physical range (canboat RangeMin/RangeMax), inclusive

  int64_t MaxPositive() const noexcept {
    return is_signed ? (int64_t{1} << (bits - 1)) - 1 : static_cast<int64_t>((uint64_t{1} << bits) - 1);
  }
  int64_t NotAvailable() const noexcept { return MaxPositive(); }
  int64_t Error() const noexcept { return MaxPositive() - 1; }
  int64_t RawMax() const noexcept { return MaxPositive() - 3; }
  int64_t RawMin() const noexcept { return is_signed ? -MaxPositive() : 0; }

  // Nearest raw value; NaN -> n/a; infinite, outside the physical or raw range -> error code. Never wraps.
  int64_t ToRaw(double v) const noexcept {
    if (std::isnan(v)) return NotAvailable();
    if (!std::isfinite(v) || v < min_phys || v > max_phys) return Error();
    const double scaled = std::round(v * per_unit);
    if (scaled < static_cast<double>(RawMin()) || scaled > static_cast<double>(RawMax())) return Error();
    return static_cast<int64_t>(scaled);
  }
  void Put(uint8_t* p, double v) const noexcept { PutRaw(p, ToRaw(v)); }
  void PutRaw(uint8_t* p, int64_t raw) const noexcept {
    const uint64_t mask = bits == 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;
    PutBits(p, offset, bits, static_cast<uint64_t>(raw) & mask);
  }
  void PutNa(uint8_t* p) const noexcept { PutRaw(p, NotAvailable()); }
  int64_t Raw(const uint8_t* p) const noexcept {
    const uint64_t r = GetBits(p, offset, bits);
    return is_signed ? SignExtend(r, bits) : static_cast<int64_t>(r);
  }
  // NaN for n/a, error and reserved codes.
  double Get(const uint8_t* p) const noexcept {
    const int64_t r = Raw(p);
    if (r > RawMax() || r < RawMin()) return std::numeric_limits<double>::quiet_NaN();
    return static_cast<double>(r) / per_unit;
  }
};

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kAngleMax = kPi;  // signed angles: [-pi, pi] (canboat's RangeMin/RangeMax)
constexpr double kHeadingMax = kTwoPi;  // unsigned angles: [0, 2 pi]
constexpr double kRpmPerRps = 60.0;

// 127245 Rudder
constexpr Field kRudderAngleOrder{16, 16, 1e4, true, -kAngleMax, kAngleMax};
constexpr Field kRudderPosition{32, 16, 1e4, true, -kAngleMax, kAngleMax};
// 127488 Engine Parameters, Rapid Update
constexpr Field kEngineSpeed{8, 16, 4, false, 0, 16383};
constexpr Field kEngineBoost{24, 16, 0.01, false, 0, 6553200};
constexpr Field kEngineTilt{40, 8, 1, true, -127, 124};
// 127250 Vessel Heading
constexpr Field kHeading{8, 16, 1e4, false, 0, kHeadingMax};
constexpr Field kDeviation{24, 16, 1e4, true, -kAngleMax, kAngleMax};
constexpr Field kVariation{40, 16, 1e4, true, -kAngleMax, kAngleMax};
// 127251 Rate of Turn (canboat's range is the raw range)
constexpr Field kRate{8, 32, 32e6, true, -1e9, 1e9};
// 127257 Attitude
constexpr Field kYaw{8, 16, 1e4, true, -kAngleMax, kAngleMax};
constexpr Field kPitch{24, 16, 1e4, true, -kAngleMax, kAngleMax};
constexpr Field kRoll{40, 16, 1e4, true, -kAngleMax, kAngleMax};
// 129025 Position, Rapid Update
constexpr Field kLatitude{0, 32, 1e7, true, -90, 90};
constexpr Field kLongitude{32, 32, 1e7, true, -180, 180};
// 129026 COG & SOG, Rapid Update
constexpr Field kCog{16, 16, 1e4, false, 0, kHeadingMax};
constexpr Field kSog{32, 16, 100, false, 0, 655.32};
// 128259 Speed
constexpr Field kStw{8, 16, 100, false, 0, 655.32};
constexpr Field kSpeedSog{24, 16, 100, false, 0, 655.32};
// 127237 Heading/Track control
constexpr Field kCommandedRudderAngle{24, 16, 1e4, true, -kAngleMax, kAngleMax};
// telegraph order (ours, docs/can.md)
constexpr Field kTelegraphShaftSpeed{24, 16, 4, true, -8191.75, 8191.0};
constexpr Field kTelegraphLever{40, 8, 1, true, -5, 5};

constexpr size_t kSingleFrameLen = 8;
constexpr size_t kHeadingTrackControlLen = 21;

// [0, 2 pi): headings and courses are periodic, the sim's heading need not be normalised. NaN stays NaN.
double WrapTwoPi(double a) noexcept {
  if (!std::isfinite(a)) return a;
  double r = std::fmod(a, kTwoPi);
  if (r < 0) r += kTwoPi;
  if (r >= kTwoPi) r = 0;  // fmod of a tiny negative number
  return r;
}
// [-pi, pi)
double WrapPi(double a) noexcept {
  if (!std::isfinite(a)) return a;
  return WrapTwoPi(a + kPi) - kPi;
}

void StartFrame(can_frame* f, uint32_t pgn, uint8_t priority, uint8_t source) noexcept {
  std::memset(f, 0, sizeof(*f));
  f->can_id = MakeCanId(N2kId{priority, pgn, source, 0xFF});
  f->len = 8;
  std::memset(f->data, 0xFF, 8);  // reserved bits and unused fields are 1
}

bool IsCommandPgn(uint32_t pgn) noexcept {
  return pgn == kPgnRudder || pgn == kPgnHeadingTrackControl || pgn == kPgnTelegraphOrder;
}

bool SourceIn(const std::vector<uint8_t>& list, uint8_t source) noexcept {
  for (const uint8_t s : list) {
    if (s == source) return true;
  }
  return false;
}

std::optional<DecodedCommand> Reject(RejectReason r, RejectReason* why) noexcept {
  if (why) *why = r;
  return std::nullopt;
}

// Applies the n/a / error / limit rules to an angle-order raw field.
std::optional<DecodedCommand> RudderOrder(const Field& f, const uint8_t* p, const N2kId& id,
                                          const CommandLimits& limits, RejectReason* why) noexcept {
  const int64_t raw = f.Raw(p);
  if (raw == f.NotAvailable()) return Reject(RejectReason::kNotAvailable, why);
  if (raw > f.RawMax() || raw < f.RawMin()) return Reject(RejectReason::kOutOfRange, why);
  double angle = static_cast<double>(raw) / f.per_unit;
  // an order at the limit may round past it by up to half a resolution step (35 deg = 0.61087 rad -> 6109e-4):
  // accept that and clamp, reject anything beyond
  const double tolerance = 0.5 / f.per_unit;
  if (!(std::fabs(angle) <= limits.max_rudder_rad + tolerance)) return Reject(RejectReason::kOutOfRange, why);
  angle = std::clamp(angle, -limits.max_rudder_rad, limits.max_rudder_rad);
  if (why) *why = RejectReason::kNone;
  return DecodedCommand{DecodedCommand::Kind::kRudderOrder, angle, id.source, id.pgn};
}

}  // namespace

// ---- identifiers ------------------------------------------------------------------------------------------------
canid_t MakeCanId(const N2kId& id) noexcept {
  const uint32_t pgn = id.pgn & 0x3FFFFu;
  const uint32_t pf = (pgn >> 8) & 0xFFu;
  uint32_t v = (static_cast<uint32_t>(id.priority & 7u) << 26) | static_cast<uint32_t>(id.source);
  if (pf < 240) {
    v |= ((pgn & 0x3FF00u) << 8) | (static_cast<uint32_t>(id.destination) << 8);  // PDU1: PS = destination
  } else {
    v |= pgn << 8;  // PDU2: PS = group extension
  }
  return v | CAN_EFF_FLAG;
}

std::optional<N2kId> ParseCanId(canid_t can_id) noexcept {
  if (!(can_id & CAN_EFF_FLAG) || (can_id & (CAN_RTR_FLAG | CAN_ERR_FLAG))) return std::nullopt;
  const uint32_t v = can_id & CAN_EFF_MASK;
  if (v & (1u << 25)) return std::nullopt;  // EDP = 1: ISO 15765-3, not NMEA 2000
  N2kId id;
  id.priority = static_cast<uint8_t>((v >> 26) & 7u);
  id.source = static_cast<uint8_t>(v & 0xFFu);
  const uint32_t dp_pf = (v >> 16) & 0x1FFu;  // DP | PF
  const uint32_t ps = (v >> 8) & 0xFFu;
  if ((dp_pf & 0xFFu) < 240) {
    id.pgn = dp_pf << 8;
    id.destination = static_cast<uint8_t>(ps);
  } else {
    id.pgn = (dp_pf << 8) | ps;
    id.destination = 0xFF;
  }
  return id;
}

// ---- sensor frames ----------------------------------------------------------------------------------------------
bool EncodeSensorFrame(uint32_t pgn, const SensorValues& v, const CanConfig& cfg, uint8_t priority,
                       can_frame* frame) noexcept {
  uint8_t* d = frame->data;
  switch (pgn) {
    case kPgnRudder:
      StartFrame(frame, pgn, priority, cfg.source_address);
      d[0] = cfg.rudder_instance;
      d[1] = 0xF8;  // direction order 0 "No Order", reserved 5 bits = 1
      if (v.rudder_order_valid) {
        kRudderAngleOrder.Put(d, v.rudder_order_rad);
      } else {
        kRudderAngleOrder.PutNa(d);
      }
      kRudderPosition.Put(d, v.rudder_angle_rad);
      return true;
    case kPgnEngineRapid:
      StartFrame(frame, pgn, priority, cfg.source_address);
      d[0] = cfg.engine_instance;
      kEngineSpeed.Put(d, std::fabs(v.engine_rpm));
      kEngineBoost.PutNa(d);
      kEngineTilt.PutNa(d);
      return true;
    case kPgnVesselHeading:
      StartFrame(frame, pgn, priority, cfg.source_address);
      d[0] = v.sid;
      kHeading.Put(d, WrapTwoPi(v.heading_rad));
      kDeviation.PutNa(d);
      kVariation.PutNa(d);
      d[7] = 0xFC;  // reference 0 "True", reserved 6 bits = 1
      return true;
    case kPgnRateOfTurn:
      StartFrame(frame, pgn, priority, cfg.source_address);
      d[0] = v.sid;
      kRate.Put(d, v.rate_of_turn_radps);
      return true;
    case kPgnAttitude:
      StartFrame(frame, pgn, priority, cfg.source_address);
      d[0] = v.sid;
      kYaw.Put(d, WrapPi(v.yaw_rad));
      kPitch.Put(d, v.pitch_rad);
      kRoll.Put(d, v.roll_rad);
      return true;
    case kPgnPositionRapid:
      StartFrame(frame, pgn, priority, cfg.source_address);
      kLatitude.Put(d, v.lat_deg);
      kLongitude.Put(d, v.lon_deg);
      return true;
    case kPgnCogSogRapid:
      StartFrame(frame, pgn, priority, cfg.source_address);
      d[0] = v.sid;
      d[1] = 0xFC;  // COG reference 0 "True", reserved 6 bits = 1
      kCog.Put(d, WrapTwoPi(v.cog_rad));
      kSog.Put(d, v.sog_mps);
      return true;
    case kPgnSpeed:
      StartFrame(frame, pgn, priority, cfg.source_address);
      d[0] = v.sid;
      kStw.Put(d, std::fabs(v.stw_mps));
      kSpeedSog.PutNa(d);  // a log measures through the water; SOG is in 129026
      // byte 5 water reference type 0xFF n/a, 48:4 speed direction n/a, reserved: all left 1
      return true;
    default:
      return false;
  }
}

bool DecodeSensorFrame(const N2kId& id, const can_frame& frame, SensorValues* v) noexcept {
  if (frame.len != kSingleFrameLen) return false;
  const uint8_t* d = frame.data;
  switch (id.pgn) {
    case kPgnRudder: {
      v->rudder_angle_rad = kRudderPosition.Get(d);
      const double order = kRudderAngleOrder.Get(d);
      v->rudder_order_valid = !std::isnan(order);
      v->rudder_order_rad = order;
      return true;
    }
    case kPgnEngineRapid:
      v->engine_rpm = kEngineSpeed.Get(d);
      return true;
    case kPgnVesselHeading:
      v->sid = d[0];
      v->heading_rad = kHeading.Get(d);
      return true;
    case kPgnRateOfTurn:
      v->sid = d[0];
      v->rate_of_turn_radps = kRate.Get(d);
      return true;
    case kPgnAttitude:
      v->sid = d[0];
      v->yaw_rad = kYaw.Get(d);
      v->pitch_rad = kPitch.Get(d);
      v->roll_rad = kRoll.Get(d);
      return true;
    case kPgnPositionRapid:
      v->lat_deg = kLatitude.Get(d);
      v->lon_deg = kLongitude.Get(d);
      return true;
    case kPgnCogSogRapid:
      v->sid = d[0];
      v->cog_rad = kCog.Get(d);
      v->sog_mps = kSog.Get(d);
      return true;
    case kPgnSpeed:
      v->sid = d[0];
      v->stw_mps = kStw.Get(d);
      return true;
    default:
      return false;
  }
}

// ---- commands ---------------------------------------------------------------------------------------------------
const char* RejectReasonName(RejectReason r) noexcept {
  switch (r) {
    case RejectReason::kNone: return "none";
    case RejectReason::kNotN2k: return "not_n2k";
    case RejectReason::kUnknownPgn: return "unknown_pgn";
    case RejectReason::kSourceNotAccepted: return "source_not_accepted";
    case RejectReason::kWrongLength: return "wrong_length";
    case RejectReason::kNotAvailable: return "not_available";
    case RejectReason::kOutOfRange: return "out_of_range";
    case RejectReason::kWrongInstance: return "wrong_instance";
    case RejectReason::kWrongManufacturer: return "wrong_manufacturer";
    case RejectReason::kMalformedFastPacket: return "malformed_fast_packet";
    case RejectReason::kInterleavedFastPacket: return "interleaved_fast_packet";
    case RejectReason::kCount: break;
  }
  return "unknown";
}

bool CommandSourceAccepted(const CanConfig& cfg, uint32_t pgn, uint8_t source) noexcept {
  for (const PgnSources& p : cfg.allow_sources) {
    if (p.pgn == pgn) return SourceIn(p.sources, source);
  }
  return SourceIn(cfg.accepted_sources, source);
}

bool SteeringModeCarriesOrder(uint8_t steering_mode) noexcept { return steering_mode == kSteeringModeFollowUp; }

std::optional<DecodedCommand> DecodeCommand(const N2kId& id, const uint8_t* payload, size_t len,
                                            const CanConfig& cfg, const CommandLimits& limits,
                                            RejectReason* why) noexcept {
  if (!IsCommandPgn(id.pgn)) return Reject(RejectReason::kUnknownPgn, why);
  if (!CommandSourceAccepted(cfg, id.pgn, id.source)) return Reject(RejectReason::kSourceNotAccepted, why);
  if (payload == nullptr) return Reject(RejectReason::kWrongLength, why);

  switch (id.pgn) {
    case kPgnRudder:
      if (len != kSingleFrameLen) return Reject(RejectReason::kWrongLength, why);
      if (payload[0] != cfg.rudder_instance) return Reject(RejectReason::kWrongInstance, why);
      // the direction order (8:3) is informational: the angle order alone is the command
      return RudderOrder(kRudderAngleOrder, payload, id, limits, why);

    case kPgnHeadingTrackControl: {
      if (len < kHeadingTrackControlLen) return Reject(RejectReason::kWrongLength, why);
      const auto mode = static_cast<uint8_t>(GetBits(payload, 8, 3));
      if (!SteeringModeCarriesOrder(mode)) return Reject(RejectReason::kNotAvailable, why);
      return RudderOrder(kCommandedRudderAngle, payload, id, limits, why);
    }

    case kPgnTelegraphOrder: {
      if (len != kSingleFrameLen) return Reject(RejectReason::kWrongLength, why);
      const auto manufacturer = static_cast<uint16_t>(GetBits(payload, 0, 11));
      const auto industry = static_cast<uint8_t>(GetBits(payload, 13, 3));
      if (manufacturer != (cfg.manufacturer_code & 0x7FFu) || industry != (cfg.industry_code & 7u)) {
        return Reject(RejectReason::kWrongManufacturer, why);
      }
      if (payload[2] != cfg.engine_instance) return Reject(RejectReason::kWrongInstance, why);
      const int64_t raw = kTelegraphShaftSpeed.Raw(payload);
      if (raw == kTelegraphShaftSpeed.NotAvailable()) return Reject(RejectReason::kNotAvailable, why);
      if (raw > kTelegraphShaftSpeed.RawMax() || raw < kTelegraphShaftSpeed.RawMin()) {
        return Reject(RejectReason::kOutOfRange, why);
      }
      double rps = static_cast<double>(raw) / kTelegraphShaftSpeed.per_unit / kRpmPerRps;
      const double tolerance = 0.5 / kTelegraphShaftSpeed.per_unit / kRpmPerRps;  // rounding, as for the rudder
      if (!(std::fabs(rps) <= limits.max_rps + tolerance)) return Reject(RejectReason::kOutOfRange, why);
      rps = std::clamp(rps, -limits.max_rps, limits.max_rps);
      // byte 5, the lever position, is informational only
      if (why) *why = RejectReason::kNone;
      return DecodedCommand{DecodedCommand::Kind::kRpsOrder, rps, id.source, id.pgn};
    }
  }
  return Reject(RejectReason::kUnknownPgn, why);
}

std::optional<DecodedCommand> DecodeCommandFrame(const can_frame& frame, FastPacketAssembler* fp,
                                                 const CanConfig& cfg, const CommandLimits& limits,
                                                 RejectReason* why) noexcept {
  const std::optional<N2kId> id = ParseCanId(frame.can_id);
  if (!id) return Reject(RejectReason::kNotN2k, why);
  if (!IsCommandPgn(id->pgn)) return Reject(RejectReason::kUnknownPgn, why);
  if (!CommandSourceAccepted(cfg, id->pgn, id->source)) return Reject(RejectReason::kSourceNotAccepted, why);
  if (frame.len > CAN_MAX_DLEN) return Reject(RejectReason::kWrongLength, why);
  if (!IsFastPacketPgn(id->pgn)) return DecodeCommand(*id, frame.data, frame.len, cfg, limits, why);

  if (fp == nullptr) return Reject(RejectReason::kMalformedFastPacket, why);
  uint8_t msg[kFastPacketMax];
  size_t msg_len = 0;
  switch (fp->Feed(*id, frame, msg, &msg_len)) {
    case FastPacketAssembler::Result::kIncomplete:
      if (why) *why = RejectReason::kNone;
      return std::nullopt;
    case FastPacketAssembler::Result::kMalformed:
      return Reject(RejectReason::kMalformedFastPacket, why);
    case FastPacketAssembler::Result::kInterleaved:
      return Reject(RejectReason::kInterleavedFastPacket, why);
    case FastPacketAssembler::Result::kComplete:
      break;
  }
  return DecodeCommand(*id, msg, msg_len, cfg, limits, why);
}

bool EncodeRudderOrderFrame(double angle_rad, const CanConfig& cfg, uint8_t source, can_frame* frame) noexcept {
  StartFrame(frame, kPgnRudder, 2, source);
  uint8_t* d = frame->data;
  d[0] = cfg.rudder_instance;
  d[1] = 0xF8;  // direction order 0 "No Order"
  const int64_t raw = kRudderAngleOrder.ToRaw(angle_rad);
  kRudderAngleOrder.PutRaw(d, raw);
  kRudderPosition.PutNa(d);
  return raw <= kRudderAngleOrder.RawMax();
}

bool EncodeTelegraphOrderFrame(double rps, const CanConfig& cfg, uint8_t source, can_frame* frame) noexcept {
  StartFrame(frame, kPgnTelegraphOrder, 2, source);
  uint8_t* d = frame->data;
  PutBits(d, 0, 11, cfg.manufacturer_code & 0x7FFu);
  PutBits(d, 11, 2, 3);  // reserved
  PutBits(d, 13, 3, cfg.industry_code & 7u);
  d[2] = cfg.engine_instance;
  const int64_t raw = kTelegraphShaftSpeed.ToRaw(rps * kRpmPerRps);
  kTelegraphShaftSpeed.PutRaw(d, raw);
  kTelegraphLever.PutNa(d);  // byte 5: lever position n/a; bytes 6-7 reserved 0xFF
  return raw <= kTelegraphShaftSpeed.RawMax();
}

// ---- fast packet ------------------------------------------------------------------------------------------------
bool IsFastPacketPgn(uint32_t pgn) noexcept { return pgn == kPgnHeadingTrackControl; }

size_t EncodeFastPacket(const N2kId& id, const uint8_t* payload, size_t len, uint8_t seq,
                        std::array<can_frame, 32>* frames) noexcept {
  if (len == 0 || len > kFastPacketMax || payload == nullptr) return 0;
  const canid_t can_id = MakeCanId(id);
  const auto counter = static_cast<uint8_t>((seq & 7u) << 5);
  size_t pos = 0, n = 0;
  while (pos < len) {
    can_frame& f = (*frames)[n];
    std::memset(&f, 0, sizeof(f));
    f.can_id = can_id;
    f.len = 8;
    std::memset(f.data, 0xFF, 8);
    f.data[0] = static_cast<uint8_t>(counter | n);
    size_t first = 1;
    if (n == 0) {
      f.data[1] = static_cast<uint8_t>(len);
      first = 2;
    }
    const size_t chunk = std::min(len - pos, size_t{8} - first);
    std::memcpy(f.data + first, payload + pos, chunk);
    pos += chunk;
    ++n;
  }
  return n;
}

size_t FastPacketAssembler::ActiveStreams() const noexcept {
  size_t n = 0;
  for (const Stream& s : streams_) n += s.active ? 1 : 0;
  return n;
}

FastPacketAssembler::Result FastPacketAssembler::Feed(const N2kId& id, const can_frame& frame, uint8_t* out,
                                                      size_t* out_len) noexcept {
  if (frame.len < 1 || frame.len > CAN_MAX_DLEN) return Result::kMalformed;
  const uint8_t seq = frame.data[0] >> 5;
  const uint8_t index = frame.data[0] & 0x1Fu;

  Stream* stream = nullptr;
  for (Stream& s : streams_) {
    if (s.active && s.pgn == id.pgn && s.source == id.source) {
      stream = &s;
      break;
    }
  }

  if (index == 0) {
    bool interleaved = false;
    if (stream != nullptr) {  // a new message while the old one is incomplete: the old one is lost
      stream->active = false;
      interleaved = true;
    }
    if (frame.len < 2 || frame.data[1] == 0 || frame.data[1] > kFastPacketMax) return Result::kMalformed;
    const uint8_t len = frame.data[1];
    const size_t in_frame0 = std::min<size_t>(len, 6);
    if (frame.len < 2 + in_frame0) return Result::kMalformed;
    if (len <= 6) {  // complete in one frame
      std::memcpy(out, frame.data + 2, len);
      *out_len = len;
      return Result::kComplete;
    }
    // a free slot, else the oldest stream
    Stream* slot = nullptr;
    for (Stream& s : streams_) {
      if (!s.active) {
        slot = &s;
        break;
      }
    }
    if (slot == nullptr) {
      slot = &streams_[0];
      for (Stream& s : streams_) {
        if (clock_ - s.started > clock_ - slot->started) slot = &s;
      }
    }
    slot->active = true;
    slot->pgn = id.pgn;
    slot->source = id.source;
    slot->seq = seq;
    slot->len = len;
    slot->expected_frames = static_cast<uint8_t>(1 + (len - 6 + 6) / 7);
    slot->received_mask = 1;
    slot->started = clock_++;
    std::memcpy(slot->data.data(), frame.data + 2, 6);
    return interleaved ? Result::kInterleaved : Result::kIncomplete;
  }

  if (stream == nullptr) return Result::kMalformed;
  if (seq != stream->seq) {
    stream->active = false;
    return Result::kInterleaved;
  }
  const uint32_t bit = 1u << index;
  if (index >= stream->expected_frames || (stream->received_mask & bit)) {
    stream->active = false;
    return Result::kMalformed;
  }
  const size_t pos = 6 + (size_t{index} - 1) * 7;
  const size_t chunk = std::min<size_t>(stream->len - pos, 7);
  if (frame.len < 1 + chunk) {
    stream->active = false;
    return Result::kMalformed;
  }
  std::memcpy(stream->data.data() + pos, frame.data + 1, chunk);
  stream->received_mask |= bit;
  const uint32_t all = stream->expected_frames >= 32 ? ~uint32_t{0} : (1u << stream->expected_frames) - 1;
  if (stream->received_mask != all) return Result::kIncomplete;
  std::memcpy(out, stream->data.data(), stream->len);
  *out_len = stream->len;
  stream->active = false;
  return Result::kComplete;
}

}  // namespace shipsim::io

// libFuzzer target: the NMEA 2000 receive path (io/n2k.h) on any frame sequence. The input is a sequence of
// 13-byte records, each one CAN frame as the kernel hands it over: can_id (4 bytes, little endian, flags
// included), DLC (a byte, taken modulo 9: CAN_RAW delivers 0..8), 8 data bytes. Every frame goes through
// DecodeCommandFrame with one FastPacketAssembler (the I/O thread's path), DecodeSensorFrame and, for an N2K id,
// DecodeCommand on its bytes. Checked besides "no crash, no sanitizer report":
//  - a rejection carries a reason with a name, an accepted command is finite and within the limits;
//  - the assembler keeps at most its 16 streams, and whatever came before, a complete 127237 fast packet from an
//    accepted source still reassembles and decodes to its order (bad input loses no state);
//  - the first bytes of the input, as a payload, survive EncodeFastPacket -> Feed unchanged.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "io/n2k.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using namespace shipsim::io;
using shipsim::fuzz::Fail;

constexpr CommandLimits kLimits{0.6108652381980153 /* 35 deg */, 2.5};

CanConfig Cfg() {
  CanConfig c;
  c.accepted_sources = {0x23, 0x24};
  return c;
}

void CheckDecoded(const std::optional<DecodedCommand>& cmd, RejectReason why) {
  if (cmd) {
    if (!std::isfinite(cmd->value)) Fail("accepted command with a non-finite value");
    const double lim = cmd->kind == DecodedCommand::Kind::kRudderOrder ? kLimits.max_rudder_rad : kLimits.max_rps;
    if (std::abs(cmd->value) > lim * (1 + 1e-9)) Fail("accepted command beyond the limits");
  } else if (why != RejectReason::kNone) {
    if (static_cast<int>(why) >= static_cast<int>(RejectReason::kCount)) Fail("reject reason out of range");
    const char* n = RejectReasonName(why);
    if (n == nullptr || *n == '\0') Fail("reject reason without a name");
  }
}

// A 21-byte 127237 (heading/track control) message from the accepted source 0x23, fed frame by frame to the
// assembler the fuzzed frames went through, must complete unchanged.
void CheckAssemblerStillWorks(FastPacketAssembler* fp) {
  uint8_t payload[21];
  for (size_t i = 0; i < sizeof payload; ++i) payload[i] = static_cast<uint8_t>(0x30 + i);
  const N2kId id{2, kPgnHeadingTrackControl, 0x23, 0xFF};
  std::array<can_frame, 32> frames{};
  const size_t n = EncodeFastPacket(id, payload, sizeof payload, 5, &frames);
  if (n == 0) Fail("EncodeFastPacket refused a 21-byte payload");
  uint8_t out[kFastPacketMax];
  size_t out_len = 0;
  FastPacketAssembler::Result r = FastPacketAssembler::Result::kIncomplete;
  for (size_t i = 0; i < n; ++i) r = fp->Feed(*ParseCanId(frames[i].can_id), frames[i], out, &out_len);
  if (r != FastPacketAssembler::Result::kComplete || out_len != sizeof payload ||
      std::memcmp(out, payload, sizeof payload) != 0) {
    Fail("a complete 127237 fast packet did not reassemble after the fuzzed frames");
  }
}

void CheckRoundTrip(const uint8_t* data, size_t size) {
  if (size < 2) return;
  const size_t len = 1 + data[0] % kFastPacketMax;
  if (len > size - 1) return;
  const N2kId id{3, kPgnHeadingTrackControl, 0x24, 0xFF};
  std::array<can_frame, 32> frames{};
  const size_t n = EncodeFastPacket(id, data + 1, len, data[0] >> 5, &frames);
  if (n == 0) Fail("EncodeFastPacket refused a payload of 1..223 bytes");
  FastPacketAssembler fp;
  uint8_t out[kFastPacketMax];
  size_t out_len = 0;
  for (size_t i = 0; i < n; ++i) {
    const auto r = fp.Feed(id, frames[i], out, &out_len);
    const bool last = i + 1 == n;
    if (r != (last ? FastPacketAssembler::Result::kComplete : FastPacketAssembler::Result::kIncomplete))
      Fail("EncodeFastPacket -> Feed: unexpected result");
  }
  if (out_len != len || std::memcmp(out, data + 1, len) != 0) Fail("EncodeFastPacket -> Feed changed the payload");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const CanConfig cfg = Cfg();
  FastPacketAssembler fp;
  constexpr size_t kRecord = 13;
  for (size_t off = 0; off + kRecord <= size; off += kRecord) {
    can_frame f{};
    std::memcpy(&f.can_id, data + off, 4);
    f.len = static_cast<uint8_t>(data[off + 4] % 9);
    std::memcpy(f.data, data + off + 5, 8);

    RejectReason why = RejectReason::kNone;
    CheckDecoded(DecodeCommandFrame(f, &fp, cfg, kLimits, &why), why);
    if (fp.ActiveStreams() > 16) Fail("more active fast-packet streams than the assembler has");

    if (const auto id = ParseCanId(f.can_id)) {
      if (id->pgn > 0x3FFFF || id->priority > 7) Fail("ParseCanId: PGN or priority out of range");
      if (MakeCanId(*id) != ((f.can_id & CAN_EFF_MASK) | CAN_EFF_FLAG)) Fail("ParseCanId -> MakeCanId changed the id");
      why = RejectReason::kNone;
      CheckDecoded(DecodeCommand(*id, f.data, f.len, cfg, kLimits, &why), why);
      SensorValues v;
      DecodeSensorFrame(*id, f, &v);
    }
  }
  CheckAssemblerStillWorks(&fp);
  CheckRoundTrip(data, size);
  return 0;
}

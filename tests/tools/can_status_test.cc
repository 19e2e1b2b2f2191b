// The CAN counters as a run reports them (docs/can.md "Faults"): the telemetry JSON's `can` object and the CAN
// part of SimStatus (bridge::CanSummary; tests/bridge/bridge_test.cc checks that SimStatus carries it).
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "tools/session/can_attachment.h"

namespace shipsim::tools {
namespace {

io::CanCounters Faulty() {
  io::CanCounters c;
  c.rx_frames = 1000, c.tx_frames = 500, c.commands_accepted = 7;
  c.error_frames = 9, c.bus_off = 2, c.error_passive = 3, c.error_warning = 4, c.restarted = 5, c.tx_timeout = 6;
  c.interface_down = 1, c.reopened = 1, c.rx_kernel_dropped = 42, c.rx_backlogged = 17, c.inbox_full = 8;
  c.tx_queue_full = 11;
  c.rejected[static_cast<size_t>(io::RejectReason::kSourceNotAccepted)] = 30;
  c.rejected[static_cast<size_t>(io::RejectReason::kWrongLength)] = 12;
  c.rejected[static_cast<size_t>(io::RejectReason::kInterleavedFastPacket)] = 1;
  c.source_rejected = {25, 4, 1};  // 127245, 127237, 65305
  return c;
}

TEST(CanStatus, TelemetryJsonCountsEveryFault) {
  const nlohmann::json j = CanCountersJson(Faulty());
  EXPECT_EQ(j["bus_off"], 2u);
  EXPECT_EQ(j["restarted"], 5u);
  EXPECT_EQ(j["error_passive"], 3u);
  EXPECT_EQ(j["rx_backlogged"], 17u);
  EXPECT_EQ(j["rx_kernel_dropped"], 42u);
  EXPECT_EQ(j["inbox_full"], 8u);
  EXPECT_EQ(j["rejected_total"], 43u);
  EXPECT_EQ(j["rejected"]["source_not_accepted"], 30u);
  EXPECT_EQ(j["rejected"]["wrong_length"], 12u);
  EXPECT_EQ(j["rejected"]["interleaved_fast_packet"], 1u);
  EXPECT_EQ(j["source_rejected"], (nlohmann::json{{"127245", 25}, {"127237", 4}, {"65305", 1}}));
}

TEST(CanStatus, SimStatusSummaryCarriesEveryFault) {
  const bridge::CanSummary s = CanSummaryOf(Faulty());
  EXPECT_EQ(s.rx_frames, 1000u);
  EXPECT_EQ(s.tx_frames, 500u);
  EXPECT_EQ(s.commands_accepted, 7u);
  EXPECT_EQ(s.rejected, 43u);
  EXPECT_EQ(s.error_frames, 9u);
  EXPECT_EQ(s.bus_off, 2u);
  EXPECT_EQ(s.error_passive, 3u);
  EXPECT_EQ(s.error_warning, 4u);
  EXPECT_EQ(s.restarted, 5u);
  EXPECT_EQ(s.tx_timeout, 6u);
  EXPECT_EQ(s.interface_down, 1u);
  EXPECT_EQ(s.reopened, 1u);
  EXPECT_EQ(s.rx_kernel_dropped, 42u);
  EXPECT_EQ(s.rx_backlogged, 17u);
  EXPECT_EQ(s.inbox_full, 8u);
  EXPECT_EQ(s.tx_queue_full, 11u);
  // every reason by its name, in RejectReason order (kNone left out)
  ASSERT_EQ(s.n_reasons, static_cast<size_t>(io::RejectReason::kCount) - 1);
  for (size_t i = 0; i < s.n_reasons; ++i) {
    const auto r = static_cast<io::RejectReason>(i + 1);
    EXPECT_STREQ(s.rejected_by_reason[i].name, io::RejectReasonName(r));
    EXPECT_EQ(s.rejected_by_reason[i].count, Faulty().rejected[i + 1]) << io::RejectReasonName(r);
  }
  ASSERT_EQ(s.n_source_pgns, 3u);
  EXPECT_EQ(s.source_rejected[0].pgn, io::kPgnRudder);
  EXPECT_EQ(s.source_rejected[0].count, 25u);
  EXPECT_EQ(s.source_rejected[1].pgn, io::kPgnHeadingTrackControl);
  EXPECT_EQ(s.source_rejected[1].count, 4u);
  EXPECT_EQ(s.source_rejected[2].pgn, io::kPgnTelegraphOrder);
  EXPECT_EQ(s.source_rejected[2].count, 1u);
}

}  // namespace
}  // namespace shipsim::tools

// The simulator's node on a CAN bus: an I/O thread that decodes commands into the loop's CAN inbox and sends the
// sensor PGNs from the loop's state at their configured rates. The tick never touches CAN: the hand-offs are the
// lock-free CommandInbox (in) and a TripleBuffer<TickRecord> (out).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <thread>

#include "io/can_config.h"
#include "io/can_transport.h"
#include "io/n2k.h"
#include "rt_core/loop/inbox.h"
#include "rt_core/loop/mailbox.h"
#include "rt_core/loop/records.h"

namespace shipsim::io {

struct CanCounters {
  uint64_t rx_frames = 0, tx_frames = 0;
  uint64_t tx_queue_full = 0;        // frames not sent because the TX queue was full (never blocked)
  uint64_t rx_kernel_dropped = 0;    // SO_RXQ_OVFL
  uint64_t error_frames = 0, bus_off = 0, error_passive = 0, error_warning = 0, restarted = 0, tx_timeout = 0;
  uint64_t interface_down = 0, reopened = 0;
  // iterations that reached the receive limit (the I/O thread takes at most kRxBurst frames per iteration, so that
  // the outputs still go out; the rest wait for the next): a bus delivering more than ~128,000 frames/s for a
  // while, e.g. a babbling node
  uint64_t rx_backlogged = 0;
  uint64_t commands_accepted = 0, inbox_full = 0;
  std::array<uint64_t, static_cast<size_t>(RejectReason::kCount)> rejected{};
  // source_not_accepted per command PGN (kCommandPgns order: 127245, 127237, 65305): spoofed or unknown senders
  std::array<uint64_t, kCommandPgns.size()> source_rejected{};
  uint64_t rejected_total() const {
    uint64_t s = 0;
    for (uint64_t r : rejected) s += r;
    return s;
  }
};

// Builds the sensor values of one instant from the loop's record (lat/lon through the configured origin).
SensorValues SensorValuesFromRecord(const TickRecord& r, const CanConfig& cfg);

class CanNode {
 public:
  static constexpr int kRxBurst = 256;  // frames taken per iteration at most
  // `log` (may be null): every frame, both directions, in candump -l format on the simulation time line.
  CanNode(const CanConfig& cfg, const CommandLimits& limits, std::unique_ptr<CanTransport> transport,
          CommandInbox* inbox, TripleBuffer<TickRecord>* state, double dt_s, std::FILE* log);
  ~CanNode();

  void Start();
  void Stop();
  // One iteration of the I/O thread (exposed for tests): wait up to timeout_ms for frames, take them, send due
  // outputs, recover the interface if it went down.
  void Poll(int timeout_ms);
  // A consistent copy (the I/O thread publishes one every iteration). One reading thread only.
  CanCounters counters();

 private:
  void HandleFrame(const can_frame& f, const RxInfo& info);
  void HandleError(const can_frame& f);
  void SendOutputs();
  void Send(const can_frame& f, double t_s);
  void Log(double t_s, const can_frame& f);

  CanConfig cfg_;
  CommandLimits limits_;
  std::unique_ptr<CanTransport> transport_;
  CommandInbox* inbox_;
  TripleBuffer<TickRecord>* state_;
  double dt_s_;
  std::FILE* log_;
  FastPacketAssembler assembler_;
  std::array<double, 16> next_due_s_{};
  uint8_t sid_ = 0;
  bool down_ = false;
  int64_t last_reopen_ns_ = 0;
  double last_t_s_ = 0;
  CanCounters c_;
  TripleBuffer<CanCounters> published_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Decodes the inbound frames of a candump log (frames not from our own source address) into timed commands for a
// deterministic replay, counting what is rejected. Message on an unreadable file or line.
struct ReplayCommands {
  std::vector<TimedCommand> commands;
  CanCounters counters;
};
std::expected<ReplayCommands, std::string> LoadReplay(const std::string& path, const CanConfig& cfg,
                                                      const CommandLimits& limits);

}  // namespace shipsim::io

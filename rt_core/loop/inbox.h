// The loop's command inbox: one per producer (the scenario's script, CAN, DDS, a test), lock-free SPSC.
// Commands carry the simulation time at which they take effect (0: the next tick), so that a recorded or scripted
// feed is applied at exact ticks. A producer that feeds ahead of time raises a watermark, "every command with
// t <= W has been pushed"; in deterministic mode the loop waits for W >= t before it takes the commands of time t,
// so that the result does not depend on the producer's thread timing. Live producers leave W at +inf.
#pragma once

#include <atomic>
#include <limits>

#include "rt_core/loop/command.h"
#include "rt_core/loop/mailbox.h"

namespace shipsim {

class CommandInbox {
 public:
  static constexpr size_t kCapacity = 256;

  // producer side
  bool Push(const TimedCommand& c) noexcept { return queue_.Push(c); }
  bool Push(const Command& c) noexcept { return Push(TimedCommand{0.0, c}); }
  void SetWatermark(double t_s) noexcept { watermark_.store(t_s, std::memory_order_release); }
  void Close() noexcept { SetWatermark(std::numeric_limits<double>::infinity()); }

  // consumer side (the loop)
  bool Pop(TimedCommand* c) noexcept { return queue_.Pop(c); }
  const TimedCommand* Front() noexcept { return queue_.Front(); }  // the next Pop's command, without taking it
  double watermark() const noexcept { return watermark_.load(std::memory_order_acquire); }

 private:
  SpscQueue<TimedCommand, kCapacity> queue_;
  std::atomic<double> watermark_{std::numeric_limits<double>::infinity()};
};

}  // namespace shipsim

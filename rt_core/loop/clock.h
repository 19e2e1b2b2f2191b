// The loop's clock: real (CLOCK_MONOTONIC with absolute clock_nanosleep) or simulated (tests, deterministic mode).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace shipsim {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual int64_t NowNs() noexcept = 0;
  // Sleeps until the absolute time `deadline_ns` (returns at once if it has passed).
  virtual void SleepUntilNs(int64_t deadline_ns) noexcept = 0;
  // Busy-waits on NowNs() until `deadline_ns` (returns at once if it has passed): no system call, no sleep, so no
  // scheduler wake-up between the deadline and the return; it burns the CPU meanwhile (LoopConfig::spin_ns).
  virtual void SpinUntilNs(int64_t deadline_ns) noexcept;
};

// CLOCK_MONOTONIC; clock_nanosleep(TIMER_ABSTIME), retried on EINTR. (std::this_thread::sleep_until is not
// absolute in libstdc++ 12: it converts to a relative sleep.)
class MonotonicClock final : public Clock {
 public:
  int64_t NowNs() noexcept override;
  void SleepUntilNs(int64_t deadline_ns) noexcept override;
};

// Time moves only when the loop sleeps: to the deadline, plus any jump scheduled for that sleep (to test the
// overrun policy without wall-clock timing).
class SimulatedClock final : public Clock {
 public:
  int64_t NowNs() noexcept override { return now_ns_; }
  void SleepUntilNs(int64_t deadline_ns) noexcept override;
  // Time moves to the deadline (a spin ends exactly there); counts no sleep and takes no scheduled jump.
  void SpinUntilNs(int64_t deadline_ns) noexcept override;
  uint64_t spins() const { return spins_; }
  // At the `sleep_index`-th call of SleepUntilNs (0-based) time overshoots the deadline by `late_ns`.
  bool ScheduleLateWake(uint64_t sleep_index, int64_t late_ns) noexcept;
  void Advance(int64_t dt_ns) noexcept { now_ns_ += dt_ns; }
  uint64_t sleeps() const { return sleeps_; }

 private:
  struct Jump {
    uint64_t index;
    int64_t late_ns;
  };
  int64_t now_ns_ = 0;
  uint64_t sleeps_ = 0;
  uint64_t spins_ = 0;
  std::array<Jump, 16> jumps_{};
  size_t n_jumps_ = 0;
};

}  // namespace shipsim

#include "rt_core/loop/clock.h"

#include <cerrno>
#include <ctime>

namespace shipsim {

int64_t MonotonicClock::NowNs() noexcept {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void MonotonicClock::SleepUntilNs(int64_t deadline_ns) noexcept {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

void Clock::SpinUntilNs(int64_t deadline_ns) noexcept {
  while (NowNs() < deadline_ns) {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();  // the spin-wait hint: less power, no memory-order mis-speculation at the exit
#endif
  }
}

void SimulatedClock::SpinUntilNs(int64_t deadline_ns) noexcept {
  if (deadline_ns > now_ns_) now_ns_ = deadline_ns;
  ++spins_;
}

void SimulatedClock::SleepUntilNs(int64_t deadline_ns) noexcept {
  if (deadline_ns > now_ns_) now_ns_ = deadline_ns;
  for (size_t i = 0; i < n_jumps_; ++i) {
    if (jumps_[i].index == sleeps_) now_ns_ += jumps_[i].late_ns;
  }
  ++sleeps_;
}

bool SimulatedClock::ScheduleLateWake(uint64_t sleep_index, int64_t late_ns) noexcept {
  if (n_jumps_ == jumps_.size()) return false;
  jumps_[n_jumps_++] = {sleep_index, late_ns};
  return true;
}

}  // namespace shipsim

// The only types that cross threads: lock-free, allocation-free after construction, single producer / single
// consumer. TripleBuffer<T> carries the latest value (state to publishers, telemetry); SpscQueue<T, N> carries a
// stream (commands in, trace records out).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace shipsim {

// Latest-value hand-off. The writer never waits; the reader gets the newest complete value.
template <typename T>
class TripleBuffer {
  static_assert(std::is_trivially_copyable_v<T> || std::is_copy_assignable_v<T>);

 public:
  // Writer: fill `back()` then call `Publish()`.
  T& back() { return slots_[back_]; }
  void Publish() {
    const uint8_t prev = middle_.exchange(static_cast<uint8_t>(back_ | kDirty), std::memory_order_acq_rel);
    back_ = prev & kIndex;
  }
  void Write(const T& v) {
    back() = v;
    Publish();
  }
  // Reader: true if a value newer than the last read was taken into `front()`.
  bool Update() {
    if (!(middle_.load(std::memory_order_relaxed) & kDirty)) return false;
    const uint8_t prev = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = prev & kIndex;
    return true;
  }
  const T& front() const { return slots_[front_]; }

 private:
  static constexpr uint8_t kDirty = 0x4, kIndex = 0x3;
  std::array<T, 3> slots_{};
  uint8_t back_ = 0, front_ = 1;
  std::atomic<uint8_t> middle_{2};
};

// Bounded ring buffer; N a power of two. Push fails (returns false) when full, never blocks.
template <typename T, size_t N>
class SpscQueue {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "capacity must be a power of two");

 public:
  bool Push(const T& v) {
    const size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_cache_ == N) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head - tail_cache_ == N) return false;
    }
    slots_[head & (N - 1)] = v;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }
  bool Pop(T* out) {
    const size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_cache_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail == head_cache_) return false;
    }
    *out = slots_[tail & (N - 1)];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }
  // Consumer: the oldest element without taking it (valid until the next Pop), or null when empty.
  const T* Front() {
    const size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_cache_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail == head_cache_) return nullptr;
    }
    return &slots_[tail & (N - 1)];
  }
  size_t SizeApprox() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  static constexpr size_t capacity() { return N; }

 private:
  alignas(64) std::atomic<size_t> head_{0};
  size_t tail_cache_ = 0;  // producer's view of tail
  alignas(64) std::atomic<size_t> tail_{0};
  size_t head_cache_ = 0;  // consumer's view of head
  alignas(64) std::array<T, N> slots_{};
};

}  // namespace shipsim

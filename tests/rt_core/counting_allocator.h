// A counting global operator new for the no-allocation tests. Include it in exactly one .cc of a test binary.
// Only allocations made on a thread that has armed the counter are counted, so a worker thread may allocate.
#pragma once
// GCC 12 pairs the inlined malloc of operator new with the free of operator delete across Eigen's aligned
// allocation paths and warns (-Wmismatched-new-delete); the pairing here is new/delete throughout.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <atomic>
#include <cstdlib>
#include <new>

namespace shipsim::testing {
inline thread_local bool t_count_allocations = false;
inline std::atomic<long> g_counted_allocations{0};

// Counts the allocations made on this thread while it lives.
class AllocationCounter {
 public:
  AllocationCounter() : start_(g_counted_allocations.load()) { t_count_allocations = true; }
  ~AllocationCounter() { t_count_allocations = false; }
  long count() const { return g_counted_allocations.load() - start_; }
  void Pause() { t_count_allocations = false; }
  void Resume() { t_count_allocations = true; }

 private:
  long start_;
};

// Makes the nth allocation on this thread from now (1 = the next) fail with std::bad_alloc, as an exhausted heap
// would: for tests of what an exception from inside a computation leaves behind. Disarmed when it fires or dies.
inline thread_local long t_fail_countdown = 0;
class AllocationFailure {
 public:
  explicit AllocationFailure(long nth) { t_fail_countdown = nth; }
  ~AllocationFailure() { t_fail_countdown = 0; }
  bool fired() const { return t_fail_countdown == 0; }
};
}  // namespace shipsim::testing

void* operator new(std::size_t n) {
  if (shipsim::testing::t_count_allocations) shipsim::testing::g_counted_allocations.fetch_add(1);
  if (shipsim::testing::t_fail_countdown > 0 && --shipsim::testing::t_fail_countdown == 0) throw std::bad_alloc();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
// the nothrow forms too (std::stable_sort's temporary buffer uses them): otherwise the runtime's own nothrow new
// would pair with the free above (ASan: alloc-dealloc-mismatch)
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (shipsim::testing::t_count_allocations) shipsim::testing::g_counted_allocations.fetch_add(1);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

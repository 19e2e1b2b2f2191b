#include "rt_core/loop/worker.h"

#include <chrono>

namespace shipsim {

WorkerThread::WorkerThread(SeakeepingWorker* worker, double jitter_max_ms, uint64_t seed)
    : worker_(worker), jitter_max_ms_(jitter_max_ms), rng_(seed), thread_([this] { Main(); }) {}

WorkerThread::~WorkerThread() {
  // wait for a request in flight to finish, then tell the thread to quit
  int p = phase_.load(std::memory_order_acquire);
  while (p == kRequested) {
    phase_.wait(p, std::memory_order_acquire);
    p = phase_.load(std::memory_order_acquire);
  }
  phase_.store(kQuit, std::memory_order_release);
  phase_.notify_all();
  thread_.join();
}

bool WorkerThread::TrySubmit(const WorkerSnapshot& s) noexcept {
  if (phase_.load(std::memory_order_acquire) != kIdle) return false;
  request_ = s;
  phase_.store(kRequested, std::memory_order_release);
  phase_.notify_all();
  return true;
}

bool WorkerThread::TryTake(WorkerResult* out) noexcept {
  if (phase_.load(std::memory_order_acquire) != kDone) return false;
  *out = result_;
  phase_.store(kIdle, std::memory_order_release);
  return true;
}

bool WorkerThread::WaitTake(WorkerResult* out, const std::atomic<bool>* stop) noexcept {
  int p = phase_.load(std::memory_order_acquire);
  if (p == kIdle) return false;
  if (!stop) {
    while (p == kRequested) {
      phase_.wait(kRequested, std::memory_order_acquire);
      p = phase_.load(std::memory_order_acquire);
    }
    return TryTake(out);
  }
  // std::atomic::wait has no timeout: poll, so that a stop request ends the wait (a stalled worker, a SIGTERM)
  for (int spins = 0; p == kRequested; ++spins) {
    if (stop->load(std::memory_order_relaxed)) return false;
    if (spins < 1000) {
      std::this_thread::yield();
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    p = phase_.load(std::memory_order_acquire);
  }
  return TryTake(out);
}

void WorkerThread::Main() {
  std::uniform_real_distribution<double> jitter(0.0, jitter_max_ms_);
  for (;;) {
    int p = phase_.load(std::memory_order_acquire);
    while (p != kRequested && p != kQuit) {
      phase_.wait(p, std::memory_order_acquire);
      p = phase_.load(std::memory_order_acquire);
    }
    if (p == kQuit) return;
    const auto t0 = std::chrono::steady_clock::now();
    WorkerResult r;
    r.request_tick = request_.tick;
    try {
      worker_->Compute(request_, &r);
      r.status &= ~kWorkerThrew;  // the bit is the thread's to set
    } catch (...) {
      // caught here, on the worker thread: an exception must neither end the process (std::terminate) nor reach
      // the loop. The answer is marked and emptied; the loop rejects it and counts it.
      r = WorkerResult{};
      r.status = kWorkerThrew;
    }
    r.request_tick = request_.tick;  // the worker cannot mislabel its answer
    r.compute_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (jitter_max_ms_ > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(jitter(rng_)));
    result_ = r;
    phase_.store(kDone, std::memory_order_release);
    phase_.notify_all();
  }
}

}  // namespace shipsim

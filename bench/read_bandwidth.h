// The memory read bandwidth the panel benchmarks measure their floors against (bench_panel, bench_speed).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <thread>
#include <vector>

namespace shipsim::bench {

// Read bandwidth (bytes/s) over a buffer of `bytes` (make it far larger than the caches), `threads` readers, best of
// `reps`.
inline double ReadBandwidth(std::size_t bytes, int threads, int reps) {
  using Clock = std::chrono::steady_clock;
  const std::size_t n = bytes / sizeof(double);
  std::vector<double> buf(n, 1.0);
  double best = 0;
  std::vector<double> sums(static_cast<std::size_t>(threads));
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        const std::size_t lo = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
        const std::size_t hi = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads);
        double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
        std::size_t i = lo;
        for (; i + 4 <= hi; i += 4) s0 += buf[i], s1 += buf[i + 1], s2 += buf[i + 2], s3 += buf[i + 3];
        for (; i < hi; ++i) s0 += buf[i];
        sums[static_cast<std::size_t>(t)] = s0 + s1 + s2 + s3;
      });
    for (auto& th : pool) th.join();
    best = std::max(best, static_cast<double>(bytes) / std::chrono::duration<double>(Clock::now() - t0).count());
  }
  double total = 0;
  for (double s : sums) total += s;
  if (total != static_cast<double>(n)) std::fprintf(stderr, "bandwidth check sum wrong\n");
  return best;
}

}  // namespace shipsim::bench

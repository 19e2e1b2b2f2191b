// The deterministic mode end to end, through RunSession (what `shipsim run --deterministic` calls): the trace of
// a 600 s S-175 scenario with a rudder script and a seakeeping worker hashes to a fixed value; the same value over
// 5 repeated runs and with the worker's results delayed by a random 0-20 ms (--worker-jitter-ms 20).
// The state's transcendentals come from rt_core/det_math.h, not glibc, so the value is the same on every x86-64
// whatever libm variant glibc dispatches to (checked by tools_det_math_dispatch); another compiler or FP contraction
// switched on would need a new value, stated in the commit. (Changed with det_math: 0x9fbbb5f85a5e54ba before.)
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "config/config.h"
#include "tests/rt_core/test_worker.h"
#include "tests/support/source_dir.h"
#include "tools/session/run_session.h"

namespace shipsim {
namespace {

// FNV-1a 64 of the trace file's first 12 columns (tick and the 11 kinematic columns; tools/output/csv.h appended
// the first-order wave motions after them, which are zero in this run without a hydrodynamic database and are
// checked to be so): the value from before the columns were appended, so the state history is unchanged bit for bit.
// (With a worker attached the trace goes on with the wave forces, the worker's weight and the flags: not checked.)
constexpr uint64_t kGoldenTraceHash = 0x8aa6245f965b423eull;
constexpr size_t kHashedColumns = 12;

uint64_t Fnv1a(const std::string& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

std::string ReadFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Each line cut after its first `n` comma-separated columns; the six wave-motion columns after them must read "0"
// (else *nonzero).
std::string FirstColumns(const std::string& text, size_t n, size_t* nonzero) {
  std::string out;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    size_t pos = std::string::npos, from = 0;  // the n-th comma
    for (size_t c = 0; c < n; ++c) {
      pos = line.find(',', from);
      if (pos == std::string::npos) break;
      from = pos + 1;
    }
    out.append(line, 0, pos == std::string::npos ? line.size() : pos);
    out.push_back('\n');
    if (!header && pos != std::string::npos) {
      std::istringstream rest(line.substr(pos + 1));
      std::string v;
      for (int k = 0; k < 6 && std::getline(rest, v, ','); ++k) *nonzero += v != "0" ? 1 : 0;
    }
    header = false;
  }
  return out;
}

struct GoldenRun {
  uint64_t hash;
  tools::RunResult result;
};

GoldenRun RunOnce(double jitter_ms, const std::string& tag) {
  const auto sc = config::LoadScenarioFile(shipsim_test::SourcePath("tests/testdata/scenarios/s175_script_600s.yaml"));
  EXPECT_TRUE(sc.has_value());
  const auto model = BuildShipModel(sc->ship);
  EXPECT_TRUE(model.has_value());
  tools::RunOptions opt;
  opt.deterministic = true;
  opt.speed = 0;  // as fast as possible
  opt.worker_jitter_ms = jitter_ms;
  opt.trace_file = ::testing::TempDir() + "golden_trace_" + tag + ".csv";
  opt.status = false;
  testing::TestWorker worker;
  std::atomic<bool> stop{false};
  GoldenRun r;
  auto res = tools::RunSession(*sc, *model, opt, &worker, stop);
  EXPECT_TRUE(res.has_value()) << (res ? "" : res.error());
  if (res) r.result = *res;
  size_t nonzero = 0;
  r.hash = Fnv1a(FirstColumns(ReadFile(opt.trace_file), kHashedColumns, &nonzero));
  EXPECT_EQ(nonzero, 0u) << "wave-motion columns without a database";
  std::remove(opt.trace_file.c_str());
  return r;
}

GTEST_TEST(RunGoldenTest, TraceHashIsFixedRepeatableAndIndependentOfWorkerTiming) {
  const GoldenRun first = RunOnce(0, "0");
  std::printf("trace hash 0x%016llx, %llu ticks, %llu worker results\n", static_cast<unsigned long long>(first.hash),
              static_cast<unsigned long long>(first.result.telemetry.ticks),
              static_cast<unsigned long long>(first.result.telemetry.worker_results));
  EXPECT_EQ(first.result.telemetry.ticks, 60000u);
  EXPECT_EQ(first.result.telemetry.worker_results, 599u);  // the request at 600 s is not answered within the run
  EXPECT_EQ(first.result.telemetry.worker_late, 0u);
  EXPECT_EQ(first.hash, kGoldenTraceHash);
  for (int i = 1; i <= 5; ++i) EXPECT_EQ(RunOnce(0, std::to_string(i)).hash, first.hash) << "repeat " << i;
  const GoldenRun jittered = RunOnce(20, "j");
  EXPECT_EQ(jittered.hash, first.hash) << "with --worker-jitter-ms 20";
  EXPECT_EQ(jittered.result.telemetry.worker_late, 0u);
}

}  // namespace
}  // namespace shipsim

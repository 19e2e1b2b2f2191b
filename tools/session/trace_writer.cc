#include "tools/session/trace_writer.h"

#include <fmt/format.h>

#include "tools/output/csv.h"

namespace shipsim::tools {

std::string TraceHeader(bool wave_columns) {
  return "tick," + StateCsvHeader() +
         (wave_columns ? ",wave_x_n,wave_y_n,wave_k_nm,wave_n_nm,worker_weight,flags" : "");
}

std::string TraceLine(const TickRecord& r, bool wave_columns) {
  // shortest round-trip decimals: a trace is as exact as the state
  if (!wave_columns) return fmt::format("{},{}\n", r.tick, fmt::join(StateColumnValues(r, r.wave_motions), ","));
  const Vector4d& f = r.wave_forces;
  return fmt::format("{},{},{},{},{},{},{},{}\n", r.tick, fmt::join(StateColumnValues(r, r.wave_motions), ","), f(0),
                     f(1), f(2), f(3), r.worker_weight, r.flags);
}

std::expected<std::unique_ptr<TraceWriter>, std::string> TraceWriter::Attach(const std::string& path, Loop& loop,
                                                                             bool wave_columns) {
  auto f = OpenCsv(path, TraceHeader(wave_columns));
  if (!f) return std::unexpected("--trace " + path + ": cannot open for writing");
  f->flush();  // the header is there from the start
  std::unique_ptr<TraceWriter> w(new TraceWriter(std::move(*f), wave_columns));
  loop.AttachTrace(&w->queue_);
  return w;
}

void TraceWriter::Drain(bool final) {
  TickRecord rec;
  while (queue_.Pop(&rec)) file_ << TraceLine(rec, wave_columns_);
  const auto now = std::chrono::steady_clock::now();
  if (final || now - last_flush_ >= kTraceFlushInterval) {
    file_.flush();
    last_flush_ = now;
  }
}

}  // namespace shipsim::tools

#include "tools/session/trace_writer.h"

#include <fmt/format.h>

#include "tools/output/csv.h"

namespace shipsim::tools {

std::string TraceHeader() { return "tick," + StateCsvHeader(); }

std::string TraceLine(const TickRecord& r) {
  // shortest round-trip decimals: a trace is as exact as the state
  return fmt::format("{},{}\n", r.tick, fmt::join(StateColumnValues(r, r.wave_motions), ","));
}

std::expected<std::unique_ptr<TraceWriter>, std::string> TraceWriter::Attach(const std::string& path, Loop& loop) {
  auto f = OpenCsv(path, TraceHeader());
  if (!f) return std::unexpected("--trace " + path + ": cannot open for writing");
  f->flush();  // the header is there from the start
  std::unique_ptr<TraceWriter> w(new TraceWriter(std::move(*f)));
  loop.AttachTrace(&w->queue_);
  return w;
}

void TraceWriter::Drain(bool final) {
  TickRecord rec;
  while (queue_.Pop(&rec)) file_ << TraceLine(rec);
  const auto now = std::chrono::steady_clock::now();
  if (final || now - last_flush_ >= kTraceFlushInterval) {
    file_.flush();
    last_flush_ = now;
  }
}

}  // namespace shipsim::tools

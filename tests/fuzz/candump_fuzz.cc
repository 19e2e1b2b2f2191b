// libFuzzer target: the candump -l log format (io/candump_log.h) and the replay loader that reads a whole log
// (io/can_node.h LoadReplay). Every line of the input goes through ParseLogLine: an error must say something; a
// line that parses must format back (FormatLogLine) to a line that parses to the same frame and interface, and
// formats again to the same text (below 2^32 s). Then the whole input, as a file, goes through LoadReplay: an error
// must name the file; every command it returns must have a finite time.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "io/can_node.h"
#include "io/candump_log.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using namespace shipsim::io;
using shipsim::fuzz::Fail;

bool SameFrame(const can_frame& a, const can_frame& b) {
  if (a.can_id != b.can_id || a.len != b.len) return false;
  return std::memcmp(a.data, b.data, a.len) == 0;
}

void CheckLine(std::string_view line) {
  const auto l = ParseLogLine(line);
  if (!l) {
    if (l.error().empty()) Fail("ParseLogLine: an error without a message");
    return;
  }
  if (!std::isfinite(l->t_s)) Fail("ParseLogLine: a non-finite time");
  if (l->frame.len > 8) Fail("ParseLogLine: more than 8 data bytes");
  const std::string text = FormatLogLine(l->t_s, l->interface, l->frame);
  const auto again = ParseLogLine(text);
  if (!again) Fail("FormatLogLine wrote a line ParseLogLine rejects: " + text + " (" + again.error() + ")");
  if (!SameFrame(again->frame, l->frame) || again->interface != l->interface)
    Fail("ParseLogLine -> FormatLogLine -> ParseLogLine changed the frame: " + text);
  // the text must not drift on a second pass where a double resolves microseconds (below 2^32 s, ulp <= 1 us;
  // above it a time's last digit may round either way: no loss that a real log, epoch seconds, can show)
  if (l->t_s < 4294967296.0 && FormatLogLine(again->t_s, again->interface, again->frame) != text)
    Fail("FormatLogLine is not stable: " + text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  for (size_t p = 0; p <= all.size();) {
    size_t nl = all.find('\n', p);
    if (nl == std::string_view::npos) nl = all.size();
    CheckLine(all.substr(p, nl - p));
    p = nl + 1;
  }

  static const shipsim::fuzz::ScratchFile file(".log");
  const std::string& path = file.Write(data, size);
  CanConfig cfg;
  cfg.accepted_sources = {0x23, 0x24};
  const CommandLimits limits{0.6108652381980153, 2.5};
  const auto replay = LoadReplay(path, cfg, limits);
  if (!replay) {
    if (replay.error().rfind(path + ":", 0) != 0)
      Fail("LoadReplay: the error does not name the file: " + replay.error());
    return 0;
  }
  for (const auto& c : replay->commands) {
    if (!std::isfinite(c.t_s)) Fail("LoadReplay: a command at a non-finite time");
  }
  return 0;
}

#include "io/candump_log.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace shipsim::io {
namespace {

int Hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::string FormatLogLine(double t_s, std::string_view interface, const can_frame& f) {
  const double whole = std::floor(t_s);
  long long sec = static_cast<long long>(whole);
  long usec = std::lround((t_s - whole) * 1e6);
  if (usec >= 1000000) ++sec, usec -= 1000000;
  // the interface name is appended, not formatted into the buffer: any length fits (ParseLogLine takes any)
  char buf[48];
  std::snprintf(buf, sizeof buf, "(%010lld.%06ld) ", sec, usec);
  std::string s = buf;
  s.append(interface);
  if (f.can_id & CAN_EFF_FLAG) {
    std::snprintf(buf, sizeof buf, " %08X#", f.can_id & CAN_EFF_MASK);
  } else {
    std::snprintf(buf, sizeof buf, " %03X#", f.can_id & CAN_SFF_MASK);
  }
  s += buf;
  if (f.can_id & CAN_RTR_FLAG) return s + "R";
  for (int i = 0; i < f.len && i < 8; ++i) {
    std::snprintf(buf, sizeof buf, "%02X", f.data[i]);
    s += buf;
  }
  return s;
}

std::expected<LogLine, std::string> ParseLogLine(std::string_view line) {
  LogLine out;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  if (line.size() < 4 || line[0] != '(') return std::unexpected("expected '(SECONDS.MICROS) IFACE ID#DATA'");
  const size_t close = line.find(')');
  if (close == std::string_view::npos) return std::unexpected("missing ')' after the timestamp");
  const std::string ts(line.substr(1, close - 1));
  char* end = nullptr;
  out.t_s = std::strtod(ts.c_str(), &end);
  if (end == ts.c_str() || *end != '\0' || !std::isfinite(out.t_s)) return std::unexpected("bad timestamp '" + ts + "'");
  // candump writes 10 digits of seconds (%010lld); FormatLogLine converts the seconds to an integer
  if (!(out.t_s >= 0 && out.t_s < kMaxLogTimeS))
    return std::unexpected("timestamp '" + ts + "' outside 0 .. 9999999999.999999 s");
  size_t p = close + 1;
  while (p < line.size() && line[p] == ' ') ++p;
  const size_t sp = line.find(' ', p);
  if (sp == std::string_view::npos) return std::unexpected("missing the frame after the interface name");
  out.interface = std::string(line.substr(p, sp - p));
  std::string_view fr = line.substr(sp + 1);
  const size_t hash = fr.find('#');
  if (hash == std::string_view::npos) return std::unexpected("missing '#' in the frame");
  const std::string_view id = fr.substr(0, hash);
  uint32_t v = 0;
  if (id.empty() || std::from_chars(id.data(), id.data() + id.size(), v, 16).ptr != id.data() + id.size()) {
    return std::unexpected("bad CAN id '" + std::string(id) + "'");
  }
  if (id.size() == 8) {
    if (v > CAN_EFF_MASK) return std::unexpected("extended id out of range");
    out.frame.can_id = v | CAN_EFF_FLAG;
  } else if (id.size() == 3) {
    if (v > CAN_SFF_MASK) return std::unexpected("standard id out of range");
    out.frame.can_id = v;
  } else {
    return std::unexpected("a CAN id has 3 (standard) or 8 (extended) hex digits, got '" + std::string(id) + "'");
  }
  std::string_view data = fr.substr(hash + 1);
  if (data == "R") {
    out.frame.can_id |= CAN_RTR_FLAG;
    return out;
  }
  if (data.size() % 2 != 0 || data.size() > 16) return std::unexpected("data must be 0-8 bytes of hex pairs");
  out.frame.len = static_cast<uint8_t>(data.size() / 2);
  for (size_t i = 0; i < data.size(); i += 2) {
    const int hi = Hex(data[i]), lo = Hex(data[i + 1]);
    if (hi < 0 || lo < 0) return std::unexpected("bad hex in the data");
    out.frame.data[i / 2] = static_cast<uint8_t>(hi * 16 + lo);
  }
  return out;
}

}  // namespace shipsim::io

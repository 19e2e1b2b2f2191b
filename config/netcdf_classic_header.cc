#include "config/netcdf_classic_header.h"

#include <netcdf.h>

#include <cstdint>

#include <fmt/format.h>

namespace shipsim::config {

std::optional<std::string> CheckNetcdfClassicHeader(const std::vector<unsigned char>& b) {
  if (b.size() < 4 || b[0] != 'C' || b[1] != 'D' || b[2] != 'F') return std::nullopt;  // not classic
  const int version = b[3];
  if (version != 1 && version != 2 && version != 5)
    return fmt::format("classic NetCDF version byte {} (expected 1, 2 or 5)", version);
  const bool wide = version == 5;  // CDF-5: 64-bit counts and sizes
  size_t p = 4;
  std::string bad;
  auto fail = [&](std::string what) {
    if (bad.empty()) bad = fmt::format("{} at byte {}", what, p);
    return false;
  };
  auto uint = [&](int bytes, uint64_t& v) {
    if (b.size() - p < static_cast<size_t>(bytes)) return fail("the header ends early");
    v = 0;
    for (int i = 0; i < bytes; ++i) v = (v << 8) | b[p++];
    return true;
  };
  auto count = [&](uint64_t& v) { return uint(wide ? 8 : 4, v); };
  auto skip = [&](uint64_t n, const char* what) {
    if (n > b.size() - p) return fail(fmt::format("{} of {} bytes runs past the header", what, n));
    p += static_cast<size_t>(n);
    return true;
  };
  auto name = [&](const char* what) {
    uint64_t n = 0;
    if (!count(n)) return false;
    if (n > NC_MAX_NAME) return fail(fmt::format("a {} name of {} bytes (NetCDF allows {})", what, n, NC_MAX_NAME));
    return skip((n + 3) / 4 * 4, "a name");
  };
  // a list's tag and count; each element takes at least 8 bytes, so a count beyond what is left is corrupt
  auto list = [&](uint64_t tag_expected, const char* what, uint64_t& n) {
    uint64_t tag = 0;
    if (!uint(4, tag) || !count(n)) return false;
    if (tag == 0 && n == 0) return true;  // ABSENT
    if (tag != tag_expected) return fail(fmt::format("the {} list's tag {} (expected {} or absent)", what, tag, tag_expected));
    if (n > (b.size() - p) / 8) return fail(fmt::format("{} {}s in a header of {} bytes", n, what, b.size()));
    return true;
  };
  auto attributes = [&]() {
    uint64_t n = 0;
    if (!list(0x0C, "attribute", n)) return false;
    for (uint64_t i = 0; i < n; ++i) {
      uint64_t type = 0, len = 0;
      if (!name("attribute") || !uint(4, type) || !count(len)) return false;
      static constexpr int kSize[] = {0, 1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8};
      if (type < 1 || type > (wide ? 11u : 6u)) return fail(fmt::format("an attribute of type {}", type));
      const uint64_t size = static_cast<uint64_t>(kSize[type]);
      if (len > (b.size() - p) / size) return fail(fmt::format("an attribute of {} values runs past the header", len));
      if (!skip((len * size + 3) / 4 * 4, "an attribute's values")) return false;
    }
    return true;
  };
  uint64_t numrecs = 0, n = 0;
  if (!count(numrecs) || !list(0x0A, "dimension", n)) return bad;
  for (uint64_t i = 0; i < n; ++i) {
    uint64_t len = 0;
    if (!name("dimension") || !count(len)) return bad;
  }
  if (!attributes() || !list(0x0B, "variable", n)) return bad;
  for (uint64_t i = 0; i < n; ++i) {
    uint64_t rank = 0, type = 0, vsize = 0, begin = 0;
    if (!name("variable") || !count(rank)) return bad;
    if (rank > NC_MAX_VAR_DIMS) {
      fail(fmt::format("a variable of rank {} (NetCDF allows {})", rank, NC_MAX_VAR_DIMS));
      return bad;
    }
    if (!skip(rank * (wide ? 8 : 4), "a variable's dimension ids") || !attributes() || !uint(4, type) ||
        !count(vsize) || !uint(version == 1 ? 4 : 8, begin))
      return bad;
  }
  return std::nullopt;
}

}  // namespace shipsim::config

// ShipX .mgf reader (hull_offsets.h).
#include "config/hull_offsets.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace shipsim::config {

namespace {

std::vector<std::string_view> Tokens(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    const size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

std::optional<double> ParseDouble(std::string_view t) {
  if (t.starts_with('+')) t.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> ParseInt(std::string_view t) {
  if (t.starts_with('+')) t.remove_prefix(1);
  int v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return v;
}

// The file's lines with a cursor that skips blank ones; every error names a line.
class Reader {
 public:
  Reader(std::string file, std::vector<std::string> lines) : file_(std::move(file)), lines_(std::move(lines)) {}

  void Error(int line, std::string key, std::string message) {
    diags_.push_back(Diagnostic{file_, line, std::move(key), std::move(message)});
  }
  Diagnostics& diags() { return diags_; }

  // The tokens of the next non-blank line, exactly `n` of them, or an error naming `what`; nullopt stops reading.
  std::optional<std::vector<std::string_view>> Next(size_t n, const std::string& key, std::string_view what) {
    while (next_ < lines_.size() && Tokens(lines_[next_]).empty()) ++next_;
    if (next_ >= lines_.size()) {
      Error(static_cast<int>(lines_.size()), key, fmt::format("the file ends here; expected {}", what));
      return std::nullopt;
    }
    line_ = static_cast<int>(next_) + 1;
    auto t = Tokens(lines_[next_++]);
    if (t.size() != n) {
      Error(line_, key, fmt::format("expected {}, got '{}'", what, lines_[next_ - 1]));
      return std::nullopt;
    }
    return t;
  }
  std::optional<double> Number(const std::string& key, std::string_view what) {
    const auto t = Next(1, key, what);
    if (!t) return std::nullopt;
    const auto v = ParseDouble((*t)[0]);
    if (!v) Error(line_, key, fmt::format("expected {}, got '{}'", what, (*t)[0]));
    return v;
  }
  std::optional<int> Integer(const std::string& key, std::string_view what) {
    const auto t = Next(1, key, what);
    if (!t) return std::nullopt;
    const auto v = ParseInt((*t)[0]);
    if (!v) Error(line_, key, fmt::format("expected {}, got '{}'", what, (*t)[0]));
    return v;
  }
  int line() const { return line_; }
  // Only blank lines left.
  bool AtEnd() {
    while (next_ < lines_.size() && Tokens(lines_[next_]).empty()) ++next_;
    return next_ >= lines_.size();
  }

 private:
  std::string file_;
  std::vector<std::string> lines_;
  size_t next_ = 1;  // line 1 is the name
  int line_ = 0;
  Diagnostics diags_;
};

std::expected<panel::HullOffsets, Diagnostics> Load(const std::string& path) {
  namespace fs = std::filesystem;
  auto fail = [&](std::string message) {
    return std::unexpected(Diagnostics{Diagnostic{path, 0, "", std::move(message)}});
  };
  std::error_code ec;
  if (!fs::exists(path, ec)) return fail("cannot open hull offsets file: no such file");
  if (fs::is_directory(path, ec)) return fail("cannot read hull offsets file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("cannot open hull offsets file for reading");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(std::move(l));
  }
  if (lines.empty() || Tokens(lines[0]).empty()) {
    return fail("not a ShipX .mgf file: the first line must hold the ship's name");
  }
  panel::HullOffsets h;
  h.name = std::string(lines[0].substr(lines[0].find_first_not_of(" \t")));
  while (!h.name.empty() && (h.name.back() == ' ' || h.name.back() == '\t')) h.name.pop_back();
  Reader r(path, std::move(lines));
  const auto lpp = r.Number("lpp", "Lpp (a number in m)");
  if (!lpp) return std::unexpected(std::move(r.diags()));
  if (!(*lpp > 0)) r.Error(r.line(), "lpp", fmt::format("Lpp must be > 0 m, got {}", *lpp));
  h.lpp_m = *lpp;
  // Sections up to the end of the file. There is no count line: the IDs count down to 1, so the first ID is the
  // number of sections, which tells a file cut between two sections from a complete one.
  int last_line = r.line();
  while (!r.AtEnd()) {
    const std::string nth = fmt::format("section #{}", h.sections.size() + 1);
    const auto id = r.Integer(nth, fmt::format("the ID of {} (a whole number)", nth));
    if (!id) return std::unexpected(std::move(r.diags()));
    const std::string key = fmt::format("section {}", *id);
    panel::HullOffsets::Section sec;
    sec.id = *id;
    const auto x = r.Number(key, "the section's x (a number in m from Lpp/2, + aft)");
    if (!x) return std::unexpected(std::move(r.diags()));
    sec.x_m = -*x;  // file: + aft; mesh: + forward
    for (const auto& other : h.sections) {
      if (other.x_m == sec.x_m) r.Error(r.line(), key, fmt::format("x = {} m repeats section {}", *x, other.id));
    }
    const auto n = r.Integer(key, "the section's number of points (a whole number)");
    if (!n) return std::unexpected(std::move(r.diags()));
    if (*n < 2) {
      r.Error(r.line(), key, fmt::format("needs at least 2 points, got {}", *n));
      return std::unexpected(std::move(r.diags()));
    }
    for (int k = 0; k < *n; ++k) {
      const std::string what =
          fmt::format("point {} of {}: two numbers 'y z' (half-breadth, height above base, m)", k + 1, *n);
      const auto t = r.Next(2, key, what);
      if (!t) return std::unexpected(std::move(r.diags()));
      const auto y = ParseDouble((*t)[0]), z = ParseDouble((*t)[1]);
      if (!y || !z) {
        r.Error(r.line(), key, fmt::format("expected {}, got '{} {}'", what, (*t)[0], (*t)[1]));
        return std::unexpected(std::move(r.diags()));
      }
      if (*y < 0) r.Error(r.line(), key, fmt::format("point {}: half-breadth must be >= 0 m, got {}", k + 1, *y));
      sec.points.emplace_back(*y, *z);
    }
    h.sections.push_back(std::move(sec));
    last_line = r.line();
  }
  const int count = static_cast<int>(h.sections.size());
  if (count < 2) {
    r.Error(last_line, "", fmt::format("needs at least 2 sections, found {}", count));
    return std::unexpected(std::move(r.diags()));
  }
  const int first = h.sections.front().id;
  for (int i = 0; i < count; ++i) {
    if (h.sections[i].id != first - i) {
      r.Error(0, fmt::format("section {}", h.sections[i].id),
              fmt::format("section IDs must count down by one from the first ({}) to 1; section #{} has ID {}", first,
                          i + 1, h.sections[i].id));
      return std::unexpected(std::move(r.diags()));
    }
  }
  if (h.sections.back().id != 1) {
    r.Error(last_line, "",
            fmt::format("the file ends after section {}: the IDs count down to 1 from the number of sections ({}), "
                        "so {} sections are missing",
                        h.sections.back().id, first, h.sections.back().id - 1));
  }
  if (!r.diags().empty()) return std::unexpected(std::move(r.diags()));
  return h;
}

}  // namespace

std::expected<panel::HullOffsets, Diagnostics> LoadShipxMgf(const std::string& path) {
  try {
    return Load(path);
  } catch (const std::exception& e) {
    return std::unexpected(Diagnostics{Diagnostic{path, 0, "", std::string("internal error: ") + e.what()}});
  }
}

}  // namespace shipsim::config

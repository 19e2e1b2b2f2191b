// Strict YAML loader for ship and scenario files. See config.h for the contract and docs/config.md for the format.
//
// Structure: a Reporter collects the diagnostics of one file; a Section wraps one YAML map, hands out its entries
// by key (remembering which keys were asked for, so that the rest can be reported as unknown) and reads typed
// values from them. Every reader reports its own errors and returns nullopt / false on failure; the caller only
// builds a result when the file's Reporter holds no error.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/config.h"
#include "config/hull_offsets.h"

namespace shipsim::config {

std::string Format(const Diagnostic& d) {
  if (d.key.empty()) return fmt::format("{}:{}: {}", d.file, d.line, d.message);
  return fmt::format("{}:{}: {}: {}", d.file, d.line, d.key, d.message);
}

namespace {

namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180.0;

// ---- units -----------------------------------------------------------------------------------------------------

enum class Dim {
  kLength,
  kMass,
  kVolume,
  kArea,
  kDensity,
  kAcceleration,
  kTime,
  kAngle,
  kAngularRate,
  kSpeed,
  kRotationRate,
  kInertia,
  kFrequency,
};

struct Unit {
  std::string_view name;
  double to_si;
};

struct DimInfo {
  Dim dim;
  std::string_view noun;     // "length"
  std::string_view example;  // "175 m"
  std::vector<Unit> units;   // the first spelling of each unit is the one listed in messages
  std::vector<std::string_view> listed;
};

const std::vector<DimInfo>& Dims() {
  static const std::vector<DimInfo> dims = {
      {Dim::kLength,
       "length",
       "175 m",
       {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"km", 1000.0}},
       {"m", "cm", "mm", "km"}},
      {Dim::kMass, "mass", "24610 t", {{"kg", 1.0}, {"t", 1000.0}}, {"kg", "t"}},
      {Dim::kVolume, "volume", "24009 m^3", {{"m^3", 1.0}}, {"m^3"}},
      {Dim::kArea, "area", "32.5 m^2", {{"m^2", 1.0}}, {"m^2"}},
      {Dim::kDensity, "density", "1025 kg/m^3", {{"kg/m^3", 1.0}}, {"kg/m^3"}},
      {Dim::kAcceleration, "acceleration", "9.81 m/s^2", {{"m/s^2", 1.0}}, {"m/s^2"}},
      {Dim::kTime, "time", "18.8 s", {{"s", 1.0}, {"min", 60.0}, {"h", 3600.0}}, {"s", "min", "h"}},
      {Dim::kAngle, "angle", "35 deg", {{"deg", kDeg}, {"rad", 1.0}}, {"deg", "rad"}},
      {Dim::kAngularRate, "angular rate", "2.32 deg/s", {{"deg/s", kDeg}, {"rad/s", 1.0}}, {"deg/s", "rad/s"}},
      {Dim::kSpeed, "speed", "15 kn", {{"m/s", 1.0}, {"kn", 1852.0 / 3600.0}}, {"m/s", "kn"}},
      {Dim::kRotationRate, "propeller rate", "160 rpm", {{"rps", 1.0}, {"rpm", 1.0 / 60.0}}, {"rps", "rpm"}},
      {Dim::kInertia,
       "moment of inertia",
       "3.3e8 kg*m^2",
       {{"kg*m^2", 1.0}, {"kg m^2", 1.0}, {"t*m^2", 1000.0}, {"t m^2", 1000.0}},
       {"kg*m^2", "t*m^2"}},
      {Dim::kFrequency, "frequency", "100 Hz", {{"Hz", 1.0}, {"kHz", 1000.0}}, {"Hz", "kHz"}},
  };
  return dims;
}

const DimInfo& Info(Dim dim) {
  for (const auto& d : Dims()) {
    if (d.dim == dim) return d;
  }
  return Dims().front();  // unreachable: every Dim is in the table
}

std::string Article(std::string_view noun) {
  const bool vowel = !noun.empty() && std::string_view("aeiou").find(noun.front()) != std::string_view::npos;
  return fmt::format("{} {}", vowel ? "an" : "a", noun);
}

// "a length such as '175 m'"
std::string Expected(Dim dim) {
  const auto& d = Info(dim);
  return fmt::format("{} such as '{}'", Article(d.noun), d.example);
}

std::string UnitList(Dim dim) { return fmt::format("{}", fmt::join(Info(dim).listed, ", ")); }

// Collapses runs of blanks to one space, so that "kg  m^2" and "kg m^2" are the same unit.
std::string NormalizeUnit(std::string_view s) {
  std::string out;
  bool blank = false;
  for (char c : s) {
    if (c == ' ' || c == '\t') {
      blank = true;
      continue;
    }
    if (blank && !out.empty()) out += ' ';
    blank = false;
    out += c;
  }
  return out;
}

const Unit* FindUnit(Dim dim, std::string_view name) {
  for (const auto& u : Info(dim).units) {
    if (u.name == name) return &u;
  }
  return nullptr;
}

const DimInfo* DimOfUnit(std::string_view name) {
  for (const auto& d : Dims()) {
    if (FindUnit(d.dim, name) != nullptr) return &d;
  }
  return nullptr;
}

// ---- scalar parsing --------------------------------------------------------------------------------------------

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string Lower(std::string_view s) {
  std::string out(s);
  std::ranges::transform(out, out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

struct LeadingNumber {
  double value = 0;
  std::string_view rest;  // trimmed text after the number (the unit, if any)
};

// Parses the number at the start of `text` (decimal or YAML's .inf/.nan spellings); nullopt if there is none.
std::optional<LeadingNumber> ParseLeadingNumber(std::string_view text) {
  std::string_view s = Trim(text);
  const size_t token_end = std::min(s.find_first_of(" \t"), s.size());
  const std::string token = Lower(s.substr(0, token_end));
  if (token == ".inf" || token == "+.inf" || token == "-.inf" || token == ".nan") {
    const double v = token == ".nan" ? std::numeric_limits<double>::quiet_NaN() : (token[0] == '-' ? -kInf : kInf);
    return LeadingNumber{v, Trim(s.substr(token_end))};
  }
  if (s.starts_with('+')) s.remove_prefix(1);
  if (s.empty() || s.front() == '+' || (s.front() == '-' && s.size() > 1 && s[1] == '+')) return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) {
    v = s.front() == '-' ? -kInf : kInf;  // beyond double range: reported as not finite
  } else if (ec != std::errc()) {
    return std::nullopt;
  }
  return LeadingNumber{v, Trim(std::string_view(end, s.data() + s.size()))};
}

// Levenshtein distance, for "did you mean" hints.
size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// ---- diagnostics -----------------------------------------------------------------------------------------------

int LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::string KindOf(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return fmt::format("'{}'", node.Scalar());
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "an undefined node";
  }
}

class Reporter {
 public:
  explicit Reporter(std::string file) : file_(std::move(file)) {}
  void Error(int line, std::string key, std::string message) {
    diags_.push_back(Diagnostic{file_, line, std::move(key), std::move(message)});
  }
  void Append(const Diagnostics& more) { diags_.insert(diags_.end(), more.begin(), more.end()); }
  bool ok() const { return diags_.empty(); }
  size_t count() const { return diags_.size(); }
  const std::string& file() const { return file_; }
  // The diagnostics in line order: this file's first, then those of files it refers to (in their own order).
  Diagnostics Take() {
    std::ranges::stable_sort(diags_, [this](const Diagnostic& a, const Diagnostic& b) {
      const bool a_own = a.file == file_, b_own = b.file == file_;
      if (a_own != b_own) return a_own;
      return a_own && a.line < b.line;
    });
    return std::move(diags_);
  }

 private:
  std::string file_;
  Diagnostics diags_;
};

// One `key: value` of a map, with the line of its key and its dotted path.
struct Entry {
  std::string key;
  int line = 0;
  YAML::Node value;
  std::string path;
};

std::string JoinPath(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

// Bounds of a value, checked in SI units; `text` is the message ("must be > 0").
struct Bound {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;
  std::string_view text;

  bool Ok(double x) const {
    const double tol = 1e-12;  // 90 deg converted to rad is not exactly pi/2
    if (lo_open ? !(x > lo) : !(x >= lo - tol * std::abs(lo))) return false;
    if (hi_open ? !(x < hi) : !(x <= hi + tol * std::abs(hi))) return false;
    return true;
  }
};

constexpr Bound kAny{};
constexpr Bound kPositive{0, kInf, true, false, "must be > 0"};
constexpr Bound kNonNegative{0, kInf, false, false, "must be >= 0"};
constexpr Bound kFraction{0, 1, false, true, "must be in [0, 1)"};
constexpr Bound kPosition{-1, 1, false, false, "must be in [-1, 1] (a position as a fraction of lpp)"};
constexpr Bound kRudderLimit{0, 90 * kDeg, true, false, "must be in (0, 90] deg"};
constexpr Bound kHeadingChange{0, 180 * kDeg, true, true, "must be in (0, 180) deg"};
constexpr Bound kLoopRate{0, 10e3, true, false, "must be > 0 and <= 10 kHz"};
constexpr Bound kTickCount{1, kInf, false, false, "must be >= 1"};
constexpr Bound kCanAddress{0, 251, false, false,
                            "must be in [0, 251] (252-253 are reserved, 254 is the null and 255 the global address)"};
constexpr Bound kCanInstance{0, 252, false, false,
                             "must be in [0, 252] (253-255 are the reserved, error and not-available values)"};
constexpr Bound kManufacturerCode{0, 2047, false, false, "must be in [0, 2047] (an 11-bit code)"};
constexpr Bound kIndustryCode{0, 7, false, false, "must be in [0, 7] (a 3-bit code)"};
constexpr Bound kLatitude{-90 * kDeg, 90 * kDeg, false, false, "must be in [-90, 90] deg"};
constexpr Bound kLongitude{-180 * kDeg, 180 * kDeg, false, false, "must be in [-180, 180] deg"};
constexpr Bound kOutputInterval{0.01, 60, false, false, "must be 0 s (output off) or in [0.01 s, 60 s]"};

// A per-value source map `{value: X, source: "..."}` -> the entry of X; any other node is returned unchanged.
std::optional<Entry> Unwrap(Reporter& rep, const Entry& e) {
  if (!e.value.IsMap()) return e;
  std::optional<Entry> value;
  bool has_source = false;
  for (auto it = e.value.begin(); it != e.value.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
    const int line = LineOf(it->first);
    if (key == "value") {
      value = Entry{e.key, line, it->second, e.path};
    } else if (key == "source") {
      has_source = true;
      if (!it->second.IsScalar() || Trim(it->second.Scalar()).empty()) {
        rep.Error(line, e.path + ".source", "a per-value source must be a non-empty string");
        return std::nullopt;
      }
    } else {
      rep.Error(line, JoinPath(e.path, key),
                fmt::format("unknown key '{}' in a per-value source map; expected only 'value' and 'source'", key));
      return std::nullopt;
    }
  }
  if (!value) {
    rep.Error(e.line, e.path + ".value", "a map as value must be a per-value source map {value: X, source: \"...\"}");
    return std::nullopt;
  }
  if (!has_source) {
    rep.Error(e.line, e.path + ".source", "a per-value map {value: X, source: \"...\"} needs a non-empty source");
    return std::nullopt;
  }
  if (value->value.IsMap()) {
    rep.Error(value->line, e.path, "the value of a per-value source map must not be a map");
    return std::nullopt;
  }
  return value;
}

bool CheckBound(Reporter& rep, const Entry& e, double si, const Bound& b) {
  if (b.Ok(si)) return true;
  rep.Error(e.line, e.path, fmt::format("{} (got '{}')", b.text, e.value.Scalar()));
  return false;
}

std::optional<double> ReadQuantity(Reporter& rep, const Entry& raw, Dim dim, const Bound& bound) {
  const auto e = Unwrap(rep, raw);
  if (!e) return std::nullopt;
  if (e->value.IsNull()) {
    rep.Error(e->line, e->path, fmt::format("missing value, expected {}", Expected(dim)));
    return std::nullopt;
  }
  if (!e->value.IsScalar()) {
    rep.Error(e->line, e->path, fmt::format("expected {}, got {}", Expected(dim), KindOf(e->value)));
    return std::nullopt;
  }
  const std::string& text = e->value.Scalar();
  const auto num = ParseLeadingNumber(text);
  if (!num) {
    rep.Error(e->line, e->path, fmt::format("'{}' is not a quantity, expected {}", text, Expected(dim)));
    return std::nullopt;
  }
  if (num->rest.empty()) {
    rep.Error(e->line, e->path, fmt::format("missing unit, expected {}", Expected(dim)));
    return std::nullopt;
  }
  const std::string unit_name = NormalizeUnit(num->rest);
  const Unit* unit = FindUnit(dim, unit_name);
  if (unit == nullptr) {
    const DimInfo* other = DimOfUnit(unit_name);
    if (other != nullptr) {
      rep.Error(e->line, e->path,
                fmt::format("'{}' is {} unit, expected {}; accepted units: {}", unit_name, Article(other->noun),
                            Expected(dim), UnitList(dim)));
    } else {
      rep.Error(
          e->line, e->path,
          fmt::format("unknown unit '{}', expected {}; accepted units: {}", unit_name, Expected(dim), UnitList(dim)));
    }
    return std::nullopt;
  }
  if (!std::isfinite(num->value)) {
    rep.Error(e->line, e->path, fmt::format("must be a finite number (got '{}')", text));
    return std::nullopt;
  }
  const double si = num->value * unit->to_si;
  if (!CheckBound(rep, *e, si, bound)) return std::nullopt;
  return si;
}

bool IsQuoted(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "!"; }

std::optional<double> ReadNumberNode(Reporter& rep, const Entry& raw, const Bound& bound) {
  const auto e = Unwrap(rep, raw);
  if (!e) return std::nullopt;
  if (e->value.IsNull()) {
    rep.Error(e->line, e->path, "missing value, expected a plain number");
    return std::nullopt;
  }
  if (!e->value.IsScalar()) {
    rep.Error(e->line, e->path, fmt::format("expected a plain number, got {}", KindOf(e->value)));
    return std::nullopt;
  }
  const std::string& text = e->value.Scalar();
  if (IsQuoted(e->value)) {
    rep.Error(e->line, e->path, fmt::format("expected a plain number, got the quoted string \"{}\"", text));
    return std::nullopt;
  }
  const auto num = ParseLeadingNumber(text);
  if (!num) {
    rep.Error(e->line, e->path, fmt::format("expected a plain number, got '{}'", text));
    return std::nullopt;
  }
  if (!num->rest.empty()) {
    const std::string unit_name = NormalizeUnit(num->rest);
    if (DimOfUnit(unit_name) != nullptr) {
      rep.Error(e->line, e->path,
                fmt::format("dimensionless coefficient: expected a plain number without unit, got '{}'", text));
    } else {
      rep.Error(e->line, e->path, fmt::format("expected a plain number, got '{}'", text));
    }
    return std::nullopt;
  }
  if (!std::isfinite(num->value)) {
    rep.Error(e->line, e->path, fmt::format("must be a finite number (got '{}')", text));
    return std::nullopt;
  }
  if (!CheckBound(rep, *e, num->value, bound)) return std::nullopt;
  return num->value;
}

// A plain whole number (a count such as a number of ticks): a plain number without fraction that fits an int.
std::optional<int> ReadIntegerNode(Reporter& rep, const Entry& raw, const Bound& bound) {
  const auto e = Unwrap(rep, raw);
  if (!e) return std::nullopt;
  const auto v = ReadNumberNode(rep, *e, kAny);
  if (!v) return std::nullopt;
  if (std::trunc(*v) != *v) {
    rep.Error(e->line, e->path, fmt::format("expected a whole number, got '{}'", e->value.Scalar()));
    return std::nullopt;
  }
  if (!CheckBound(rep, *e, *v, bound)) return std::nullopt;
  if (std::abs(*v) > std::numeric_limits<int>::max()) {
    rep.Error(e->line, e->path,
              fmt::format("must be at most {} in magnitude (got '{}')", std::numeric_limits<int>::max(),
                          e->value.Scalar()));
    return std::nullopt;
  }
  return static_cast<int>(*v);
}

// A whole number as ReadIntegerNode, or in YAML hex (`0x40`), as CAN addresses and codes are often written.
std::optional<int> ReadCodeNode(Reporter& rep, const Entry& raw, const Bound& bound) {
  const auto e = Unwrap(rep, raw);
  if (!e) return std::nullopt;
  const std::string_view text = e->value.IsScalar() && !IsQuoted(e->value) ? Trim(e->value.Scalar()) : "";
  if (!text.starts_with("0x")) return ReadIntegerNode(rep, *e, bound);
  const std::string_view digits = text.substr(2);
  unsigned long long v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v, 16);
  if (digits.empty() || end != digits.data() + digits.size() ||
      (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    rep.Error(e->line, e->path,
              fmt::format("expected a whole number, decimal or hex such as 0x40, got '{}'", e->value.Scalar()));
    return std::nullopt;
  }
  const double d = ec == std::errc::result_out_of_range ? kInf : static_cast<double>(v);
  if (!CheckBound(rep, *e, d, bound)) return std::nullopt;
  if (d > std::numeric_limits<int>::max()) {
    rep.Error(e->line, e->path,
              fmt::format("must be at most {} (got '{}')", std::numeric_limits<int>::max(), e->value.Scalar()));
    return std::nullopt;
  }
  return static_cast<int>(v);
}

// A sequence of exactly `n` plain numbers; `shape` names them in messages ("[k0, k1, k2]").
std::optional<std::vector<double>> ReadNumberList(Reporter& rep, const Entry& raw, size_t n, std::string_view shape) {
  const auto e = Unwrap(rep, raw);
  if (!e) return std::nullopt;
  if (!e->value.IsSequence()) {
    rep.Error(e->line, e->path,
              fmt::format("expected a sequence of {} plain numbers {}, got {}", n, shape, KindOf(e->value)));
    return std::nullopt;
  }
  if (e->value.size() != n) {
    rep.Error(e->line, e->path, fmt::format("expected exactly {} numbers {}, got {}", n, shape, e->value.size()));
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (size_t i = 0; i < n; ++i) {
    const YAML::Node item = e->value[i];
    const int line = LineOf(item) > 0 ? LineOf(item) : e->line;
    const auto v = ReadNumberNode(rep, Entry{e->key, line, item, fmt::format("{}[{}]", e->path, i)}, kAny);
    ok = ok && v.has_value();
    out.push_back(v.value_or(0));
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::string> ReadStringNode(Reporter& rep, const Entry& e) {
  if (e.value.IsNull()) {
    rep.Error(e.line, e.path, "missing value, expected a non-empty string");
    return std::nullopt;
  }
  if (!e.value.IsScalar()) {
    rep.Error(e.line, e.path, fmt::format("expected a string, got {}", KindOf(e.value)));
    return std::nullopt;
  }
  if (Trim(e.value.Scalar()).empty()) {
    rep.Error(e.line, e.path, "must be a non-empty string");
    return std::nullopt;
  }
  return e.value.Scalar();
}

std::optional<size_t> ReadEnumNode(Reporter& rep, const Entry& e, std::span<const std::string_view> choices) {
  const std::string listed = fmt::format("{}", fmt::join(choices, ", "));
  if (!e.value.IsScalar()) {
    rep.Error(e.line, e.path, fmt::format("expected one of: {}; got {}", listed, KindOf(e.value)));
    return std::nullopt;
  }
  for (size_t i = 0; i < choices.size(); ++i) {
    if (e.value.Scalar() == choices[i]) return i;
  }
  rep.Error(e.line, e.path, fmt::format("unknown value '{}', expected one of: {}", e.value.Scalar(), listed));
  return std::nullopt;
}

std::optional<bool> ReadBoolNode(Reporter& rep, const Entry& e) {
  if (e.value.IsScalar() && !IsQuoted(e.value)) {
    const std::string& s = e.value.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  rep.Error(e.line, e.path, fmt::format("expected true or false, got {}", KindOf(e.value)));
  return std::nullopt;
}

// One YAML map. Keys are looked up through Find/Require (which records them as known); Finish() reports the
// keys nobody asked for.
class Section {
 public:
  // `node` is the value at `path`, whose key is on `line` (0 for the document root).
  Section(Reporter& rep, const YAML::Node& node, std::string path, int line)
      : rep_(rep), path_(std::move(path)), line_(line) {
    if (!node.IsMap()) {
      const std::string where = path_.empty() ? "the file" : fmt::format("'{}'", path_);
      rep_.Error(line_ > 0 ? line_ : LineOf(node), path_,
                 fmt::format("{} must be a map of keys, got {}", where, KindOf(node)));
      return;
    }
    valid_ = true;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const int key_line = LineOf(it->first);
      if (!it->first.IsScalar()) {
        rep_.Error(key_line, path_, "keys must be plain strings");
        continue;
      }
      const std::string key = it->first.Scalar();
      const bool duplicate = std::ranges::any_of(entries_, [&](const Entry& e) { return e.key == key; });
      if (duplicate) {
        rep_.Error(key_line, JoinPath(path_, key), fmt::format("duplicate key '{}'", key));
        continue;
      }
      entries_.push_back(Entry{key, key_line, it->second, JoinPath(path_, key)});
    }
  }
  Section(Reporter& rep, const Entry& e) : Section(rep, e.value, e.path, e.line) {}

  bool valid() const { return valid_; }
  int line() const { return line_; }
  const std::string& path() const { return path_; }
  Reporter& reporter() { return rep_; }

  bool Has(std::string_view key) const {
    return std::ranges::any_of(entries_, [&](const Entry& e) { return e.key == key; });
  }

  std::optional<Entry> Find(std::string_view key) {
    if (std::ranges::find(known_, key) == known_.end()) known_.emplace_back(key);
    for (const auto& e : entries_) {
      if (e.key == key) return e;
    }
    return std::nullopt;
  }

  // `what` completes the message: "missing required key 'lpp' (a length such as '175 m')".
  std::optional<Entry> Require(std::string_view key, std::string_view what = {}) {
    auto e = Find(key);
    if (!e && valid_) {
      rep_.Error(line_, JoinPath(path_, key),
                 what.empty() ? fmt::format("missing required key '{}'", key)
                              : fmt::format("missing required key '{}' ({})", key, what));
    }
    return e;
  }

  // Typed readers. Each writes *out only on success and returns false if the value is missing or invalid.
  bool Quantity(std::string_view key, Dim dim, double* out, const Bound& b = kAny) {
    const auto e = Require(key, Expected(dim));
    return e && Store(ReadQuantity(rep_, *e, dim, b), out);
  }
  // Optional: true when absent (leaves *out) or valid.
  bool OptionalQuantity(std::string_view key, Dim dim, double* out, const Bound& b = kAny) {
    const auto e = Find(key);
    return !e || Store(ReadQuantity(rep_, *e, dim, b), out);
  }
  bool Number(std::string_view key, double* out, const Bound& b = kAny) {
    const auto e = Require(key, "a plain number");
    return e && Store(ReadNumberNode(rep_, *e, b), out);
  }
  bool OptionalNumber(std::string_view key, double* out, const Bound& b = kAny) {
    const auto e = Find(key);
    return !e || Store(ReadNumberNode(rep_, *e, b), out);
  }
  bool Integer(std::string_view key, int* out, const Bound& b = kAny) {
    const auto e = Require(key, "a whole number");
    return e && StoreInt(ReadIntegerNode(rep_, *e, b), out);
  }
  bool OptionalInteger(std::string_view key, int* out, const Bound& b = kAny) {
    const auto e = Find(key);
    return !e || StoreInt(ReadIntegerNode(rep_, *e, b), out);
  }
  // A whole number that may be written in hex (`0x40`); optional as OptionalInteger.
  bool OptionalCode(std::string_view key, int* out, const Bound& b = kAny) {
    const auto e = Find(key);
    return !e || StoreInt(ReadCodeNode(rep_, *e, b), out);
  }
  bool String(std::string_view key, std::string* out) {
    const auto e = Require(key, "a string");
    if (!e) return false;
    auto v = ReadStringNode(rep_, *e);
    if (!v) return false;
    *out = std::move(*v);
    return true;
  }
  bool Bool(std::string_view key, bool* out) {
    const auto e = Require(key, "true or false");
    if (!e) return false;
    const auto v = ReadBoolNode(rep_, *e);
    if (v) *out = *v;
    return v.has_value();
  }
  std::optional<size_t> Enum(std::string_view key, std::span<const std::string_view> choices) {
    const auto e = Require(key, fmt::format("one of: {}", fmt::join(choices, ", ")));
    if (!e) return std::nullopt;
    return ReadEnumNode(rep_, *e, choices);
  }
  bool NumberList(std::string_view key, size_t n, std::string_view shape, double* out) {
    const auto e = Require(key, fmt::format("a sequence {}", shape));
    if (!e) return false;
    const auto v = ReadNumberList(rep_, *e, n, shape);
    if (!v) return false;
    std::ranges::copy(*v, out);
    return true;
  }
  // The `source:` every coefficient section must carry.
  void RequireSource() {
    const auto e = Require("source", "every coefficient section names where its values come from");
    if (e) ReadStringNode(rep_, *e);
  }

  // Reports the keys no reader asked for.
  void Finish() {
    if (!valid_) return;
    for (const auto& e : entries_) {
      if (std::ranges::find(known_, e.key) != known_.end()) continue;
      std::string hint;
      size_t best = 3;
      for (const auto& k : known_) {
        const size_t d = EditDistance(e.key, k);
        if (d < best && d <= std::max<size_t>(1, k.size() / 3)) {
          best = d;
          hint = fmt::format("did you mean '{}'?", k);
        }
      }
      if (hint.empty()) hint = fmt::format("expected one of: {}", fmt::join(known_, ", "));
      rep_.Error(e.line, e.path, fmt::format("unknown key '{}'; {}", e.key, hint));
    }
  }

 private:
  static bool Store(const std::optional<double>& v, double* out) {
    if (v) *out = *v;
    return v.has_value();
  }
  static bool StoreInt(const std::optional<int>& v, int* out) {
    if (v) *out = *v;
    return v.has_value();
  }

  Reporter& rep_;
  std::string path_;
  int line_ = 0;
  bool valid_ = false;
  std::vector<Entry> entries_;
  std::vector<std::string> known_;
};

// ---- file access -----------------------------------------------------------------------------------------------

std::optional<YAML::Node> ParseFile(Reporter& rep, const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    rep.Error(0, "", "cannot open file: no such file");
    return std::nullopt;
  }
  if (fs::is_directory(path, ec)) {
    rep.Error(0, "", "cannot read file: it is a directory");
    return std::nullopt;
  }
  std::ifstream in(path);
  if (!in) {
    rep.Error(0, "", "cannot open file for reading");
    return std::nullopt;
  }
  try {
    YAML::Node root = YAML::Load(in);
    if (root.IsNull()) {
      rep.Error(0, "", "the file is empty; expected a top-level 'ship:' or 'scenario:' section");
      return std::nullopt;
    }
    return root;
  } catch (const YAML::Exception& e) {
    rep.Error(e.mark.line >= 0 ? e.mark.line + 1 : 0, "", fmt::format("YAML syntax error: {}", e.msg));
  }
  return std::nullopt;
}

bool HasTopKey(const YAML::Node& root, std::string_view key) {
  if (!root.IsMap()) return false;
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  }
  return false;
}

// ---- ship files ------------------------------------------------------------------------------------------------

constexpr std::string_view kModels[] = {"mmg", "son_nomoto"};
constexpr std::string_view kWakeModels[] = {"yasukawa_2015", "son_nomoto_1981"};
constexpr std::string_view kRudderInflowModels[] = {"yasukawa_2015", "son_nomoto_1981"};
constexpr std::string_view kLateralTerms[] = {"v",   "r",   "p",     "phi",     "vvv",   "rrr",
                                              "vvr", "vrr", "vvphi", "vphiphi", "rrphi", "rphiphi"};

void ReadEnvironment(Section& s, Environment* env) {
  s.RequireSource();
  s.Quantity("water_density", Dim::kDensity, &env->rho_kgpm3, kPositive);
  s.Quantity("gravity", Dim::kAcceleration, &env->g_mps2, kPositive);
  s.Finish();
}

// Returns the line of `gm` (0 if it is missing or invalid) for the roll check made once the hull model is known.
int ReadParticulars(Section& s, const Environment& env, bool env_ok, Particulars* p, bool* kg_given,
                    int* section_line) {
  Reporter& rep = s.reporter();
  s.RequireSource();
  const bool lpp = s.Quantity("lpp", Dim::kLength, &p->lpp_m, kPositive);
  const bool breadth = s.Quantity("breadth", Dim::kLength, &p->breadth_m, kPositive);
  const bool draft = s.Quantity("draft", Dim::kLength, &p->draft_m, kPositive);
  const bool disp = s.Quantity("displacement", Dim::kVolume, &p->displacement_m3, kPositive);
  p->mass_kg = 0;
  s.OptionalQuantity("mass", Dim::kMass, &p->mass_kg, kPositive);
  if (!s.Has("mass") && disp && env_ok) p->mass_kg = env.rho_kgpm3 * p->displacement_m3;
  const bool lcg = s.Quantity("lcg", Dim::kLength, &p->x_g_m);
  // KG only enters the roll equation: optional for a 3-DOF model, required with roll (checked by the caller)
  double kg = 0;
  const bool kg_ok = s.OptionalQuantity("kg", Dim::kLength, &kg, kPositive) && s.Has("kg");
  p->z_g_m = kg_ok && draft ? p->draft_m - kg : 0.0;
  *kg_given = s.Has("kg");
  *section_line = s.line();
  const bool gm_ok = s.Quantity("gm", Dim::kLength, &p->gm_m);
  s.Quantity("kxx", Dim::kLength, &p->k_xx_m, kPositive);
  s.Quantity("kzz", Dim::kLength, &p->k_zz_m, kPositive);

  if (lpp && lcg && std::abs(p->x_g_m) > 0.5 * p->lpp_m) {
    const auto e = s.Find("lcg");
    rep.Error(e->line, e->path,
              fmt::format("|lcg| = {:g} m puts G outside the ship (must be <= lpp/2 = {:g} m)", std::abs(p->x_g_m),
                          0.5 * p->lpp_m));
  }
  if (lpp && breadth && draft && disp) {
    const double cb = p->displacement_m3 / (p->lpp_m * p->breadth_m * p->draft_m);
    if (cb > 1.0) {
      const auto e = s.Find("displacement");
      rep.Error(e->line, e->path,
                fmt::format("displacement exceeds lpp * breadth * draft (block coefficient {:.3f} > 1)", cb));
    }
  }
  s.Finish();
  const auto gm = s.Find("gm");
  return gm && gm_ok ? gm->line : 0;
}

void ReadMmg(Reporter& rep, const Entry& entry, MmgHull* h) {
  Section mmg(rep, entry);
  if (!mmg.valid()) return;
  if (const auto e = mmg.Require("added_mass", "section with m_x, m_y, j_z")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Number("m_x", &h->m_x_nd, kNonNegative);
      s.Number("m_y", &h->m_y_nd, kNonNegative);
      s.Number("j_z", &h->j_z_nd, kNonNegative);
      s.Finish();
    }
  }
  if (const auto e = mmg.Require("hull", "section with the hull force derivatives")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Number("r0", &h->r0_nd, kPositive);
      const std::pair<std::string_view, double*> coefs[] = {
          {"x_vv", &h->x_vv},   {"x_vr", &h->x_vr},   {"x_rr", &h->x_rr},   {"x_vvvv", &h->x_vvvv},
          {"y_v", &h->y_v},     {"y_r", &h->y_r},     {"y_vvv", &h->y_vvv}, {"y_vvr", &h->y_vvr},
          {"y_vrr", &h->y_vrr}, {"y_rrr", &h->y_rrr}, {"n_v", &h->n_v},     {"n_r", &h->n_r},
          {"n_vvv", &h->n_vvv}, {"n_vvr", &h->n_vvr}, {"n_vrr", &h->n_vrr}, {"n_rrr", &h->n_rrr},
      };
      for (const auto& [key, out] : coefs) s.Number(key, out);
      s.Finish();
    }
  }
  if (const auto e = mmg.Require("propeller", "section with the propeller data")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Quantity("diameter", Dim::kLength, &h->prop_diameter_m, kPositive);
      s.Number("t_p", &h->t_p, kFraction);
      s.Number("w_p0", &h->w_p0, kFraction);
      s.NumberList("k_t", 3, "[k0, k1, k2]", h->k_t);
      s.Number("x_p", &h->x_p_nd, kPosition);
      if (const auto w = s.Require("wake", "map with model: yasukawa_2015 or son_nomoto_1981")) {
        Section wake(rep, *w);
        if (wake.valid()) {
          // `source` is optional here: the propeller section's source covers the wake.
          if (const auto src = wake.Find("source")) ReadStringNode(rep, *src);
          const auto model = wake.Enum("model", kWakeModels);
          if (model == 0u) {
            h->wake_model = MmgHull::WakeModel::kYasukawa2015;
            wake.Number("c1", &h->wake_c1, kNonNegative);
            wake.Number("c2_pos", &h->wake_c2_pos, kPositive);
            wake.Number("c2_neg", &h->wake_c2_neg, kPositive);
          } else if (model == 1u) {
            h->wake_model = MmgHull::WakeModel::kSonNomoto1981;
            wake.Number("tau", &h->wake_tau);
          }
          if (model) wake.Finish();  // with an unknown model, the other keys cannot be judged
        }
      }
      s.Finish();
    }
  }
  if (const auto e = mmg.Require("rudder", "section with the rudder data")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Quantity("area", Dim::kArea, &h->rudder_area_m2, kPositive);
      s.Quantity("span", Dim::kLength, &h->rudder_span_m, kPositive);
      s.Number("f_alpha", &h->f_alpha, kPositive);
      s.Number("t_r", &h->t_r, kFraction);
      s.Number("a_h", &h->a_h);
      s.Number("x_h", &h->x_h_nd, kPosition);
      s.Number("x_r", &h->x_r_nd, kPosition);
      s.Number("epsilon", &h->epsilon, kPositive);
      s.Number("kappa", &h->kappa, kNonNegative);
      if (const auto inflow = s.Find("inflow_model")) {  // optional; MmgHull's default is yasukawa_2015
        if (const auto m = ReadEnumNode(rep, *inflow, kRudderInflowModels)) {
          h->rudder_inflow =
              *m == 0 ? MmgHull::RudderInflowModel::kYasukawa2015 : MmgHull::RudderInflowModel::kSonNomoto1981;
        }
      }
      s.Number("l_r", &h->l_r_nd);
      s.Number("gamma_r_pos", &h->gamma_r_pos, kNonNegative);
      s.Number("gamma_r_neg", &h->gamma_r_neg, kNonNegative);
      s.Finish();
    }
  }
  h->has_roll = false;
  if (const auto e = mmg.Find("roll")) {
    h->has_roll = true;
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Quantity("j_xx", Dim::kInertia, &h->j_xx_kgm2, kNonNegative);
      s.Number("damping_ratio", &h->roll_damping_ratio, kNonNegative);
      s.Quantity("z_h", Dim::kLength, &h->z_h_m);
      s.Quantity("z_r", Dim::kLength, &h->z_r_m);
      s.Quantity("z_added_mass", Dim::kLength, &h->z_added_mass_m);
      s.Finish();
    }
  }
  mmg.Finish();
}

void ReadSonNomoto(Reporter& rep, const Entry& entry, SonNomotoHull* h) {
  Section sn(rep, entry);
  if (!sn.valid()) return;
  if (const auto e = sn.Require("masses", "section with the prime masses and inertias")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Number("m", &h->m, kPositive);
      s.Number("m_x", &h->m_x, kNonNegative);
      s.Number("m_y", &h->m_y, kNonNegative);
      s.Number("i_x", &h->i_x, kPositive);
      s.Number("i_z", &h->i_z, kPositive);
      s.Number("j_x", &h->j_x, kNonNegative);
      s.Number("j_z", &h->j_z, kNonNegative);
      s.Number("alpha_y", &h->alpha_y);
      s.Number("l_x", &h->l_x);
      s.Number("l_y", &h->l_y);
      s.Finish();
    }
  }
  if (const auto e = sn.Require("surge", "section with the surge derivatives")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Number("x_uu", &h->x_uu);
      s.Number("x_vr", &h->x_vr);
      s.Number("x_rr", &h->x_rr);
      s.Number("x_phiphi", &h->x_phiphi);
      s.Number("x_vv", &h->x_vv);
      s.Finish();
    }
  }
  const std::pair<std::string_view, double*> lateral[] = {{"sway", h->y}, {"roll", h->k}, {"yaw", h->n}};
  for (const auto& [name, out] : lateral) {
    if (const auto e = sn.Require(name, "section with the 12 lateral polynomial terms")) {
      Section s(rep, *e);
      if (!s.valid()) continue;
      s.RequireSource();
      for (size_t i = 0; i < std::size(kLateralTerms); ++i) s.Number(kLateralTerms[i], &out[i]);
      s.Finish();
    }
  }
  if (const auto e = sn.Require("propulsion", "section with the propeller and rudder data")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Number("kappa", &h->kappa, kNonNegative);
      s.Number("epsilon", &h->epsilon, kPositive);
      s.Number("x_r", &h->x_r, kPosition);
      s.Number("w_p", &h->w_p, kFraction);
      s.Number("tau", &h->tau);
      s.Number("x_p", &h->x_p, kPosition);
      s.Number("c_pv", &h->c_pv);
      s.Number("c_pr", &h->c_pr);
      s.Number("gamma", &h->gamma, kNonNegative);
      s.Number("c_rr", &h->c_rr);
      s.Number("c_rrrr", &h->c_rrrr);
      s.Number("c_rrrv", &h->c_rrrv);
      s.Number("c_rx", &h->c_rx);
      s.Number("a_h", &h->a_h);
      s.Number("z_r", &h->z_r);
      s.Number("x_h", &h->x_h, kPosition);
      double k_t[2] = {0, 0};
      if (s.NumberList("k_t", 2, "[k0, k1]", k_t)) {
        h->k_t0 = k_t[0];
        h->k_t1 = k_t[1];
      }
      s.Number("thrust_deduction", &h->thrust_deduction, kFraction);
      s.Quantity("propeller_diameter", Dim::kLength, &h->prop_diameter_m, kPositive);
      s.Quantity("rudder_area", Dim::kArea, &h->rudder_area_m2, kPositive);
      s.Number("rudder_aspect_ratio", &h->rudder_aspect_ratio, kPositive);
      s.Bool("inflow_fix_2022", &h->inflow_fix_2022);
      s.Finish();
    }
  }
  sn.Finish();
}

constexpr std::string_view kHullFormats[] = {"shipx_mgf"};

// `hull_geometry:` (optional): the hull offsets for the panel mesher, a file relative to the ship file. The file is
// read here too, so that check-config reports a broken one (its errors name the offsets file).
void ReadHullGeometry(Reporter& rep, const Entry& entry, std::optional<HullGeometrySpec>* out) {
  Section s(rep, entry);
  if (!s.valid()) return;
  const size_t before = rep.count();
  HullGeometrySpec h;
  if (const auto e = s.Require("source", "where the offsets come from")) {
    if (auto v = ReadStringNode(rep, *e)) h.source = std::move(*v);
  }
  const auto format = s.Enum("format", kHullFormats);
  if (format) h.format = std::string(kHullFormats[*format]);
  std::string file;
  int file_line = entry.line;
  if (s.String("offsets_file", &file)) {
    const auto e = s.Find("offsets_file");
    file_line = e->line;
    fs::path p(file);
    if (p.is_relative()) p = fs::path(rep.file()).parent_path() / p;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      rep.Error(e->line, e->path, fmt::format("no such hull offsets file: {}", p.lexically_normal().string()));
    } else {
      h.offsets_file = fs::absolute(p, ec).lexically_normal().string();
    }
  }
  s.Finish();
  if (rep.count() != before) return;
  if (auto offsets = LoadShipxMgf(h.offsets_file); !offsets) {
    rep.Error(file_line, JoinPath(entry.path, "offsets_file"),
              fmt::format("the hull offsets file {} has errors", h.offsets_file));
    rep.Append(offsets.error());
    return;
  }
  *out = std::move(h);
}

void ReadShipDocument(Reporter& rep, const YAML::Node& root, ShipParams* p,
                      std::optional<HullGeometrySpec>* hull_geometry) {
  Section top(rep, root, "", 0);
  if (!top.valid()) return;
  if (top.Has("scenario") && !top.Has("ship")) {
    rep.Error(0, "", "this is a scenario file (top-level 'scenario:'), not a ship file");
    return;
  }
  std::optional<size_t> model;
  if (const auto e = top.Require("ship", "section with name and model")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.String("name", &p->name);
      model = s.Enum("model", kModels);
      s.Finish();
    }
  }
  bool env_ok = false;
  if (const auto e = top.Require("environment", "section with water_density and gravity")) {
    Section s(rep, *e);
    if (s.valid()) {
      const size_t before = rep.count();
      ReadEnvironment(s, &p->env);
      env_ok = rep.count() == before;
    }
  }
  int gm_line = 0, particulars_line = 0;
  bool kg_given = true;
  if (const auto e = top.Require("particulars", "section with the principal particulars")) {
    Section s(rep, *e);
    if (s.valid()) gm_line = ReadParticulars(s, p->env, env_ok, &p->particulars, &kg_given, &particulars_line);
  }
  const auto mmg = top.Find("mmg");
  const auto sn = top.Find("son_nomoto");
  bool has_roll = false;
  if (model == 0u || (!model && mmg)) {
    if (sn) rep.Error(sn->line, sn->path, "section 'son_nomoto' given, but ship.model is mmg");
    if (!mmg) {
      rep.Error(0, "mmg", "missing required section 'mmg' (ship.model is mmg)");
    } else {
      MmgHull h;
      ReadMmg(rep, *mmg, &h);
      has_roll = h.has_roll;
      p->hull = h;
    }
  }
  if (model == 1u || (!model && sn)) {
    if (mmg && model) rep.Error(mmg->line, mmg->path, "section 'mmg' given, but ship.model is son_nomoto");
    if (!sn) {
      rep.Error(0, "son_nomoto", "missing required section 'son_nomoto' (ship.model is son_nomoto)");
    } else {
      SonNomotoHull h;
      ReadSonNomoto(rep, *sn, &h);
      has_roll = true;
      p->hull = h;
    }
  }
  if (has_roll && !kg_given) {
    rep.Error(particulars_line, "particulars.kg",
              "missing required key 'kg' (height of G above base): the roll model needs it");
  }
  if (has_roll && gm_line > 0 && !(p->particulars.gm_m > 0)) {
    rep.Error(
        gm_line, "particulars.gm",
        fmt::format("must be > 0 when roll is modelled (got {:g} m): the ship would capsize", p->particulars.gm_m));
  }
  if (const auto e = top.Require("steering", "section with max_angle and max_rate")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Quantity("max_angle", Dim::kAngle, &p->steering.max_angle_rad, kRudderLimit);
      s.Quantity("max_rate", Dim::kAngularRate, &p->steering.max_rate_radps, kPositive);
      s.Finish();
    }
  }
  if (const auto e = top.Require("engine", "section with max_rate and time_constant")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.RequireSource();
      s.Quantity("max_rate", Dim::kRotationRate, &p->engine.max_rps, kPositive);
      s.Quantity("time_constant", Dim::kTime, &p->engine.time_constant_s, kNonNegative);
      s.OptionalNumber("inverse_rps_coefficient", &p->engine.inverse_rps_coefficient, kNonNegative);
      s.OptionalQuantity("inverse_rps_threshold", Dim::kRotationRate, &p->engine.inverse_rps_threshold_rps,
                         kNonNegative);
      s.Finish();
    }
  }
  if (const auto e = top.Find("hull_geometry")) ReadHullGeometry(rep, *e, hull_geometry);
  top.Finish();
}

std::expected<ShipParams, Diagnostics> LoadShip(const std::string& path,
                                                std::optional<HullGeometrySpec>* hull_geometry = nullptr) {
  Reporter rep(path);
  ShipParams p;
  std::optional<HullGeometrySpec> hull;
  if (const auto root = ParseFile(rep, path)) ReadShipDocument(rep, *root, &p, &hull);
  if (!rep.ok()) return std::unexpected(rep.Take());
  if (hull_geometry != nullptr) *hull_geometry = std::move(hull);
  return p;
}

// ---- scenario files --------------------------------------------------------------------------------------------

constexpr std::string_view kManeuverTypes[] = {"turning", "zigzag"};
constexpr std::string_view kDirections[] = {"starboard", "port"};
constexpr std::string_view kScriptCommands[] = {"rudder", "telegraph", "waves"};

// {height, period, direction}: `initial.waves` and a script event's `waves`. All three keys are required.
bool ReadWaves(Reporter& rep, const Entry& entry, WaveEnvironment* w) {
  Section s(rep, entry);
  if (!s.valid()) return false;
  const size_t before = rep.count();
  s.Quantity("height", Dim::kLength, &w->height_m, kNonNegative);
  s.Quantity("period", Dim::kTime, &w->period_s, kPositive);
  double dir = 0;
  if (s.Quantity("direction", Dim::kAngle, &dir)) {
    // the direction the waves come from, clockwise from north, in [0, 2 pi)
    constexpr double kTwoPi = 2 * std::numbers::pi;
    dir = std::fmod(dir, kTwoPi);
    if (dir < 0) dir += kTwoPi;
    w->direction_rad = dir < kTwoPi ? dir : 0.0;
  }
  s.Finish();
  return rep.count() == before;
}

// `loop:` (optional): tick rate and the seakeeping worker's period and latency. Settles dt and rate_hz: without
// loop.rate, rate = 1/dt; with loop.rate only, dt = 1/rate; with both, they must agree.
void ReadLoop(Reporter& rep, Section& top, bool dt_given, bool dt_ok, bool duration_ok, Scenario* sc) {
  const auto e = top.Find("loop");
  if (!e) {
    if (dt_ok) sc->loop.rate_hz = 1.0 / sc->dt_s;
    return;
  }
  Section s(rep, *e);
  if (!s.valid()) return;
  double rate = 0;
  const bool rate_given = s.Has("rate");
  const bool rate_ok = s.OptionalQuantity("rate", Dim::kFrequency, &rate, kLoopRate) && rate_given;
  if (!rate_given && dt_ok) sc->loop.rate_hz = 1.0 / sc->dt_s;
  if (rate_ok) {
    const auto r = s.Find("rate");
    if (dt_given) {
      if (dt_ok && !(std::abs(sc->dt_s * rate - 1.0) < 1e-9)) {
        rep.Error(r->line, r->path,
                  fmt::format("loop.rate = {:g} Hz disagrees with scenario.dt = {:g} s (1/dt = {:g} Hz); give one of "
                              "them, or values with dt * rate = 1",
                              rate, sc->dt_s, 1.0 / sc->dt_s));
      }
    } else {
      sc->dt_s = 1.0 / rate;
      if (duration_ok && sc->dt_s > sc->duration_s) {
        rep.Error(r->line, r->path,
                  fmt::format("the time step 1/rate = {:g} s exceeds scenario.duration = {:g} s", sc->dt_s,
                              sc->duration_s));
      }
    }
    sc->loop.rate_hz = rate;
  }
  const bool period_ok = s.OptionalInteger("worker_period", &sc->loop.worker_period_ticks, kTickCount);
  const bool latency_ok = s.OptionalInteger("worker_latency", &sc->loop.worker_latency_ticks, kTickCount);
  if (period_ok && latency_ok && sc->loop.worker_latency_ticks > sc->loop.worker_period_ticks) {
    // one request in flight at a time: its result must be applied before the next request is due
    const auto e = s.Find("worker_latency") ? s.Find("worker_latency") : s.Find("worker_period");
    rep.Error(e->line, e->path,
              fmt::format("worker_latency = {} ticks exceeds worker_period = {} ticks: the result of a request must "
                          "be applied before the next request",
                          sc->loop.worker_latency_ticks, sc->loop.worker_period_ticks));
  }
  s.Finish();
}

// `script:` (optional): a sequence of events {t, and exactly one of rudder, telegraph, waves}, in time order.
void ReadScript(Reporter& rep, const Entry& entry, const Scenario& sc, bool ship_ok, bool duration_ok,
                std::vector<TimedCommand>* script) {
  if (!entry.value.IsSequence()) {
    rep.Error(entry.line, entry.path,
              fmt::format("expected a sequence of timed events such as '- {{t: 10 s, rudder: 10 deg}}', got {}",
                          KindOf(entry.value)));
    return;
  }
  std::optional<double> last_t;  // of the last event with a valid t
  for (size_t i = 0; i < entry.value.size(); ++i) {
    const YAML::Node item = entry.value[i];
    const int item_line = LineOf(item) > 0 ? LineOf(item) : entry.line;
    Section ev(rep, item, fmt::format("{}[{}]", entry.path, i), item_line);
    if (!ev.valid()) continue;
    TimedCommand tc;
    tc.command.source = CommandSource::kScript;
    if (ev.Quantity("t", Dim::kTime, &tc.t_s, kNonNegative)) {
      const auto t = ev.Find("t");
      if (duration_ok && tc.t_s > sc.duration_s * (1 + 1e-12)) {
        rep.Error(t->line, t->path,
                  fmt::format("t = {:g} s is after the end of the run (scenario.duration = {:g} s)", tc.t_s,
                              sc.duration_s));
      } else if (last_t && tc.t_s < *last_t) {
        rep.Error(t->line, t->path,
                  fmt::format("t = {:g} s is before the previous event's t = {:g} s; events must be in time order",
                              tc.t_s, *last_t));
      }
      last_t = std::max(last_t.value_or(tc.t_s), tc.t_s);
    }
    std::vector<Entry> commands;
    for (const auto key : kScriptCommands) {
      if (auto c = ev.Find(key)) commands.push_back(std::move(*c));
    }
    std::ranges::stable_sort(commands, {}, &Entry::line);  // document order (same line: rudder, telegraph, waves)
    if (commands.empty()) {
      rep.Error(ev.line(), ev.path(),
                fmt::format("an event needs exactly one command: {}", fmt::join(kScriptCommands, ", ")));
    } else if (commands.size() > 1) {
      rep.Error(commands[1].line, commands[1].path,
                fmt::format("an event holds exactly one command, got both '{}' and '{}'; give each its own event",
                            commands[0].key, commands[1].key));
    } else if (const Entry& c = commands.front(); c.key == "rudder") {
      tc.command.kind = CommandKind::kRudderOrder;
      if (const auto v = ReadQuantity(rep, c, Dim::kAngle, kAny)) {
        tc.command.value = *v;
        if (ship_ok && std::abs(*v) > sc.ship.steering.max_angle_rad * (1 + 1e-12)) {
          rep.Error(c.line, c.path,
                    fmt::format("|rudder| = {:g} deg exceeds the ship's steering limit max_angle = {:g} deg ({})",
                                std::abs(*v) / kDeg, sc.ship.steering.max_angle_rad / kDeg, sc.ship_file));
        }
      }
    } else if (c.key == "telegraph") {
      tc.command.kind = CommandKind::kRpsOrder;
      if (const auto v = ReadQuantity(rep, c, Dim::kRotationRate, kAny)) {
        tc.command.value = *v;
        if (ship_ok && std::abs(*v) > sc.ship.engine.max_rps * (1 + 1e-12)) {
          rep.Error(c.line, c.path,
                    fmt::format("|telegraph| = {:g} rps exceeds the engine limit max_rate = {:g} rps of {}",
                                std::abs(*v), sc.ship.engine.max_rps, sc.ship_file));
        }
      }
    } else {
      tc.command.kind = CommandKind::kWaves;
      ReadWaves(rep, c, &tc.command.waves);
    }
    ev.Finish();
    script->push_back(tc);
  }
}

constexpr std::string_view kWatchdogPolicies[] = {"hold_last", "midships"};
// `can.rates` keys -> the PGN of their OutputRate in io::CanConfig::outputs.
constexpr std::pair<std::string_view, uint32_t> kCanRates[] = {
    {"rudder", io::kPgnRudder},           {"engine", io::kPgnEngineRapid}, {"heading", io::kPgnVesselHeading},
    {"rate_of_turn", io::kPgnRateOfTurn}, {"attitude", io::kPgnAttitude},  {"position", io::kPgnPositionRapid},
    {"cog_sog", io::kPgnCogSogRapid},     {"speed", io::kPgnSpeed},
};

// `can.accepted_sources`: a non-empty sequence of distinct source addresses, none of them our own `own` (checked
// only when `own_ok`: can.source_address is valid or absent).
void ReadAcceptedSources(Reporter& rep, const Entry& raw, bool own_ok, bool own_given, uint8_t own,
                         std::vector<uint8_t>* out) {
  const auto e = Unwrap(rep, raw);
  if (!e) return;
  if (!e->value.IsSequence()) {
    rep.Error(e->line, e->path,
              fmt::format("expected a sequence of source addresses such as [0x23, 0x24], got {}", KindOf(e->value)));
    return;
  }
  if (e->value.size() == 0) {
    rep.Error(e->line, e->path, "must name at least one source address whose commands are obeyed");
    return;
  }
  std::vector<uint8_t> sources;
  bool ok = true;
  for (size_t i = 0; i < e->value.size(); ++i) {
    const YAML::Node item = e->value[i];
    const Entry it{e->key, LineOf(item) > 0 ? LineOf(item) : e->line, item, fmt::format("{}[{}]", e->path, i)};
    const auto v = ReadCodeNode(rep, it, kCanAddress);
    if (!v) {
      ok = false;
      continue;
    }
    const auto address = static_cast<uint8_t>(*v);
    if (std::ranges::find(sources, address) != sources.end()) {
      rep.Error(it.line, it.path, fmt::format("duplicate source address {} ({:#04x})", address, address));
      ok = false;
      continue;
    }
    if (own_ok && address == own) {
      rep.Error(it.line, it.path,
                fmt::format("{} ({:#04x}) is the simulator's own address (can.source_address{}); a command source "
                            "must be another node",
                            address, address, own_given ? "" : ", by default"));
      ok = false;
    }
    sources.push_back(address);
  }
  if (ok) *out = std::move(sources);
}

// An output interval of `can.rates`: 0 s (off), or a time in [0.01 s, 60 s].
std::optional<double> ReadOutputInterval(Reporter& rep, const Entry& raw) {
  const auto e = Unwrap(rep, raw);
  if (!e) return std::nullopt;
  const auto v = ReadQuantity(rep, *e, Dim::kTime, kAny);
  if (!v) return std::nullopt;
  if (*v == 0) return 0.0;
  if (!CheckBound(rep, *e, *v, kOutputInterval)) return std::nullopt;
  return v;
}

// `can:` (optional): the NMEA 2000 node. Every key is optional and defaults to io::CanConfig's value; the interface
// name is not part of the file (it comes from the command line).
constexpr Bound kDdsDomain{0, 229, false, false,
                           "must be in [0, 229] (Cyclone's security documents cannot name domains above 230)"};
constexpr Bound kPublishRate{0, 1000, true, false, "must be > 0 and <= 1000 Hz"};
constexpr Bound kLowRate{0, 10, false, false, "must be in [0, 10] Hz (0: off)"};
constexpr Bound kGridPoints{3, 64, false, false, "must be in [3, 64]"};

// `dds:` (optional): the bridge's domain, Cyclone XML (relative to the scenario file), ship id and rates.
void ReadDds(Reporter& rep, const Entry& entry, const std::string& scenario_file,
             std::optional<bridge::DdsConfig>* out) {
  Section s(rep, entry);
  if (!s.valid()) return;
  bridge::DdsConfig d;
  if (s.Has("enabled")) s.Bool("enabled", &d.enabled);
  int domain = static_cast<int>(d.domain_id);
  if (s.OptionalInteger("domain", &domain, kDdsDomain)) d.domain_id = static_cast<uint32_t>(domain);
  if (s.Has("config")) {
    std::string file;
    if (s.String("config", &file)) {
      fs::path p(file);
      if (p.is_relative()) p = fs::path(scenario_file).parent_path() / p;
      std::error_code ec;
      if (!fs::is_regular_file(p, ec)) {
        const auto e = s.Find("config");
        rep.Error(e->line, e->path, fmt::format("no such Cyclone DDS configuration file: {}", p.string()));
      } else {
        d.config_file = p.lexically_normal().string();
      }
    }
  }
  if (s.Has("ship_id")) {
    std::string id;
    if (s.String("ship_id", &id)) {
      if (id.empty() || id.size() > 64) {
        const auto e = s.Find("ship_id");
        rep.Error(e->line, e->path, "must be 1 to 64 characters");
      } else {
        d.ship_id = id;
      }
    }
  }
  s.OptionalQuantity("state_rate", Dim::kFrequency, &d.state_rate_hz, kPublishRate);
  s.OptionalQuantity("status_rate", Dim::kFrequency, &d.status_rate_hz, kPublishRate);
  s.OptionalQuantity("wavefield_rate", Dim::kFrequency, &d.wavefield_rate_hz, kLowRate);
  s.OptionalInteger("wavefield_points", &d.wavefield_n, kGridPoints);
  s.OptionalQuantity("wavefield_spacing", Dim::kLength, &d.wavefield_spacing_m, kPositive);
  s.Finish();
  *out = d;
}

void ReadCan(Reporter& rep, const Entry& entry, std::optional<io::CanConfig>* out) {
  Section s(rep, entry);
  if (!s.valid()) return;
  io::CanConfig can;
  // An optional code into a field of CanConfig's own integer type; true when absent or valid.
  const auto code = [&s](std::string_view key, const Bound& b, auto* field) {
    int v = *field;
    if (!s.OptionalCode(key, &v, b)) return false;
    *field = static_cast<std::remove_pointer_t<decltype(field)>>(v);
    return true;
  };
  const bool own_ok = code("source_address", kCanAddress, &can.source_address);
  if (const auto e = s.Find("accepted_sources")) {
    ReadAcceptedSources(rep, *e, own_ok, s.Has("source_address"), can.source_address, &can.accepted_sources);
  } else if (own_ok && std::ranges::find(can.accepted_sources, can.source_address) != can.accepted_sources.end()) {
    const auto a = s.Find("source_address");
    rep.Error(a->line, a->path,
              fmt::format("{} ({:#04x}) is in the default accepted_sources; give accepted_sources without it",
                          can.source_address, can.source_address));
  }
  code("rudder_instance", kCanInstance, &can.rudder_instance);
  code("engine_instance", kCanInstance, &can.engine_instance);
  code("manufacturer_code", kManufacturerCode, &can.manufacturer_code);
  code("industry_code", kIndustryCode, &can.industry_code);
  if (const auto e = s.Find("watchdog")) {
    Section w(rep, *e);
    if (w.valid()) {
      w.Quantity("timeout", Dim::kTime, &can.watchdog_timeout_s, kPositive);
      if (const auto p = w.Enum("policy", kWatchdogPolicies)) {
        can.watchdog_policy =
            *p == 0 ? WatchdogPolicy::kHoldLast : WatchdogPolicy::kMidships;
      }
      w.Finish();
    }
  }
  if (const auto e = s.Find("origin")) {
    Section o(rep, *e);
    if (o.valid()) {
      double rad = 0;
      if (o.Quantity("lat", Dim::kAngle, &rad, kLatitude)) can.origin_lat_deg = rad / kDeg;
      if (o.Quantity("lon", Dim::kAngle, &rad, kLongitude)) can.origin_lon_deg = rad / kDeg;
      o.Finish();
    }
  }
  if (const auto e = s.Find("rates")) {
    Section r(rep, *e);
    if (r.valid()) {
      // `source` is optional here: the defaults follow canboat's NMEA 2000 default intervals
      if (const auto src = r.Find("source")) ReadStringNode(rep, *src);
      for (const auto& [key, pgn] : kCanRates) {
        const auto k = r.Find(key);
        if (!k) continue;
        const auto interval = ReadOutputInterval(rep, *k);
        const auto o = std::ranges::find(can.outputs, pgn, &io::OutputRate::pgn);
        if (interval && o != can.outputs.end()) o->interval_s = *interval;
      }
      r.Finish();
    }
  }
  s.Finish();
  *out = std::move(can);
}

void ReadScenarioDocument(Reporter& rep, const YAML::Node& root, Scenario* sc) {
  Section top(rep, root, "", 0);
  if (!top.valid()) return;
  if (top.Has("ship") && !top.Has("scenario")) {
    rep.Error(0, "", "this is a ship file (top-level 'ship:'), not a scenario file");
    return;
  }
  bool duration_ok = false, dt_ok = false, dt_given = false;
  bool ship_ok = false;
  if (const auto e = top.Require("scenario", "section with name, ship, dt and duration")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.String("name", &sc->name);
      std::string ship;
      if (s.String("ship", &ship)) {
        fs::path ship_path(ship);
        if (ship_path.is_relative()) ship_path = fs::path(sc->file).parent_path() / ship_path;
        sc->ship_file = ship_path.lexically_normal().string();
        auto loaded = LoadShip(sc->ship_file);
        const auto entry = s.Find("ship");
        if (loaded) {
          sc->ship = std::move(*loaded);
          ship_ok = true;
        } else {
          rep.Error(entry->line, entry->path,
                    fmt::format("ship file '{}' is invalid ({} error{})", sc->ship_file, loaded.error().size(),
                                loaded.error().size() == 1 ? "" : "s"));
          rep.Append(loaded.error());
        }
      }
      dt_given = s.Has("dt");
      dt_ok = s.OptionalQuantity("dt", Dim::kTime, &sc->dt_s, kPositive);
      duration_ok = s.Quantity("duration", Dim::kTime, &sc->duration_s, kPositive);
      s.OptionalQuantity("output_interval", Dim::kTime, &sc->output_interval_s, kPositive);
      if (dt_ok && duration_ok && sc->dt_s > sc->duration_s) {
        const auto dt = s.Find("dt");
        rep.Error(dt->line, dt->path, "must not exceed the duration");
      }
      s.Finish();
    }
  }
  ReadLoop(rep, top, dt_given, dt_ok, duration_ok, sc);
  if (const auto e = top.Require("initial", "section with speed or froude_number, and propeller")) {
    Section s(rep, *e);
    if (s.valid()) {
      const auto speed = s.Find("speed");
      const auto fn = s.Find("froude_number");
      if (speed && fn) {
        rep.Error(fn->line, fn->path, "give either speed or froude_number, not both");
      } else if (speed) {
        s.Quantity("speed", Dim::kSpeed, &sc->approach_speed_mps, kPositive);
      } else if (fn) {
        double froude = 0;
        if (s.Number("froude_number", &froude, kPositive) && ship_ok) {
          sc->approach_speed_mps = froude * std::sqrt(sc->ship.env.g_mps2 * sc->ship.particulars.lpp_m);
        }
      } else {
        rep.Error(s.line(), "initial.speed", "missing the approach speed: give speed (e.g. '15 kn') or froude_number");
      }
      if (const auto p = s.Require("propeller", "'self_propulsion' or a propeller rate such as '160 rpm'")) {
        const auto v = Unwrap(rep, *p);
        if (v && v->value.IsScalar() && v->value.Scalar() == "self_propulsion") {
          sc->rps_order.reset();
        } else if (v && (!v->value.IsScalar() || !ParseLeadingNumber(v->value.Scalar()))) {
          rep.Error(v->line, v->path,
                    fmt::format("expected 'self_propulsion' or a propeller rate such as '160 rpm', got {}",
                                KindOf(v->value)));
        } else if (v) {
          const auto n = ReadQuantity(rep, *v, Dim::kRotationRate, kAny);
          if (n) {
            sc->rps_order = *n;
            if (ship_ok && std::abs(*n) > sc->ship.engine.max_rps * (1 + 1e-12)) {
              rep.Error(v->line, v->path,
                        fmt::format("|propeller| = {:g} rps exceeds the engine limit max_rate = {:g} rps of {}",
                                    std::abs(*n), sc->ship.engine.max_rps, sc->ship_file));
            }
          }
        }
      }
      if (const auto w = s.Find("waves")) ReadWaves(rep, *w, &sc->initial_waves);
      s.Finish();
    }
  }
  if (const auto e = top.Find("script")) ReadScript(rep, *e, *sc, ship_ok, duration_ok, &sc->script);
  if (const auto e = top.Find("can")) ReadCan(rep, *e, &sc->can);
  {  // the CAN section's watchdog (or its defaults): the loop applies it once a watched inbox (the bus) is attached
    const io::CanConfig can = sc->can.value_or(io::CanConfig{});
    sc->loop.rudder_watchdog_s = can.watchdog_timeout_s;
    sc->loop.watchdog_policy = can.watchdog_policy;
  }
  if (duration_ok && sc->loop.rate_hz > 0)
    sc->loop.max_ticks = static_cast<uint64_t>(std::llround(sc->duration_s * sc->loop.rate_hz));
  if (const auto e = top.Find("dds")) ReadDds(rep, *e, sc->file, &sc->dds);
  if (const auto e = top.Find("maneuver")) {
    Section s(rep, *e);
    if (s.valid()) {
      ManeuverSpec m;
      const auto type = s.Enum("type", kManeuverTypes);
      if (type) m.type = *type == 0 ? ManeuverType::kTurning : ManeuverType::kZigzag;
      if (s.Quantity("rudder_angle", Dim::kAngle, &m.rudder_angle_rad, kRudderLimit) && ship_ok &&
          m.rudder_angle_rad > sc->ship.steering.max_angle_rad * (1 + 1e-12)) {
        const auto ra = s.Find("rudder_angle");
        rep.Error(ra->line, ra->path,
                  fmt::format("{:g} deg exceeds the ship's steering limit max_angle = {:g} deg ({})",
                              m.rudder_angle_rad / kDeg, sc->ship.steering.max_angle_rad / kDeg, sc->ship_file));
      }
      if (const auto d = s.Enum("direction", kDirections)) m.direction = *d == 0 ? +1 : -1;
      const auto heading = s.Find("heading_change");
      if (type == 1u) {
        s.Quantity("heading_change", Dim::kAngle, &m.heading_change_rad, kHeadingChange);
      } else if (type == 0u && heading) {
        rep.Error(heading->line, heading->path, "applies to zigzag maneuvers only, not to type: turning");
      }
      if (s.OptionalQuantity("execute_time", Dim::kTime, &m.execute_time_s, kNonNegative) && duration_ok &&
          m.execute_time_s >= sc->duration_s && s.Has("execute_time")) {
        const auto et = s.Find("execute_time");
        rep.Error(et->line, et->path, "must be before the end of the run (scenario.duration)");
      }
      m.approach_speed_mps = sc->approach_speed_mps;
      m.duration_s = sc->duration_s;
      m.dt_s = sc->dt_s;
      m.rps_order = 0;  // the caller fills it (self-propulsion or the scenario's rps_order)
      sc->maneuver = m;
      s.Finish();
    }
  }
  top.Finish();
}

Diagnostics InternalError(const std::string& path, const char* what) {
  return Diagnostics{Diagnostic{path, 0, "", std::string("internal error while reading the file: ") + what}};
}

}  // namespace

std::expected<ShipParams, Diagnostics> LoadShipFile(const std::string& path) {
  try {
    return LoadShip(path);
  } catch (const std::exception& e) {
    return std::unexpected(InternalError(path, e.what()));
  } catch (...) {
    return std::unexpected(InternalError(path, "unknown exception"));
  }
}

std::expected<std::optional<HullGeometrySpec>, Diagnostics> LoadHullGeometry(const std::string& ship_file) {
  try {
    std::optional<HullGeometrySpec> hull;
    if (auto ship = LoadShip(ship_file, &hull); !ship) return std::unexpected(std::move(ship.error()));
    return hull;
  } catch (const std::exception& e) {
    return std::unexpected(InternalError(ship_file, e.what()));
  } catch (...) {
    return std::unexpected(InternalError(ship_file, "unknown exception"));
  }
}

std::expected<Scenario, Diagnostics> LoadScenarioFile(const std::string& path) {
  try {
    Reporter rep(path);
    Scenario sc;
    sc.file = path;
    if (const auto root = ParseFile(rep, path)) ReadScenarioDocument(rep, *root, &sc);
    if (!rep.ok()) return std::unexpected(rep.Take());
    return sc;
  } catch (const std::exception& e) {
    return std::unexpected(InternalError(path, e.what()));
  } catch (...) {
    return std::unexpected(InternalError(path, "unknown exception"));
  }
}

Diagnostics CheckFile(const std::string& path) {
  try {
    Reporter rep(path);
    const auto root = ParseFile(rep, path);
    if (!root) return rep.Take();
    const bool ship = HasTopKey(*root, "ship");
    const bool scenario = HasTopKey(*root, "scenario");
    if (scenario && !ship) {
      auto r = LoadScenarioFile(path);
      return r ? Diagnostics{} : std::move(r.error());
    }
    if (ship) {
      auto r = LoadShipFile(path);
      return r ? Diagnostics{} : std::move(r.error());
    }
    rep.Error(0, "", "neither a ship file (top-level 'ship:') nor a scenario file (top-level 'scenario:')");
    return rep.Take();
  } catch (const std::exception& e) {
    return InternalError(path, e.what());
  } catch (...) {
    return InternalError(path, "unknown exception");
  }
}

}  // namespace shipsim::config

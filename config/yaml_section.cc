#include "config/yaml_section.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <limits>
#include <system_error>

namespace shipsim::config {

std::string Format(const Diagnostic& d) {
  if (d.key.empty()) return fmt::format("{}:{}: {}", d.file, d.line, d.message);
  return fmt::format("{}:{}: {}: {}", d.file, d.line, d.key, d.message);
}

namespace detail {

namespace {

namespace fs = std::filesystem;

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

bool IsQuoted(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "!"; }

bool Store(const std::optional<double>& v, double* out) {
  if (v) *out = *v;
  return v.has_value();
}

bool StoreInt(const std::optional<int>& v, int* out) {
  if (v) *out = *v;
  return v.has_value();
}

}  // namespace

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

Diagnostics Reporter::Take() {
  std::ranges::stable_sort(diags_, [this](const Diagnostic& a, const Diagnostic& b) {
    const bool a_own = a.file == file_, b_own = b.file == file_;
    if (a_own != b_own) return a_own;
    return a_own && a.line < b.line;
  });
  return std::move(diags_);
}

std::string JoinPath(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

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


Section::Section(Reporter& rep, const YAML::Node& node, std::string path, int line)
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

bool Section::Has(std::string_view key) const {
  return std::ranges::any_of(entries_, [&](const Entry& e) { return e.key == key; });
}

std::optional<Entry> Section::Find(std::string_view key) {
  if (std::ranges::find(known_, key) == known_.end()) known_.emplace_back(key);
  for (const auto& e : entries_) {
    if (e.key == key) return e;
  }
  return std::nullopt;
}

std::optional<Entry> Section::Require(std::string_view key, std::string_view what) {
  auto e = Find(key);
  if (!e && valid_) {
    rep_.Error(line_, JoinPath(path_, key),
               what.empty() ? fmt::format("missing required key '{}'", key)
                            : fmt::format("missing required key '{}' ({})", key, what));
  }
  return e;
}

bool Section::Quantity(std::string_view key, Dim dim, double* out, const Bound& b) {
  const auto e = Require(key, Expected(dim));
  return e && Store(ReadQuantity(rep_, *e, dim, b), out);
}

bool Section::OptionalQuantity(std::string_view key, Dim dim, double* out, const Bound& b) {
  const auto e = Find(key);
  return !e || Store(ReadQuantity(rep_, *e, dim, b), out);
}

bool Section::Number(std::string_view key, double* out, const Bound& b) {
  const auto e = Require(key, "a plain number");
  return e && Store(ReadNumberNode(rep_, *e, b), out);
}

bool Section::OptionalNumber(std::string_view key, double* out, const Bound& b) {
  const auto e = Find(key);
  return !e || Store(ReadNumberNode(rep_, *e, b), out);
}

bool Section::Integer(std::string_view key, int* out, const Bound& b) {
  const auto e = Require(key, "a whole number");
  return e && StoreInt(ReadIntegerNode(rep_, *e, b), out);
}

bool Section::OptionalInteger(std::string_view key, int* out, const Bound& b) {
  const auto e = Find(key);
  return !e || StoreInt(ReadIntegerNode(rep_, *e, b), out);
}

bool Section::OptionalCode(std::string_view key, int* out, const Bound& b) {
  const auto e = Find(key);
  return !e || StoreInt(ReadCodeNode(rep_, *e, b), out);
}

bool Section::String(std::string_view key, std::string* out) {
  const auto e = Require(key, "a string");
  if (!e) return false;
  auto v = ReadStringNode(rep_, *e);
  if (!v) return false;
  *out = std::move(*v);
  return true;
}

bool Section::Bool(std::string_view key, bool* out) {
  const auto e = Require(key, "true or false");
  if (!e) return false;
  const auto v = ReadBoolNode(rep_, *e);
  if (v) *out = *v;
  return v.has_value();
}

std::optional<size_t> Section::Enum(std::string_view key, std::span<const std::string_view> choices) {
  const auto e = Require(key, fmt::format("one of: {}", fmt::join(choices, ", ")));
  if (!e) return std::nullopt;
  return ReadEnumNode(rep_, *e, choices);
}

bool Section::NumberList(std::string_view key, size_t n, std::string_view shape, double* out) {
  const auto e = Require(key, fmt::format("a sequence {}", shape));
  if (!e) return false;
  const auto v = ReadNumberList(rep_, *e, n, shape);
  if (!v) return false;
  std::ranges::copy(*v, out);
  return true;
}

void Section::RequireSource() {
  const auto e = Require("source", "every coefficient section names where its values come from");
  if (e) ReadStringNode(rep_, *e);
}

void Section::Finish() {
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

Diagnostics InternalError(const std::string& path, const char* what) {
  return Diagnostics{Diagnostic{path, 0, "", std::string("internal error while reading the file: ") + what}};
}

}  // namespace detail

}  // namespace shipsim::config

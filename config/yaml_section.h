// The strict YAML reader the ship and scenario files share.
//
// A Reporter collects the diagnostics of one file; a Section wraps one YAML map, hands out its entries by key
// (remembering which keys were asked for, so that the rest can be reported as unknown) and reads typed values from
// them. Every reader reports its own errors ("FILE:LINE: KEY: message", KEY the dotted path) and returns nullopt /
// false on failure; the caller only builds a result when the file's Reporter holds no error.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstddef>
#include <exception>
#include <expected>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "config/config.h"
#include "config/units.h"

namespace shipsim::config::detail {

// The 1-based line of `node`; 0 if it has none.
int LineOf(const YAML::Node& node);

// What `node` is, for messages: "nothing", "'text'", "a sequence", "a map".
std::string KindOf(const YAML::Node& node);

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
  Diagnostics Take();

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

// "parent.key", or "key" at the top.
std::string JoinPath(std::string_view parent, std::string_view key);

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

inline constexpr Bound kAny{};
inline constexpr Bound kPositive{0, kInf, true, false, "must be > 0"};
inline constexpr Bound kNonNegative{0, kInf, false, false, "must be >= 0"};

// A per-value source map `{value: X, source: "..."}` -> the entry of X; any other node is returned unchanged.
std::optional<Entry> Unwrap(Reporter& rep, const Entry& e);

// Reports `e` when `si` is out of `b`.
bool CheckBound(Reporter& rep, const Entry& e, double si, const Bound& b);

// "<number> <unit>" of `dim` -> SI.
std::optional<double> ReadQuantity(Reporter& rep, const Entry& raw, Dim dim, const Bound& bound);

// A plain number (a dimensionless coefficient): no unit, not quoted.
std::optional<double> ReadNumberNode(Reporter& rep, const Entry& raw, const Bound& bound);

// A plain whole number (a count such as a number of ticks): a plain number without fraction that fits an int.
std::optional<int> ReadIntegerNode(Reporter& rep, const Entry& raw, const Bound& bound);

// A whole number as ReadIntegerNode, or in YAML hex (`0x40`), as CAN addresses and codes are often written.
std::optional<int> ReadCodeNode(Reporter& rep, const Entry& raw, const Bound& bound);

// A sequence of exactly `n` plain numbers; `shape` names them in messages ("[k0, k1, k2]").
std::optional<std::vector<double>> ReadNumberList(Reporter& rep, const Entry& raw, size_t n, std::string_view shape);

std::optional<std::string> ReadStringNode(Reporter& rep, const Entry& e);

// The index of the value in `choices`.
std::optional<size_t> ReadEnumNode(Reporter& rep, const Entry& e, std::span<const std::string_view> choices);

std::optional<bool> ReadBoolNode(Reporter& rep, const Entry& e);

// One YAML map. Keys are looked up through Find/Require (which records them as known); Finish() reports the
// keys nobody asked for.
class Section {
 public:
  // `node` is the value at `path`, whose key is on `line` (0 for the document root).
  Section(Reporter& rep, const YAML::Node& node, std::string path, int line);
  Section(Reporter& rep, const Entry& e) : Section(rep, e.value, e.path, e.line) {}

  bool valid() const { return valid_; }
  int line() const { return line_; }
  const std::string& path() const { return path_; }
  Reporter& reporter() { return rep_; }

  bool Has(std::string_view key) const;

  std::optional<Entry> Find(std::string_view key);

  // `what` completes the message: "missing required key 'lpp' (a length such as '175 m')".
  std::optional<Entry> Require(std::string_view key, std::string_view what = {});

  // Typed readers. Each writes *out only on success and returns false if the value is missing or invalid.
  bool Quantity(std::string_view key, Dim dim, double* out, const Bound& b = kAny);
  // Optional: true when absent (leaves *out) or valid.
  bool OptionalQuantity(std::string_view key, Dim dim, double* out, const Bound& b = kAny);
  bool Number(std::string_view key, double* out, const Bound& b = kAny);
  bool OptionalNumber(std::string_view key, double* out, const Bound& b = kAny);
  bool Integer(std::string_view key, int* out, const Bound& b = kAny);
  bool OptionalInteger(std::string_view key, int* out, const Bound& b = kAny);
  // A whole number that may be written in hex (`0x40`); optional as OptionalInteger.
  bool OptionalCode(std::string_view key, int* out, const Bound& b = kAny);
  bool String(std::string_view key, std::string* out);
  bool Bool(std::string_view key, bool* out);
  std::optional<size_t> Enum(std::string_view key, std::span<const std::string_view> choices);
  bool NumberList(std::string_view key, size_t n, std::string_view shape, double* out);
  // The `source:` every coefficient section must carry.
  void RequireSource();

  // Reports the keys no reader asked for.
  void Finish();

 private:
  Reporter& rep_;
  std::string path_;
  int line_ = 0;
  bool valid_ = false;
  std::vector<Entry> entries_;
  std::vector<std::string> known_;
};

// The YAML document of `path`; nullopt, with the error in `rep`, if the file is missing, unreadable, empty or not
// YAML.
std::optional<YAML::Node> ParseFile(Reporter& rep, const std::string& path);

// The one diagnostic of a file whose reading threw.
Diagnostics InternalError(const std::string& path, const char* what);

// Runs `load` (which returns a std::expected<T, Diagnostics>); an exception becomes InternalError(path, ...).
template <typename Load>
auto Guarded(const std::string& path, Load&& load) -> decltype(load()) {
  try {
    return load();
  } catch (const std::exception& e) {
    return std::unexpected(InternalError(path, e.what()));
  } catch (...) {
    return std::unexpected(InternalError(path, "unknown exception"));
  }
}

}  // namespace shipsim::config::detail

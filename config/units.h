// Units of the config files: the quantities a value may have, their accepted unit spellings and factors to SI, and
// the parsing of "<number> <unit>" scalars. No YAML here; config/yaml_section.h reads values with these.
#pragma once

#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shipsim::config::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kDeg = std::numbers::pi / 180.0;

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
  kInverseTime,  // a gain per time (an integral gain's rad/(rad s)): 1/s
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

const DimInfo& Info(Dim dim);

// "a length", "an angle"
std::string Article(std::string_view noun);

// "a length such as '175 m'"
std::string Expected(Dim dim);

// "m, cm, mm, km"
std::string UnitList(Dim dim);

// Collapses runs of blanks to one space, so that "kg  m^2" and "kg m^2" are the same unit.
std::string NormalizeUnit(std::string_view s);

// The unit `name` of `dim`; nullptr if `dim` has no such unit.
const Unit* FindUnit(Dim dim, std::string_view name);

// The quantity that has a unit `name`; nullptr if none has.
const DimInfo* DimOfUnit(std::string_view name);

// `s` without leading and trailing blanks (spaces, tabs).
std::string_view Trim(std::string_view s);

struct LeadingNumber {
  double value = 0;
  std::string_view rest;  // trimmed text after the number (the unit, if any)
};

// Parses the number at the start of `text` (decimal or YAML's .inf/.nan spellings); nullopt if there is none.
std::optional<LeadingNumber> ParseLeadingNumber(std::string_view text);

}  // namespace shipsim::config::detail

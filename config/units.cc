#include "config/units.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <system_error>

namespace shipsim::config::detail {

namespace {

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
      {Dim::kInverseTime, "inverse time", "0.01 1/s", {{"1/s", 1.0}, {"1/min", 1.0 / 60.0}}, {"1/s", "1/min"}},
  };
  return dims;
}

std::string Lower(std::string_view s) {
  std::string out(s);
  std::ranges::transform(out, out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

}  // namespace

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

std::string Expected(Dim dim) {
  const auto& d = Info(dim);
  return fmt::format("{} such as '{}'", Article(d.noun), d.example);
}

std::string UnitList(Dim dim) { return fmt::format("{}", fmt::join(Info(dim).listed, ", ")); }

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

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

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

}  // namespace shipsim::config::detail

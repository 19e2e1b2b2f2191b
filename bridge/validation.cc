#include "bridge/validation.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <numbers>

#include "rt_core/kinematics.h"
#include "rt_core/sea_state.h"
#include "rt_core/waves.h"

namespace shipsim::bridge {
namespace {
// printf-style formatting (g++ 12 has no <format>)
[[gnu::format(printf, 1, 2)]] std::string Fmt(const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}
}  // namespace

const char* ActionName(int64_t action) {
  static constexpr const char* kNames[] = {"PAUSE", "RESUME", "RESET", "SET_WAVES", "SET_RUDDER", "SET_TELEGRAPH"};
  return action >= 0 && action < 6 ? kNames[action] : "action?";
}

bool ForAnotherShip(const InstructorFields& f, const CommandLimitsDds& lim) {
  return !f.ship_id.empty() && f.ship_id != lim.ship_id;
}

std::expected<Command, std::string> ValidateInstructorCommand(const InstructorFields& f, const CommandLimitsDds& lim) {
  if (f.ship_id.empty()) return std::unexpected(Fmt("ship_id is empty (this simulator is '%s')", lim.ship_id.c_str()));
  if (f.ship_id != lim.ship_id)
    return std::unexpected(Fmt("ship_id '%s' is not this simulator's '%s'", f.ship_id.c_str(), lim.ship_id.c_str()));
  if (f.action < 0 || f.action > 5)
    return std::unexpected(Fmt("action %lld out of range 0..5", static_cast<long long>(f.action)));
  const char* name = ActionName(f.action);
  const struct {
    const char* n;
    double v;
  } doubles[] = {{"wave_height_m", f.wave_height_m}, {"wave_period_s", f.wave_period_s},
                 {"wave_direction_rad", f.wave_direction_rad}, {"rudder_rad", f.rudder_rad}, {"rps", f.rps},
                 {"wave_gamma", f.wave_gamma}, {"wave_spreading_s", f.wave_spreading_s}};
  for (const auto& d : doubles)
    if (!std::isfinite(d.v)) return std::unexpected(Fmt("%s: %s is not finite (%g)", name, d.n, d.v));

  Command c;
  c.source = CommandSource::kDds;
  switch (f.action) {
    case 0: c.kind = CommandKind::kPause; break;
    case 1: c.kind = CommandKind::kResume; break;
    case 2: c.kind = CommandKind::kReset; break;
    case 3: {
      if (f.wave_spectrum < 0 || f.wave_spectrum > 2)
        return std::unexpected(Fmt("%s: spectrum %lld out of range 0..2 (0 regular, 1 JONSWAP, 2 Pierson-Moskowitz)",
                                   name, static_cast<long long>(f.wave_spectrum)));
      const bool regular = f.wave_spectrum == 0;
      const char* hn = regular ? "height" : "significant height";
      const char* tn = regular ? "period" : "peak period";
      const double h = f.wave_height_m, t = f.wave_period_s;
      if (h < 0) return std::unexpected(Fmt("%s: %s %g m below 0 m", name, hn, h));
      if (h > kMaxWaveHeightM) return std::unexpected(Fmt("%s: %s %g m above %g m", name, hn, h, kMaxWaveHeightM));
      if (t < kMinWavePeriodS) return std::unexpected(Fmt("%s: %s %g s below %g s", name, tn, t, kMinWavePeriodS));
      if (t > kMaxWavePeriodS) return std::unexpected(Fmt("%s: %s %g s above %g s", name, tn, t, kMaxWavePeriodS));
      const double lambda = waves::DeepWaterWavelength(t, lim.g_mps2), steep = h / lambda;
      if (steep > kMaxSteepness)
        return std::unexpected(Fmt("%s: too steep: %s = %.3f above 1/7 (%s %g m, %s %g s, wavelength %.1f m): %s",
                                   name, regular ? "H/lambda" : "Hs/lambda_p", steep, hn, h, tn, t, lambda,
                                   regular ? "such a wave breaks" : "such a sea breaks"));
      c.kind = CommandKind::kWaves;
      c.waves = WaveEnvironment{};
      c.waves.height_m = h, c.waves.period_s = t, c.waves.direction_rad = WrapTwoPi(f.wave_direction_rad);
      if (regular) break;  // the irregular fields are ignored
      c.waves.spectrum = static_cast<WaveSpectrum>(f.wave_spectrum);
      if (c.waves.spectrum == WaveSpectrum::kJonswap) {
        if (f.wave_gamma < kMinGamma || f.wave_gamma > kMaxGamma)
          return std::unexpected(
              Fmt("%s: JONSWAP gamma %g outside [%g, %g]", name, f.wave_gamma, kMinGamma, kMaxGamma));
        c.waves.gamma = f.wave_gamma;
      } else {
        c.waves.gamma = 1;  // Pierson-Moskowitz
      }
      if (f.wave_spreading_s < 0 || f.wave_spreading_s > kMaxSpreading)
        return std::unexpected(Fmt("%s: spreading exponent s = %g outside [0, %g] (0: long-crested)", name,
                                   f.wave_spreading_s, kMaxSpreading));
      // a live sea is built inside one tick (rt_core/sea_state.h kMaxLiveWaveFrequencies)
      if (f.wave_components < 0 || f.wave_components > static_cast<int64_t>(kMaxLiveWaveFrequencies))
        return std::unexpected(Fmt("%s: %lld frequency components outside [0, %zu] (0: the default %u; a sea set "
                                   "live is built inside one tick)",
                                   name, static_cast<long long>(f.wave_components), kMaxLiveWaveFrequencies,
                                   static_cast<unsigned>(kDefaultWaveFrequencies)));
      const int64_t dirs = f.wave_directions == 0 ? 1 : f.wave_directions;
      if (dirs < 1 || dirs > static_cast<int64_t>(kMaxWaveDirections))
        return std::unexpected(Fmt("%s: %lld directions outside [1, %zu]", name, static_cast<long long>(dirs),
                                   kMaxWaveDirections));
      if (dirs > 1 && !(f.wave_spreading_s > 0))
        return std::unexpected(Fmt("%s: %lld directions need a directional spreading (spreading > 0); a long-crested "
                                   "sea has one direction",
                                   name, static_cast<long long>(dirs)));
      if (f.wave_spreading_s > 0 && dirs < 5)  // spread evenly over the circle: 2 would be +-90 deg, none ahead
        return std::unexpected(Fmt("%s: a short-crested sea (spreading %g) needs 5 or more directions (they are "
                                   "spread evenly around the circle)",
                                   name, f.wave_spreading_s));
      const int64_t freqs = f.wave_components == 0 ? kDefaultWaveFrequencies : f.wave_components;
      if (freqs * dirs > static_cast<int64_t>(kMaxWaveComponents))
        return std::unexpected(Fmt("%s: %lld components x %lld directions exceed the %zu components a sea state holds",
                                   name, static_cast<long long>(freqs), static_cast<long long>(dirs),
                                   kMaxWaveComponents));
      c.waves.spreading_s = f.wave_spreading_s;
      c.waves.n_frequencies = static_cast<uint16_t>(f.wave_components);
      c.waves.n_directions = static_cast<uint16_t>(dirs);
      c.waves.seed = f.wave_seed;
      break;
    }
    case 4: {
      const double limit = lim.max_rudder_rad + 0.5 * kRudderTolerance;
      if (!(std::abs(f.rudder_rad) <= limit))
        return std::unexpected(
            Fmt("%s: |rudder| %g rad beyond the limit %g rad", name, f.rudder_rad, lim.max_rudder_rad));
      c.kind = CommandKind::kRudderOrder;
      c.value = f.rudder_rad;
      break;
    }
    default: {
      if (!(std::abs(f.rps) <= lim.max_rps))
        return std::unexpected(Fmt("%s: |rps| %g rev/s beyond the limit %g rev/s", name, f.rps, lim.max_rps));
      c.kind = CommandKind::kRpsOrder;
      c.value = f.rps;
      break;
    }
  }
  return c;
}

}  // namespace shipsim::bridge

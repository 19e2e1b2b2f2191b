#include "bridge/validation.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <numbers>

#include "rt_core/kinematics.h"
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

std::expected<Command, std::string> ValidateInstructorCommand(const InstructorFields& f, const CommandLimitsDds& lim) {
  if (f.ship_id != lim.ship_id)
    return std::unexpected(Fmt("ship_id '%s' is not this simulator's '%s'", f.ship_id.c_str(), lim.ship_id.c_str()));
  if (f.action < 0 || f.action > 5)
    return std::unexpected(Fmt("action %lld out of range 0..5", static_cast<long long>(f.action)));
  const char* name = ActionName(f.action);
  const struct {
    const char* n;
    double v;
  } doubles[] = {{"wave_height_m", f.wave_height_m}, {"wave_period_s", f.wave_period_s},
                 {"wave_direction_rad", f.wave_direction_rad}, {"rudder_rad", f.rudder_rad}, {"rps", f.rps}};
  for (const auto& d : doubles)
    if (!std::isfinite(d.v)) return std::unexpected(Fmt("%s: %s is not finite (%g)", name, d.n, d.v));

  Command c;
  c.source = CommandSource::kDds;
  switch (f.action) {
    case 0: c.kind = CommandKind::kPause; break;
    case 1: c.kind = CommandKind::kResume; break;
    case 2: c.kind = CommandKind::kReset; break;
    case 3: {
      const double h = f.wave_height_m, t = f.wave_period_s;
      if (h < 0) return std::unexpected(Fmt("%s: height %g m below 0 m", name, h));
      if (h > kMaxWaveHeightM) return std::unexpected(Fmt("%s: height %g m above %g m", name, h, kMaxWaveHeightM));
      if (t < kMinWavePeriodS) return std::unexpected(Fmt("%s: period %g s below %g s", name, t, kMinWavePeriodS));
      if (t > kMaxWavePeriodS) return std::unexpected(Fmt("%s: period %g s above %g s", name, t, kMaxWavePeriodS));
      const double lambda = waves::DeepWaterWavelength(t, lim.g_mps2), steep = h / lambda;
      if (steep > kMaxSteepness)
        return std::unexpected(Fmt("%s: too steep: H/lambda = %.3f above 1/7 (height %g m, period %g s, wavelength "
                                   "%.1f m): such a wave breaks",
                                   name, steep, h, t, lambda));
      c.kind = CommandKind::kWaves;
      c.waves = WaveEnvironment{h, t, WrapTwoPi(f.wave_direction_rad)};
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

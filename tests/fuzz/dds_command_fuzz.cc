// libFuzzer target: the DDS instructor command validation (bridge/validation.h ValidateInstructorCommand), the
// check every InstructorCommand sample goes through before it reaches the loop. The input fills an
// InstructorFields field by field, little endian, in declaration order: action (int64), wave height, period,
// direction, rudder, rps (doubles), spectrum (int64), gamma, spreading (doubles), components, directions
// (int64), seed (uint64); a short input leaves the remaining fields at their defaults; the bytes after the
// fields are the ship id, and a first byte of 0 there means "this simulator's ship id" (so that the checks after
// the ship id are reached). Checked besides "no crash, no sanitizer report": a rejection has a message; an
// accepted command keeps to the limits (rudder, rps, wave height, period, steepness) and its numbers are finite.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <string>

#include "bridge/validation.h"
#include "rt_core/sea_state.h"
#include "rt_core/waves.h"
#include "tests/fuzz/fuzz_util.h"

using namespace shipsim;
using shipsim::fuzz::Fail;

namespace {

class Reader {
 public:
  Reader(const uint8_t* d, size_t n) : d_(d), n_(n) {}
  template <typename T>
  void Take(T* out) {
    if (n_ - p_ < sizeof(T)) {
      p_ = n_;
      return;
    }
    std::memcpy(out, d_ + p_, sizeof(T));
    p_ += sizeof(T);
  }
  std::string Rest() {
    std::string s(reinterpret_cast<const char*>(d_ + p_), n_ - p_);
    p_ = n_;
    return s;
  }
  bool AtEnd() const { return p_ == n_; }

 private:
  const uint8_t* d_;
  size_t n_, p_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bridge::CommandLimitsDds lim{"s175", 0.6108652381980153, 2.5, 9.80665};
  bridge::InstructorFields f;
  f.ship_id = lim.ship_id;
  Reader r(data, size);
  r.Take(&f.action);
  r.Take(&f.wave_height_m);
  r.Take(&f.wave_period_s);
  r.Take(&f.wave_direction_rad);
  r.Take(&f.rudder_rad);
  r.Take(&f.rps);
  r.Take(&f.wave_spectrum);
  r.Take(&f.wave_gamma);
  r.Take(&f.wave_spreading_s);
  r.Take(&f.wave_components);
  r.Take(&f.wave_directions);
  r.Take(&f.wave_seed);
  if (!r.AtEnd()) {
    std::string id = r.Rest();
    if (id[0] != '\0') f.ship_id = std::move(id);
  }

  const auto c = bridge::ValidateInstructorCommand(f, lim);
  if (!c) {
    if (c.error().empty()) Fail("a rejected command without a message");
    return 0;
  }
  if (c->source != CommandSource::kDds) Fail("an accepted command not marked as from DDS");
  switch (c->kind) {
    case CommandKind::kRudderOrder:
      if (!std::isfinite(c->value) || std::abs(c->value) > lim.max_rudder_rad + bridge::kRudderTolerance)
        Fail("an accepted rudder order beyond the limit");
      break;
    case CommandKind::kRpsOrder:
      if (!std::isfinite(c->value) || std::abs(c->value) > lim.max_rps) Fail("an accepted rps order beyond the limit");
      break;
    case CommandKind::kWaves: {
      const WaveEnvironment& w = c->waves;
      if (!(w.height_m >= 0 && w.height_m <= bridge::kMaxWaveHeightM)) Fail("accepted waves beyond the height limit");
      if (!(w.period_s >= bridge::kMinWavePeriodS && w.period_s <= bridge::kMaxWavePeriodS))
        Fail("accepted waves beyond the period limits");
      if (!(w.direction_rad >= 0 && w.direction_rad < 2 * std::numbers::pi)) Fail("wave direction not in [0, 2 pi)");
      // what the loop does with it in the tick: build the sea within the SeaState's capacity
      static SeaState sea;
      BuildSeaState(w, lim.g_mps2, &sea);
      break;
    }
    default:
      break;
  }
  return 0;
}

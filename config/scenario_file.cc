// Scenario files (top-level `scenario:`): the ship file named, time step and duration, the initial condition, the
// loop settings, the timed script, the CAN and DDS sections and the maneuver; and CheckFile, which tells ship and
// scenario files apart. The format is in docs/config.md.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "config/can_section.h"
#include "config/config.h"
#include "config/dds_section.h"
#include "config/ship_file.h"
#include "config/units.h"
#include "config/yaml_section.h"
#include "rt_core/sea_state.h"
#include "rt_core/waves.h"

namespace shipsim::config {

using namespace detail;

namespace {

namespace fs = std::filesystem;

constexpr Bound kHeadingChange{0, 180 * kDeg, true, true, "must be in (0, 180) deg"};
constexpr Bound kLoopRate{0, 10e3, true, false, "must be > 0 and <= 10 kHz"};
constexpr Bound kTickCount{1, kInf, false, false, "must be >= 1"};

constexpr std::string_view kManeuverTypes[] = {"turning", "zigzag"};
constexpr std::string_view kDirections[] = {"starboard", "port"};
constexpr std::string_view kScriptCommands[] = {"rudder", "telegraph", "waves"};

constexpr std::string_view kSpectra[] = {"regular", "jonswap", "pierson_moskowitz"};
constexpr std::string_view kExecutes[] = {"time", "wave_trough_midship"};
constexpr std::string_view kRegularOnlyKeys[] = {"height", "period", "wavelength_ratio"};
constexpr std::string_view kIrregularOnlyKeys[] = {"significant_height", "peak_period", "gamma", "spreading",
                                                   "components", "directions", "seed"};
constexpr Bound kGamma{1, 20, false, false, "must be in [1, 20] (JONSWAP's usual range; 1 = Pierson-Moskowitz)"};
constexpr Bound kSpreading{0, 1000, false, false, "must be in [0, 1000] (0 = long-crested)"};
constexpr Bound kWavelengthRatio{0, 100, true, false, "must be > 0 and <= 100"};
constexpr Bound kComponents{1, static_cast<double>(kMaxWaveFrequencies), false, false,
                            "must be in [1, 4096] (rt_core/sea_state.h's kMaxWaveFrequencies)"};
constexpr Bound kWaveDirections{1, static_cast<double>(kMaxWaveDirections), false, false,
                            "must be in [1, 64] (rt_core/sea_state.h's kMaxWaveDirections)"};
constexpr Bound kSeed{0, kInf, false, false, "must be >= 0"};
constexpr double kMaxSteepness = 1.0 / 7.0;  // H / lambda, the breaking limit (as bridge/validation.h)

// A sea state: `initial.waves` and a script event's `waves`. Regular (the default `spectrum: regular`): height,
// one of period and wavelength_ratio (lambda / Lpp; the period from deep-water dispersion with the ship's g), and
// direction. Irregular (`spectrum: jonswap | pierson_moskowitz`): significant_height, peak_period and direction,
// optionally gamma (JONSWAP only), spreading (cos-2s exponent s), components, directions and seed. `ship` is null
// when the ship file is invalid (then wavelength_ratio and the steepness are not checked).
bool ReadWaves(Reporter& rep, const Entry& entry, const ShipParams* ship, WaveEnvironment* w) {
  Section s(rep, entry);
  if (!s.valid()) return false;
  const size_t before = rep.count();
  *w = WaveEnvironment{};
  if (const auto sp = s.Has("spectrum") ? s.Enum("spectrum", kSpectra) : std::optional<size_t>(0))
    w->spectrum = static_cast<WaveSpectrum>(*sp);
  const bool spectrum_ok = rep.count() == before;
  const std::string_view spectrum_name = kSpectra[static_cast<size_t>(w->spectrum)];
  if (w->regular()) {
    for (const auto key : kIrregularOnlyKeys) {
      if (const auto e = s.Find(key)) {
        rep.Error(e->line, e->path,
                  fmt::format("applies to irregular seas only (spectrum: jonswap or pierson_moskowitz); a regular "
                              "wave{} takes height, period or wavelength_ratio, and direction",
                              spectrum_ok ? "" : " (spectrum invalid, read as regular)"));
      }
    }
    s.Quantity("height", Dim::kLength, &w->height_m, kNonNegative);
    const auto period = s.Find("period");
    const auto ratio = s.Find("wavelength_ratio");
    if (period && ratio) {
      rep.Error(ratio->line, ratio->path, "give either period or wavelength_ratio (lambda/L), not both");
    } else if (period) {
      s.Quantity("period", Dim::kTime, &w->period_s, kPositive);
    } else if (ratio) {
      double r = 0;
      if (s.Number("wavelength_ratio", &r, kWavelengthRatio) && ship) {
        w->period_s = waves::DeepWaterPeriod(r * ship->particulars.lpp_m, ship->env.g_mps2);
      }
    } else {
      rep.Error(s.line(), JoinPath(s.path(), "period"),
                "missing required key 'period' (a time such as '8 s'), or give wavelength_ratio (lambda/L) "
                "instead");
    }
    if (ship && w->height_m > 0 && w->period_s > 0 && rep.count() == before) {
      const double lambda = waves::DeepWaterWavelength(w->period_s, ship->env.g_mps2);
      if (w->height_m / lambda > kMaxSteepness) {
        const auto h = s.Find("height");
        rep.Error(h->line, h->path,
                  fmt::format("too steep: H/lambda = {:.3f} above 1/7 (height {:g} m, wavelength {:.1f} m): such a "
                              "wave breaks",
                              w->height_m / lambda, w->height_m, lambda));
      }
    }
  } else {
    for (const auto key : kRegularOnlyKeys) {
      if (const auto e = s.Find(key)) {
        rep.Error(e->line, e->path,
                  fmt::format("applies to regular waves only; spectrum: {} takes significant_height and peak_period",
                              spectrum_name));
      }
    }
    s.Quantity("significant_height", Dim::kLength, &w->height_m, kNonNegative);
    s.Quantity("peak_period", Dim::kTime, &w->period_s, kPositive);
    if (w->spectrum == WaveSpectrum::kJonswap) {
      s.OptionalNumber("gamma", &w->gamma, kGamma);
    } else {
      w->gamma = 1.0;
      if (const auto g = s.Find("gamma")) {
        rep.Error(g->line, g->path,
                  "pierson_moskowitz has no peak enhancement (gamma = 1); use spectrum: jonswap with gamma");
      }
    }
    s.OptionalNumber("spreading", &w->spreading_s, kSpreading);
    int n = 0;
    if (s.Has("components") && s.OptionalInteger("components", &n, kComponents))
      w->n_frequencies = static_cast<uint16_t>(n);
    n = 0;
    if (s.Has("directions") && s.OptionalInteger("directions", &n, kWaveDirections)) {
      w->n_directions = static_cast<uint16_t>(n);
      if (n > 1 && !(w->spreading_s > 0)) {
        const auto d = s.Find("directions");
        rep.Error(d->line, d->path,
                  fmt::format("{} directions need a directional spreading (spreading > 0); a long-crested sea has "
                              "one direction",
                              n));
      }
    }
    if (w->spreading_s > 0 && w->n_directions < 5) {  // spread evenly over the circle: 2 would be +-90 deg
      const auto e = s.Find("spreading");
      rep.Error(e->line, e->path,
                "a short-crested sea (spreading > 0) needs directions >= 5, spread evenly around the circle (e.g. "
                "'directions: 21'; an odd count puts one at the mean direction); a long-crested "
                "one has spreading 0");
    }
    const size_t freqs = w->n_frequencies == 0 ? kDefaultWaveFrequencies : w->n_frequencies;
    if (freqs * w->n_directions > kMaxWaveComponents) {
      const auto e = s.Find("directions") ? s.Find("directions") : s.Find("components");
      rep.Error(e->line, e->path,
                fmt::format("{} frequencies x {} directions exceed the {} components a sea state holds "
                            "(rt_core/sea_state.h)",
                            freqs, w->n_directions, kMaxWaveComponents));
    }
    n = 0;
    if (s.Has("seed") && s.OptionalInteger("seed", &n, kSeed)) w->seed = static_cast<uint64_t>(n);
  }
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

// `seakeeping.panel:` (optional): the live panel coupling (PanelCouplingSpec).
void ReadPanelCoupling(Reporter& rep, const Entry& entry, std::optional<PanelCouplingSpec>* out) {
  Section s(rep, entry);
  if (!s.valid()) return;
  PanelCouplingSpec p;
  constexpr Bound kCount{1, kInf, false, false, "must be >= 1"};
  constexpr Bound kRamp{1, 100, false, false, "must be 1 .. 100 encounter periods"};
  constexpr Bound kStep{0, 10, true, false, "must be > 0 s and <= 10 s"};
  s.OptionalQuantity("time_step", Dim::kTime, &p.time_step_s, kStep);
  for (auto [key, field] : {std::pair{"panels", &p.panels}, std::pair{"n_length", &p.n_length},
                            std::pair{"n_girth", &p.n_girth}}) {
    int v = 0;
    if (s.Has(key) && s.OptionalInteger(key, &v, kCount)) *field = v;
  }
  s.OptionalNumber("panels_per_wavelength", &p.panels_per_wavelength, kPositive);
  s.OptionalNumber("panels_per_short_wavelength", &p.panels_per_short_wavelength, kNonNegative);
  s.OptionalNumber("domain_wavelengths", &p.domain_wavelengths, kPositive);
  s.OptionalNumber("beach_wavelengths", &p.beach_wavelengths, kPositive);
  for (auto [key, field] : {std::pair{"max_fs_panel", &p.max_fs_panel_m}, std::pair{"min_domain", &p.min_domain_m}}) {
    double v = 0;
    if (s.Has(key) && s.OptionalQuantity(key, Dim::kLength, &v, kPositive)) *field = v;
  }
  s.OptionalNumber("downstream_wavelengths", &p.downstream_wavelengths, kNonNegative);
  s.OptionalInteger("downstream_column_density", &p.downstream_column_density, kCount);
  s.OptionalInteger("ramp_periods", &p.ramp_periods, kRamp);
  s.OptionalQuantity("restart_gap", Dim::kTime, &p.restart_gap_s, kPositive);
  s.OptionalQuantity("blend_time", Dim::kTime, &p.blend_time_s, kPositive);
  s.OptionalQuantity("max_result_age", Dim::kTime, &p.max_result_age_s, kPositive);
  const size_t before = rep.count();
  s.Finish();
  if (rep.count() == before) *out = p;
}

// What the panel coupling needs beyond its own section: a hull to mesh and the design wave.
void CheckPanelCoupling(Reporter& rep, const Entry& seakeeping, const Scenario& sc, bool ship_ok) {
  Section s(rep, seakeeping);
  const auto e = s.Find("panel");
  if (!e || !ship_ok) return;
  const auto hull = LoadHullGeometry(sc.ship_file);
  if (hull && !*hull) {
    rep.Error(e->line, e->path,
              fmt::format("the panel solver meshes the hull from the ship file's `hull_geometry:` section, and {} has "
                          "none",
                          sc.ship_file));
  }
  const WaveEnvironment& w = sc.initial_waves;
  if (!w.regular() || !(w.height_m > 0)) {
    rep.Error(e->line, e->path,
              "the panel solver's free surface is sized for the initial sea, which must be a regular wave "
              "(`initial.waves: {height, period or wavelength_ratio, direction}`); irregular seas and calm water run "
              "on the table model alone");
  }
}

// `seakeeping:` (optional): `database: <file relative to the scenario>` or `database: none`; `panel:` (optional).
void ReadSeakeeping(Reporter& rep, const Entry& entry, const std::string& scenario_file, std::string* database,
                    std::optional<PanelCouplingSpec>* panel) {
  Section s(rep, entry);
  if (!s.valid()) return;
  if (const auto p = s.Find("panel")) ReadPanelCoupling(rep, *p, panel);
  std::string db;
  if (s.String("database", &db)) {
    if (db != "none") {
      fs::path p(db);
      if (p.is_relative()) p = fs::path(scenario_file).parent_path() / p;
      const std::string resolved = p.lexically_normal().string();
      std::error_code ec;
      const auto e = s.Find("database");
      if (!fs::is_regular_file(resolved, ec)) {
        rep.Error(e->line, e->path,
                  fmt::format("hydrodynamic database '{}' (resolved against the scenario's directory) does not exist "
                              "or is not a file; give a NetCDF file (config/hydro/*.nc) or 'none'",
                              resolved));
      } else {
        *database = resolved;
      }
    }
  }
  s.Finish();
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
      ReadWaves(rep, c, ship_ok ? &sc.ship : nullptr, &tc.command.waves);
      const WaveEnvironment& w = tc.command.waves;
      if (!w.regular() && (w.n_frequencies == 0 ? kDefaultWaveFrequencies : w.n_frequencies) > kMaxLiveWaveFrequencies)
        rep.Error(c.line, c.path,
                  fmt::format("a sea state set during the run is built inside one tick: at most {} frequency "
                              "components (initial.waves may have more)",
                              kMaxLiveWaveFrequencies));
    }
    ev.Finish();
    script->push_back(tc);
  }
}

void ReadScenarioDocument(Reporter& rep, const YAML::Node& root, const std::string& ship_override, Scenario* sc) {
  Section top(rep, root, "", 0);
  if (!top.valid()) return;
  if (top.Has("ship") && !top.Has("scenario")) {
    rep.Error(0, "", "this is a ship file (top-level 'ship:'), not a scenario file");
    return;
  }
  bool duration_ok = false, dt_ok = false, dt_given = false;
  bool ship_ok = false;
  bool waves_ok = true;  // initial.waves (or the top-level waves:) absent or valid
  int initial_waves_line = 0;
  if (const auto e = top.Require("scenario", "section with name, ship, dt and duration")) {
    Section s(rep, *e);
    if (s.valid()) {
      s.String("name", &sc->name);
      std::string ship;
      if (s.String("ship", &ship)) {
        // --ship: the same scenario on another ship file (given relative to the working directory)
        fs::path ship_path(ship_override.empty() ? ship : ship_override);
        if (ship_path.is_relative() && ship_override.empty()) ship_path = fs::path(sc->file).parent_path() / ship_path;
        sc->ship_file = ship_path.lexically_normal().string();
        auto loaded = LoadShip(sc->ship_file);
        const auto entry = s.Find("ship");
        if (loaded) {
          sc->ship = std::move(*loaded);
          ship_ok = true;
        } else {
          rep.Error(entry->line, entry->path,
                    fmt::format("ship file '{}'{} is invalid ({} error{})", sc->ship_file,
                                ship_override.empty() ? "" : " (--ship)", loaded.error().size(),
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
      if (const auto w = s.Find("waves")) {
        initial_waves_line = w->line;
        waves_ok = ReadWaves(rep, *w, ship_ok ? &sc->ship : nullptr, &sc->initial_waves);
      }
      s.Finish();
    }
  }
  // `waves:` at the top level: the sea from the start, the same as initial.waves (the scenario's waves section of
  // docs/operating.md; `shipsim run --waves` overrides either); one of the two, not both
  if (const auto w = top.Find("waves")) {
    if (initial_waves_line > 0) {
      rep.Error(w->line, w->path,
                fmt::format("the sea from the start is given twice: here and in initial.waves (line {}); keep one",
                            initial_waves_line));
    } else {
      waves_ok = ReadWaves(rep, *w, ship_ok ? &sc->ship : nullptr, &sc->initial_waves);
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
  if (const auto e = top.Find("seakeeping")) {
    ReadSeakeeping(rep, *e, sc->file, &sc->hydro_database, &sc->panel);
    if (sc->panel) CheckPanelCoupling(rep, *e, *sc, ship_ok);
  }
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
      if (s.Has("execute")) {
        if (const auto ex = s.Enum("execute", kExecutes); ex == 1u) {
          m.execute = ManeuverSpec::Execute::kWaveTroughMidship;
          const WaveEnvironment& w = sc->initial_waves;
          if (waves_ok && (!w.regular() || !(w.height_m > 0) || !(w.period_s > 0))) {
            const auto e = s.Find("execute");
            rep.Error(e->line, e->path,
                      "wave_trough_midship needs regular waves from the start: an initial.waves with height > 0 "
                      "and spectrum: regular");
          }
        }
      }
      if (const auto ap = s.Find("approach_autopilot")) {  // heading hold before the execute
        Section a(rep, *ap);
        if (a.valid()) {
          auto& pid = m.approach_autopilot;
          pid.enabled = true;
          a.Number("kp", &pid.kp, kPositive);
          a.Quantity("kd", Dim::kTime, &pid.kd_s, kNonNegative);
          a.OptionalQuantity("ti", Dim::kTime, &pid.ti_s, kNonNegative);
          a.Quantity("max_rudder", Dim::kAngle, &pid.max_rudder_rad, kRudderLimit);
          a.Finish();
        }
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

bool HasTopKey(const YAML::Node& root, std::string_view key) {
  if (!root.IsMap()) return false;
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  }
  return false;
}

}  // namespace

std::expected<Scenario, Diagnostics> LoadScenarioFile(const std::string& path, const std::string& ship_override) {
  return Guarded(path, [&]() -> std::expected<Scenario, Diagnostics> {
    Reporter rep(path);
    Scenario sc;
    sc.file = path;
    if (const auto root = ParseFile(rep, path)) ReadScenarioDocument(rep, *root, ship_override, &sc);
    if (!rep.ok()) return std::unexpected(rep.Take());
    return sc;
  });
}

std::expected<WaveEnvironment, Diagnostics> ParseWavesOption(const std::string& text, const ShipParams& ship,
                                                             const std::string& source) {
  Reporter rep(source);  // the text is a one-line file: its diagnostics are on line 1
  if (text == "calm") return WaveEnvironment{};
  try {
    const YAML::Node node = YAML::Load(text);
    if (!node.IsMap()) {
      rep.Error(1, "waves",
                fmt::format("expected 'calm' or a mapping in the syntax of a scenario's waves: section, such as "
                            "'{{height: 3.5 m, period: 8.9 s, direction: 180 deg}}', got '{}'",
                            text));
      return std::unexpected(rep.Take());
    }
    WaveEnvironment w;
    ReadWaves(rep, Entry{"waves", 1, node, "waves"}, &ship, &w);
    if (!rep.ok()) return std::unexpected(rep.Take());
    return w;
  } catch (const YAML::Exception& e) {
    rep.Error(1, "waves", fmt::format("not YAML: {} (give e.g. '{{height: 3.5 m, period: 8.9 s, direction: 180 deg}}')",
                                      e.msg));
    return std::unexpected(rep.Take());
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
    if (HasTopKey(*root, "autopilot")) {  // the reference autopilot's gains (config/autopilot/)
      auto r = LoadAutopilotGainsFile(path);
      return r ? Diagnostics{} : std::move(r.error());
    }
    rep.Error(0, "", "neither a ship file (top-level 'ship:'), a scenario file (top-level 'scenario:') nor an "
                     "autopilot gains file (top-level 'autopilot:')");
    return rep.Take();
  } catch (const std::exception& e) {
    return InternalError(path, e.what());
  } catch (...) {
    return InternalError(path, "unknown exception");
  }
}

}  // namespace shipsim::config

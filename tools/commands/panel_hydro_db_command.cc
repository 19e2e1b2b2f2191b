#include "tools/commands/panel_hydro_db_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "config/hydro_db_file.h"
#include "rt_core/panel/wave_response.h"
#include "rt_core/seakeeping/hydro_db.h"
#include "tools/commands/panel_drift_setup.h"

extern "C" void openblas_set_num_threads(int num_threads);  // OpenBLAS (the BLAS Eigen uses: EIGEN_USE_BLAS)

namespace shipsim::tools {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::array<double, 6> kMirror = {1, -1, 1, -1, 1, -1};  // port-starboard: sway, roll, yaw change sign

std::mutex g_print;
void Progress(const std::string& s) {
  std::lock_guard<std::mutex> lock(g_print);
  std::fprintf(stderr, "shipsim panel hydro-db: %s\n", s.c_str());
}
int Fail(int code, const std::string& msg) {
  Progress(msg);
  return code;
}

struct Key {
  double speed_mps = 0, heading_deg = 0, lambda_over_l = 0;
  std::string Text() const {
    return fmt::format("U {:g} m/s, heading {:g}, lambda/L {:g}", speed_mps, heading_deg, lambda_over_l);
  }
  std::string Id() const { return fmt::format("{:.9g}|{:.9g}|{:.9g}", speed_mps, heading_deg, lambda_over_l); }
};

struct Result {
  std::array<std::complex<double>, 6> rao{};
  std::array<double, 6> drift{};
  bool near_critical_tau = false;
  double wall_s = 0;
};

// What a case's result depends on besides its key: the body, its set-up and the time-domain settings. A case in
// FILE.cases.jsonl with another fingerprint is not reused.
std::string Fingerprint(const PanelHydroDbOptions& o, const DriftSetup& s, int n_body) {
  const PanelDriftOptions& r = o.run;
  std::string modes;
  for (bool m : s.modes) modes += m ? '1' : '0';
  return fmt::format(
      "body {} n_body {} mass {:.9g} ref {:.9g},{:.9g},{:.9g} b44 {:.9g} modes {} | ppw {:.9g} ppsw {:.9g} "
      "domain {:.9g} "
      "min_domain {:.9g} beach {:.9g}/{:.9g} max_fs {:.9g} spp {} periods {}/{}/{} zero_speed_fs {} solve {} det {}"
      "{}",
      r.body.body, n_body, s.mass_kg, s.ref.x(), s.ref.y(), s.ref.z(), s.b44, modes, r.panels_per_wavelength,
      r.panels_per_short_wavelength, r.domain_wavelengths, r.min_domain_m.value_or(-1), r.beach_wavelengths,
      r.beach_strength, r.max_fs_panel_m.value_or(-1), r.steps_per_period, r.periods, r.ramp_periods,
      r.analysis_periods, r.zero_speed_free_surface, r.solve_mode, r.deterministic,
      // (only when set: the fingerprints of databases built before these options stay valid)
      r.downstream_wavelengths != 0 || r.downstream_column_density != 1
          ? fmt::format(" downstream {:.9g}/{}", r.downstream_wavelengths, r.downstream_column_density)
          : std::string());
}

nlohmann::json ResultJson(const Key& k, const std::string& fingerprint, const Result& r) {
  nlohmann::json rao = nlohmann::json::array(), drift = nlohmann::json::array();
  for (int d = 0; d < 6; ++d) {
    rao.push_back({r.rao[static_cast<std::size_t>(d)].real(), r.rao[static_cast<std::size_t>(d)].imag()});
    drift.push_back(r.drift[static_cast<std::size_t>(d)]);
  }
  return {{"speed_mps", k.speed_mps}, {"heading_deg", k.heading_deg}, {"lambda_over_l", k.lambda_over_l},
          {"fingerprint", fingerprint}, {"rao", rao}, {"drift", drift},
          {"near_critical_tau", r.near_critical_tau}, {"wall_s", r.wall_s}};
}

// The cases an earlier run finished (FILE.cases.jsonl): each with its key and fingerprint. Lines that do not parse
// (an interrupted write) are counted in `broken`.
struct Done {
  Key key;
  std::string fingerprint;
  Result result;
};
std::vector<Done> ReadDone(const std::string& path, int& broken) {
  std::vector<Done> done;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      Done d;
      d.key = {j.at("speed_mps").get<double>(), j.at("heading_deg").get<double>(), j.at("lambda_over_l").get<double>()};
      d.fingerprint = j.at("fingerprint").get<std::string>();
      for (int k = 0; k < 6; ++k) {
        d.result.rao[static_cast<std::size_t>(k)] = {j.at("rao").at(k).at(0).get<double>(),
                                                     j.at("rao").at(k).at(1).get<double>()};
        d.result.drift[static_cast<std::size_t>(k)] = j.at("drift").at(k).get<double>();
      }
      d.result.near_critical_tau = j.at("near_critical_tau").get<bool>();
      d.result.wall_s = j.at("wall_s").get<double>();
      done.push_back(std::move(d));
    } catch (const std::exception&) {
      ++broken;
    }
  }
  return done;
}

}  // namespace

bool PanelCaseDiverged(const std::array<std::complex<double>, 6>& rao, const std::array<double, 6>& drift,
                       double length_m, double rho_kgpm3, double g_mps2) {
  const double f_max = rho_kgpm3 * g_mps2 * length_m * length_m, m_max = f_max * length_m;
  for (std::size_t d = 0; d < 6; ++d) {
    const double a = std::abs(rao[d]);
    if (!std::isfinite(rao[d].real()) || !std::isfinite(rao[d].imag()) || !std::isfinite(drift[d])) return true;
    if (a > (d < 3 ? 10.0 : 1.0)) return true;
    if (std::abs(drift[d]) > (d < 3 ? f_max : m_max)) return true;
  }
  return false;
}

namespace {

std::optional<std::string> CheckOptions(const PanelHydroDbOptions& o) {
  if (o.speeds_mps.empty() && o.froude_numbers.empty())
    return "give the forward speeds as --speeds LIST [m/s], --froude-numbers LIST or both (0: zero speed)";
  for (double u : o.speeds_mps)
    if (!(std::isfinite(u) && u >= 0 && u < 30)) return fmt::format("--speeds {}: expected 0 <= U < 30 m/s", u);
  for (double f : o.froude_numbers)
    if (!(std::isfinite(f) && f >= 0 && f <= 1)) return fmt::format("--froude-numbers {}: expected 0 <= Fn <= 1", f);
  if (o.headings_deg.empty()) return "--headings: give at least one heading in 0..180 [deg] (180 head seas)";
  for (double h : o.headings_deg)
    if (!(std::isfinite(h) && h >= 0 && h <= 180))
      return fmt::format("--headings {}: expected 0..180 deg (the other side follows by symmetry)", h);
  if (o.run.lambda_over_l.empty()) return "--lambda-over-l: give at least one wavelength / Lpp";
  if (o.out.empty()) return "--out FILE: the database file to write";
  if (o.jobs < 1 || o.jobs > 64) return fmt::format("--jobs {}: expected 1..64", o.jobs);
  if (o.run.radiation) return "--radiation does not apply to a database";
  if (o.run.fixed) return "--fixed does not apply: the database holds the free ship's RAOs";
  return std::nullopt;
}

// The sorted, duplicate-free values of v.
std::vector<double> Axis(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

int PanelHydroDbMain(const PanelHydroDbOptions& opt) {
  PanelMeshOptions mo = opt.run.body;
  mo.no_free_surface = true;
  if (auto bad = CheckOptions(opt)) return Fail(2, *bad);
  {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(mo.body, ec)) {
      auto built = BuildPanelMesh(mo, {});
      if (!built) return Fail(built.error().exit_code, built.error().message);
      return Fail(2, mo.body + ": a ship file with hull_geometry is needed (the analytic bodies have no database)");
    }
  }
  PanelDriftOptions check = opt.run;
  check.heading_deg = 180;
  check.froude_number = 0.1;  // the downstream options' checks: the database's speeds are checked on their own
  if (auto bad = CheckPanelDriftOptions(check, false)) return Fail(2, *bad);
  auto built = BuildPanelBody(mo, Progress);
  if (!built) return built.error();
  const PanelMeshResult& body = *built;
  if (body.kind != "ship") return Fail(2, mo.body + ": not a ship file");
  const double g = body.g_mps2, lpp = FroudeLength(body);

  std::vector<double> speeds = opt.speeds_mps;
  for (double f : opt.froude_numbers) speeds.push_back(f * std::sqrt(g * lpp));
  speeds = Axis(speeds);
  const std::vector<double> headings = Axis(opt.headings_deg), lambdas = Axis(opt.run.lambda_over_l);

  // one set-up per speed (at speed the ship is held in yaw: panel_drift_command.h)
  std::vector<DriftSetup> setups;
  std::vector<std::string> fingerprints;
  for (double u : speeds) {
    PanelDriftOptions o = opt.run;
    o.froude_number = u / std::sqrt(g * lpp);
    auto s = BuildDriftSetup(o, body, Progress);
    if (!s) return Fail(s.error().first, s.error().second);
    fingerprints.push_back(Fingerprint(opt, *s, body.body.size()));
    setups.push_back(std::move(*s));
  }

  // the grid, and what an earlier run left
  const std::string cases_path = opt.out + ".cases.jsonl";
  std::map<std::string, Result> results;
  int other = 0, broken = 0;
  for (const Done& d : ReadDone(cases_path, broken)) {
    std::size_t i = 0;
    while (i < speeds.size() && std::abs(speeds[i] - d.key.speed_mps) > 1e-9 * std::max(1.0, speeds[i])) ++i;
    if (i < speeds.size() && d.fingerprint == fingerprints[i]) results[d.key.Id()] = d.result;
    else ++other;
  }
  struct Task {
    Key key;
    std::size_t setup = 0;
  };
  std::vector<Task> tasks;
  const std::size_t total = speeds.size() * headings.size() * lambdas.size();
  for (std::size_t i = 0; i < speeds.size(); ++i)
    for (double h : headings)
      for (double l : lambdas) {
        const Key k{speeds[i], h, l};
        if (!results.count(k.Id())) tasks.push_back({k, i});
      }
  const std::size_t reused = total - tasks.size();
  Progress(fmt::format("{} cases ({} speeds x {} headings x {} wavelengths); {} reused from {}{}{}", total,
                       speeds.size(), headings.size(), lambdas.size(), reused, cases_path,
                       broken ? fmt::format("; {} interrupted lines not used", broken) : "",
                       other ? fmt::format("; {} cases of other settings or speeds not reused", other) : ""));
  {
    std::error_code ec;
    const auto dir = std::filesystem::path(opt.out).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  }
  bool ends_in_newline = true;  // an interrupted last line: start the next on a line of its own
  {
    std::ifstream in(cases_path, std::ios::binary | std::ios::ate);
    if (in && in.tellg() > 0) {
      in.seekg(-1, std::ios::end);
      ends_in_newline = in.get() == '\n';
    }
  }
  std::ofstream cases(cases_path, std::ios::app);
  if (!cases) return Fail(1, fmt::format("--out {}: cannot write {}", opt.out, cases_path));
  if (!ends_in_newline) cases << "\n";

  const int jobs = std::min<int>(opt.jobs, std::max<int>(1, static_cast<int>(tasks.size())));
  // one case per core; by the flag, not the cases left, so that a resumed run computes as the first did
  if (opt.jobs > 1) openblas_set_num_threads(1);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex results_mutex;
  std::string failure;
  std::size_t finished = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::size_t i = next++; i < tasks.size() && !stop; i = next++) {
      const Task& t = tasks[i];
      const DriftSetup& s = setups[t.setup];
      const double omega = std::sqrt(2 * kPi * g / (t.key.lambda_over_l * s.lc));
      const panel::WaveResponseSettings w = DriftCaseSettings(s, opt.run, omega, t.key.heading_deg, t.key.speed_mps);
      const auto c0 = std::chrono::steady_clock::now();
      auto r = panel::RunWaveResponse(body.body, w);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
      std::lock_guard<std::mutex> lock(results_mutex);
      if (!r) {
        if (failure.empty()) failure = fmt::format("{}: {}", t.key.Text(), r.error());
        stop = true;
        return;
      }
      Result res;
      for (int d = 0; d < 6; ++d) {
        res.rao[static_cast<std::size_t>(d)] = r->motion(d);
        res.drift[static_cast<std::size_t>(d)] = r->drift.total(d);
      }
      res.near_critical_tau = r->near_critical_tau;
      res.wall_s = wall;
      results[t.key.Id()] = res;
      cases << ResultJson(t.key, fingerprints[t.setup], res).dump() << "\n";
      cases.flush();
      ++finished;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double left = elapsed / static_cast<double>(finished) * static_cast<double>(tasks.size() - finished);
      Progress(fmt::format("[{}/{}] {}: sigma_x {:.3g}, heave {:.3g}, pitch/kA {:.3g}{} ({:.0f} s; about {:.0f} s "
                           "left)", reused + finished, total, t.key.Text(),
                           -r->drift.total(0) / (s.force_scale), std::abs(r->motion(2)),
                           std::abs(r->motion(4)) / r->k_1pm, r->near_critical_tau ? " NEAR tau = 1/4" : "", wall,
                           left));
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  cases.close();
  if (!failure.empty())
    return Fail(1, failure + fmt::format(" ({} cases finished are kept in {}: a rerun resumes)", results.size(),
                                         cases_path));

  // ---- the database: the headings completed by symmetry ----
  seakeeping::HydroDatabase db;
  db.body_name = body.name;
  db.rho_kgpm3 = body.rho_kgpm3;
  db.g_mps2 = g;
  db.water_depth_m = std::numeric_limits<double>::infinity();
  db.motion_reference_m = {setups[0].ref.x(), setups[0].ref.y(), setups[0].ref.z()};
  db.forward_speed_mps = speeds;
  struct Dir {
    double rad;
    double heading_deg;
    bool mirrored;
  };
  std::vector<Dir> dirs;
  for (double h : headings) {
    dirs.push_back({h * kPi / 180, h, false});
    if (h > 0 && h < 180) dirs.push_back({(360 - h) * kPi / 180, h, true});
  }
  std::sort(dirs.begin(), dirs.end(), [](const Dir& a, const Dir& b) { return a.rad < b.rad; });
  for (const Dir& d : dirs) db.wave_direction_rad.push_back(d.rad);
  std::vector<double> lam_by_omega = lambdas;  // omega ascending: lambda descending
  std::reverse(lam_by_omega.begin(), lam_by_omega.end());
  for (double l : lam_by_omega) db.omega_radps.push_back(std::sqrt(2 * kPi * g / (l * lpp)));
  db.rao.assign(db.ns() * db.nb() * db.nw() * 6, {});
  db.drift.assign(db.ns() * db.nb() * db.nw() * 6, 0.0);
  std::vector<std::string> near, diverged;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t si = 0; si < db.ns(); ++si)
    for (std::size_t b = 0; b < db.nb(); ++b)
      for (std::size_t w = 0; w < db.nw(); ++w) {
        const Key k{speeds[si], dirs[b].heading_deg, lam_by_omega[w]};
        const Result& r = results.at(k.Id());
        if (r.near_critical_tau && !dirs[b].mirrored) near.push_back(k.Text());
        const bool bad = PanelCaseDiverged(r.rao, r.drift, lpp, body.rho_kgpm3, g);
        if (bad && !dirs[b].mirrored) diverged.push_back(k.Text());
        for (int d = 0; d < 6; ++d) {
          const double m = dirs[b].mirrored ? kMirror[static_cast<std::size_t>(d)] : 1.0;
          db.rao[db.Index(si, b, w, d)] = bad ? std::complex<double>(nan, nan) : m * r.rao[static_cast<std::size_t>(d)];
          db.drift[db.Index(si, b, w, d)] = bad ? nan : m * r.drift[static_cast<std::size_t>(d)];
        }
      }
  std::string speeds_text, heads_text, lam_text;
  for (double u : speeds) speeds_text += fmt::format("{:g} ", u);
  for (double h : headings) heads_text += fmt::format("{:g} ", h);
  for (double l : lambdas) lam_text += fmt::format("{:g} ", l);
  db.provenance = fmt::format(
      "shipsim panel hydro-db: the time-domain Rankine panel solver (Neumann-Kelvin at speed; docs/forward_speed.md), "
      "{} free (held in yaw at speed), RAOs and the mean drift of eq. (9) by direct pressure integration about G; "
      "speeds [m/s] {}, headings [deg] {}(the other side by port-starboard symmetry), lambda/L {}; settings: {}{}{}",
      body.name, speeds_text, heads_text, lam_text, fingerprints[0],
      near.empty() ? "" : "; near tau = 1/4 (no periodic solution): " + fmt::format("{}", fmt::join(near, "; ")),
      diverged.empty() ? ""
                       : "; diverged, written as NaN (unknown): " + fmt::format("{}", fmt::join(diverged, "; ")));
  if (auto wr = config::WriteHydroDatabase(db, opt.out); !wr) return Fail(1, wr.error());
  Progress(fmt::format("wrote {} ({} speeds x {} directions x {} frequencies; {} cases run now, {} reused)", opt.out,
                       db.ns(), db.nb(), db.nw(), finished, reused));
  if (!near.empty())
    Progress(fmt::format("near tau = 1/4, no periodic solution (in the file all the same): {}", fmt::join(near, "; ")));
  if (!diverged.empty())
    Progress(fmt::format("diverged (no first-order solution; written as NaN, unknown): {}", fmt::join(diverged, "; ")));
  return 0;
}

CommandHandler AddPanelHydroDbCommand(CLI::App* panel) {
  auto [c, opt] = NewCommand<PanelHydroDbOptions>(panel, "hydro-db",
      "A hydrodynamic database (docs/hydro_database.md) from the panel solver for a ship file: RAOs and mean drift "
      "per forward speed, heading and wavelength, each case a `panel drift` run of the free ship; the headings "
      "0..180 completed by symmetry; resumable (FILE.cases.jsonl), one case per worker thread (--jobs)");
  AddPanelBodyOptions(c, &opt->run.body);
  c->add_option("--speeds", opt->speeds_mps, "forward speeds [m/s], comma separated")->delimiter(',');
  c->add_option("--froude-numbers", opt->froude_numbers, "or the speeds as U / sqrt(g Lpp), comma separated")
      ->delimiter(',');
  c->add_option("--headings", opt->headings_deg,
                "headings [deg] in 0..180, comma separated (180 head seas, 90 beam seas from starboard)")
      ->delimiter(',');
  c->add_option("--lambda-over-l", opt->run.lambda_over_l, "wavelength / Lpp, comma separated")->delimiter(',');
  c->add_option("--out", opt->out, "the database file to write (NetCDF-4); the cases go to FILE.cases.jsonl");
  c->add_option("--jobs", opt->jobs, "cases at once, one per worker thread")->capture_default_str();
  c->add_option("--dof", opt->run.dof, "free modes (default: all six, yaw held at speed)")->delimiter(',');
  c->add_option("--roll-damping-ratio", opt->run.roll_damping_ratio,
                "viscous roll damping, fraction of critical (default: the ship file's)");
  const std::string g = "Time domain (the ship defaults of `panel drift`)";
  c->add_option("--panels-per-wavelength", opt->run.panels_per_wavelength)->capture_default_str()->group(g);
  auto* ppsw = c->add_option("--panels-per-short-wavelength", opt->run.panels_per_short_wavelength,
                             "[2 at speed, as panel drift]")->group(g);
  c->add_option("--steps-per-period", opt->run.steps_per_period)->capture_default_str()->group(g);
  AddDownstreamOptions(c, &opt->run, g);
  c->add_option("--periods", opt->run.periods)->capture_default_str()->group(g);
  c->add_option("--ramp-periods", opt->run.ramp_periods)->capture_default_str()->group(g);
  c->add_option("--analysis-periods", opt->run.analysis_periods)->capture_default_str()->group(g);
  auto* domain = c->add_option("--domain-wavelengths", opt->run.domain_wavelengths, "[3; 2 with any speed]")->group(g);
  auto* beach = c->add_option("--beach-wavelengths", opt->run.beach_wavelengths, "[1.5; 1 with any speed]")->group(g);
  c->add_option("--max-fs-panel", opt->run.max_fs_panel_m)->group(g);
  c->add_flag("--zero-speed-free-surface", opt->run.zero_speed_free_surface)->group(g);
  c->add_flag("--deterministic", opt->run.deterministic)->group(g);
  // the ship defaults of panel drift (panel_drift_command.cc); one free surface rule for the whole grid
  opt->run.panels_per_wavelength = 12;
  opt->run.periods = 16;
  opt->run.ramp_periods = 4;
  opt->run.analysis_periods = 6;
  return {c, [opt, ppsw, domain, beach] {
            PanelHydroDbOptions o = *opt;
            if (!o.run.body.panels && !o.run.body.n_length && !o.run.body.n_girth) o.run.body.panels = 40;
            auto positive = [](double v) { return v > 0; };
            const bool moving = std::any_of(o.speeds_mps.begin(), o.speeds_mps.end(), positive) ||
                                std::any_of(o.froude_numbers.begin(), o.froude_numbers.end(), positive);
            if (domain->count() == 0) o.run.domain_wavelengths = moving ? 2 : 3;
            if (beach->count() == 0) o.run.beach_wavelengths = moving ? 1 : 1.5;
            if (ppsw->count() == 0) o.run.panels_per_short_wavelength = 2;
            return PanelHydroDbMain(o);
          }};
}

}  // namespace shipsim::tools

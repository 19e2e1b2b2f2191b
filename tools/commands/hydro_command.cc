#include "tools/commands/hydro_command.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "config/config.h"
#include "config/hydro_db_file.h"

namespace shipsim::tools {
namespace {

int Fail(const char* sub, int code, const std::string& msg) {
  std::fprintf(stderr, "shipsim hydro %s: %s\n", sub, msg.c_str());
  return code;
}

std::string Range(const std::vector<double>& v, double scale, const char* unit) {
  if (v.empty()) return "none";
  if (v.size() == 1) return fmt::format("1 value: {:.6g} {}", v[0] * scale, unit);
  return fmt::format("{} values, {:.6g} .. {:.6g} {}", v.size(), v.front() * scale, v.back() * scale, unit);
}

}  // namespace

std::string HydroInfoText(const seakeeping::HydroDatabase& db) {
  std::string s;
  auto line = [&](const std::string& l) {
    s.append(l);
    s.push_back('\n');
  };
  line(fmt::format("body: {}", db.body_name.empty() ? "(unnamed)" : db.body_name));
  line(fmt::format("format version: {}", db.format_version));
  line(fmt::format("rho {} kg/m^3, g {} m/s^2, water depth {} m", db.rho_kgpm3, db.g_mps2, db.water_depth_m));
  line(fmt::format("motion reference point (seakeeping frame): x {} m, y {} m, z {} m", db.motion_reference_m[0],
                   db.motion_reference_m[1], db.motion_reference_m[2]));
  line(fmt::format("forward_speed: {}", Range(db.forward_speed_mps, 1, "m/s")));
  line(fmt::format("wave_direction: {}",
                   Range(db.wave_direction_rad, 180 / std::numbers::pi, "deg (travel to, ccw from bow; 180 head)")));
  line(fmt::format("omega: {}", Range(db.omega_radps, 1, "rad/s (wave frequency)")));
  line(fmt::format("rao: {}", db.has_rao() ? "present" : "absent"));
  line(fmt::format("excitation_force: {}", db.excitation.empty() ? "absent" : "present"));
  line(fmt::format("added_mass, radiation_damping: {}", db.added_mass.empty() ? "absent" : "present"));
  if (db.has_drift()) {
    static const char* names[6] = {"X", "Y", "Z", "K", "M", "N"};
    std::string known;
    for (int d = 0; d < 6; ++d) {
      bool any = false;
      for (size_t i = static_cast<size_t>(d); i < db.drift.size(); i += 6) any = any || !std::isnan(db.drift[i]);
      if (any) known.append(known.empty() ? "" : ", ").append(names[d]);
    }
    line(fmt::format("drift_force: present ({} known)", known));
  } else {
    line("drift_force: absent");
  }
  line(fmt::format("provenance: {}", db.provenance));
  return s;
}

int HydroImportVeresMain(const HydroImportVeresOptions& opt) {
  auto db = config::ImportVeres(opt.re1, opt.re2, opt.re8);
  if (!db) return Fail("import-veres", 2, db.error());
  if (!opt.source.empty()) db->provenance.append("; source: ").append(opt.source);
  if (auto w = config::WriteHydroDatabase(*db, opt.out); !w) return Fail("import-veres", 1, w.error());
  auto back = config::LoadHydroDatabase(opt.out);
  if (!back) {
    for (const auto& d : back.error()) std::fprintf(stderr, "%s\n", config::Format(d).c_str());
    return Fail("import-veres", 1, "the written file does not read back");
  }
  std::fprintf(stderr, "shipsim hydro import-veres: wrote %s (%zu speeds, %zu directions, %zu frequencies)\n",
               opt.out.c_str(), db->ns(), db->nb(), db->nw());
  return 0;
}

int HydroInfoMain(const std::string& file) {
  auto db = config::LoadHydroDatabase(file);
  if (!db) {
    for (const auto& d : db.error()) std::fprintf(stderr, "%s\n", config::Format(d).c_str());
    return 2;
  }
  std::fputs(HydroInfoText(*db).c_str(), stdout);
  return 0;
}

int HydroCheckMain(const std::vector<std::string>& files) {
  int bad = 0;
  for (const auto& f : files) {
    auto db = config::LoadHydroDatabase(f);
    if (!db) {
      for (const auto& d : db.error()) std::fprintf(stderr, "%s\n", config::Format(d).c_str());
      ++bad;
    }
  }
  if (bad == 0) std::fprintf(stderr, "%zu file(s) valid\n", files.size());
  return bad == 0 ? 0 : 2;
}

CommandHandler AddHydroCommand(CLI::App* parent) {
  CLI::App* hydro = parent->add_subcommand(
      "hydro", "Hydrodynamic database files (NetCDF-4, Capytaine's layout): import VERES results, show, validate");
  hydro->require_subcommand(1);

  auto imp = std::make_shared<HydroImportVeresOptions>();
  CLI::App* c = hydro->add_subcommand(
      "import-veres", "Convert ShipX/VERES .re1 (motions), .re2 (drift), .re8 (excitation) into a database file");
  c->add_option("--re1", imp->re1, "motion transfer functions (.re1)")->required();
  c->add_option("--re2", imp->re2, "added resistance and drift coefficients (.re2)");
  c->add_option("--re8", imp->re8, "wave excitation transfer functions (.re8)");
  c->add_option("-o,--out", imp->out, "output NetCDF file")->required();
  c->add_option("--source", imp->source, "where the VERES files come from, appended to the provenance");

  auto info_file = std::make_shared<std::string>();
  CLI::App* i = hydro->add_subcommand("info", "Axes, what is present and the provenance of a database file");
  i->add_option("FILE", *info_file, "database file (.nc)")->required();

  auto check_files = std::make_shared<std::vector<std::string>>();
  CLI::App* k = hydro->add_subcommand(
      "check", "Validate database files: exit 0 if all are valid, 2 if not; each error on stderr as "
               "FILE:0: VARIABLE: message");
  k->add_option("FILE", *check_files, "database files (.nc)")->required();

  return {hydro, [=] {
            if (c->parsed()) return HydroImportVeresMain(*imp);
            if (i->parsed()) return HydroInfoMain(*info_file);
            if (k->parsed()) return HydroCheckMain(*check_files);
            return 2;
          }};
}

}  // namespace shipsim::tools

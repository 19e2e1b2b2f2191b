// libFuzzer target: the hydrodynamic database loader (config/hydro_db_file.h LoadHydroDatabase). Two modes, by the
// first byte of the input:
//  - odd: the rest is a file's bytes, written to a scratch file and loaded, if it is a classic NetCDF file
//    ("CDF\x01", "\x02", "\x05": libnetcdf's own parser). Inputs of any other format are skipped: Debian 12's
//    libhdf5 1.10.8, under the NetCDF-4 format, crashes inside nc_open on corrupt HDF5 files within seconds of
//    fuzzing (docs/fuzzing.md; tests/fuzz/known/), which no check of ours can prevent and which would stop every
//    run here.
//  - even: the rest drives the NetCDF API to write a well-formed NetCDF-4 file of any shape: dimensions,
//    variables of any type and rank, global attributes, all named from the names the loader looks for, with
//    values from the input (NaN and infinities included); up to 40 definitions, ended early by a 0xFF byte.
//    libhdf5 writes it, so it reads it; what is fuzzed is our reading and validation of every variable, which a
//    database file from elsewhere can get wrong.
// Checked besides "no crash, no sanitizer report, no exception": a failure has at least one diagnostic, each with a
// message and the file's name; a database that loads passes ValidateHydroDatabase, writes (WriteHydroDatabase)
// and reads back with the same axes.
#include <netcdf.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "config/hydro_db_file.h"
#include "tests/fuzz/fuzz_util.h"

using shipsim::fuzz::Fail;

namespace {

class Bytes {
 public:
  Bytes(const uint8_t* d, size_t n) : d_(d), n_(n) {}
  bool Empty() const { return p_ >= n_; }
  uint8_t U8() { return p_ < n_ ? d_[p_++] : 0; }
  double Number() {  // a menu of meaningful values, or 8 raw bytes
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    static constexpr double kMenu[] = {0,
                                       1,
                                       -1,
                                       0.5,
                                       3.14159265358979,
                                       9.81,
                                       1025,
                                       1e6,
                                       1e-12,
                                       1e300,
                                       -kInf,
                                       kInf,
                                       std::numeric_limits<double>::quiet_NaN(),
                                       2,
                                       0.1,
                                       6.28318530717959};
    const uint8_t k = U8();
    if (k < 200) return kMenu[k % (sizeof kMenu / sizeof kMenu[0])] * (1 + (k / 16) * 0.25);
    double v = 0;
    for (size_t i = 0; i < sizeof v; ++i) reinterpret_cast<uint8_t*>(&v)[i] = U8();
    return v;
  }

 private:
  const uint8_t* d_;
  size_t n_, p_ = 0;
};

constexpr const char* kDims[] = {"forward_speed",  "wave_direction", "omega", "radiating_dof",
                                 "influenced_dof", "complex",        "three", "other"};
constexpr const char* kVars[] = {"forward_speed",
                                 "wave_direction",
                                 "omega",
                                 "radiating_dof",
                                 "influenced_dof",
                                 "complex",
                                 "added_mass",
                                 "radiation_damping",
                                 "excitation_force",
                                 "rao",
                                 "drift_force",
                                 "rho",
                                 "g",
                                 "water_depth",
                                 "inertia_matrix",
                                 "hydrostatic_stiffness",
                                 "body_name",
                                 "motion_reference"};
constexpr const char* kAtts[] = {"shipsim_format_version", "provenance",        "body_name",          "source",
                                 "motion_reference_m",     "capytaine_version", "creation_of_dataset"};
constexpr const char* kStrings[] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw", "re", "im", "", "surge"};
constexpr nc_type kTypes[] = {NC_DOUBLE, NC_DOUBLE, NC_DOUBLE, NC_FLOAT, NC_INT, NC_STRING, NC_CHAR, NC_INT64};

// Writes the file the input describes; false when the NetCDF library refuses a step (then nothing is loaded).
bool WriteStructured(Bytes& b, const std::string& path) {
  int nc = 0;
  if (const int st = nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc); st != NC_NOERR)
    Fail("nc_create failed on " + path + ": " + nc_strerror(st));
  int dims[8];
  size_t dim_len[8];
  bool have_dim[8] = {};
  struct Var {
    int id;
    nc_type type;
    size_t count;
  };
  std::vector<Var> vars;
  bool have_var[sizeof kVars / sizeof kVars[0]] = {};
  for (int op = 0; op < 40 && !b.Empty(); ++op) {
    const uint8_t code = b.U8();
    if (code == 0xFF) break;  // end of the definitions: the values follow
    switch (code % 3) {
      case 0: {  // dimension
        const size_t k = b.U8() % 8;
        if (have_dim[k]) break;
        dim_len[k] = b.U8() % 9;  // 0..8; 0 is an unlimited dimension in NetCDF-4 only when asked: fixed here
        if (dim_len[k] == 0) dim_len[k] = 1;
        if (nc_def_dim(nc, kDims[k], dim_len[k], &dims[k]) != NC_NOERR) break;
        have_dim[k] = true;
        break;
      }
      case 1: {  // variable over up to 5 of the dimensions defined so far
        const size_t k = b.U8() % (sizeof kVars / sizeof kVars[0]);
        if (have_var[k]) break;
        const nc_type t = kTypes[b.U8() % (sizeof kTypes / sizeof kTypes[0])];
        const int rank = b.U8() % 6;
        int vd[5];
        size_t count = 1;
        int r = 0;
        for (int i = 0; i < rank; ++i) {
          const size_t d = b.U8() % 8;
          if (!have_dim[d]) continue;
          vd[r++] = dims[d];
          count *= dim_len[d];
        }
        int id = 0;
        if (nc_def_var(nc, kVars[k], t, r, vd, &id) != NC_NOERR) break;
        have_var[k] = true;
        vars.push_back({id, t, count});
        break;
      }
      default: {  // global attribute
        const char* name = kAtts[b.U8() % (sizeof kAtts / sizeof kAtts[0])];
        const uint8_t kind = b.U8() % 3;
        if (kind == 0) {
          const int v = static_cast<int>(b.U8()) - 1;
          nc_put_att_int(nc, NC_GLOBAL, name, NC_INT, 1, &v);
        } else if (kind == 1) {
          const char* s = kStrings[b.U8() % (sizeof kStrings / sizeof kStrings[0])];
          nc_put_att_text(nc, NC_GLOBAL, name, std::strlen(s), s);
        } else {
          const size_t n = b.U8() % 5;
          double v[4];
          for (size_t i = 0; i < n; ++i) v[i] = b.Number();
          nc_put_att_double(nc, NC_GLOBAL, name, NC_DOUBLE, n, v);
        }
      }
    }
  }
  if (nc_enddef(nc) != NC_NOERR) {
    nc_close(nc);
    return false;
  }
  for (const Var& v : vars) {
    if (v.type == NC_STRING) {
      std::vector<const char*> s(v.count);
      for (auto& x : s) x = kStrings[b.U8() % (sizeof kStrings / sizeof kStrings[0])];
      nc_put_var_string(nc, v.id, s.data());
    } else if (v.type == NC_CHAR) {
      std::vector<char> s(v.count);
      for (auto& x : s) x = static_cast<char>(b.U8());
      nc_put_var_text(nc, v.id, s.data());
    } else {
      std::vector<double> d(v.count);
      for (auto& x : d) x = b.Number();
      nc_put_var_double(nc, v.id, d.data());  // NC_ERANGE for a value the type cannot hold: the fill value stays
    }
  }
  nc_close(nc);
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const shipsim::fuzz::ScratchFile in(".nc");
  static const shipsim::fuzz::ScratchFile out("_out.nc");
  if (size < 1) return 0;
  std::string path;
  if (data[0] & 1) {
    const bool classic =
        size >= 5 && std::memcmp(data + 1, "CDF", 3) == 0 && (data[4] == 1 || data[4] == 2 || data[4] == 5);
    if (!classic) return 0;
    path = in.Write(data + 1, size - 1);
  } else {
    Bytes b(data + 1, size - 1);
    // a new name each time: libhdf5 refuses to create a file it still holds open, and a file it wrote may stay
    // open when libFuzzer reruns an input at once (its leak check)
    static int serial = 0;
    static const struct Cleanup {
      std::string base;
      ~Cleanup() {
        for (const char* k : {".0", ".1"}) std::remove((base + k).c_str());
      }
    } cleanup{in.path()};
    std::remove(path.c_str());
    path = in.path() + "." + std::to_string(++serial % 2);
    std::remove(path.c_str());
    if (!WriteStructured(b, path)) return 0;
  }
  try {
    const auto db = shipsim::config::LoadHydroDatabase(path);
    if (!db) {
      if (db.error().empty()) Fail("LoadHydroDatabase failed with no diagnostic");
      if (std::getenv("SHIPSIM_FUZZ_VERBOSE"))  // to see how far a seed gets: its diagnostics
        for (const auto& d : db.error()) std::fprintf(stderr, "%s\n", shipsim::config::Format(d).c_str());
      for (const auto& d : db.error()) {
        if (d.message.empty()) Fail("LoadHydroDatabase: a diagnostic without a message");
        if (d.file != path) Fail("LoadHydroDatabase: a diagnostic that does not name the file: " + d.file);
      }
      return 0;
    }
    const auto diags = shipsim::config::ValidateHydroDatabase(*db, path);
    if (!diags.empty()) Fail("a loaded database fails validation: " + shipsim::config::Format(diags.front()));
    const auto w = shipsim::config::WriteHydroDatabase(*db, out.path());
    if (!w) Fail("a loaded database does not write: " + w.error());
    const auto back = shipsim::config::LoadHydroDatabase(out.path());
    if (!back) Fail("a written database does not read back: " + shipsim::config::Format(back.error().front()));
    if (back->omega_radps != db->omega_radps || back->wave_direction_rad != db->wave_direction_rad ||
        back->forward_speed_mps != db->forward_speed_mps) {
      Fail("a database changed its axes on the way through a file");
    }
  } catch (const std::exception& e) {
    Fail(std::string("LoadHydroDatabase threw: ") + e.what());
  }
  return 0;
}

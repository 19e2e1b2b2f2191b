// The hydrodynamic database file (config/hydro_db_file.h): the NetCDF round trip, the load-time validation, and the
// conventions of the VERES importer proved against the files themselves.
//
// Sources:
//  - config/hydro/s175_veres.re1/.re2/.re8: ShipX/VERES 4.02.3 strip theory of the S-175, condition T = 9.5 m,
//    from MSS HYDRO/vessels_shipx/s175 (commit 736a3d1, MIT; /work/shared/data/s175_veres/README.md);
//  - the tables of s175_reference.md §5.3a (head seas: heave/zeta, pitch/(k zeta), sigma_aw per speed) and §5.3b
//    (beam seas, zero speed), extracted from the same files by the reference's author;
//  - config/hydro/s175_capytaine_bem.nc: an independent 3D BEM (Capytaine 2.3.1, 1,830 panels, zero speed, about
//    G) of the same ship (/work/shared/data/s175_bem/README.md), and tests/testdata/hydro/rao_*_nodamp.csv, the RAOs
//    the author of that run computed from it;
//  - linear wave theory for the long-wave limits (a ship much shorter than the wave follows the surface).
#include <gtest/gtest.h>
#include <netcdf.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <complex>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "config/hydro_db_file.h"
#include "tests/support/source_dir.h"

namespace shipsim::config {
namespace {

namespace fs = std::filesystem;
using seakeeping::HydroDatabase;
using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// S-175 particulars of the VERES files' header (s175_reference.md §1, §5.1)
constexpr double kRho = 1025, kLpp = 175, kBeam = 25.4;

std::string Hydro(const std::string& name) { return shipsim_test::SourcePath("config/hydro/") + name; }

const HydroDatabase& Veres() {
  static const HydroDatabase db = [] {
    auto r = ImportVeres(Hydro("s175_veres.re1"), Hydro("s175_veres.re2"), Hydro("s175_veres.re8"));
    EXPECT_TRUE(r.has_value()) << r.error();
    return r.value_or(HydroDatabase{});
  }();
  return db;
}

const HydroDatabase& Bem() {
  static const HydroDatabase db = [] {
    auto r = LoadHydroDatabase(Hydro("s175_capytaine_bem.nc"));
    EXPECT_TRUE(r.has_value());
    return r.value_or(HydroDatabase{});
  }();
  return db;
}

size_t DirIndex(const HydroDatabase& db, double beta) {
  for (size_t b = 0; b < db.nb(); ++b)
    if (std::abs(db.wave_direction_rad[b] - beta) < 1e-9) return b;
  ADD_FAILURE() << "no wave direction " << beta / kDeg << " deg";
  return 0;
}

size_t OmegaIndex(const HydroDatabase& db, double omega, double tol) {
  for (size_t w = 0; w < db.nw(); ++w)
    if (std::abs(db.omega_radps[w] - omega) < tol) return w;
  ADD_FAILURE() << "no frequency " << omega;
  return 0;
}

// A complex quantity interpolated linearly in omega (real and imaginary parts).
Complex Interp(const HydroDatabase& db, const std::vector<Complex>& v, size_t s, size_t b, double omega, int d) {
  for (size_t w = 0; w + 1 < db.nw(); ++w) {
    const double w0 = db.omega_radps[w], w1 = db.omega_radps[w + 1];
    if (omega >= w0 && omega <= w1) {
      const double t = (omega - w0) / (w1 - w0);
      return (1 - t) * v[db.Index(s, b, w, d)] + t * v[db.Index(s, b, w + 1, d)];
    }
  }
  ADD_FAILURE() << "omega " << omega << " outside the axis";
  return {};
}

double PhaseDeg(Complex c) { return std::arg(c) / kDeg; }
double PhaseDiffDeg(Complex a, Complex b) { return std::abs(std::arg(a / b)) / kDeg; }

// ------------------------------------------------------------------------------------------------------------------
// Round trip and validation

class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/shipsim_hydro_XXXXXX";
    path_ = mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string File(const std::string& name) const { return (fs::path(path_) / name).string(); }

 private:
  std::string path_;
};

// A small database with every part present and distinct values everywhere.
HydroDatabase Synthetic() {
  HydroDatabase db;
  db.body_name = "box";
  db.provenance = "synthetic, tests/config/hydro_db_test.cc";
  db.rho_kgpm3 = 1025;
  db.g_mps2 = 9.81;
  db.water_depth_m = std::numeric_limits<double>::infinity();
  db.motion_reference_m = {-2.5, 0.0, 0.05};
  db.forward_speed_mps = {0.0, 5.1};
  db.wave_direction_rad = {0.0, kPi / 2, kPi, 1.9 * kPi};
  db.omega_radps = {0.3, 0.55, 0.9};
  const size_t nwave = db.ns() * db.nb() * db.nw() * 6, nrad = db.ns() * db.nw() * 36;
  for (size_t i = 0; i < nwave; ++i) {
    db.rao.emplace_back(std::sin(1.0 + 0.37 * static_cast<double>(i)), std::cos(0.3 * static_cast<double>(i)) / 3);
    db.excitation.emplace_back(1e6 * std::sin(0.11 * static_cast<double>(i)), -2e7 / (1.0 + static_cast<double>(i)));
    db.drift.push_back(i % 6 == 2 ? std::numeric_limits<double>::quiet_NaN() : 1e4 * std::cos(0.7 * double(i)));
  }
  for (size_t i = 0; i < nrad; ++i) {
    db.added_mass.push_back(1e7 * (1.5 + std::sin(0.2 * static_cast<double>(i))));
    db.radiation_damping.push_back(3e6 * (1.1 + std::cos(0.13 * static_cast<double>(i))));
  }
  return db;
}

bool BitEqual(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<uint64_t>(a[i]) != std::bit_cast<uint64_t>(b[i])) return false;
  return true;
}
bool BitEqual(const std::vector<Complex>& a, const std::vector<Complex>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<uint64_t>(a[i].real()) != std::bit_cast<uint64_t>(b[i].real()) ||
        std::bit_cast<uint64_t>(a[i].imag()) != std::bit_cast<uint64_t>(b[i].imag()))
      return false;
  return true;
}

void ExpectSame(const HydroDatabase& a, const HydroDatabase& b) {
  EXPECT_EQ(a.format_version, b.format_version);
  EXPECT_EQ(a.body_name, b.body_name);
  EXPECT_EQ(a.provenance, b.provenance);
  EXPECT_TRUE(BitEqual(std::vector<double>{a.rho_kgpm3, a.g_mps2, a.water_depth_m},
                       std::vector<double>{b.rho_kgpm3, b.g_mps2, b.water_depth_m}));
  EXPECT_TRUE(BitEqual(std::vector<double>(a.motion_reference_m.begin(), a.motion_reference_m.end()),
                       std::vector<double>(b.motion_reference_m.begin(), b.motion_reference_m.end())));
  EXPECT_TRUE(BitEqual(a.forward_speed_mps, b.forward_speed_mps));
  EXPECT_TRUE(BitEqual(a.wave_direction_rad, b.wave_direction_rad));
  EXPECT_TRUE(BitEqual(a.omega_radps, b.omega_radps));
  EXPECT_TRUE(BitEqual(a.rao, b.rao));
  EXPECT_TRUE(BitEqual(a.excitation, b.excitation));
  EXPECT_TRUE(BitEqual(a.drift, b.drift));
  EXPECT_TRUE(BitEqual(a.added_mass, b.added_mass));
  EXPECT_TRUE(BitEqual(a.radiation_damping, b.radiation_damping));
}

TEST(HydroDbFile, RoundTripIsBitExact) {
  TempDir dir;
  const HydroDatabase db = Synthetic();
  const std::string path = dir.File("synthetic.nc");
  ASSERT_TRUE(WriteHydroDatabase(db, path).has_value());
  auto back = LoadHydroDatabase(path);
  ASSERT_TRUE(back.has_value()) << Format(back.error().front());
  ExpectSame(db, *back);
  // and once more: a file written from what was read is the same again
  ASSERT_TRUE(WriteHydroDatabase(*back, dir.File("again.nc")).has_value());
  auto again = LoadHydroDatabase(dir.File("again.nc"));
  ASSERT_TRUE(again.has_value());
  ExpectSame(db, *again);
}

TEST(HydroDbFile, PartsMayBeAbsent) {
  TempDir dir;
  HydroDatabase db = Synthetic();
  db.excitation.clear();
  db.added_mass.clear();
  db.radiation_damping.clear();
  db.drift.clear();
  ASSERT_TRUE(WriteHydroDatabase(db, dir.File("rao_only.nc")).has_value());
  auto back = LoadHydroDatabase(dir.File("rao_only.nc"));
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(back->has_rao());
  EXPECT_FALSE(back->has_drift());
  EXPECT_TRUE(back->excitation.empty());
  EXPECT_TRUE(back->added_mass.empty());
}

// Expects exactly the failure `key` of `path`, its message containing `what`.
void ExpectError(const std::string& path, const std::string& key, const std::string& what) {
  auto r = LoadHydroDatabase(path);
  ASSERT_FALSE(r.has_value()) << "loaded, expected an error on " << key;
  bool found = false;
  std::string all;
  for (const auto& d : r.error()) {
    all.append(Format(d)).append("\n");
    EXPECT_EQ(d.file, path);
    if (d.key == key && d.message.find(what) != std::string::npos) found = true;
  }
  EXPECT_TRUE(found) << "wanted " << key << ": ..." << what << "...; got\n" << all;
}

// Writes the synthetic database and lets `edit` change the file through the NetCDF API.
template <class Edit>
std::string BadFile(const TempDir& dir, const std::string& name, Edit edit) {
  const std::string path = dir.File(name);
  EXPECT_TRUE(WriteHydroDatabase(Synthetic(), path).has_value());
  int nc = -1;
  EXPECT_EQ(nc_open(path.c_str(), NC_WRITE, &nc), NC_NOERR);
  EXPECT_EQ(nc_redef(nc), NC_NOERR);
  edit(nc);
  EXPECT_EQ(nc_close(nc), NC_NOERR);
  return path;
}

int Var(int nc, const char* name) {
  int id = -1;
  EXPECT_EQ(nc_inq_varid(nc, name, &id), NC_NOERR) << name;
  return id;
}

TEST(HydroDbFile, MissingFileAndNotNetcdf) {
  TempDir dir;
  ExpectError(dir.File("nothing.nc"), "", "no such file");
  const std::string text = dir.File("text.nc");
  std::ofstream(text) << "this is not a NetCDF file\n";
  ExpectError(text, "", "not a readable NetCDF file");
}

// Found by tests/fuzz (hydro_db target): a classic-format header whose name length says 4 GiB makes libnetcdf 4.9.0
// calloc that much in nc_open (lazily: a normal process stays small; libFuzzer flags the size). The loader must
// come back with an error naming the file, not crash. The input is the fuzz corpus's file minus its mode byte.
TEST(HydroDbFile, ClassicHeaderWithAHugeNameLength) {
  TempDir dir;
  std::ifstream in(shipsim_test::SourcePath("tests/fuzz/corpus/hydro_db/crash-classic-name-length-4GiB"),
                   std::ios::binary);
  ASSERT_TRUE(in);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1u);
  const std::string file = dir.File("huge_name.nc");
  std::ofstream(file, std::ios::binary) << bytes.substr(1);
  ExpectError(file, "", "not a readable NetCDF file");
}

// Found by tests/fuzz (hydro_db target) in CI at 8534f40: a classic header whose variable declares a rank of
// 1.1e9 makes libnetcdf 4.9.0 malloc 8.9 GB in nc_open, past tools/fuzz's 8 GB limit for the name-length case
// above. The loader now walks a classic header itself before nc_open and bounds every count by the bytes left
// (config/netcdf_classic_header.h): the error names the rank and the byte.
TEST(HydroDbFile, ClassicHeaderWithAHugeRankIsCaughtBeforeNetcdf) {
  TempDir dir;
  for (const auto& [input, what] : std::vector<std::pair<std::string, std::string>>{
           {"oom-classic-rank-1.1e9", "a variable of rank 1107362304 (NetCDF allows 1024)"},
           {"crash-classic-name-length-4GiB", "a dimension name of 4294967295 bytes"},
           {"classic_truncated", "7 variables in a header of 200 bytes"}}) {
    std::ifstream in(shipsim_test::SourcePath("tests/fuzz/corpus/hydro_db/") + input, std::ios::binary);
    ASSERT_TRUE(in) << input;
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 1u);
    const std::string file = dir.File(input + ".nc");
    std::ofstream(file, std::ios::binary) << bytes.substr(1);  // minus the fuzz target's mode byte
    ExpectError(file, "", "a corrupt classic header: " + what);
  }
}

// The header walk must pass every well-formed classic file: the three classic formats (CDF-1, 64-bit offset,
// CDF-5), with an unlimited dimension, attributes of several types on the file and on variables, variables of rank
// 0 to 3. They are not databases, so the loader reports what is missing, never a corrupt header.
TEST(HydroDbFile, WellFormedClassicHeadersPassTheWalk) {
  TempDir dir;
  for (const int format : {0, NC_64BIT_OFFSET, NC_64BIT_DATA}) {
    const std::string file = dir.File("classic_" + std::to_string(format) + ".nc");
    int nc = -1;
    ASSERT_EQ(nc_create(file.c_str(), NC_CLOBBER | format, &nc), NC_NOERR);
    int d_om = 0, d_dir = 0, d_rec = 0, d_len = 0, v = 0;
    ASSERT_EQ(nc_def_dim(nc, "omega", 3, &d_om), NC_NOERR);
    ASSERT_EQ(nc_def_dim(nc, "wave_direction", 2, &d_dir), NC_NOERR);
    ASSERT_EQ(nc_def_dim(nc, "rec", NC_UNLIMITED, &d_rec), NC_NOERR);
    ASSERT_EQ(nc_def_dim(nc, "strlen", 13, &d_len), NC_NOERR);
    ASSERT_EQ(nc_put_att_text(nc, NC_GLOBAL, "title", 9, "a classic"), NC_NOERR);
    const double values[3] = {1, 2, 3};
    ASSERT_EQ(nc_put_att_double(nc, NC_GLOBAL, "values", NC_DOUBLE, 3, values), NC_NOERR);
    const short flags[3] = {1, 2, 3};
    ASSERT_EQ(nc_put_att_short(nc, NC_GLOBAL, "flags", NC_SHORT, 3, flags), NC_NOERR);
    ASSERT_EQ(nc_def_var(nc, "omega", NC_DOUBLE, 1, &d_om, &v), NC_NOERR);
    ASSERT_EQ(nc_put_att_text(nc, v, "units", 5, "rad/s"), NC_NOERR);
    const int dims3[3] = {d_om, d_dir, d_len};
    ASSERT_EQ(nc_def_var(nc, "cube", NC_FLOAT, 3, dims3, &v), NC_NOERR);
    ASSERT_EQ(nc_def_var(nc, "scalar", NC_BYTE, 0, nullptr, &v), NC_NOERR);
    ASSERT_EQ(nc_def_var(nc, "records", NC_INT, 1, &d_rec, &v), NC_NOERR);
    const signed char one = 1;
    ASSERT_EQ(nc_put_att_schar(nc, v, "tiny", NC_BYTE, 1, &one), NC_NOERR);
    ASSERT_EQ(nc_enddef(nc), NC_NOERR);
    const int rec[2] = {4, 5};
    const size_t start = 0, count = 2;
    ASSERT_EQ(nc_put_vara_int(nc, v, &start, &count, rec), NC_NOERR);
    ASSERT_EQ(nc_close(nc), NC_NOERR);
    auto r = LoadHydroDatabase(file);
    ASSERT_FALSE(r.has_value()) << format;
    for (const auto& d : r.error()) {
      EXPECT_EQ(d.message.find("corrupt classic header"), std::string::npos) << format << ": " << d.message;
      EXPECT_EQ(d.message.find("not a readable NetCDF file"), std::string::npos) << format << ": " << d.message;
    }
  }
}

TEST(HydroDbFile, UnsupportedVersion) {
  TempDir dir;
  const auto path = BadFile(dir, "v99.nc", [](int nc) {
    const int v = 99;
    nc_put_att_int(nc, NC_GLOBAL, "shipsim_format_version", NC_INT, 1, &v);
  });
  ExpectError(path, ":shipsim_format_version", "format version 99 is not supported");
}

TEST(HydroDbFile, AxesMustAscendAndDirectionsLieInTheCircle) {
  TempDir dir;
  const auto omega = BadFile(dir, "omega.nc", [](int nc) {
    nc_enddef(nc);
    const double w[3] = {0.3, 0.9, 0.55};
    nc_put_var_double(nc, Var(nc, "omega"), w);
  });
  ExpectError(omega, "omega", "strictly ascending");
  const auto beta = BadFile(dir, "beta.nc", [](int nc) {
    nc_enddef(nc);
    const double b[4] = {0.0, kPi / 2, kPi, 7.0};
    nc_put_var_double(nc, Var(nc, "wave_direction"), b);
  });
  ExpectError(beta, "wave_direction", "outside the allowed range");
  const auto nan_speed = BadFile(dir, "speed.nc", [](int nc) {
    nc_enddef(nc);
    const double u[2] = {0.0, std::numeric_limits<double>::quiet_NaN()};
    nc_put_var_double(nc, Var(nc, "forward_speed"), u);
  });
  ExpectError(nan_speed, "forward_speed", "outside the allowed range");
}

TEST(HydroDbFile, GravityAndDensityMustBePositive) {
  TempDir dir;
  const auto path = BadFile(dir, "g.nc", [](int nc) {
    nc_enddef(nc);
    const double g = -9.81, rho = 0;
    nc_put_var_double(nc, Var(nc, "g"), &g);
    nc_put_var_double(nc, Var(nc, "rho"), &rho);
  });
  ExpectError(path, "g", "must be positive");
  ExpectError(path, "rho", "must be positive");
}

TEST(HydroDbFile, VariablesNeedTheirDimensions) {
  TempDir dir;
  const auto path = BadFile(dir, "dims.nc", [](int nc) {
    nc_rename_var(nc, Var(nc, "rao"), "rao_old");
    int dims[2] = {};
    nc_inq_dimid(nc, "omega", &dims[0]);
    nc_inq_dimid(nc, "complex", &dims[1]);
    int id = -1;
    nc_def_var(nc, "rao", NC_DOUBLE, 2, dims, &id);
  });
  ExpectError(path, "rao", "has dimensions (omega, complex)");
}

TEST(HydroDbFile, DofsMustBeTheRigidBodyDofs) {
  TempDir dir;
  const auto path = BadFile(dir, "dofs.nc", [](int nc) {
    nc_enddef(nc);
    const char* names[6] = {"Surge", "Sway", "Heave", "Roll", "Yaw", "Pitch"};
    nc_put_var_string(nc, Var(nc, "influenced_dof"), names);
  });
  ExpectError(path, "influenced_dof", "Surge, Sway, Heave, Roll, Pitch, Yaw in that order");
}

TEST(HydroDbFile, NonFiniteValuesAreNamed) {
  TempDir dir;
  const auto path = BadFile(dir, "inf.nc", [](int nc) {
    nc_enddef(nc);
    const size_t at[4] = {1, 2, 3, 4};
    const double inf = std::numeric_limits<double>::infinity();
    nc_put_var1_double(nc, Var(nc, "added_mass"), at, &inf);
  });
  ExpectError(path, "added_mass", "non-finite value");
}

TEST(HydroDbFile, MissingCoordinate) {
  TempDir dir;
  const auto path = BadFile(dir, "noomega.nc", [](int nc) { nc_rename_var(nc, Var(nc, "omega"), "omega_x"); });
  ExpectError(path, "omega", "missing");
}

TEST(HydroDbFile, WriteRejectsInconsistentSizes) {
  TempDir dir;
  HydroDatabase db = Synthetic();
  db.drift.pop_back();
  auto r = WriteHydroDatabase(db, dir.File("bad.nc"));
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("drift_force"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find(dir.File("bad.nc")), std::string::npos) << r.error();
  EXPECT_FALSE(fs::exists(dir.File("bad.nc")));
}

// ------------------------------------------------------------------------------------------------------------------
// A plain Capytaine dataset

// rao_{head,beam}_nodamp.csv: lambda_over_L, omega, k, then |q| and phase [deg] per dof (rotations per k zeta);
// q(t) = |q| cos(omega t - phase), i.e. Q = |q| e^{i phase} with e^{-i omega t}.
std::vector<std::vector<double>> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || !std::isdigit(static_cast<unsigned char>(line[0]))) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

// The RAOs of `db` at beta against a CSV of the BEM run: the largest relative complex difference over the dofs
// that are not zero by symmetry, and the number of values compared.
std::pair<double, int> CompareWithCsv(const HydroDatabase& db, const std::string& file, double beta,
                                      const std::vector<int>& dofs) {
  const size_t b = DirIndex(db, beta);
  double worst = 0;
  int compared = 0;
  for (const auto& row : ReadCsv(shipsim_test::SourcePath("tests/testdata/hydro/") + file)) {
    const double omega = row[1], k = row[2];
    if (omega < db.omega_radps.front() - 1e-5 || omega > db.omega_radps.back() + 1e-5) continue;  // CSV-only rows
    const size_t w = OmegaIndex(db, omega, 1e-5);
    for (int d : dofs) {
      Complex ref = std::polar(row[static_cast<size_t>(3 + 2 * d)], row[static_cast<size_t>(4 + 2 * d)] * kDeg);
      if (d >= 3) ref *= k;  // the CSV's rotations are per k zeta
      const Complex got = db.rao[db.Index(0, b, w, d)];
      worst = std::max(worst, std::abs(got - ref) / std::abs(ref));
      ++compared;
    }
  }
  return {worst, compared};
}

TEST(HydroCapytaine, PlainDatasetLoadsAndItsRaosAreTheBemRunsOwn) {
  const HydroDatabase& db = Bem();
  ASSERT_EQ(db.ns(), 1u);
  ASSERT_EQ(db.nb(), 2u);
  EXPECT_EQ(db.nw(), 13u);
  EXPECT_EQ(db.body_name, "s175");
  EXPECT_EQ(db.rho_kgpm3, 1025);
  EXPECT_TRUE(std::isinf(db.water_depth_m));
  EXPECT_FALSE(db.has_drift());
  ASSERT_TRUE(db.has_rao());  // computed from excitation, added mass, damping, inertia and stiffness
  EXPECT_NE(db.provenance.find("RAOs computed by shipsim"), std::string::npos);
  EXPECT_DOUBLE_EQ(db.motion_reference_m[0], -2.547);
  // The CSVs were computed with shipsim's mesh restoring moved to G (mass_restoring.json "restoring_used"); the
  // file's hydrostatic_stiffness, which the loader uses, is Capytaine's own (C44 1.1 % lower, a roll-yaw term C46):
  // close, not equal.
  EXPECT_LT(CompareWithCsv(db, "rao_head_nodamp.csv", kPi, {0, 2, 4}).first, 0.02);
  EXPECT_LT(CompareWithCsv(db, "rao_beam_nodamp.csv", kPi / 2, {1, 2}).first, 0.002);
  // With the CSVs' own matrices the solve reproduces them to their printed precision.
  HydroDatabase same = db;
  std::array<double, 36> mass{}, restoring{};
  const double m = 24548633.91785668;  // mass_restoring.json: rho V of the mesh, kxx 8.331, kyy = kzz 42 m
  for (int i = 0; i < 3; ++i) mass[static_cast<size_t>(i * 7)] = m;
  mass[3 * 7] = m * 8.331 * 8.331;
  mass[4 * 7] = mass[5 * 7] = m * 42.0 * 42.0;
  restoring[2 * 6 + 2] = 31683583.639809202;  // "restoring_used": C33, C35 = C53, C44, C55 about G
  restoring[2 * 6 + 4] = restoring[4 * 6 + 2] = 137545199.53709915;
  restoring[3 * 6 + 3] = 238732312.8743722;
  restoring[4 * 6 + 4] = 49561266915.43918;
  ASSERT_TRUE(ComputeRaos(same, mass, restoring).has_value());
  const auto [head_err, head_n] = CompareWithCsv(same, "rao_head_nodamp.csv", kPi, {0, 2, 4});
  const auto [beam_err, beam_n] = CompareWithCsv(same, "rao_beam_nodamp.csv", kPi / 2, {0, 1, 2, 3, 4, 5});
  EXPECT_LT(head_err, 2e-5);
  EXPECT_LT(beam_err, 2e-5);
  EXPECT_EQ(head_n, 13 * 3);
  EXPECT_EQ(beam_n, 13 * 6);
}

// ------------------------------------------------------------------------------------------------------------------
// VERES: the conventions, proved against the files

TEST(HydroVeres, AxesAndSymmetryCompletion) {
  const HydroDatabase& db = Veres();
  ASSERT_EQ(db.ns(), 5u);
  ASSERT_EQ(db.nw(), 36u);
  ASSERT_EQ(db.nb(), 36u);  // 0..180 deg every 10 deg, completed to the full circle
  for (size_t b = 0; b < db.nb(); ++b)
    EXPECT_NEAR(db.wave_direction_rad[b], 10.0 * static_cast<double>(b) * kDeg, 1e-12);
  EXPECT_NEAR(db.forward_speed_mps[2], 10 * 1852.0 / 3600, 1e-5);  // 10 kn
  EXPECT_NEAR(db.motion_reference_m[0], -2.54748, 1e-9);           // the .re1 header: 2.547 m aft, z 9.55 m (KG)
  EXPECT_NEAR(db.motion_reference_m[2], 0.05, 1e-9);
  // port-starboard mirror: beta and 2 pi - beta; sway, roll, yaw and drift Y, N change sign
  const std::array<double, 6> sign = {1, -1, 1, -1, 1, -1};
  for (size_t s = 0; s < db.ns(); ++s)
    for (size_t b = 1; b < db.nb(); ++b)
      for (size_t w = 0; w < db.nw(); ++w) {
        if (2 * b == db.nb()) continue;  // head seas: its own mirror image (below)
        for (int d = 0; d < 6; ++d) {
          const size_t m = db.nb() - b;
          ASSERT_EQ(db.rao[db.Index(s, b, w, d)], sign[static_cast<size_t>(d)] * db.rao[db.Index(s, m, w, d)]);
          ASSERT_EQ(db.excitation[db.Index(s, b, w, d)],
                    sign[static_cast<size_t>(d)] * db.excitation[db.Index(s, m, w, d)]);
          const double a = db.drift[db.Index(s, b, w, d)], c = db.drift[db.Index(s, m, w, d)];
          if (d == 0 || d == 1 || d == 5) ASSERT_EQ(a, sign[static_cast<size_t>(d)] * c);
          else ASSERT_TRUE(std::isnan(a) && std::isnan(c));  // VERES gives no heave, roll or pitch drift
        }
      }
  // head and following seas are their own mirror images: no sway, roll or yaw
  for (double beta : {0.0, kPi})
    for (size_t w = 0; w < db.nw(); ++w)
      EXPECT_LT(std::abs(db.rao[db.Index(0, DirIndex(db, beta), w, 1)]), 1e-5);
}

// s175_reference.md §5.3a (VERES heading 0 = head seas): sigma_aw = R_aw / (rho g zeta^2 B^2 / L)
TEST(HydroVeres, HeadSeasAreBetaPiAndAddedResistanceIsAForceAft) {
  const HydroDatabase& db = Veres();
  const size_t head = DirIndex(db, kPi);
  const double g = 9.81, scale = kRho * g * kBeam * kBeam / kLpp;
  struct Row {
    size_t speed;  // 0, 5, 10, 15, 20 kn
    double omega, heave, pitch_over_k, sigma;
  };
  // λ/L 0.502 at 0 kn; 0.984 at 10 kn; 1.080 at 15 and 20 kn; 0.805 at 20 kn
  for (const Row& r : {Row{0, 0.8378, 0.353, 0.086, 2.20}, Row{2, 0.5984, 0.685, 0.789, 4.39},
                       Row{3, 0.5712, 1.096, 0.967, 7.37}, Row{4, 0.5712, 1.228, 0.984, 11.26},
                       Row{4, 0.6614, 0.040, 0.206, 2.29}}) {
    const size_t w = OmegaIndex(db, r.omega, 1e-4);
    const double k = r.omega * r.omega / g;
    const double fx = db.drift[db.Index(r.speed, head, w, 0)];
    EXPECT_LT(fx, 0) << "added resistance pushes the ship aft (-x)";
    EXPECT_NEAR(-fx / scale, r.sigma, 0.006) << "speed " << r.speed << " omega " << r.omega;
    // the table's three decimals (truncated or rounded)
    EXPECT_NEAR(std::abs(db.rao[db.Index(r.speed, head, w, 2)]), r.heave, 1e-3);
    EXPECT_NEAR(std::abs(db.rao[db.Index(r.speed, head, w, 4)]) / k, r.pitch_over_k, 1e-3);  // rad/m
  }
  // following seas (beta = 0, VERES 180) at zero speed: no added resistance, a push forward if anything (§5.1)
  for (size_t w = 0; w < db.nw(); ++w) EXPECT_GE(db.drift[db.Index(0, DirIndex(db, 0), w, 0)], -1e-6 * scale);
}

// s175_reference.md §5.3b (VERES heading 90, zero speed): sigma_Y = 31.33 at omega 0.8378 (λ/L 0.502)
TEST(HydroVeres, BeamSeaDriftPushesTheShipAlongTheWaves) {
  const HydroDatabase& db = Veres();
  const double g = 9.81, scale = kRho * g * kBeam * kBeam / kLpp;
  const size_t from_starboard = DirIndex(db, kPi / 2), from_port = DirIndex(db, 3 * kPi / 2);
  const size_t w = OmegaIndex(db, 0.8378, 1e-4);
  const double fy = db.drift[db.Index(0, from_starboard, w, 1)];
  EXPECT_GT(fy, 0) << "waves travelling to port (+y) push the ship to port";
  EXPECT_NEAR(fy / scale, 31.33, 0.006);
  EXPECT_NEAR(db.drift[db.Index(0, from_port, w, 1)] / scale, -31.33, 0.006);
  EXPECT_NEAR(-db.drift[db.Index(0, from_starboard, w, 0)] / scale, 0.373, 6e-4);
  EXPECT_NEAR(std::abs(db.drift[db.Index(0, from_starboard, w, 5)]) / (scale * kLpp), 1.7948, 1e-4);
  // the first-order motions there: sway, heave, roll/(k zeta) of the table
  const double k = 0.8378 * 0.8378 / g;
  EXPECT_NEAR(std::abs(db.rao[db.Index(0, from_starboard, w, 1)]), 0.564, 6e-4);
  EXPECT_NEAR(std::abs(db.rao[db.Index(0, from_starboard, w, 2)]), 1.379, 6e-4);
  EXPECT_NEAR(std::abs(db.rao[db.Index(0, from_starboard, w, 3)]) / k, 0.043, 6e-4);
}

// Linear wave theory, contract conventions (e^{-i omega t}, crest at the origin at t = 0): a ship in a wave much
// longer than itself follows the surface. Head seas (beta = pi, eta = Re(e^{-ikx - i omega t})): heave -> 1,
// pitch (bow down) = -d eta/dx -> +ik, surge = the particles' horizontal displacement along -x -> -i. Beam seas from
// starboard (beta = pi/2, eta = Re(e^{iky - i omega t})): heave -> 1, sway -> +i, roll (port up) = d eta/dy -> +ik.
TEST(HydroVeres, LongWaveLimits) {
  const HydroDatabase& db = Veres();
  const double omega = db.omega_radps.front();  // 60 s, λ = 5600 m = 32 L
  const double k = omega * omega / db.g_mps2;
  const size_t head = DirIndex(db, kPi), beam = DirIndex(db, kPi / 2);
  auto near = [](Complex got, Complex want, double tol, const char* what) {
    EXPECT_LT(std::abs(got - want), tol) << what << ": got " << got << " want " << want;
  };
  for (size_t s = 0; s < db.ns(); ++s) {  // at every speed
    near(db.rao[db.Index(s, head, 0, 2)], 1.0, 0.01, "head-sea heave");
    near(db.rao[db.Index(s, head, 0, 4)] / k, Complex(0, 1), 0.03, "head-sea pitch/k");
  }
  // zero speed only: VERES's surge at speed falls to 0.81 at 20 kn even in this wave
  near(db.rao[db.Index(0, head, 0, 0)], Complex(0, -1), 0.01, "head-sea surge");
  near(db.rao[db.Index(0, beam, 0, 2)], 1.0, 0.01, "beam-sea heave");
  near(db.rao[db.Index(0, beam, 0, 1)], Complex(0, 1), 0.02, "beam-sea sway");
  // roll: the phase of the static limit +ik; the magnitude (1.35) is still amplified by the roll resonance at
  // omega_4 = 0.35 rad/s (s175_reference.md §5.2) and the coupling with sway
  const Complex roll = db.rao[db.Index(0, beam, 0, 3)] / k;
  EXPECT_NEAR(std::arg(roll) / kDeg, 90, 1) << roll;
  EXPECT_GT(std::abs(roll), 1.0);
  EXPECT_LT(std::abs(roll), 1.5);
}

// VERES (strip theory) against Capytaine (3D BEM), zero speed, about the same point G: the /work/shared/data/
// s175_bem README reports beam-sea heave and sway within 1-2 %, head-sea heave within 1-3 % in long waves and pitch
// 2.7-4 % lower. The tolerances below are per point, from that comparison; a sign, conjugation or heading error
// moves the phase by tens of degrees or 180 deg and fails them.
TEST(HydroVeres, AgreesWithTheCapytaineBemAtZeroSpeed) {
  const HydroDatabase& v = Veres();
  const HydroDatabase& b = Bem();
  struct Point {
    double beta, lambda_over_l;
    int dof;
    double mag_tol, phase_tol_deg;
  };
  const double g = 9.81;
  const Point points[] = {
      // head seas: pitch at 0.7, 1.0, 1.2; heave at 1.0 and 1.2 (at 0.7 heave is near its minimum, 0.2,
      // where the two differ by 9 % and 25 deg: checked loosely)
      {kPi, 0.7, 4, 0.05, 15}, {kPi, 1.0, 4, 0.07, 5}, {kPi, 1.2, 4, 0.05, 5},
      {kPi, 0.7, 2, 0.12, 30}, {kPi, 1.0, 2, 0.12, 12}, {kPi, 1.2, 2, 0.03, 6},
      // beam seas from starboard: heave and sway
      {kPi / 2, 0.5, 2, 0.03, 3}, {kPi / 2, 0.7, 2, 0.03, 3}, {kPi / 2, 1.0, 2, 0.03, 3}, {kPi / 2, 1.2, 2, 0.03, 3},
      {kPi / 2, 0.5, 1, 0.03, 3}, {kPi / 2, 0.7, 1, 0.03, 3}, {kPi / 2, 1.0, 1, 0.03, 3}, {kPi / 2, 1.2, 1, 0.03, 3},
  };
  for (const Point& p : points) {
    const double omega = std::sqrt(2 * kPi * g / (p.lambda_over_l * kLpp));
    const size_t w = OmegaIndex(b, omega, 1e-6);
    const Complex qb = b.rao[b.Index(0, DirIndex(b, p.beta), w, p.dof)];
    const Complex qv = Interp(v, v.rao, 0, DirIndex(v, p.beta), omega, p.dof);
    const double mag = std::abs(qv) / std::abs(qb) - 1;
    const double dphi = PhaseDiffDeg(qv, qb);
    EXPECT_LT(std::abs(mag), p.mag_tol) << "beta " << p.beta / kDeg << " λ/L " << p.lambda_over_l << " dof "
                                        << p.dof << ": VERES " << std::abs(qv) << "/" << PhaseDeg(qv) << " BEM "
                                        << std::abs(qb) << "/" << PhaseDeg(qb);
    EXPECT_LT(dphi, p.phase_tol_deg) << "beta " << p.beta / kDeg << " λ/L " << p.lambda_over_l << " dof " << p.dof
                                     << ": VERES " << PhaseDeg(qv) << " BEM " << PhaseDeg(qb) << " deg";
  }
}

// The excitation forces follow the same conversion (.re8 against Capytaine's excitation_force): the phases agree
// within 20 deg (17 deg for head-sea heave at λ/L 1.0, a few deg elsewhere); the magnitudes of beam-sea sway and
// heave force and head-sea heave force within 15 %. (Head-sea pitch moment: VERES is 25-29 % above the BEM at
// λ/L 1.0-1.2 while the pitch RAOs agree within 5 %: not checked.)
TEST(HydroVeres, ExcitationAgreesWithTheCapytaineBem) {
  const HydroDatabase& v = Veres();
  const HydroDatabase& b = Bem();
  for (const auto& [beta, dof] : {std::pair{kPi, 2}, std::pair{kPi, 4}, std::pair{kPi / 2, 1}, std::pair{kPi / 2, 2}}) {
    for (double lol : {1.0, 1.2, 1.6}) {
      const double omega = std::sqrt(2 * kPi * 9.81 / (lol * kLpp));
      const Complex fb = b.excitation[b.Index(0, DirIndex(b, beta), OmegaIndex(b, omega, 1e-6), dof)];
      const Complex fv = Interp(v, v.excitation, 0, DirIndex(v, beta), omega, dof);
      if (dof != 4) {
        EXPECT_LT(std::abs(std::abs(fv) / std::abs(fb) - 1), 0.15) << beta << " " << lol << " " << dof;
      }
      EXPECT_LT(PhaseDiffDeg(fv, fb), 20) << beta << " " << lol << " " << dof;
    }
  }
}

// The shipped file is what the importer makes of the shipped VERES files (the CLI test re-runs the command).
TEST(HydroVeres, ShippedFileIsTheImport) {
  auto shipped = LoadHydroDatabase(Hydro("s175_veres.nc"));
  ASSERT_TRUE(shipped.has_value()) << Format(shipped.error().front());
  HydroDatabase fresh = Veres();
  ASSERT_EQ(shipped->provenance.rfind(fresh.provenance, 0), 0u) << "provenance starts with the importer's";
  fresh.provenance = shipped->provenance;  // + the --source of the command in config/hydro/README.md
  ExpectSame(fresh, *shipped);
}

TEST(HydroVeres, ImporterErrorsNameFileAndLine) {
  TempDir dir;
  std::ifstream in(Hydro("s175_veres.re1"));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_GT(lines.size(), 100u);
  {  // a garbled number on line 20
    std::ofstream out(dir.File("bad.re1"));
    for (size_t i = 0; i < lines.size(); ++i) out << (i == 19 ? "  3  0.9xyz  0.1" : lines[i]) << "\n";
  }
  auto r = ImportVeres(dir.File("bad.re1"), "", "");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find(dir.File("bad.re1") + ":20:"), std::string::npos) << r.error();
  {  // truncated
    std::ofstream out(dir.File("short.re1"));
    for (size_t i = 0; i < 200; ++i) out << lines[i] << "\n";
  }
  r = ImportVeres(dir.File("short.re1"), "", "");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("ends early"), std::string::npos) << r.error();
  // a .re2 of another run
  r = ImportVeres(Hydro("s175_veres.re1"), dir.File("short.re1"), "");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("short.re1"), std::string::npos) << r.error();
  // motions only
  r = ImportVeres(Hydro("s175_veres.re1"), "", "");
  ASSERT_TRUE(r.has_value()) << r.error();
  EXPECT_TRUE(r->has_rao());
  EXPECT_FALSE(r->has_drift());
  EXPECT_TRUE(r->excitation.empty());
}

}  // namespace
}  // namespace shipsim::config

#include "config/hydro_db_file.h"

#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "config/netcdf_classic_header.h"

namespace shipsim::config {

namespace {

using seakeeping::HydroDatabase;
using seakeeping::kHydroDbFormatVersion;
using seakeeping::kHydroDof;
using Complex = std::complex<double>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 2 * std::numbers::pi;
// Capytaine's names of a rigid body's six degrees of freedom, in the order of hydro_db.h.
constexpr std::array<const char*, kHydroDof> kDofNames = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};

// ---------------------------------------------------------------------------------------------------------------
// Axes of the file's variables and the permutation between the file's order and the in-memory order.

enum Axis { kSpeed, kDirection, kOmega, kRadiating, kInfluenced, kComplexAxis, kAxisCount };
constexpr std::array<const char*, kAxisCount> kAxisNames = {"forward_speed",  "wave_direction", "omega",
                                                           "radiating_dof", "influenced_dof", "complex"};

std::optional<Axis> AxisOf(std::string_view dim_name) {
  for (int a = 0; a < kAxisCount; ++a)
    if (dim_name == kAxisNames[a]) return static_cast<Axis>(a);
  return std::nullopt;
}

using AxisSizes = std::array<size_t, kAxisCount>;

// Copies `src`, laid out row-major over the axes `src_axes`, into `dst`, laid out over `dst_axes` (the same set of
// axes, any order; an axis of size 1 may be missing from `src_axes`: it is then broadcast).
void Permute(const std::vector<double>& src, const std::vector<Axis>& src_axes, const std::vector<Axis>& dst_axes,
             const AxisSizes& n, std::vector<double>& dst) {
  // stride in src of each axis (0 when the axis is absent from src)
  std::array<size_t, kAxisCount> src_stride{};
  size_t s = 1;
  for (auto it = src_axes.rbegin(); it != src_axes.rend(); ++it) {
    src_stride[*it] = s;
    s *= n[*it];
  }
  size_t total = 1;
  for (Axis a : dst_axes) total *= n[a];
  dst.assign(total, 0.0);
  std::vector<size_t> idx(dst_axes.size(), 0);
  for (size_t k = 0; k < total; ++k) {
    size_t off = 0;
    for (size_t i = 0; i < dst_axes.size(); ++i) off += idx[i] * src_stride[dst_axes[i]];
    dst[k] = src[off];
    for (size_t i = dst_axes.size(); i-- > 0;) {
      if (++idx[i] < n[dst_axes[i]]) break;
      idx[i] = 0;
    }
  }
}

// In-memory layouts (hydro_db.h) and the layouts shipsim writes (Capytaine's order: `complex` first, then the
// problem's parameters, omega before wave_direction, the dofs last).
const std::vector<Axis> kMemWave = {kSpeed, kDirection, kOmega, kInfluenced};
const std::vector<Axis> kMemWaveComplex = {kSpeed, kDirection, kOmega, kInfluenced, kComplexAxis};
const std::vector<Axis> kMemRadiation = {kSpeed, kOmega, kRadiating, kInfluenced};
const std::vector<Axis> kFileWave = {kSpeed, kOmega, kDirection, kInfluenced};
const std::vector<Axis> kFileWaveComplex = {kComplexAxis, kSpeed, kOmega, kDirection, kInfluenced};
const std::vector<Axis> kFileRadiation = {kSpeed, kOmega, kRadiating, kInfluenced};

std::vector<Complex> ToComplex(const std::vector<double>& interleaved) {
  std::vector<Complex> out(interleaved.size() / 2);
  for (size_t i = 0; i < out.size(); ++i) out[i] = Complex(interleaved[2 * i], interleaved[2 * i + 1]);
  return out;
}

std::vector<double> FromComplex(const std::vector<Complex>& c) {
  std::vector<double> out(2 * c.size());
  for (size_t i = 0; i < c.size(); ++i) {
    out[2 * i] = c[i].real();
    out[2 * i + 1] = c[i].imag();
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Reading

// The most values one variable of a database file may hold (10^8 doubles = 800 MB): far above any real table.
constexpr size_t kMaxValues = 100000000;

class Reader {
 public:
  Reader(std::string path, int ncid) : path_(std::move(path)), nc_(ncid) {}

  void Error(const std::string& key, const std::string& message) { diags_.push_back({path_, 0, key, message}); }
  Diagnostics& diags() { return diags_; }
  int nc() const { return nc_; }

  std::optional<int> VarId(const char* name) const {
    int id = 0;
    if (nc_inq_varid(nc_, name, &id) != NC_NOERR) return std::nullopt;
    return id;
  }

  std::vector<std::string> DimNames(int varid) const {
    int ndims = 0;
    nc_inq_varndims(nc_, varid, &ndims);
    std::vector<int> dimids(static_cast<size_t>(ndims));
    if (ndims > 0) nc_inq_vardimid(nc_, varid, dimids.data());
    std::vector<std::string> names;
    for (int d : dimids) {
      char name[NC_MAX_NAME + 1] = {};
      nc_inq_dimname(nc_, d, name);
      names.emplace_back(name);
    }
    return names;
  }

  std::optional<size_t> DimLen(const char* name) const {
    int dimid = 0;
    if (nc_inq_dimid(nc_, name, &dimid) != NC_NOERR) return std::nullopt;
    size_t len = 0;
    nc_inq_dimlen(nc_, dimid, &len);
    return len;
  }

  bool IsNumeric(int varid) const {
    nc_type t = 0;
    nc_inq_vartype(nc_, varid, &t);
    return t == NC_DOUBLE || t == NC_FLOAT || t == NC_INT || t == NC_SHORT || t == NC_BYTE || t == NC_INT64 ||
           t == NC_UINT || t == NC_USHORT || t == NC_UBYTE || t == NC_UINT64;
  }

  // All values of a numeric variable, in the file's order.
  std::optional<std::vector<double>> Values(int varid, const char* name) {
    if (!IsNumeric(varid)) {
      Error(name, "is not numeric");
      return std::nullopt;
    }
    int ndims = 0;
    nc_inq_varndims(nc_, varid, &ndims);
    std::vector<int> dimids(static_cast<size_t>(ndims));
    if (ndims > 0) nc_inq_vardimid(nc_, varid, dimids.data());
    size_t total = 1;
    for (int d : dimids) {
      size_t len = 0;
      nc_inq_dimlen(nc_, d, &len);
      // a crafted file may declare huge (unwritten) dimensions: no product may wrap or exceed what a database needs
      if (len != 0 && total > kMaxValues / len) {
        Error(name, fmt::format("has more than {} values: not a hydrodynamic database", kMaxValues));
        return std::nullopt;
      }
      total *= len;
    }
    std::vector<double> v(total);
    if (total > 0) {
      const int st = nc_get_var_double(nc_, varid, v.data());
      if (st != NC_NOERR) {
        Error(name, fmt::format("cannot be read: {}", nc_strerror(st)));
        return std::nullopt;
      }
    }
    return v;
  }

  // A 0-d numeric variable.
  std::optional<double> Scalar(const char* name, bool required) {
    const auto id = VarId(name);
    if (!id) {
      if (required) Error(name, "missing (a scalar variable)");
      return std::nullopt;
    }
    if (!DimNames(*id).empty()) {
      Error(name, "must be a scalar (no dimensions)");
      return std::nullopt;
    }
    auto v = Values(*id, name);
    if (!v || v->size() != 1) return std::nullopt;
    return (*v)[0];
  }

  // A 1-d string variable (NetCDF-4 NC_STRING, as xarray writes a coordinate of strings).
  std::optional<std::vector<std::string>> Strings(const char* name) {
    const auto id = VarId(name);
    if (!id) return std::nullopt;
    nc_type t = 0;
    nc_inq_vartype(nc_, *id, &t);
    const auto dims = DimNames(*id);
    if (t != NC_STRING || dims.size() > 1) {
      Error(name, "must be a variable of strings (NetCDF-4 string type) with at most one dimension");
      return std::nullopt;
    }
    const size_t n = dims.empty() ? 1 : DimLen(dims[0].c_str()).value_or(0);
    std::vector<char*> raw(n, nullptr);
    if (n > 0 && nc_get_var_string(nc_, *id, raw.data()) != NC_NOERR) {
      Error(name, "cannot be read");
      return std::nullopt;
    }
    std::vector<std::string> out;
    for (char* s : raw) out.emplace_back(s ? s : "");
    if (n > 0) nc_free_string(n, raw.data());
    return out;
  }

  // A global text attribute (NC_CHAR or NC_STRING).
  std::optional<std::string> TextAttribute(const char* name) const {
    nc_type t = 0;
    size_t len = 0;
    if (nc_inq_att(nc_, NC_GLOBAL, name, &t, &len) != NC_NOERR) return std::nullopt;
    if (t == NC_CHAR) {
      std::string s(len, '\0');
      if (len > 0) nc_get_att_text(nc_, NC_GLOBAL, name, s.data());
      while (!s.empty() && s.back() == '\0') s.pop_back();
      return s;
    }
    if (t == NC_STRING && len >= 1) {
      std::vector<char*> raw(len, nullptr);
      nc_get_att_string(nc_, NC_GLOBAL, name, raw.data());
      std::string s = raw[0] ? raw[0] : "";
      nc_free_string(len, raw.data());
      return s;
    }
    return std::nullopt;
  }

  // A global numeric attribute; nullopt when absent. `count` values are required when it is present.
  std::optional<std::vector<double>> NumberAttribute(const char* name, size_t count) {
    nc_type t = 0;
    size_t len = 0;
    if (nc_inq_att(nc_, NC_GLOBAL, name, &t, &len) != NC_NOERR) return std::nullopt;
    if (t == NC_CHAR || t == NC_STRING || len != count) {
      Error(std::string(":") + name, fmt::format("must be {} number(s)", count));
      return std::nullopt;
    }
    std::vector<double> v(len);
    nc_get_att_double(nc_, NC_GLOBAL, name, v.data());
    return v;
  }

  // Reads variable `name` into the in-memory layout `mem_axes`. The variable's dimensions must be exactly the axes
  // of `mem_axes` (any order); `forward_speed` may be missing when the file has one speed only.
  // nullopt with no error when the variable is absent.
  std::optional<std::vector<double>> Array(const char* name, const std::vector<Axis>& mem_axes, const AxisSizes& n,
                                           bool speed_dim_in_file) {
    const auto id = VarId(name);
    if (!id) return std::nullopt;
    std::vector<Axis> file_axes;
    bool ok = true;
    for (const auto& d : DimNames(*id)) {
      const auto a = AxisOf(d);
      if (!a || std::find(mem_axes.begin(), mem_axes.end(), *a) == mem_axes.end() ||
          std::find(file_axes.begin(), file_axes.end(), *a) != file_axes.end()) {
        ok = false;
        break;
      }
      file_axes.push_back(*a);
    }
    for (Axis a : mem_axes) {
      const bool present = std::find(file_axes.begin(), file_axes.end(), a) != file_axes.end();
      if (!present && !(a == kSpeed && !speed_dim_in_file)) ok = false;
    }
    if (!ok) {
      std::string want;
      for (Axis a : mem_axes) {
        if (!want.empty()) want.append(", ");
        want.append(kAxisNames[a]);
      }
      std::string got;
      for (const auto& d : DimNames(*id)) {
        if (!got.empty()) got.append(", ");
        got.append(d);
      }
      Error(name, fmt::format("has dimensions ({}); expected ({}) in any order{}", got, want,
                              speed_dim_in_file ? "" : ", forward_speed optional"));
      return std::nullopt;
    }
    auto raw = Values(*id, name);
    if (!raw) return std::nullopt;
    std::vector<double> out;
    Permute(*raw, file_axes, mem_axes, n, out);
    return out;
  }

 private:
  std::string path_;
  int nc_;
  Diagnostics diags_;
};

// An axis coordinate: the 1-d variable of the dimension of the same name.
std::optional<std::vector<double>> Coordinate(Reader& r, const char* name) {
  const auto id = r.VarId(name);
  if (!id) {
    r.Error(name, "missing (the coordinate variable of the dimension of that name)");
    return std::nullopt;
  }
  const auto dims = r.DimNames(*id);
  if (dims.size() != 1 || dims[0] != name) {
    r.Error(name, fmt::format("must be a coordinate: one dimension, named '{}'", name));
    return std::nullopt;
  }
  return r.Values(*id, name);
}

void CheckDofNames(Reader& r, const char* name) {
  const auto dof = r.Strings(name);
  if (!dof) {
    if (!r.VarId(name)) r.Error(name, "missing (the dof names Surge, Sway, Heave, Roll, Pitch, Yaw)");
    return;
  }
  bool ok = dof->size() == kHydroDof;
  for (size_t i = 0; ok && i < dof->size(); ++i) ok = (*dof)[i] == kDofNames[i];
  if (!ok) {
    std::string got;
    for (const auto& s : *dof) {
      if (!got.empty()) got.append(", ");
      got.append(s);
    }
    r.Error(name, fmt::format("must be the rigid-body dofs Surge, Sway, Heave, Roll, Pitch, Yaw in that order "
                              "(one body); got {}",
                              got));
  }
}

// RAOs from the equation of motion in the frequency domain (time factor e^{-i omega t}, Capytaine's):
//   sum_j [-omega^2 (M_ij + A_ij) - i omega B_ij + C_ij] X_j = F_i,
// with A_ij = added_mass[radiating j][influenced i] (the force in dof i due to motion in dof j), M and C indexed
// (influenced i, radiating j) as Capytaine writes inertia_matrix and hydrostatic_stiffness. False if the system is
// singular somewhere.
bool SolveRaos(HydroDatabase& db, const std::vector<double>& mass, const std::vector<double>& stiffness) {
  using Mat = Eigen::Matrix<Complex, kHydroDof, kHydroDof>;
  using Vec = Eigen::Matrix<Complex, kHydroDof, 1>;
  db.rao.assign(db.excitation.size(), Complex(0, 0));
  for (size_t s = 0; s < db.ns(); ++s) {
    for (size_t w = 0; w < db.nw(); ++w) {
      const double om = db.omega_radps[w];
      Mat z;
      for (int i = 0; i < kHydroDof; ++i) {
        for (int j = 0; j < kHydroDof; ++j) {
          const double a = db.added_mass[db.RadiationIndex(s, w, j, i)];
          const double b = db.radiation_damping[db.RadiationIndex(s, w, j, i)];
          const double m = mass[static_cast<size_t>(i * kHydroDof + j)];
          const double c = stiffness[static_cast<size_t>(i * kHydroDof + j)];
          z(i, j) = Complex(-om * om * (m + a) + c, -om * b);
        }
      }
      const Eigen::FullPivLU<Mat> lu(z);
      if (!lu.isInvertible()) return false;
      for (size_t b = 0; b < db.nb(); ++b) {
        Vec f;
        for (int d = 0; d < kHydroDof; ++d) f(d) = db.excitation[db.Index(s, b, w, d)];
        const Vec x = lu.solve(f);
        for (int d = 0; d < kHydroDof; ++d) {
          if (!std::isfinite(x(d).real()) || !std::isfinite(x(d).imag())) return false;
          db.rao[db.Index(s, b, w, d)] = x(d);
        }
      }
    }
  }
  return true;
}

std::string Join(const Diagnostics& d) {
  std::string out;
  for (const auto& x : d) {
    if (!out.empty()) out.push_back('\n');
    out.append(Format(x));
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------

std::expected<void, std::string> ComputeRaos(HydroDatabase& db, const std::array<double, 36>& inertia,
                                             const std::array<double, 36>& stiffness) {
  const size_t nwave = db.ns() * db.nb() * db.nw() * kHydroDof, nrad = db.ns() * db.nw() * kHydroDof * kHydroDof;
  if (db.excitation.size() != nwave || db.added_mass.size() != nrad || db.radiation_damping.size() != nrad)
    return std::unexpected("ComputeRaos: excitation, added mass and radiation damping are needed for every case");
  if (!SolveRaos(db, std::vector<double>(inertia.begin(), inertia.end()),
                 std::vector<double>(stiffness.begin(), stiffness.end()))) {
    db.rao.clear();
    return std::unexpected("ComputeRaos: the equation of motion is singular at some frequency");
  }
  return {};
}

Diagnostics ValidateHydroDatabase(const HydroDatabase& db, const std::string& file) {
  Diagnostics out;
  auto err = [&](const std::string& key, const std::string& msg) { out.push_back({file, 0, key, msg}); };
  if (db.format_version < 1 || db.format_version > kHydroDbFormatVersion)
    err(":shipsim_format_version",
        fmt::format("format version {} is not supported (this build reads 1 to {})", db.format_version,
                    kHydroDbFormatVersion));
  if (!(db.rho_kgpm3 > 0) || !std::isfinite(db.rho_kgpm3))
    err("rho", fmt::format("must be positive and finite, got {}", db.rho_kgpm3));
  if (!(db.g_mps2 > 0) || !std::isfinite(db.g_mps2))
    err("g", fmt::format("must be positive and finite, got {}", db.g_mps2));
  if (!(db.water_depth_m > 0))
    err("water_depth", fmt::format("must be positive (inf: deep water), got {}", db.water_depth_m));
  for (double x : db.motion_reference_m)
    if (!std::isfinite(x)) err(":motion_reference_m", "must be three finite numbers");
  auto axis = [&](const char* name, const std::vector<double>& v, double lo, double hi, bool lo_open) {
    if (v.empty()) {
      err(name, "is empty (at least one value)");
      return;
    }
    for (size_t i = 0; i < v.size(); ++i) {
      const double x = v[i];
      if (!std::isfinite(x) || x < lo || x >= hi || (lo_open && x <= lo)) {
        err(name, fmt::format("value {} at index {} is outside the allowed range {}{}, {})", x, i,
                              lo_open ? "(" : "[", lo, hi));
        return;
      }
      if (i > 0 && !(x > v[i - 1])) {
        err(name, fmt::format("must be strictly ascending: index {} ({}) does not exceed index {} ({})", i, x, i - 1,
                              v[i - 1]));
        return;
      }
    }
  };
  const double inf = std::numeric_limits<double>::infinity();
  axis("forward_speed", db.forward_speed_mps, -inf, inf, false);
  axis("omega", db.omega_radps, 0, inf, true);
  const bool wave_data = !db.rao.empty() || !db.excitation.empty() || !db.drift.empty();
  if (wave_data || !db.wave_direction_rad.empty()) axis("wave_direction", db.wave_direction_rad, 0, kTwoPi, false);
  const size_t nwave = db.ns() * db.nb() * db.nw() * kHydroDof;
  const size_t nrad = db.ns() * db.nw() * kHydroDof * kHydroDof;
  auto size_check = [&](const char* name, size_t have, size_t want, const char* dims) {
    if (have != 0 && have != want)
      err(name, fmt::format("has {} values; its dimensions ({}) give {}", have, dims, want));
  };
  size_check("rao", db.rao.size(), nwave, "forward_speed, wave_direction, omega, influenced_dof");
  size_check("excitation_force", db.excitation.size(), nwave, "forward_speed, wave_direction, omega, influenced_dof");
  size_check("drift_force", db.drift.size(), nwave, "forward_speed, wave_direction, omega, influenced_dof");
  size_check("added_mass", db.added_mass.size(), nrad, "forward_speed, omega, radiating_dof, influenced_dof");
  size_check("radiation_damping", db.radiation_damping.size(), nrad,
             "forward_speed, omega, radiating_dof, influenced_dof");
  if (db.added_mass.empty() != db.radiation_damping.empty())
    err(db.added_mass.empty() ? "added_mass" : "radiation_damping",
        "added_mass and radiation_damping come together: one is missing");
  auto finite_c = [&](const char* name, const std::vector<Complex>& v, bool nan_ok) {
    for (size_t i = 0; i < v.size(); ++i) {
      const bool unknown = std::isnan(v[i].real()) && std::isnan(v[i].imag());
      if ((nan_ok && unknown) || (std::isfinite(v[i].real()) && std::isfinite(v[i].imag()))) continue;
      err(name, fmt::format("non-finite value at flat index {}{}", i,
                            nan_ok ? " (NaN in both parts, unknown, is allowed)" : " (values must be finite)"));
      return;
    }
  };
  auto finite_r = [&](const char* name, const std::vector<double>& v, bool nan_ok) {
    for (size_t i = 0; i < v.size(); ++i)
      if (std::isinf(v[i]) || (!nan_ok && std::isnan(v[i]))) {
        err(name, fmt::format("non-finite value at flat index {}{}", i, nan_ok ? " (NaN, unknown, is allowed)" : ""));
        return;
      }
  };
  finite_c("rao", db.rao, true);
  finite_c("excitation_force", db.excitation, false);
  finite_r("drift_force", db.drift, true);
  finite_r("added_mass", db.added_mass, false);
  finite_r("radiation_damping", db.radiation_damping, false);
  return out;
}


std::expected<HydroDatabase, Diagnostics> LoadHydroDatabase(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return std::unexpected(Diagnostics{{path, 0, "", "no such file (hydrodynamic database, NetCDF-4)"}});
  {
    // the classic format's header first (netcdf_classic_header.h): at most its first 16 MB are read
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> head(4);
    in.read(reinterpret_cast<char*>(head.data()), 4);
    head.resize(static_cast<size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    if (head.size() == 4 && head[0] == 'C' && head[1] == 'D' && head[2] == 'F') {
      const auto size = std::filesystem::file_size(path, ec);
      const size_t n = ec ? 4 : static_cast<size_t>(std::min<std::uintmax_t>(size, 16u << 20));
      head.resize(n);
      in.read(reinterpret_cast<char*>(head.data()) + 4, static_cast<std::streamsize>(n - 4));
      head.resize(4 + static_cast<size_t>(std::max<std::streamsize>(in.gcount(), 0)));
      if (auto bad = CheckNetcdfClassicHeader(head))
        return std::unexpected(Diagnostics{{path, 0, "", "not a readable NetCDF file: a corrupt classic header: " + *bad}});
    }
  }
  int ncid = -1;
  const int st = nc_open(path.c_str(), NC_NOWRITE, &ncid);
  if (st != NC_NOERR)
    return std::unexpected(
        Diagnostics{{path, 0, "", fmt::format("not a readable NetCDF file: {}", nc_strerror(st))}});
  struct Closer {
    int id;
    ~Closer() { nc_close(id); }
  } closer{ncid};
  Reader r(path, ncid);
  HydroDatabase db;

  // Which kind of file: shipsim's own (the version attribute) or a plain Capytaine dataset.
  bool own = false;
  {
    nc_type t = 0;
    size_t len = 0;
    if (nc_inq_att(ncid, NC_GLOBAL, "shipsim_format_version", &t, &len) == NC_NOERR) {
      own = true;
      int v = 0;
      if (t == NC_CHAR || t == NC_STRING || len != 1 ||
          nc_get_att_int(ncid, NC_GLOBAL, "shipsim_format_version", &v) != NC_NOERR) {
        r.Error(":shipsim_format_version", "must be one integer");
      } else if (v < 1 || v > kHydroDbFormatVersion) {
        r.Error(":shipsim_format_version",
                fmt::format("format version {} is not supported (this build reads 1 to {})", v,
                            kHydroDbFormatVersion));
        return std::unexpected(r.diags());
      }
      db.format_version = v;
    }
  }

  // Axes
  const bool speed_dim = r.DimLen("forward_speed").has_value();
  if (speed_dim) {
    if (auto v = Coordinate(r, "forward_speed")) db.forward_speed_mps = *v;
  } else if (auto u = r.Scalar("forward_speed", false)) {
    db.forward_speed_mps = {*u};
  } else {
    if (own) r.Error("forward_speed", "missing (a dimension and coordinate, m/s)");
    else r.Error("forward_speed", "missing (Capytaine writes it as a scalar; m/s)");
  }
  if (auto v = Coordinate(r, "omega")) db.omega_radps = *v;
  if (r.DimLen("wave_direction")) {
    if (auto v = Coordinate(r, "wave_direction")) db.wave_direction_rad = *v;
  }
  if (r.DimLen("influenced_dof")) CheckDofNames(r, "influenced_dof");
  if (r.DimLen("radiating_dof")) CheckDofNames(r, "radiating_dof");
  if (r.DimLen("complex")) {
    const auto c = r.Strings("complex");
    if (!c || c->size() != 2 || (*c)[0] != "re" || (*c)[1] != "im")
      r.Error("complex", "must be the coordinate [\"re\", \"im\"] (Capytaine's separate_complex_values)");
  }
  if (!r.diags().empty()) return std::unexpected(r.diags());

  // Scalars and attributes
  db.rho_kgpm3 = r.Scalar("rho", true).value_or(kNaN);
  db.g_mps2 = r.Scalar("g", true).value_or(kNaN);
  db.water_depth_m = r.Scalar("water_depth", false).value_or(std::numeric_limits<double>::infinity());
  if (auto name = r.Strings("body_name"); name && name->size() == 1) db.body_name = (*name)[0];
  if (auto ref = r.NumberAttribute("motion_reference_m", 3)) {
    for (int i = 0; i < 3; ++i) db.motion_reference_m[static_cast<size_t>(i)] = (*ref)[static_cast<size_t>(i)];
  }
  std::string provenance = r.TextAttribute("provenance").value_or("");
  if (!own) {
    std::string p = "Capytaine dataset";
    if (auto v = r.TextAttribute("capytaine_version")) p.append(" (Capytaine ").append(*v).append(")");
    if (auto v = r.TextAttribute("source")) p.append(": ").append(*v);
    if (auto v = r.TextAttribute("creation_of_dataset")) p.append("; created ").append(*v);
    if (!provenance.empty()) p.append("; ").append(provenance);
    if (!r.NumberAttribute("motion_reference_m", 3))
      p.append("; the file does not state the motion reference point (no motion_reference_m attribute): taken as "
               "the origin");
    provenance = p;
  }

  // Arrays
  const AxisSizes n = {db.ns(), db.nb(), db.nw(), kHydroDof, kHydroDof, 2};
  if (auto v = r.Array("rao", kMemWaveComplex, n, speed_dim)) db.rao = ToComplex(*v);
  if (auto v = r.Array("excitation_force", kMemWaveComplex, n, speed_dim)) db.excitation = ToComplex(*v);
  if (auto v = r.Array("drift_force", kMemWave, n, speed_dim)) db.drift = std::move(*v);
  if (auto v = r.Array("added_mass", kMemRadiation, n, speed_dim)) db.added_mass = std::move(*v);
  if (auto v = r.Array("radiation_damping", kMemRadiation, n, speed_dim)) db.radiation_damping = std::move(*v);
  if ((!db.rao.empty() || !db.excitation.empty() || !db.drift.empty()) && db.wave_direction_rad.empty())
    r.Error("wave_direction", "missing (a dimension and coordinate, rad) but the file has per-direction data");
  if (!r.diags().empty()) return std::unexpected(r.diags());

  // A plain Capytaine dataset has no RAOs: solve the equation of motion when everything it needs is there.
  if (db.rao.empty() && !db.excitation.empty() && !db.added_mass.empty() && !db.radiation_damping.empty()) {
    const std::vector<Axis> matrix_axes = {kInfluenced, kRadiating};
    const AxisSizes n0 = {1, 0, 0, kHydroDof, kHydroDof, 0};
    auto m = r.Array("inertia_matrix", matrix_axes, n0, true);
    auto c = r.Array("hydrostatic_stiffness", matrix_axes, n0, true);
    if (!r.diags().empty()) return std::unexpected(r.diags());
    if (m && c) {
      if (!SolveRaos(db, *m, *c)) {
        r.Error("rao", "cannot be computed: the equation of motion is singular at some frequency");
        return std::unexpected(r.diags());
      }
      provenance.append(
          "; RAOs computed by shipsim from excitation_force, added_mass, radiation_damping, inertia_matrix and "
          "hydrostatic_stiffness ((-w^2 (M + A) - i w B + C) X = F, no viscous damping)");
    }
  }
  db.provenance = provenance;

  Diagnostics v = ValidateHydroDatabase(db, path);
  if (!v.empty()) return std::unexpected(v);
  return db;
}

// ---------------------------------------------------------------------------------------------------------------
// Writing

namespace {

class Writer {
 public:
  explicit Writer(std::string path) : path_(std::move(path)) {}
  ~Writer() {
    if (nc_ >= 0) nc_close(nc_);
  }
  bool Check(int st, const std::string& what) {
    if (st != NC_NOERR && error_.empty()) error_ = fmt::format("{}: {}: {}", path_, what, nc_strerror(st));
    return st == NC_NOERR;
  }
  const std::string& error() const { return error_; }
  int& nc() { return nc_; }

 private:
  std::string path_;
  int nc_ = -1;
  std::string error_;
};

}  // namespace

std::expected<void, std::string> WriteHydroDatabase(const HydroDatabase& db, const std::string& path) {
  if (const Diagnostics d = ValidateHydroDatabase(db, path); !d.empty()) return std::unexpected(Join(d));
  const std::string tmp = path + ".tmp";
  {
    Writer w(tmp);
    if (!w.Check(nc_create(tmp.c_str(), NC_CLOBBER | NC_NETCDF4, &w.nc()), "cannot create"))
      return std::unexpected(w.error());
    const int nc = w.nc();
    const double nan = kNaN;
    // dimensions
    int d[kAxisCount] = {};
    const size_t lens[kAxisCount] = {db.ns(), db.nb(), db.nw(), kHydroDof, kHydroDof, 2};
    for (int a = 0; a < kAxisCount; ++a) w.Check(nc_def_dim(nc, kAxisNames[a], lens[a], &d[a]), kAxisNames[a]);
    auto def = [&](const char* name, nc_type type, const std::vector<Axis>& axes, const char* long_name,
                   const char* units) {
      int dims[kAxisCount] = {};
      for (size_t i = 0; i < axes.size(); ++i) dims[i] = d[axes[i]];
      int id = -1;
      w.Check(nc_def_var(nc, name, type, static_cast<int>(axes.size()), dims, &id), name);
      if (type == NC_DOUBLE) w.Check(nc_def_var_fill(nc, id, 0, &nan), name);
      if (axes.size() > 1) w.Check(nc_def_var_deflate(nc, id, 1, 1, 4), name);  // lossless: shuffle + zlib 4
      if (long_name) w.Check(nc_put_att_text(nc, id, "long_name", std::strlen(long_name), long_name), name);
      if (units) w.Check(nc_put_att_text(nc, id, "units", std::strlen(units), units), name);
      return id;
    };
    const int v_speed = def("forward_speed", NC_DOUBLE, {kSpeed}, "Forward speed", "m/s");
    const int v_dir = def("wave_direction", NC_DOUBLE, {kDirection}, "Wave direction", "rad");
    const int v_omega = def("omega", NC_DOUBLE, {kOmega}, "Angular frequency", "rad/s");
    const int v_rad = def("radiating_dof", NC_STRING, {kRadiating}, "Radiating DOF", nullptr);
    const int v_inf = def("influenced_dof", NC_STRING, {kInfluenced}, "Influenced DOF", nullptr);
    const int v_cplx = def("complex", NC_STRING, {kComplexAxis}, nullptr, nullptr);
    const int v_rho = def("rho", NC_DOUBLE, {}, "Water density", "kg/m^3");
    const int v_g = def("g", NC_DOUBLE, {}, "Gravity", "m/s^2");
    const int v_depth = def("water_depth", NC_DOUBLE, {}, "Water depth", "m");
    const int v_body = def("body_name", NC_STRING, {}, nullptr, nullptr);
    int v_rao = -1, v_exc = -1, v_drift = -1, v_am = -1, v_damp = -1;
    if (db.has_rao())
      v_rao = def("rao", NC_DOUBLE, kFileWaveComplex, "Motion response amplitude operator", "m/m, rad/m");
    if (!db.excitation.empty())
      v_exc = def("excitation_force", NC_DOUBLE, kFileWaveComplex, "Excitation force", "N/m, N m/m");
    if (db.has_drift())
      v_drift = def("drift_force", NC_DOUBLE, kFileWave, "Mean drift force per wave amplitude squared",
                    "N/m^2, N m/m^2");
    if (!db.added_mass.empty()) {
      v_am = def("added_mass", NC_DOUBLE, kFileRadiation, "Added mass", "kg, kg m, kg m^2");
      v_damp = def("radiation_damping", NC_DOUBLE, kFileRadiation, "Radiation damping", "kg/s, kg m/s, kg m^2/s");
    }
    // global attributes
    const int version = db.format_version;
    w.Check(nc_put_att_int(nc, NC_GLOBAL, "shipsim_format_version", NC_INT, 1, &version), "shipsim_format_version");
    w.Check(nc_put_att_text(nc, NC_GLOBAL, "provenance", db.provenance.size(), db.provenance.c_str()), "provenance");
    w.Check(nc_put_att_double(nc, NC_GLOBAL, "motion_reference_m", NC_DOUBLE, 3, db.motion_reference_m.data()),
            "motion_reference_m");
    const std::string conventions =
        "shipsim hydrodynamic database (docs/hydro_database.md), Capytaine's layout and conventions: seakeeping frame "
        "x forward, y port, z up, origin midship on the calm waterline; dofs Surge..Yaw; wave_direction = direction "
        "the waves travel to, counter-clockwise from +x (pi = head seas); omega = wave frequency; complex amplitudes "
        "per unit wave amplitude with time factor exp(-i omega t), incident crest at the origin at t = 0; rao in m/m "
        "and rad/m about motion_reference_m; drift_force per amplitude squared, NaN where unknown";
    w.Check(nc_put_att_text(nc, NC_GLOBAL, "Conventions_shipsim", conventions.size(), conventions.c_str()),
            "Conventions_shipsim");
    if (!w.error().empty()) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);  // unlinking the still-open file is fine; its handle closes after
      return std::unexpected(w.error());
    }
    w.Check(nc_enddef(nc), "enddef");
    // data
    w.Check(nc_put_var_double(nc, v_speed, db.forward_speed_mps.data()), "forward_speed");
    if (db.nb() > 0) w.Check(nc_put_var_double(nc, v_dir, db.wave_direction_rad.data()), "wave_direction");
    w.Check(nc_put_var_double(nc, v_omega, db.omega_radps.data()), "omega");
    std::array<const char*, kHydroDof> dofs = kDofNames;
    w.Check(nc_put_var_string(nc, v_rad, dofs.data()), "radiating_dof");
    w.Check(nc_put_var_string(nc, v_inf, dofs.data()), "influenced_dof");
    const char* cplx[2] = {"re", "im"};
    w.Check(nc_put_var_string(nc, v_cplx, cplx), "complex");
    w.Check(nc_put_var_double(nc, v_rho, &db.rho_kgpm3), "rho");
    w.Check(nc_put_var_double(nc, v_g, &db.g_mps2), "g");
    w.Check(nc_put_var_double(nc, v_depth, &db.water_depth_m), "water_depth");
    const char* body = db.body_name.c_str();
    w.Check(nc_put_var_string(nc, v_body, &body), "body_name");
    const AxisSizes n = {db.ns(), db.nb(), db.nw(), kHydroDof, kHydroDof, 2};
    std::vector<double> buf;
    if (v_rao >= 0) {
      Permute(FromComplex(db.rao), kMemWaveComplex, kFileWaveComplex, n, buf);
      w.Check(nc_put_var_double(nc, v_rao, buf.data()), "rao");
    }
    if (v_exc >= 0) {
      Permute(FromComplex(db.excitation), kMemWaveComplex, kFileWaveComplex, n, buf);
      w.Check(nc_put_var_double(nc, v_exc, buf.data()), "excitation_force");
    }
    if (v_drift >= 0) {
      Permute(db.drift, kMemWave, kFileWave, n, buf);
      w.Check(nc_put_var_double(nc, v_drift, buf.data()), "drift_force");
    }
    if (v_am >= 0) {
      Permute(db.added_mass, kMemRadiation, kFileRadiation, n, buf);
      w.Check(nc_put_var_double(nc, v_am, buf.data()), "added_mass");
      Permute(db.radiation_damping, kMemRadiation, kFileRadiation, n, buf);
      w.Check(nc_put_var_double(nc, v_damp, buf.data()), "radiation_damping");
    }
    w.Check(nc_close(nc), "close");
    w.nc() = -1;
    if (!w.error().empty()) {
      std::filesystem::remove(tmp);
      return std::unexpected(w.error());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return std::unexpected(fmt::format("{}: cannot rename {} to it: {}", path, tmp, ec.message()));
  return {};
}

// ---------------------------------------------------------------------------------------------------------------
// VERES

namespace {

// The numbers of a VERES text file after its header lines, with their line numbers.
class VeresTokens {
 public:
  static std::expected<VeresTokens, std::string> Open(const std::string& path, int header_lines) {
    std::ifstream in(path);
    if (!in) return std::unexpected(fmt::format("{}: cannot open", path));
    VeresTokens t;
    t.path_ = path;
    std::string line;
    int lineno = 0;
    while (std::getline(in, line)) {
      ++lineno;
      if (lineno <= header_lines) {
        t.header_.push_back(line);
        continue;
      }
      std::istringstream ss(line);
      std::string tok;
      while (ss >> tok) t.toks_.push_back({tok, lineno});
    }
    if (lineno < header_lines)
      return std::unexpected(fmt::format("{}: shorter than its {}-line header", path, header_lines));
    return t;
  }
  const std::vector<std::string>& header() const { return header_; }
  bool Number(const char* what, double& out) {
    if (!error_.empty()) return false;
    if (pos_ >= toks_.size()) {
      error_ = fmt::format("{}: ends early: expected {}", path_, what);
      return false;
    }
    const auto& [tok, line] = toks_[pos_++];
    char* end = nullptr;
    out = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || !std::isfinite(out)) {
      error_ = fmt::format("{}:{}: expected {} (a number), got '{}'", path_, line, what, tok);
      return false;
    }
    return true;
  }
  bool Integer(const char* what, int& out) {
    double x = 0;
    if (!Number(what, x)) return false;
    if (x != std::floor(x) || x < 0 || x > 1e6) {
      error_ = fmt::format("{}:{}: expected {} (a non-negative integer), got {}", path_, toks_[pos_ - 1].second,
                           what, x);
      return false;
    }
    out = static_cast<int>(x);
    return true;
  }
  void Fail(const std::string& msg) {
    if (error_.empty()) {
      const int line = pos_ > 0 && pos_ <= toks_.size() ? toks_[pos_ - 1].second : 0;
      error_ = fmt::format("{}:{}: {}", path_, line, msg);
    }
  }
  bool AtEnd() const { return pos_ == toks_.size(); }
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::pair<std::string, int>> toks_;
  size_t pos_ = 0;
  std::string error_;
};

// One VERES transfer-function file (.re1 motions or .re8 excitation): values as in the file.
struct VeresTf {
  double rho = 0, g = 0, lpp = 0, beam = 0, draft = 0, lcg_aft = 0, vcg = 0;
  std::vector<double> speed, heading_deg, omega;                 // as in the file
  std::array<double, 2> motion_point{};                          // x_mot (aft of Lpp/2), z_mot (above base)
  std::vector<Complex> v;                                        // (speed, heading, omega, dof)
  std::vector<std::string> header;
};

std::expected<VeresTf, std::string> ReadVeresTf(const std::string& path) {
  auto t = VeresTokens::Open(path, 6);
  if (!t) return std::unexpected(t.error());
  VeresTf f;
  f.header = t->header();
  int nv = 0, nh = 0, nf = 0, nd = 0;
  t->Number("rho", f.rho);
  t->Number("g", f.g);
  t->Number("Lpp", f.lpp);
  t->Number("B", f.beam);
  t->Number("T", f.draft);
  t->Number("LCG", f.lcg_aft);
  t->Number("VCG", f.vcg);
  t->Integer("number of speeds", nv);
  t->Integer("number of headings", nh);
  t->Integer("number of frequencies", nf);
  t->Integer("number of dofs", nd);
  if (!t->error().empty()) return std::unexpected(t->error());
  if (nd != kHydroDof) t->Fail(fmt::format("expected 6 dofs, the file says {}", nd));
  if (nv < 1 || nh < 1 || nf < 1) t->Fail("the numbers of speeds, headings and frequencies must be positive");
  if (!t->error().empty()) return std::unexpected(t->error());
  f.v.resize(static_cast<size_t>(nv * nh * nf * nd));
  size_t k = 0;
  for (int s = 0; s < nv; ++s) {
    double u = 0, sink = 0, trim = 0, xm = 0, zm = 0;
    t->Number("speed", u);
    t->Number("sinkage", sink);
    t->Number("trim", trim);
    t->Number("x of the motion reference point", xm);
    t->Number("z of the motion reference point", zm);
    if (s == 0) f.motion_point = {xm, zm};
    else if (xm != f.motion_point[0] || zm != f.motion_point[1])
      t->Fail("the motion reference point changes with speed (not supported)");
    f.speed.push_back(u);
    for (int h = 0; h < nh; ++h) {
      double hd = 0;
      t->Number("heading", hd);
      if (s == 0) f.heading_deg.push_back(hd);
      else if (hd != f.heading_deg[static_cast<size_t>(h)]) t->Fail("the headings differ between speeds");
      for (int w = 0; w < nf; ++w) {
        double om = 0;
        t->Number("frequency", om);
        if (s == 0 && h == 0) f.omega.push_back(om);
        else if (std::abs(om - f.omega[static_cast<size_t>(w)]) > 1e-6)
          t->Fail("the frequencies differ between speeds or headings");
        for (int d = 0; d < nd; ++d) {
          double idx = 0, re = 0, im = 0;
          t->Number("dof number", idx);
          if (t->error().empty() && idx != d + 1) t->Fail(fmt::format("expected dof number {}, got {}", d + 1, idx));
          t->Number("real part", re);
          t->Number("imaginary part", im);
          f.v[k++] = Complex(re, im);
        }
        if (!t->error().empty()) return std::unexpected(t->error());
      }
    }
  }
  if (!t->AtEnd()) t->Fail("unexpected data after the last frequency");
  if (!t->error().empty()) return std::unexpected(t->error());
  return f;
}

struct VeresDrift {
  double rho = 0, g = 0, lpp = 0, beam = 0, draft = 0;
  std::vector<double> speed, heading_deg, omega;
  std::vector<std::array<double, 3>> sigma;  // (speed, heading, omega): sigma_X, sigma_Y, sigma_N
};

std::expected<VeresDrift, std::string> ReadVeresDrift(const std::string& path) {
  auto t = VeresTokens::Open(path, 6);
  if (!t) return std::unexpected(t.error());
  VeresDrift f;
  int nv = 0, nh = 0, nf = 0;
  t->Number("rho", f.rho);
  t->Number("g", f.g);
  t->Number("Lpp", f.lpp);
  t->Number("B", f.beam);
  t->Number("T", f.draft);
  t->Integer("number of speeds", nv);
  t->Integer("number of headings", nh);
  t->Integer("number of frequencies", nf);
  if (!t->error().empty()) return std::unexpected(t->error());
  if (nv < 1 || nh < 1 || nf < 1) t->Fail("the numbers of speeds, headings and frequencies must be positive");
  for (int s = 0; s < nv && t->error().empty(); ++s) {
    for (int h = 0; h < nh && t->error().empty(); ++h) {
      double u = 0, hd = 0;
      t->Number("speed", u);
      t->Number("heading", hd);
      if (h == 0) f.speed.push_back(u);
      else if (u != f.speed.back()) t->Fail("the speed changes within a speed's block");
      if (s == 0) f.heading_deg.push_back(hd);
      else if (hd != f.heading_deg[static_cast<size_t>(h)]) t->Fail("the headings differ between speeds");
      for (int w = 0; w < nf; ++w) {
        double om = 0;
        std::array<double, 3> sg{};
        t->Number("frequency", om);
        t->Number("sigma_X", sg[0]);
        t->Number("sigma_Y", sg[1]);
        t->Number("sigma_N", sg[2]);
        if (s == 0 && h == 0) f.omega.push_back(om);
        else if (om != f.omega[static_cast<size_t>(w)]) t->Fail("the frequencies differ between speeds or headings");
        f.sigma.push_back(sg);
      }
    }
  }
  if (t->error().empty() && !t->AtEnd()) t->Fail("unexpected data after the last frequency");
  if (!t->error().empty()) return std::unexpected(t->error());
  return f;
}

std::string Trimmed(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

// The text after "KEY:" in a VERES header line, "" when absent.
std::string HeaderField(const std::vector<std::string>& header, std::string_view key) {
  for (const auto& l : header) {
    const size_t p = l.find(key);
    if (p != std::string::npos) return Trimmed(l.substr(p + key.size()));
  }
  return "";
}

bool Near(double a, double b, double rel) { return std::abs(a - b) <= rel * std::max(1.0, std::abs(b)); }

}  // namespace

std::expected<HydroDatabase, std::string> ImportVeres(const std::string& re1, const std::string& re2,
                                                      const std::string& re8) {
  auto mot = ReadVeresTf(re1);
  if (!mot) return std::unexpected(mot.error());
  std::optional<VeresTf> exc;
  std::optional<VeresDrift> drift;
  if (!re8.empty()) {
    auto e = ReadVeresTf(re8);
    if (!e) return std::unexpected(e.error());
    exc = std::move(*e);
  }
  if (!re2.empty()) {
    auto d = ReadVeresDrift(re2);
    if (!d) return std::unexpected(d.error());
    drift = std::move(*d);
  }
  // The three files must describe the same run: same water, ship, speeds, headings and frequencies (the .re2
  // prints fewer digits).
  auto same_axes = [&](const std::string& file, const std::vector<double>& u, const std::vector<double>& h,
                       const std::vector<double>& w, double tol) -> std::optional<std::string> {
    auto cmp = [&](const char* what, const std::vector<double>& a,
                   const std::vector<double>& b) -> std::optional<std::string> {
      if (a.size() != b.size())
        return fmt::format("{}: {} {} differ from the {} of {} ({} against {})", file, a.size(), what, what, re1,
                           a.size(), b.size());
      for (size_t i = 0; i < a.size(); ++i)
        if (!Near(a[i], b[i], tol))
          return fmt::format("{}: {} {} at index {} differs from {}'s {}", file, what, a[i], i, re1, b[i]);
      return std::nullopt;
    };
    if (auto e = cmp("speeds", u, mot->speed)) return e;
    if (auto e = cmp("headings", h, mot->heading_deg)) return e;
    if (auto e = cmp("frequencies", w, mot->omega)) return e;
    return std::nullopt;
  };
  if (exc) {
    if (auto e = same_axes(re8, exc->speed, exc->heading_deg, exc->omega, 1e-6)) return std::unexpected(*e);
    if (exc->rho != mot->rho || exc->g != mot->g || exc->lpp != mot->lpp || exc->beam != mot->beam ||
        exc->motion_point != mot->motion_point)
      return std::unexpected(fmt::format("{}: water, ship or motion reference point differ from {}'s", re8, re1));
  }
  if (drift) {
    if (auto e = same_axes(re2, drift->speed, drift->heading_deg, drift->omega, 1e-3)) return std::unexpected(*e);
    if (drift->rho != mot->rho || drift->g != mot->g || drift->lpp != mot->lpp || drift->beam != mot->beam)
      return std::unexpected(fmt::format("{}: water or ship differ from {}'s", re2, re1));
  }
  const size_t nv = mot->speed.size(), nh = mot->heading_deg.size(), nf = mot->omega.size();
  for (size_t h = 0; h < nh; ++h) {
    const double hd = mot->heading_deg[h];
    if (!(hd >= 0 && hd <= 180) || (h > 0 && !(hd > mot->heading_deg[h - 1])))
      return std::unexpected(fmt::format("{}: headings must ascend within 0..180 deg (one side); got {} at index {}",
                                         re1, hd, h));
  }
  for (size_t v = 1; v < nv; ++v)
    if (!(mot->speed[v] > mot->speed[v - 1]))
      return std::unexpected(fmt::format("{}: speeds must ascend", re1));
  // frequencies: ascending in the output; VERES may list them either way
  std::vector<size_t> worder(nf);
  for (size_t i = 0; i < nf; ++i) worder[i] = i;
  std::sort(worder.begin(), worder.end(), [&](size_t a, size_t b) { return mot->omega[a] < mot->omega[b]; });
  for (size_t i = 1; i < nf; ++i)
    if (!(mot->omega[worder[i]] > mot->omega[worder[i - 1]]))
      return std::unexpected(fmt::format("{}: a frequency occurs twice", re1));

  HydroDatabase db;
  db.body_name = HeaderField(mot->header, "Ship name:");
  db.rho_kgpm3 = mot->rho;
  db.g_mps2 = mot->g;
  db.water_depth_m = std::numeric_limits<double>::infinity();
  // VERES gives the motion reference point as x aft of Lpp/2 and z above the base line.
  db.motion_reference_m = {-mot->motion_point[0], 0.0, mot->motion_point[1] - mot->draft};
  db.forward_speed_mps = mot->speed;
  for (size_t w : worder) db.omega_radps.push_back(mot->omega[w]);

  // Directions. VERES's axes are x aft, y starboard, z up, its time factor e^{+i omega t}, and its heading h the
  // direction the waves travel to counter-clockwise (seen from above) from its +x (aft): h = 0 head seas, h = 90
  // waves travelling to starboard. That frame is the seakeeping frame turned 180 deg about z, so
  // beta = h + 180 deg, and a VERES amplitude Q_V becomes conj(R Q_V) with R = diag(-1, -1, 1, -1, -1, 1)
  // (tests/config/hydro_db_test.cc shows it against the long-wave limits and the Capytaine BEM). The other side
  // (beta = 180 deg - h) follows by port-starboard symmetry: sway, roll and yaw change sign.
  struct Dir {
    double beta;
    size_t h;
    bool mirrored;
  };
  std::vector<Dir> dirs;
  const double deg = std::numbers::pi / 180;
  for (size_t h = 0; h < nh; ++h) {
    const double hd = mot->heading_deg[h];
    double beta = std::numbers::pi + hd * deg;
    if (hd == 180) beta = 0;
    dirs.push_back({beta, h, false});
    if (hd > 0 && hd < 180) dirs.push_back({std::numbers::pi - hd * deg, h, true});
  }
  std::sort(dirs.begin(), dirs.end(), [](const Dir& a, const Dir& b) { return a.beta < b.beta; });
  for (size_t i = 1; i < dirs.size(); ++i)
    if (!(dirs[i].beta > dirs[i - 1].beta)) return std::unexpected(fmt::format("{}: a heading occurs twice", re1));
  for (const auto& d : dirs) db.wave_direction_rad.push_back(d.beta);

  constexpr std::array<double, kHydroDof> kAxes = {-1, -1, 1, -1, -1, 1};
  constexpr std::array<double, kHydroDof> kMirror = {1, -1, 1, -1, 1, -1};
  const size_t nb = dirs.size();
  const size_t total = nv * nb * nf * kHydroDof;
  db.rao.resize(total);
  if (exc) db.excitation.resize(total);
  if (drift) db.drift.assign(total, kNaN);
  // sigma -> N/m^2: F_X = sigma_X rho g zeta^2 B^2 / L, F_Y likewise, M_Z = sigma_N rho g zeta^2 B^2 (s175_reference
  // §5.1); sigma_X > 0 is added resistance, a force aft (+x of VERES, -x of the seakeeping frame).
  const double force_scale = mot->rho * mot->g * mot->beam * mot->beam / mot->lpp;
  const double moment_scale = mot->rho * mot->g * mot->beam * mot->beam;
  for (size_t s = 0; s < nv; ++s) {
    for (size_t b = 0; b < nb; ++b) {
      const Dir& dir = dirs[b];
      for (size_t wi = 0; wi < nf; ++wi) {
        const size_t w = worder[wi];
        const size_t src = ((s * nh + dir.h) * nf + w) * kHydroDof;
        for (int d = 0; d < kHydroDof; ++d) {
          const double sign = kAxes[static_cast<size_t>(d)] * (dir.mirrored ? kMirror[static_cast<size_t>(d)] : 1.0);
          db.rao[db.Index(s, b, wi, d)] = std::conj(sign * mot->v[src + static_cast<size_t>(d)]);
          if (exc) db.excitation[db.Index(s, b, wi, d)] = std::conj(sign * exc->v[src + static_cast<size_t>(d)]);
        }
        if (drift) {
          const auto& sg = drift->sigma[(s * nh + dir.h) * nf + w];
          const double m = dir.mirrored ? -1.0 : 1.0;
          db.drift[db.Index(s, b, wi, 0)] = -sg[0] * force_scale;
          db.drift[db.Index(s, b, wi, 1)] = -sg[1] * force_scale * m;
          db.drift[db.Index(s, b, wi, 5)] = sg[2] * moment_scale * m;
        }
      }
    }
  }
  auto base = [](const std::string& p) { return std::filesystem::path(p).filename().string(); };
  std::string version = Trimmed(mot->header.empty() ? "" : mot->header[0]);
  if (const size_t p = version.find("VERES Version"); p != std::string::npos) version = Trimmed(version.substr(p));
  for (size_t p = version.find("  "); p != std::string::npos; p = version.find("  ")) version.erase(p, 1);
  db.provenance = fmt::format(
      "ShipX/{} strip theory, ship '{}', loading condition '{}'; imported by shipsim (config/hydro_db_file.cc "
      "ImportVeres) from {}{}{}: heading h (0 = head seas) -> wave_direction = h + 180 deg, VERES axes (x aft, y "
      "starboard, z up, time factor exp(+i omega t)) -> seakeeping frame (conjugate, surge, sway, roll, pitch "
      "negated), the other side completed by port-starboard symmetry (sway, roll, yaw, drift Y and N negated), "
      "drift sigma_X, sigma_Y, sigma_N made dimensional with rho g B^2/L and rho g B^2 (B = {} m, L = {} m), drift "
      "X and Y negated, moment about the motion reference point (assumed: VERES does not state it), heave/roll/pitch "
      "drift unknown (NaN); motion reference point {} m aft of Lpp/2, {} m above the base line; deep water assumed",
      version, db.body_name, HeaderField(mot->header, "Loading condition description:"), base(re1),
      re2.empty() ? "" : ", " + base(re2), re8.empty() ? "" : ", " + base(re8), mot->beam, mot->lpp,
      mot->motion_point[0], mot->motion_point[1]);
  const Diagnostics v = ValidateHydroDatabase(db, re1);
  if (!v.empty()) return std::unexpected(Join(v));
  return db;
}

}  // namespace shipsim::config

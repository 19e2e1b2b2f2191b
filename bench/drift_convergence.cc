// Convergence of the mean drift and its terms (rt_core/panel/drift.h) on the fixed deep cylinder at ka = 1, where
// the exact values are known (tests/rt_core/cylinder_analytic.h, panel_method_reference.md 1b(i)): one parameter at
// a time from the validation test's defaults (32 x 20 body panels, 20 free-surface panels per wavelength, 5
// wavelengths out, 40 steps per period). Prints a markdown table (docs/seakeeping.md, "Convergence of the drift").
// Not a test: about 10 runs of 20-60 s each.
// Usage: drift_convergence [KA]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "rt_core/panel/mesh.h"
#include "rt_core/panel/wave_response.h"
#include "tests/rt_core/cylinder_analytic.h"

using namespace shipsim::panel;

namespace {
struct Variant {
  std::string study, value;
  int n_azimuth = 32, n_vertical = 20;
  double growth = 1.15, ppw = 20, domain = 5, beach = 2;
  int spp = 40;
};
}  // namespace

int main(int argc, char** argv) {
  const double ka = argc > 1 ? std::atof(argv[1]) : 1.0;
  const testing::CylinderDriftSplit exact = testing::CylinderDrift(ka);
  std::vector<Variant> v;
  Variant base;
  base.study = "defaults";
  base.value = "-";
  v.push_back(base);
  for (auto [naz, nv, q] : {std::tuple{24, 15, 1.2}, std::tuple{48, 30, 1.1}}) {
    Variant x = base;
    x.study = "body panels (around x down)";
    x.value = std::to_string(naz) + " x " + std::to_string(nv);
    x.n_azimuth = naz, x.n_vertical = nv, x.growth = q;
    v.push_back(x);
  }
  for (double ppw : {15.0, 30.0}) {
    Variant x = base;
    x.study = "free-surface panels per wavelength";
    x.value = std::to_string(static_cast<int>(ppw));
    x.ppw = ppw;
    v.push_back(x);
  }
  for (double d : {4.0, 6.0}) {
    Variant x = base;
    x.study = "free-surface extent, wavelengths (2 of them beach)";
    x.value = std::to_string(static_cast<int>(d));
    x.domain = d;
    v.push_back(x);
  }
  for (int spp : {30, 60}) {
    Variant x = base;
    x.study = "time steps per period";
    x.value = std::to_string(spp);
    x.spp = spp;
    v.push_back(x);
  }
  const double scale = 1025.0 * 9.81;
  std::printf("Fixed cylinder, draft 10 a, ka = %.2f. Exact: waterline %.4f, velocity squared %.4f, total %.4f\n\n",
              ka, exact.waterline, exact.velocity_squared, exact.total);
  std::printf("| study | value | N | waterline | error | velocity squared | error | total | error | far field |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Variant& x : v) {
    const Mesh body = MakeVerticalCylinder(1.0, 10.0, x.n_azimuth, x.n_vertical, 4, x.growth);
    WaveResponseSettings s;
    s.omega_radps = std::sqrt(ka * 9.81);
    s.direction_rad = 0;
    s.min_domain_m = 6.0;
    s.panels_per_wavelength = x.ppw;
    s.domain_wavelengths = x.domain;
    s.beach_wavelengths = x.beach;
    s.steps_per_period = x.spp;
    auto r = RunWaveResponse(body, s);
    if (!r) {
      std::printf("| %s | %s | failed: %s |\n", x.study.c_str(), x.value.c_str(), r.error().c_str());
      continue;
    }
    const double wl = r->drift.waterline(0) / scale, v2 = r->drift.velocity_squared(0) / scale,
                 t = r->drift.total(0) / scale, ff = r->far_field.fx_n / scale;
    std::printf("| %s | %s | %d + %d | %.4f | %+.1f %% | %.4f | %+.1f %% | %.4f | %+.1f %% | %.4f |\n", x.study.c_str(),
                x.value.c_str(), r->n_body, r->n_fs, wl, 100 * (wl / exact.waterline - 1), v2,
                100 * (v2 / exact.velocity_squared - 1), t, 100 * (t / exact.total - 1), ff);
    std::fflush(stdout);
  }
  return 0;
}

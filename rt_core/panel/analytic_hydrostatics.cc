// Hydrostatics of the smooth analytic bodies (see analytic_hydrostatics.h for the closed forms).
#include "rt_core/panel/analytic_hydrostatics.h"

#include <numbers>

namespace shipsim::panel {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

AnalyticHydrostatics HemisphereHydrostatics(double radius_m) {
  const double a = radius_m;
  return {2.0 / 3.0 * kPi * a * a * a, kPi * a * a, -3.0 * a / 8, 3.0 * a / 8, 3.0 * a / 8};
}

AnalyticHydrostatics VerticalCylinderHydrostatics(double radius_m, double draft_m) {
  const double a = radius_m, t = draft_m;
  return {kPi * a * a * t, kPi * a * a, -t / 2, a * a / (4 * t), a * a / (4 * t)};
}

AnalyticHydrostatics BoxHydrostatics(double length_m, double beam_m, double draft_m) {
  const double l = length_m, b = beam_m, t = draft_m;
  return {l * b * t, l * b, -t / 2, b * b / (12 * t), l * l / (12 * t)};
}

AnalyticHydrostatics WigleyHydrostatics(const WigleyForm& f, int n) {
  double v = 0, vz = 0, awp = 0;
  for (int i = 0; i < n; ++i) {
    const double xi = -1 + (i + 0.5) * 2.0 / n;
    awp += 2 * WigleyHalfBreadth(f, xi, 0) * f.length_m / n;
    for (int k = 0; k < n; ++k) {
      const double zeta = -(k + 0.5) / n;
      const double dv = 2 * WigleyHalfBreadth(f, xi, zeta) * (f.length_m / n) * (f.draft_m / n);
      v += dv;
      vz += dv * zeta * f.draft_m;
    }
  }
  AnalyticHydrostatics h;
  h.volume_m3 = v;
  h.waterplane_area_m2 = awp;
  h.centre_of_buoyancy_z_m = vz / v;
  return h;
}

double MetacentricHeight(double draft_m, double centre_of_buoyancy_z_m, double bm_m, double kg_m) {
  return draft_m + centre_of_buoyancy_z_m + bm_m - kg_m;
}

}  // namespace shipsim::panel

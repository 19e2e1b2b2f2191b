#include "rt_core/geodesy.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rt_core/det_math.h"

namespace shipsim {
namespace {
constexpr double kE2 = kWgs84F * (2 - kWgs84F);  // first eccentricity squared
constexpr double kDegToRad = std::numbers::pi / 180;
constexpr double kMinCosLat = 1e-9;  // keeps the conversion finite at a pole origin

double WrapLon(double lon) noexcept {
  double r = std::fmod(lon + 180.0, 360.0);
  if (r < 0) r += 360.0;
  return r - 180.0;
}
double EastScale(double lat_deg) noexcept {  // metres per radian of longitude
  return PrimeVerticalRadius(lat_deg) * std::max(dmath::Cos(lat_deg * kDegToRad), kMinCosLat);
}
}  // namespace

double MeridianRadius(double lat_deg) noexcept {
  const double s = dmath::Sin(lat_deg * kDegToRad);
  const double w = 1 - kE2 * s * s;
  return kWgs84A * (1 - kE2) / (w * std::sqrt(w));
}

double PrimeVerticalRadius(double lat_deg) noexcept {
  const double s = dmath::Sin(lat_deg * kDegToRad);
  return kWgs84A / std::sqrt(1 - kE2 * s * s);
}

GeodeticPoint LocalToGeodetic(const GeodeticPoint& origin, double x_north_m, double y_east_m) noexcept {
  GeodeticPoint p;
  p.lat_deg = origin.lat_deg + x_north_m / MeridianRadius(origin.lat_deg) / kDegToRad;
  const double lat_m = 0.5 * (origin.lat_deg + p.lat_deg);
  p.lon_deg = WrapLon(origin.lon_deg + y_east_m / EastScale(lat_m) / kDegToRad);
  return p;
}

void GeodeticToLocal(const GeodeticPoint& origin, const GeodeticPoint& p, double* x_north_m,
                     double* y_east_m) noexcept {
  *x_north_m = (p.lat_deg - origin.lat_deg) * kDegToRad * MeridianRadius(origin.lat_deg);
  const double lat_m = 0.5 * (origin.lat_deg + p.lat_deg);
  *y_east_m = WrapLon(p.lon_deg - origin.lon_deg) * kDegToRad * EastScale(lat_m);
}

}  // namespace shipsim

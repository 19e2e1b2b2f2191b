// Geodetic <-> local plane conversion for the simulator's flat-earth frame: x north, y east (metres) from a
// geodetic origin. WGS84 ellipsoid, local tangent plane scaled with the radii of curvature: the meridian radius M
// at the origin for north, the prime-vertical radius N for east, evaluated at the mean latitude of origin and
// point ("mid-latitude sailing"):
//   lat = lat0 + x / M(lat0),   lon = lon0 + y / (N(lat_m) cos lat_m),   lat_m = (lat0 + lat) / 2.
// Both directions are closed-form and exact inverses of each other. With N cos(lat) taken at the origin alone
// (the plain "flat earth" of MATLAB's flat2lla) the distance error is second order in the north offset; the mean
// latitude removes most of it (tests/io/geodesy_test.cc checks the error against Vincenty's inverse and
// docs/can.md gives it). Not for use near the poles. Pure math.
#pragma once

namespace shipsim {

struct GeodeticPoint {
  double lat_deg = 0;  // + north
  double lon_deg = 0;  // + east, [-180, 180)
};

// WGS84 (NIMA TR8350.2): semi-major axis and flattening.
inline constexpr double kWgs84A = 6378137.0;
inline constexpr double kWgs84F = 1.0 / 298.257223563;

// Radii of curvature at a geodetic latitude, metres.
double MeridianRadius(double lat_deg) noexcept;       // M
double PrimeVerticalRadius(double lat_deg) noexcept;  // N

GeodeticPoint LocalToGeodetic(const GeodeticPoint& origin, double x_north_m, double y_east_m) noexcept;
// The inverse; the longitude difference is taken the short way round (across the antimeridian).
void GeodeticToLocal(const GeodeticPoint& origin, const GeodeticPoint& p, double* x_north_m,
                     double* y_east_m) noexcept;

}  // namespace shipsim

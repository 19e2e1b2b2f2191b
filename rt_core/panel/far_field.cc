// The far-field (momentum flux) mean drift force on the free-surface O-grid (see far_field.h).
#include "rt_core/panel/far_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "rt_core/det_math.h"

namespace shipsim::panel {

namespace {

using cd = std::complex<double>;

bool HasOGrid(const Mesh& fs) {
  return fs.rows > 0 && fs.cols > 0 && fs.periodic_cols && static_cast<long>(fs.rows) * fs.cols <= fs.size();
}

// Weights w_i of the first derivative at 0 of the polynomial through the nodes x_i (Lagrange: w_i = L_i'(0)).
std::vector<double> FirstDerivativeWeights(const std::vector<double>& x) {
  const size_t n = x.size();
  std::vector<double> w(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    for (size_t l = 0; l < n; ++l) {
      if (l == i) continue;
      double term = 1.0 / (x[i] - x[l]);
      for (size_t m = 0; m < n; ++m) {
        if (m == i || m == l) continue;
        term *= (0.0 - x[m]) / (x[i] - x[m]);
      }
      w[i] += term;
    }
  }
  return w;
}

// The spectral derivative d/dt of n periodic samples f_j = f(t = j), t in [0, n): DFT, multiply harmonic m by
// i 2 pi m / n (|m| < n / 2; the Nyquist harmonic of an even n gets 0), inverse DFT. O(n^2), off the real-time path.
std::vector<cd> SpectralDerivative(const std::vector<cd>& f) {
  const int n = static_cast<int>(f.size());
  std::vector<cd> e(n);  // e^{-2 pi i q / n}
  for (int q = 0; q < n; ++q) e[q] = std::polar(1.0, -2 * std::numbers::pi * q / n);
  std::vector<cd> F(n, cd(0));
  for (int m = 0; m < n; ++m)
    for (int j = 0; j < n; ++j) F[m] += f[j] * e[(static_cast<long>(m) * j) % n];
  for (int m = 0; m < n; ++m) {
    const int mm = m <= n / 2 ? m : m - n;  // signed harmonic
    F[m] *= (2 * mm == n) ? cd(0) : cd(0, 2 * std::numbers::pi * mm / n);
  }
  std::vector<cd> d(n, cd(0));
  for (int j = 0; j < n; ++j) {
    for (int m = 0; m < n; ++m) d[j] += F[m] * std::conj(e[(static_cast<long>(m) * j) % n]);
    d[j] /= n;
  }
  return d;
}

}  // namespace

std::expected<FarFieldDrift, std::string> MomentumFluxDrift(const Mesh& fs, const Eigen::VectorXcd& phi_total,
                                                            int ring, double omega_radps, double rho_kgpm3,
                                                            double g_mps2, const Eigen::Vector3d& moment_point) {
  using E = std::unexpected<std::string>;
  if (!HasOGrid(fs) || fs.rows < 3 || fs.cols < 8)
    return E("MomentumFluxDrift: '" + fs.name +
             "' is not a free-surface O-grid (needs rows >= 3, cols >= 8, periodic columns)");
  if (phi_total.size() != fs.size())
    return E("MomentumFluxDrift: phi_total has " + std::to_string(phi_total.size()) + " values for " +
             std::to_string(fs.size()) + " panels");
  if (ring < 0 || ring >= fs.rows)
    return E("MomentumFluxDrift: ring " + std::to_string(ring) + " is not in 0.." + std::to_string(fs.rows - 1));
  if (!(omega_radps > 0) || !std::isfinite(omega_radps) || !(rho_kgpm3 > 0) || !std::isfinite(rho_kgpm3) ||
      !(g_mps2 > 0) || !std::isfinite(g_mps2))
    return E("MomentumFluxDrift: omega, rho and g must be positive and finite");
  const int rows = fs.rows, cols = fs.cols;

  // The radial stencil: up to 7 consecutive rings, centred on `ring` where the grid allows.
  const int width = rows >= 7 ? 7 : (rows >= 5 ? 5 : 3);
  const int first = std::clamp(ring - width / 2, 0, rows - width);
  std::vector<double> offsets(width);
  for (int i = 0; i < width; ++i) offsets[i] = first + i - ring;
  const std::vector<double> w = FirstDerivativeWeights(offsets);

  double scale = 0;  // the grid's size, for the z = 0 check
  for (int j = 0; j < cols; ++j) scale = std::max(scale, fs.panels[ring * cols + j].centroid.head<2>().norm());
  for (int i = 0; i < width; ++i)
    for (int j = 0; j < cols; ++j) {
      const int p = (first + i) * cols + j;
      if (!(std::abs(fs.panels[p].centroid.z()) <= 1e-9 * std::max(scale, 1.0)))
        return E("MomentumFluxDrift: '" + fs.name + "' panel " + std::to_string(p) + " is not on z = 0");
      if (!std::isfinite(std::abs(phi_total[p])))
        return E("MomentumFluxDrift: phi_total at panel " + std::to_string(p) + " is not finite");
    }

  // Values on the ring and parametric derivatives.
  std::vector<cd> phi(cols), phi_s(cols, cd(0)), xy(cols);  // xy: x + i y of the centroid (for one DFT)
  std::vector<double> x_s(cols, 0.0), y_s(cols, 0.0);
  for (int j = 0; j < cols; ++j) {
    const Eigen::Vector3d& c = fs.panels[ring * cols + j].centroid;
    phi[j] = phi_total[ring * cols + j];
    xy[j] = cd(c.x(), c.y());
    for (int i = 0; i < width; ++i) {
      const int p = (first + i) * cols + j;
      phi_s[j] += w[i] * phi_total[p];
      x_s[j] += w[i] * fs.panels[p].centroid.x();
      y_s[j] += w[i] * fs.panels[p].centroid.y();
    }
  }
  FarFieldDrift out;
  const std::vector<cd> phi_t = SpectralDerivative(phi);
  const std::vector<cd> xy_t = SpectralDerivative(xy);  // x_t + i y_t (x, y real)

  // Orientation: counter-clockwise rings have (y_t, -x_t) pointing outward.
  double area2 = 0;
  for (int j = 0; j < cols; ++j) area2 += xy[j].real() * xy_t[j].imag() - xy[j].imag() * xy_t[j].real();
  if (!(std::abs(area2) > 0) || !std::isfinite(area2))
    return E("MomentumFluxDrift: ring " + std::to_string(ring) + " of '" + fs.name + "' encloses no area");
  const double sense = area2 > 0 ? 1.0 : -1.0;

  const double k = omega_radps * omega_radps / g_mps2;
  double spacing = 0;
  for (int j = 0; j < cols; ++j) spacing = std::max(spacing, std::abs(xy[(j + 1) % cols] - xy[j]));
  out.ring_points_per_wavelength = 2 * std::numbers::pi / k / spacing;
  double fx = 0, fy = 0, mz = 0, dist = 0, power = 0;
  for (int j = 0; j < cols; ++j) {
    const double xt = xy_t[j].real(), yt = xy_t[j].imag();
    const double det = x_s[j] * yt - y_s[j] * xt;
    if (!(std::abs(det) > 0) || !std::isfinite(det))
      return E("MomentumFluxDrift: singular grid mapping at ring " + std::to_string(ring) + ", column " +
               std::to_string(j));
    // [Phi_s; Phi_t] = [x_s y_s; x_t y_t] [Phi_x; Phi_y]
    const cd gx = (yt * phi_s[j] - y_s[j] * phi_t[j]) / det;
    const cd gy = (x_s[j] * phi_t[j] - xt * phi_s[j]) / det;
    const double mx = sense * yt, my = -sense * xt;  // n dl / dt
    const cd phi_n = gx * mx + gy * my;               // dPhi/dn dl / dt
    const double a = 0.5 * (k * k * std::norm(phi[j]) - std::norm(gx) - std::norm(gy));
    fx += a * mx + (gx * std::conj(phi_n)).real();
    fy += a * my + (gy * std::conj(phi_n)).real();
    const double rx = xy[j].real() - moment_point.x(), ry = xy[j].imag() - moment_point.y();
    mz += a * (rx * my - ry * mx) + ((rx * gy - ry * gx) * std::conj(phi_n)).real();
    power += (std::conj(phi[j]) * phi_n).imag();
    dist += std::sqrt(rx * rx + ry * ry);
  }
  const double c = -rho_kgpm3 / (4 * k);  // times the trapezoidal rule's dt = 1
  out.fx_n = c * fx;
  out.fy_n = c * fy;
  out.mz_nm = c * mz;
  out.energy_flux_w = rho_kgpm3 * omega_radps / (4 * k) * power;
  out.ring = ring;
  out.mean_distance_m = dist / cols;
  return out;
}

std::expected<MaruoDrift, std::string> MaruoFarFieldDrift(const Mesh& fs, const Eigen::VectorXcd& phi_disturbance,
                                                          int ring, double omega_radps, double rho_kgpm3,
                                                          double g_mps2, double direction_rad,
                                                          double dissipated_power_w) {
  if (!std::isfinite(direction_rad) || !(dissipated_power_w >= 0) || !std::isfinite(dissipated_power_w))
    return std::unexpected(std::string("MaruoFarFieldDrift: the direction must be finite and the dissipated power "
                                       ">= 0 and finite"));
  auto dd = MomentumFluxDrift(fs, phi_disturbance, ring, omega_radps, rho_kgpm3, g_mps2);
  if (!dd) return std::unexpected(dd.error());
  const double k = omega_radps * omega_radps / g_mps2;
  const double lost = k / omega_radps * (dd->energy_flux_w + dissipated_power_w);
  double sb = 0, cb = 0;
  dmath::SinCos(direction_rad, &sb, &cb);
  MaruoDrift out;
  out.fx_n = dd->fx_n + lost * cb;
  out.fy_n = dd->fy_n + lost * sb;
  out.scattered_power_w = dd->energy_flux_w;
  out.dissipated_power_w = dissipated_power_w;
  out.ring = dd->ring;
  out.mean_distance_m = dd->mean_distance_m;
  return out;
}

int RingAtDistance(const Mesh& fs, double distance_m, const Eigen::Vector3d& centre) {
  if (!HasOGrid(fs) || !std::isfinite(distance_m)) return -1;
  int best = -1;
  double best_err = 0;
  for (int r = 0; r < fs.rows; ++r) {
    double d = 0;
    for (int j = 0; j < fs.cols; ++j) d += (fs.panels[r * fs.cols + j].centroid - centre).head<2>().norm();
    const double err = std::abs(d / fs.cols - distance_m);
    if (best < 0 || err < best_err) best = r, best_err = err;
  }
  return best;
}

}  // namespace shipsim::panel

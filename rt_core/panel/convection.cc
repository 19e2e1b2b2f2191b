#include "rt_core/panel/convection.h"

#include <algorithm>

#include "rt_core/det_math.h"

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <span>

namespace shipsim::panel {

namespace {

struct PathFoot {
  double s = 0, t = 0;
  bool converged = false;
};

// Newton on (x, y)(s, t) = target from the parameters (s0, t0); the step is limited to one panel so that it cannot
// jump across the grid's seam or out of the domain on a first guess. Stops early once well outside the outer edge
// (s > rows + 2) or stuck well inside the body (s at -2).
PathFoot FindFoot(const SplineGradient& spline, const Eigen::Vector2d& target, double s0, double t0) {
  PathFoot f{s0, t0, false};
  const int rows = spline.rows(), cols = spline.cols();
  const double scale = std::max(1.0, target.norm());
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector2d r = target - spline.Position(f.s, f.t);
    if (r.norm() <= 1e-10 * scale) {
      f.converged = true;
      return f;
    }
    const Eigen::Matrix2d jac = spline.Jacobian(f.s, f.t);
    if (!(std::abs(jac.determinant()) > 0)) return f;
    Eigen::Vector2d d = jac.inverse() * r;
    const double len = d.norm();
    if (len > 1.0) d /= len;
    f.s += d.x();
    f.t += d.y();
    if (spline.periodic_cols()) f.t -= cols * std::floor(f.t / cols);
    if (f.s > rows + 2.0) return f;  // well outside the outer edge: inflow
    if (f.s < -2.0) f.s = -2.0;
  }
  return f;
}

}  // namespace

std::expected<UniformStreamConvection, std::string> UniformStreamConvection::Build(const Mesh& fs, double speed_mps,
                                                                                   double dt_s, SplineSolver solver) {
  if (!std::isfinite(speed_mps) || !(dt_s > 0))
    return std::unexpected(std::string("convection: the speed must be finite and the time step positive"));
  auto spline = SplineGradient::Build(fs, solver);
  if (!spline) return std::unexpected("convection: the free surface's spline: " + spline.error());
  if (spline->size() != fs.size())
    return std::unexpected("convection: the free surface has " + std::to_string(fs.size()) +
                           " panels beyond its structured grid's " + std::to_string(spline->size()));
  if (!spline->periodic_cols())
    return std::unexpected(std::string("convection: the free surface must be an O-grid round the body (periodic "
                                       "columns): an open edge across the columns has no inflow treatment"));
  const int rows = spline->rows(), cols = spline->cols();
  UniformStreamConvection c;
  c.n_ = fs.size();
  c.rows_ = rows;
  c.cols_ = cols;
  c.spline_.emplace(std::move(*spline));
  c.centroids_.resize(static_cast<std::size_t>(c.n_));
  for (int k = 0; k < c.n_; ++k) {
    const Eigen::Vector3d& centroid = fs.panels[static_cast<std::size_t>(k)].centroid;
    c.centroids_[static_cast<std::size_t>(k)] = centroid.head<2>();
  }
  for (int f = 0; f < 2; ++f) {
    const double shift = (f == kFull ? 1.0 : 0.5) * speed_mps * dt_s;
    c.s_[f].resize(static_cast<std::size_t>(c.n_));
    c.t_[f].resize(static_cast<std::size_t>(c.n_));
    c.weight_[f].assign(static_cast<std::size_t>(c.n_), 1.0);
    for (int k = 0; k < c.n_; ++k) {
      const int i = k / cols, j = k % cols;
      const Eigen::Vector2d& centroid = c.centroids_[static_cast<std::size_t>(k)];
      const Eigen::Vector2d target(centroid.x() + shift, centroid.y());
      if (!c.PlaceFoot(f, k, target, i + 0.5, j + 0.5)) {
        char buf[300];
        std::snprintf(buf, sizeof buf,
                      "convection: the path through free-surface panel %d (centroid %.4g, %.4g m) does not start "
                      "on the free surface's grid at x + %.4g m (the inverse mapping did not converge)",
                      k, centroid.x(), centroid.y(), shift);
        return std::unexpected(std::string(buf));
      }
    }
  }
  c.coefficients_.assign(static_cast<std::size_t>(c.spline_->coefficient_count()), 0.0);
  c.dfdy_.setZero(c.n_);
  c.work_.setZero(c.n_);
  for (int f = 0; f < 2; ++f) {
    c.s0_[f] = c.s_[f], c.t0_[f] = c.t_[f], c.weight0_[f] = c.weight_[f];
    c.inflow0_[f] = c.inflow_count_[f], c.clamped0_[f] = c.clamped_count_[f];
  }
  return c;
}

bool UniformStreamConvection::PlaceFoot(int f, int k, const Eigen::Vector2d& target, double s0, double t0) noexcept {
  const int j = k % cols_;
  const PathFoot foot = FindFoot(*spline_, target, s0, t0);
  double s = foot.s;
  const double t = foot.converged ? foot.t : j + 0.5;  // (unconverged: only inside the body or the inflow)
  const auto u = static_cast<std::size_t>(k);
  if (!foot.converged && s > 0.5 && s <= rows_) {
    s_[f][u] = k / cols_ + 0.5;
    t_[f][u] = j + 0.5;
    weight_[f][u] = 1.0;
    return false;
  }
  double weight = 1.0;
  if (s > rows_) {
    ++inflow_count_[f];
    weight = 0.0;
  } else if (s > rows_ - 0.5) {
    weight = (rows_ - s) / 0.5;  // undisturbed water from outside: linear to 0 at the outer edge
    s = rows_ - 0.5;
    ++inflow_count_[f];
  } else if (s < 0.5) {  // from inside the body's waterline (converged or not): ring 0's centroid line
    s = 0.5;
    ++clamped_count_[f];
  }
  weight_[f][u] = weight;
  s_[f][u] = s;
  t_[f][u] = t;
  return true;
}

void UniformStreamConvection::ResetFeet() noexcept {
  for (int f = 0; f < 2; ++f) {
    std::copy(s0_[f].begin(), s0_[f].end(), s_[f].begin());
    std::copy(t0_[f].begin(), t0_[f].end(), t_[f].begin());
    std::copy(weight0_[f].begin(), weight0_[f].end(), weight_[f].begin());
    inflow_count_[f] = inflow0_[f], clamped_count_[f] = clamped0_[f];
  }
}

int UniformStreamConvection::SetFrameMotion(double u0, double v0, double r0, double dt) noexcept {
  if (!spline_) return n_;
  int missed = 0;
  for (int f = 0; f < 2; ++f) {
    const double h = f == kFull ? dt : 0.5 * dt;
    // R(r0 h) and D(h) = int_0^h R(r0 s) ds
    const double a = r0 * h;
    double sn = 0, cs = 1, d_sin = h, d_cos = 0;  // D = [d_sin -d_cos; d_cos d_sin]
    if (a != 0) {
      dmath::SinCos(a, &sn, &cs);
      d_sin = sn / r0;
      d_cos = (1.0 - cs) / r0;
    }
    const Eigen::Vector2d shift(d_sin * u0 - d_cos * v0, d_cos * u0 + d_sin * v0);
    inflow_count_[f] = clamped_count_[f] = 0;
    for (int k = 0; k < n_; ++k) {
      const Eigen::Vector2d& x = centroids_[static_cast<std::size_t>(k)];
      const Eigen::Vector2d target(cs * x.x() - sn * x.y() + shift.x(), sn * x.x() + cs * x.y() + shift.y());
      // start from the last foot when it was inside (the frame's motion changes slowly), else from the centroid
      const auto u = static_cast<std::size_t>(k);
      const bool inside = weight_[f][u] > 0 && s_[f][u] > 0.5;
      const double s0 = inside ? s_[f][u] : k / cols_ + 0.5, t0 = inside ? t_[f][u] : k % cols_ + 0.5;
      if (!PlaceFoot(f, k, target, s0, t0)) ++missed;
    }
  }
  return missed;
}

bool UniformStreamConvection::Shift(Eigen::Ref<const Eigen::VectorXd> f, Foot foot,
                                    Eigen::Ref<Eigen::VectorXd> out) noexcept {
  if (!spline_ || f.size() != n_ || out.size() != n_) return false;
  if (!spline_->Fit(f.data(), coefficients_.data())) return false;
  const std::span<const double> c(coefficients_);
  const std::vector<double>& s = s_[foot];
  const std::vector<double>& t = t_[foot];
  const std::vector<double>& weight = weight_[foot];
  for (int k = 0; k < n_; ++k) {
    const auto u = static_cast<std::size_t>(k);
    out(k) = weight[u] == 0 ? 0.0 : weight[u] * spline_->Evaluate(c, s[u], t[u]).value;  // 0: from outside
  }
  return true;
}

bool UniformStreamConvection::Gradient(Eigen::Ref<const Eigen::VectorXd> f, Eigen::Ref<Eigen::VectorXd> dfdx,
                                       Eigen::Ref<Eigen::VectorXd> dfdy) noexcept {
  if (!spline_ || f.size() != n_ || dfdx.size() != n_ || dfdy.size() != n_) return false;
  return spline_->Apply(f, dfdx, dfdy);
}

bool UniformStreamConvection::Dx(Eigen::Ref<const Eigen::VectorXd> f, Eigen::Ref<Eigen::VectorXd> dfdx) noexcept {
  if (!spline_ || f.size() != n_ || dfdx.size() != n_) return false;
  return spline_->Apply(f, dfdx, dfdy_);
}

void UniformStreamConvection::Filter(Eigen::Ref<Eigen::VectorXd> f, double eps) noexcept {
  if (!spline_ || f.size() != n_ || work_.size() != n_ || eps == 0) return;
  const int rows = rows_, cols = cols_;
  auto at = [&](int i, int j) { return f(i * cols + j); };
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      // t is periodic (Build accepts O-grids only); along s, the rows with two neighbours on each side
      const int jm2 = (j - 2 + cols) % cols, jm1 = (j - 1 + cols) % cols, jp1 = (j + 1) % cols, jp2 = (j + 2) % cols;
      double d4 = at(i, jm2) - 4 * at(i, jm1) + 6 * at(i, j) - 4 * at(i, jp1) + at(i, jp2);
      if (i >= 2 && i + 2 < rows) d4 += at(i - 2, j) - 4 * at(i - 1, j) + 6 * at(i, j) - 4 * at(i + 1, j) + at(i + 2, j);
      work_(i * cols + j) = d4;
    }
  f -= (eps / 16.0) * work_;
}

}  // namespace shipsim::panel

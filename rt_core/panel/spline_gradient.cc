// Bi-quadratic B-spline derivatives on structured panel grids; the collocation system is factorised by UMFPACK.
//
// One dimension, n panels, knots at the integers: the uniform quadratic B-spline B_k has support [k - 2, k + 1],
// so on the interval [m, m + 1] (local u = s - m) the coefficients c_m, c_{m+1}, c_{m+2} act with the weights
//   value (1 - u)^2 / 2, 1/2 + u - u^2, u^2 / 2;   d/ds -(1 - u), 1 - 2u, u;   d2/ds2 1, -2, 1.
// At a centroid (u = 1/2): value 1/8, 3/4, 1/8 and d/ds -1/2, 0, 1/2. The second derivative on [m, m + 1] is the
// second difference of c_m..c_{m+2}, so its jump at knot m + 1 is the third difference starting at c_m.
// Non-periodic: n + 2 coefficients, n collocation rows and two end rows: the jumps of the second derivative at the
// knots 1 and 2 are equal (fourth difference c_0 - 4 c_1 + 6 c_2 - 4 c_3 + c_4 = 0), the same at knots n - 2 and
// n - 1; scaled by 1/8 like the collocation rows. (Not-a-knot would set the first jump to zero; for a smooth field
// the jumps are ~ h^3 f''' and vary smoothly, so equal neighbouring jumps are the more accurate closure: 2-5x
// smaller max errors at 20 panels per wavelength, docs/seakeeping.md ("Spatial derivatives").)
// Periodic: n coefficients taken mod n, n collocation rows. The 2-D operator is the Kronecker product of the two
// 1-D ones (9 entries in a collocation row, 15 in an end row, 25 in a corner row); its right-hand side is f in the
// collocation rows and 0 in the end rows. It is unsymmetric, hence UMFPACK rather than CHOLMOD.
#include "rt_core/panel/spline_gradient.h"

#include <umfpack.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace shipsim::panel {
namespace {

static_assert(UMFPACK_CONTROL == 20, "SplineGradient::control_ is sized for UMFPACK_CONTROL == 20");

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Entry {
  int col;
  double value;
};
// One row of a 1-D operator.
struct Row1d {
  int n = 0;
  std::array<Entry, 5> e{};
};

// Rows of the 1-D operator along a direction with n panels; coefficients (and rows) n + 2, or n when periodic.
std::vector<Row1d> Operator1d(int n, bool periodic) {
  std::vector<Row1d> rows;
  constexpr double a = 1.0 / 8, b = 3.0 / 4;
  if (periodic) {
    // data j in row j + 1 (mod n): the 3/4 on the diagonal, which keeps UMFPACK's pivots on it
    rows.resize(n);
    for (int j = 0; j < n; ++j) rows[(j + 1) % n] = {3, {{{j, a}, {(j + 1) % n, b}, {(j + 2) % n, a}, {}, {}}}};
    return rows;
  }
  constexpr double e = 1.0 / 8;  // end rows (fourth differences), scaled like the collocation rows
  rows.push_back({5, {{{0, e}, {1, -4 * e}, {2, 6 * e}, {3, -4 * e}, {4, e}}}});
  for (int i = 0; i < n; ++i) rows.push_back({3, {{{i, a}, {i + 1, b}, {i + 2, a}, {}, {}}}});
  rows.push_back({5, {{{n - 3, e}, {n - 2, -4 * e}, {n - 1, 6 * e}, {n, -4 * e}, {n + 1, e}}}});
  return rows;
}

// Quadratic B-spline weights at local u in [0, 1) of an interval: value and first derivative.
inline void Weights(double u, double* w, double* dw) {
  w[0] = 0.5 * (1 - u) * (1 - u);
  w[1] = 0.5 + u - u * u;
  w[2] = 0.5 * u * u;
  dw[0] = u - 1;
  dw[1] = 1 - 2 * u;
  dw[2] = u;
}

// The inverse of the dense m x m row-major matrix a (destroyed), by Gauss-Jordan with partial pivoting in a fixed
// order of operations (no BLAS: the same bits on every CPU). False if singular.
bool InvertDense(int m, std::vector<double>* a, std::vector<double>* inv) {
  const size_t n = static_cast<size_t>(m);
  std::vector<double>& A = *a;
  inv->assign(n * n, 0.0);
  std::vector<double>& B = *inv;
  for (size_t i = 0; i < n; ++i) B[i * n + i] = 1;
  for (size_t c = 0; c < n; ++c) {
    size_t p = c;
    for (size_t r = c + 1; r < n; ++r)
      if (std::abs(A[r * n + c]) > std::abs(A[p * n + c])) p = r;
    if (!(std::abs(A[p * n + c]) > 0)) return false;
    if (p != c)
      for (size_t k = 0; k < n; ++k) std::swap(A[p * n + k], A[c * n + k]), std::swap(B[p * n + k], B[c * n + k]);
    const double d = A[c * n + c];
    for (size_t k = 0; k < n; ++k) A[c * n + k] /= d, B[c * n + k] /= d;
    for (size_t r = 0; r < n; ++r) {
      if (r == c) continue;
      const double f = A[r * n + c];
      if (f == 0) continue;
      for (size_t k = 0; k < n; ++k) A[r * n + k] -= f * A[c * n + k], B[r * n + k] -= f * B[c * n + k];
    }
  }
  return true;
}

std::string PanelName(int i, int j) { return "panel (" + std::to_string(i) + ", " + std::to_string(j) + ")"; }

}  // namespace

void SplineGradient::NumericDeleter::operator()(void* numeric) const noexcept {
  if (numeric != nullptr) umfpack_di_free_numeric(&numeric);
}

SplineGradient::SplineGradient(SplineGradient&& other) noexcept { Swap(other); }

SplineGradient& SplineGradient::operator=(SplineGradient&& other) noexcept {
  if (this != &other) {
    SplineGradient tmp(std::move(other));
    Swap(tmp);
  }
  return *this;
}

void SplineGradient::Swap(SplineGradient& o) noexcept {
  using std::swap;
  swap(rows_, o.rows_);
  swap(cols_, o.cols_);
  swap(periodic_, o.periodic_);
  swap(n_s_, o.n_s_);
  swap(n_t_, o.n_t_);
  swap(ap_, o.ap_);
  swap(ai_, o.ai_);
  swap(ax_, o.ax_);
  swap(numeric_, o.numeric_);
  swap(control_, o.control_);
  swap(factor_nonzeros_, o.factor_nonzeros_);
  swap(geometry_x_, o.geometry_x_);
  swap(geometry_y_, o.geometry_y_);
  swap(inverse_jacobian_, o.inverse_jacobian_);
  swap(rhs_, o.rhs_);
  swap(coefficients_, o.coefficients_);
  swap(w_, o.w_);
  swap(wi_, o.wi_);
  swap(separable_, o.separable_);
  swap(inv_s_, o.inv_s_);
  swap(inv_t_, o.inv_t_);
  swap(tmp_, o.tmp_);
}

std::expected<SplineGradient, std::string> SplineGradient::Build(const Mesh& mesh, SplineSolver solver) {
  const std::string what = "SplineGradient: mesh '" + mesh.name + "': ";
  if (mesh.rows <= 0 || mesh.cols <= 0) {
    return std::unexpected(what + "not a structured grid (rows = " + std::to_string(mesh.rows) +
                           ", cols = " + std::to_string(mesh.cols) + "); needs rows x cols panels");
  }
  if (static_cast<long>(mesh.rows) * mesh.cols != mesh.size()) {
    return std::unexpected(what + std::to_string(mesh.rows) + " x " + std::to_string(mesh.cols) + " grid but " +
                           std::to_string(mesh.size()) + " panels");
  }
  if (mesh.rows < 4 || mesh.cols < (mesh.periodic_cols ? 3 : 4)) {
    return std::unexpected(what + std::to_string(mesh.rows) + " x " + std::to_string(mesh.cols) +
                           " grid; the spline's end conditions need at least 4 panels along a non-periodic direction"
                           " (3 around a periodic one)");
  }
  if (static_cast<long>(mesh.rows + 2) * (mesh.cols + 2) * 25 > std::numeric_limits<int>::max()) {
    return std::unexpected(what + "too large for UMFPACK's int indices");
  }
  for (int p = 0; p < mesh.size(); ++p) {
    const Eigen::Vector3d& c = mesh.panels[p].centroid;
    if (!c.allFinite()) {
      return std::unexpected(what + PanelName(p / mesh.cols, p % mesh.cols) + " has a non-finite centroid");
    }
  }

  SplineGradient g;
  g.rows_ = mesh.rows;
  g.cols_ = mesh.cols;
  g.periodic_ = mesh.periodic_cols;
  g.n_s_ = mesh.rows + 2;
  g.n_t_ = g.periodic_ ? mesh.cols : mesh.cols + 2;
  const int n = g.n_s_ * g.n_t_;

  // Kronecker product of the 1-D operators, as triplets, then compressed column (duplicates summed).
  const std::vector<Row1d> op_s = Operator1d(g.rows_, false);
  const std::vector<Row1d> op_t = Operator1d(g.cols_, g.periodic_);
  std::vector<int> ti, tj;
  std::vector<double> tx;
  for (int rs = 0; rs < g.n_s_; ++rs) {
    for (int rt = 0; rt < g.n_t_; ++rt) {
      for (int a = 0; a < op_s[rs].n; ++a) {
        for (int b = 0; b < op_t[rt].n; ++b) {
          ti.push_back(rs * g.n_t_ + rt);
          tj.push_back(op_s[rs].e[a].col * g.n_t_ + op_t[rt].e[b].col);
          tx.push_back(op_s[rs].e[a].value * op_t[rt].e[b].value);
        }
      }
    }
  }
  const int nz = static_cast<int>(tx.size());
  g.ap_.assign(n + 1, 0);
  g.ai_.assign(nz, 0);
  g.ax_.assign(nz, 0.0);
  int status = umfpack_di_triplet_to_col(n, n, nz, ti.data(), tj.data(), tx.data(), g.ap_.data(), g.ai_.data(),
                                         g.ax_.data(), nullptr);
  if (status != UMFPACK_OK) {
    return std::unexpected(what + "umfpack_di_triplet_to_col failed (status " + std::to_string(status) + ")");
  }
  g.ai_.resize(g.ap_[n]);
  g.ax_.resize(g.ap_[n]);

  std::array<double, UMFPACK_INFO> info{};
  g.rhs_.assign(n, 0.0);
  g.coefficients_.assign(n, 0.0);
  if (solver == SplineSolver::kSeparable) {
    g.separable_ = true;
    for (auto [op, m, inv] : {std::tuple{&op_s, g.n_s_, &g.inv_s_}, std::tuple{&op_t, g.n_t_, &g.inv_t_}}) {
      std::vector<double> dense(static_cast<size_t>(m) * m, 0.0);
      for (int r = 0; r < m; ++r)
        for (int k = 0; k < (*op)[static_cast<size_t>(r)].n; ++k) {
          const auto& e = (*op)[static_cast<size_t>(r)].e[static_cast<size_t>(k)];
          dense[static_cast<size_t>(r) * m + e.col] += e.value;
        }
      if (!InvertDense(m, &dense, inv)) return std::unexpected(what + "singular 1-D collocation operator");
    }
    g.tmp_.assign(n, 0.0);
  } else {
  umfpack_di_defaults(g.control_.data());
  g.control_[UMFPACK_IRSTEP] = 0;  // well conditioned: no iterative refinement (W then needs n, we keep 5 n)
  void* symbolic = nullptr;
  status =
      umfpack_di_symbolic(n, n, g.ap_.data(), g.ai_.data(), g.ax_.data(), &symbolic, g.control_.data(), info.data());
  if (status != UMFPACK_OK) {
    return std::unexpected(what + "umfpack_di_symbolic failed (status " + std::to_string(status) + ")");
  }
  void* numeric = nullptr;
  status =
      umfpack_di_numeric(g.ap_.data(), g.ai_.data(), g.ax_.data(), symbolic, &numeric, g.control_.data(), info.data());
  umfpack_di_free_symbolic(&symbolic);
  g.numeric_.reset(numeric);
  if (status != UMFPACK_OK) {
    return std::unexpected(what + "umfpack_di_numeric failed (status " + std::to_string(status) +
                           (status == UMFPACK_WARNING_singular_matrix ? ": singular collocation matrix)" : ")"));
  }
  int lnz = 0, unz = 0, n_row = 0, n_col = 0, nz_udiag = 0;
  if (umfpack_di_get_lunz(&lnz, &unz, &n_row, &n_col, &nz_udiag, g.numeric_.get()) == UMFPACK_OK) {
    g.factor_nonzeros_ = static_cast<long>(lnz) + unz;
  }
  g.w_.assign(5 * static_cast<size_t>(n), 0.0);
  g.wi_.assign(n, 0);
  }

  // the geometry: splines of the centroid x and y
  const int np = g.size();
  std::vector<double> xs(np), ys(np);
  for (int p = 0; p < np; ++p) xs[p] = mesh.panels[p].centroid.x(), ys[p] = mesh.panels[p].centroid.y();
  g.geometry_x_.assign(n, 0.0);
  g.geometry_y_.assign(n, 0.0);
  if (!g.Solve(xs.data(), g.geometry_x_.data()) || !g.Solve(ys.data(), g.geometry_y_.data())) {
    return std::unexpected(what + "umfpack_di_wsolve failed on the centroid coordinates");
  }
  // The factorisation is used without iterative refinement: check its accuracy once, on the geometry.
  for (const auto& [values, x] : {std::pair{&xs, &g.geometry_x_}, std::pair{&ys, &g.geometry_y_}}) {
    g.FillRhs(values->data());
    std::vector<double> ax(n, 0.0);
    for (int c = 0; c < n; ++c) {
      for (int k = g.ap_[c]; k < g.ap_[c + 1]; ++k) ax[g.ai_[k]] += g.ax_[k] * (*x)[c];
    }
    double residual = 0, scale = 0;
    for (int k = 0; k < n; ++k) {
      residual = std::max(residual, std::abs(ax[k] - g.rhs_[k]));
      scale = std::max(scale, std::abs(g.rhs_[k]));
    }
    if (!(residual <= 1e-10 * scale)) {
      return std::unexpected(what + "inaccurate factorisation (relative residual " + std::to_string(residual / scale) +
                             ", reciprocal condition estimate " + std::to_string(info[UMFPACK_RCOND]) + ")");
    }
  }
  std::vector<double> x_s(np), x_t(np), y_s(np), y_t(np);
  g.ApplyParametric(xs.data(), x_s.data(), x_t.data());
  g.ApplyParametric(ys.data(), y_s.data(), y_t.data());
  g.inverse_jacobian_.assign(4 * static_cast<size_t>(np), 0.0);
  double sign = 0;
  for (int p = 0; p < np; ++p) {
    const double det = x_s[p] * y_t[p] - x_t[p] * y_s[p];
    const double scale = std::hypot(x_s[p], y_s[p]) * std::hypot(x_t[p], y_t[p]);
    if (!(std::abs(det) > 1e-9 * scale)) {
      return std::unexpected(what + "degenerate mapping at " + PanelName(p / g.cols_, p % g.cols_) +
                             " (Jacobian determinant " + std::to_string(det) +
                             "; coincident or collinear centroids, or centroids not computed?)");
    }
    if (sign == 0) sign = det > 0 ? 1 : -1;
    if (det * sign < 0) {
      return std::unexpected(what + "the mapping folds at " + PanelName(p / g.cols_, p % g.cols_) +
                             " (the Jacobian determinant changes sign)");
    }
    double* jinv = &g.inverse_jacobian_[4 * static_cast<size_t>(p)];
    jinv[0] = y_t[p] / det;   // ds/dx
    jinv[1] = -x_t[p] / det;  // ds/dy
    jinv[2] = -y_s[p] / det;  // dt/dx
    jinv[3] = x_s[p] / det;   // dt/dy
  }
  return g;
}

int SplineGradient::TIndex(int k) const noexcept { return periodic_ && k >= cols_ ? k - cols_ : k; }

void SplineGradient::FillRhs(const double* f) noexcept {
  // data (i, j) sits in row (i + 1, j + 1): after the end row along s, and along t after the end row or
  // (periodic) one on, wrapping
  for (int i = 0; i < rows_; ++i) {
    double* row = &rhs_[static_cast<size_t>(i + 1) * n_t_];
    const double* fi = f + static_cast<size_t>(i) * cols_;
    if (periodic_) {
      for (int j = 0; j + 1 < cols_; ++j) row[j + 1] = fi[j];
      row[0] = fi[cols_ - 1];
    } else {
      for (int j = 0; j < cols_; ++j) row[j + 1] = fi[j];
    }
  }
}

bool SplineGradient::Solve(const double* f, double* coefficients) noexcept {
  if (separable_) {
    if (rhs_.empty()) return false;
    FillRhs(f);
    // C = Op_s^-1 R Op_t^-T: first T = R Op_t^-T (row by row), then C = Op_s^-1 T, each sum in index order
    const size_t ns = static_cast<size_t>(n_s_), nt = static_cast<size_t>(n_t_);
    for (size_t r = 0; r < ns; ++r) {
      const double* rr = &rhs_[r * nt];
      double* tr = &tmp_[r * nt];
      for (size_t j = 0; j < nt; ++j) {
        const double* inv = &inv_t_[j * nt];
        double sum = 0;
        for (size_t k = 0; k < nt; ++k) sum += inv[k] * rr[k];
        tr[j] = sum;
      }
    }
    for (size_t i = 0; i < ns; ++i) {
      double* ci = coefficients + i * nt;
      for (size_t j = 0; j < nt; ++j) ci[j] = 0;
      const double* inv = &inv_s_[i * ns];
      for (size_t r = 0; r < ns; ++r) {
        const double a = inv[r];
        if (a == 0) continue;
        const double* tr = &tmp_[r * nt];
        for (size_t j = 0; j < nt; ++j) ci[j] += a * tr[j];
      }
    }
    return true;
  }
  if (!numeric_) return false;
  FillRhs(f);
  const int status = umfpack_di_wsolve(UMFPACK_A, ap_.data(), ai_.data(), ax_.data(), coefficients, rhs_.data(),
                                       numeric_.get(), control_.data(), nullptr, wi_.data(), w_.data());
  return status == UMFPACK_OK;
}

bool SplineGradient::ApplyParametric(const double* f, double* dfds, double* dfdt) noexcept {
  if (!Solve(f, coefficients_.data())) return false;
  constexpr double a = 1.0 / 8, b = 3.0 / 4;
  const double* c = coefficients_.data();
  for (int i = 0; i < rows_; ++i) {
    const double* c0 = c + static_cast<size_t>(i) * n_t_;
    const double* c1 = c0 + n_t_;
    const double* c2 = c1 + n_t_;
    for (int j = 0; j < cols_; ++j) {
      const int j0 = j, j1 = TIndex(j + 1), j2 = TIndex(j + 2);
      const double v0 = a * c0[j0] + b * c0[j1] + a * c0[j2];
      const double v2 = a * c2[j0] + b * c2[j1] + a * c2[j2];
      const double d0 = c0[j2] - c0[j0], d1 = c1[j2] - c1[j0], d2 = c2[j2] - c2[j0];
      const size_t p = static_cast<size_t>(i) * cols_ + j;
      dfds[p] = 0.5 * (v2 - v0);
      dfdt[p] = 0.5 * (a * d0 + b * d1 + a * d2);
    }
  }
  return true;
}

bool SplineGradient::Apply(const double* f, double* dfdx, double* dfdy) noexcept {
  // parametric derivatives into the outputs, then (d/dx, d/dy) = J^-T (d/ds, d/dt) in place
  if (!ApplyParametric(f, dfdx, dfdy)) return false;
  const double* jinv = inverse_jacobian_.data();
  const size_t n = static_cast<size_t>(rows_) * cols_;
  for (size_t p = 0; p < n; ++p) {
    const double fs = dfdx[p], ft = dfdy[p];
    const double* m = jinv + 4 * p;
    dfdx[p] = m[0] * fs + m[2] * ft;
    dfdy[p] = m[1] * fs + m[3] * ft;
  }
  return true;
}

bool SplineGradient::Apply(Eigen::Ref<const Eigen::VectorXd> f, Eigen::Ref<Eigen::VectorXd> dfdx,
                           Eigen::Ref<Eigen::VectorXd> dfdy) noexcept {
  const Eigen::Index n = size();
  if (f.size() != n || dfdx.size() != n || dfdy.size() != n) return false;
  return Apply(f.data(), dfdx.data(), dfdy.data());
}

bool SplineGradient::Fit(const double* f, double* coefficients) noexcept { return Solve(f, coefficients); }

SplineSample SplineGradient::Evaluate(std::span<const double> coefficients, double s, double t) const noexcept {
  const size_t n = static_cast<size_t>(coefficient_count());
  if (n == 0 || coefficients.size() != n || !std::isfinite(s) || !std::isfinite(t)) return {kNaN, kNaN, kNaN};
  auto interval = [](double x, int panels, int* m) {
    const double fl = std::floor(x);
    *m = fl < 0 ? 0 : fl > panels - 1 ? panels - 1 : static_cast<int>(fl);
    return x - *m;
  };
  if (periodic_) {
    t -= cols_ * std::floor(t / cols_);  // [0, cols], the endpoint only by rounding: clamped by interval()
  }
  int ms = 0, mt = 0;
  const double u = interval(s, rows_, &ms), v = interval(t, cols_, &mt);
  double ws[3], dws[3], wt[3], dwt[3];
  Weights(u, ws, dws);
  Weights(v, wt, dwt);
  const int k[3] = {TIndex(mt), TIndex(mt + 1), TIndex(mt + 2)};
  SplineSample out;
  for (int a = 0; a < 3; ++a) {
    const double* row = coefficients.data() + static_cast<size_t>(ms + a) * n_t_;
    const double val = wt[0] * row[k[0]] + wt[1] * row[k[1]] + wt[2] * row[k[2]];
    const double dt = dwt[0] * row[k[0]] + dwt[1] * row[k[1]] + dwt[2] * row[k[2]];
    out.value += ws[a] * val;
    out.d_ds += dws[a] * val;
    out.d_dt += ws[a] * dt;
  }
  return out;
}

Eigen::Vector2d SplineGradient::Position(double s, double t) const noexcept {
  return {Evaluate(geometry_x_, s, t).value, Evaluate(geometry_y_, s, t).value};
}

Eigen::Matrix2d SplineGradient::Jacobian(double s, double t) const noexcept {
  const SplineSample x = Evaluate(geometry_x_, s, t), y = Evaluate(geometry_y_, s, t);
  Eigen::Matrix2d j;
  j << x.d_ds, x.d_dt, y.d_ds, y.d_dt;
  return j;
}

Eigen::Vector2d SplineGradient::Gradient(std::span<const double> coefficients, double s, double t) const noexcept {
  const SplineSample f = Evaluate(coefficients, s, t);
  const Eigen::Matrix2d j = Jacobian(s, t);
  const double det = j(0, 0) * j(1, 1) - j(0, 1) * j(1, 0);
  if (!(det != 0) || !std::isfinite(det)) return {kNaN, kNaN};
  // [f_s, f_t] = grad^T J  ->  grad = J^-T [f_s, f_t]
  return {(j(1, 1) * f.d_ds - j(1, 0) * f.d_dt) / det, (-j(0, 1) * f.d_ds + j(0, 0) * f.d_dt) / det};
}

}  // namespace shipsim::panel

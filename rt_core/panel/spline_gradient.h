// Spatial derivatives of panel-centroid fields on a structured grid: a tensor-product bi-quadratic
// B-spline in the grid's index parameters, collocated at the panel centroids, whose sparse collocation operator is
// assembled once and factorised once with UMFPACK (SuiteSparse). Physical derivatives d/dx, d/dy follow from the
// Jacobian of the mapping (x, y)(s, t), itself the spline of the centroid coordinates (same factorisation).
//
// Parameters: s along the rows (panel index i), t along the columns (panel index j); panel (i, j)'s centroid sits
// at (s, t) = (i + 1/2, j + 1/2). Knots at the integers (the panel edges), so s in [0, rows], t in [0, cols);
// t is periodic when the mesh's periodic_cols (an O-grid around a body).
// End conditions at a non-periodic end: the second derivative jumps by the same amount at the first two interior
// knots (the fourth difference of the coefficients vanishes there; not-a-knot, a zero first jump, is several times less
// accurate at the boundary). Every bi-quadratic polynomial in (s, t) is reproduced exactly; fields linear in (x, y)
// have exact gradients on any mesh (their spline is the geometry's). The z coordinate is ignored: the gradient is the
// one in the x-y plane, meant for the z = 0 free surface. Details and measured accuracy:
// docs/seakeeping.md ("Spatial derivatives").
//
// Two solvers of the same system (SplineSolver): UMFPACK on the sparse operator (the default), or - the operator
// being the Kronecker product Op_s (x) Op_t of its two 1-D operators - C = Op_s^-1 R Op_t^-T with the two small dense
// inverses formed once (Gauss-Jordan, partial pivoting) and applied by plain loops in a fixed order: the same bits on
// every x86-64, where UMFPACK's factors and solves go through OpenBLAS, whose kernels the CPU picks (the panel
// solver's deterministic mode, bvp.h, uses it; n_s n_t (n_s + n_t) operations a solve).
//
// Build() allocates and factorises (off the real-time path). Apply(), ApplyParametric() and Fit() allocate nothing,
// take no locks, throw nothing: every workspace, including UMFPACK's (umfpack_di_wsolve), is allocated at build.
// They write that workspace, so one instance serves one thread at a time; the const members are thread-safe.
#pragma once

#include <Eigen/Core>
#include <array>
#include <expected>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rt_core/panel/mesh.h"

namespace shipsim::panel {

// A spline sampled at one (s, t): its value and its parametric derivatives.
struct SplineSample {
  double value = 0;
  double d_ds = 0;
  double d_dt = 0;
};

enum class SplineSolver { kUmfpack, kSeparable };

class SplineGradient {
 public:
  // From a structured mesh (rows x cols > 0; at least 4 panels along a non-periodic direction, 3 around a periodic
  // one; panel centroids filled; a non-degenerate, non-folding mapping). The error names what is wrong.
  static std::expected<SplineGradient, std::string> Build(const Mesh& mesh,
                                                          SplineSolver solver = SplineSolver::kUmfpack);
  SplineSolver solver() const noexcept { return separable_ ? SplineSolver::kSeparable : SplineSolver::kUmfpack; }

  // A moved-from instance is empty: size() 0, Apply() and Fit() false, Evaluate() and Position() NaN.
  SplineGradient(SplineGradient&& other) noexcept;
  SplineGradient& operator=(SplineGradient&& other) noexcept;
  SplineGradient(const SplineGradient&) = delete;
  SplineGradient& operator=(const SplineGradient&) = delete;
  ~SplineGradient() = default;

  // f: size() values at the panel centroids (panel order i * cols + j). Writes df/dx, df/dy at the centroids.
  // False (outputs untouched) only for a moved-from instance or a failed solve (never seen after a good Build).
  bool Apply(const double* f, double* dfdx, double* dfdy) noexcept;
  // The same with sizes checked (false on a mismatch).
  bool Apply(Eigen::Ref<const Eigen::VectorXd> f, Eigen::Ref<Eigen::VectorXd> dfdx,
             Eigen::Ref<Eigen::VectorXd> dfdy) noexcept;
  // df/ds, df/dt at the centroids.
  bool ApplyParametric(const double* f, double* dfds, double* dfdt) noexcept;

  // The spline coefficients of f (coefficient_count() of them) for Evaluate()/Gradient() at any (s, t).
  bool Fit(const double* f, double* coefficients) noexcept;
  // The spline with the given coefficients at (s, t); t wraps when periodic; s (and a non-periodic t) outside the
  // domain extrapolates the end piece.
  SplineSample Evaluate(std::span<const double> coefficients, double s, double t) const noexcept;
  // df/dx, df/dy of that spline at (s, t) (the geometry's Jacobian at (s, t); NaN where it is singular).
  Eigen::Vector2d Gradient(std::span<const double> coefficients, double s, double t) const noexcept;

  // The mapping: (x, y) at (s, t), and its Jacobian [dx/ds dx/dt; dy/ds dy/dt].
  Eigen::Vector2d Position(double s, double t) const noexcept;
  Eigen::Matrix2d Jacobian(double s, double t) const noexcept;

  int rows() const noexcept { return rows_; }
  int cols() const noexcept { return cols_; }
  bool periodic_cols() const noexcept { return periodic_; }
  int size() const noexcept { return rows_ * cols_; }
  // Unknowns of the collocation system: (rows + 2) x (cols + 2), or (rows + 2) x cols when periodic.
  int coefficient_count() const noexcept { return n_s_ * n_t_; }
  long matrix_nonzeros() const noexcept { return static_cast<long>(ai_.size()); }
  long factor_nonzeros() const noexcept { return factor_nonzeros_; }  // nnz(L) + nnz(U)

 private:
  struct NumericDeleter {
    void operator()(void* numeric) const noexcept;
  };
  SplineGradient() = default;
  void Swap(SplineGradient& other) noexcept;
  void FillRhs(const double* f) noexcept;  // f into the collocation rows of rhs_
  bool Solve(const double* f, double* coefficients) noexcept;
  int TIndex(int k) const noexcept;  // coefficient column k (may be past the end when periodic)

  int rows_ = 0, cols_ = 0;
  bool periodic_ = false;
  int n_s_ = 0, n_t_ = 0;     // coefficients along s and t
  std::vector<int> ap_, ai_;  // the collocation matrix, compressed column
  std::vector<double> ax_;
  std::unique_ptr<void, NumericDeleter> numeric_;
  std::array<double, 20> control_{};  // UMFPACK_CONTROL
  long factor_nonzeros_ = 0;
  bool separable_ = false;
  std::vector<double> inv_s_, inv_t_, tmp_;  // kSeparable: Op_s^-1 (n_s x n_s), Op_t^-1 (n_t x n_t), row-major
  std::vector<double> geometry_x_, geometry_y_;  // spline coefficients of the centroid x, y
  std::vector<double> inverse_jacobian_;         // per panel: ds/dx, ds/dy, dt/dx, dt/dy
  // real-time workspace
  std::vector<double> rhs_, coefficients_, w_;
  std::vector<int> wi_;
};

}  // namespace shipsim::panel

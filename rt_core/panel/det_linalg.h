// Dense linear algebra whose results do not depend on the CPU: the same bits on every x86-64 machine, for the
// panel solver's deterministic mode (BoundarySystemOptions::deterministic; the loop's deterministic coupling needs
// the same forces wherever it runs).
//
// OpenBLAS picks its kernels by the CPU at run time (Haswell, SkylakeX, ... : different blockings, FMA or not), so
// the same factorisation and products differ in the last bits from one machine to the next. These kernels are
// fixed code: plain loops in a fixed order of summation, compiled without FP contraction (rt_core's
// -ffp-contract=off) and without run-time dispatch (only the compile-time baseline ISA), and split over threads
// only by output columns or rows, each computed by one thread in the same order whatever the thread count.
// Slower than OpenBLAS (the benchmark, bench/bench_panel, gives the factor); exact to rounding like it.
//
// The order of the operations is the textbook one, whatever the blocking: every entry is updated by one product at
// a time, a_ij <- a_ij - l_ik u_kj for k = 0, 1, ... (right-looking LU), b_i <- b_i - l_ik x_k for k ascending
// (forward substitution), b_i <- b_i - u_ik x_k for k descending then / u_ii (back substitution), y_i = ((0 + a_i0
// x_0) + a_i1 x_1) + ... (Gemv, Gemm). The blocked, packed, threaded kernels only regroup which entries are
// computed when; each entry sees the same operations in the same order, so the results equal those of the plain
// triple loops bit for bit (tests/rt_core/panel_det_test.cc checks it against such loops), for any thread count and
// block size. The one exception is Gemv with transpose (a dot product per column): see there.
#pragma once

#include <Eigen/Core>
#include <expected>
#include <string>

namespace shipsim::panel::detla {

// LU with partial pivoting (row interchanges; the pivot is the first entry of largest magnitude in its column),
// P A = L U in place: `lu` holds L (unit diagonal, below) and U; perm[i] = the original row now at row i;
// swaps[k] = the row exchanged with row k at step k (LAPACK's ipiv, 0-based), which Solve applies in place.
struct Lu {
  Eigen::MatrixXd lu;
  Eigen::VectorXi perm;
  Eigen::VectorXi swaps;
  int n() const { return static_cast<int>(lu.rows()); }
};

// Errors: a non-square matrix, a zero pivot (the column named). threads: 1 or more (results do not depend on it).
std::expected<Lu, std::string> Factorize(Eigen::MatrixXd a, int threads = 2);

// x = A^-1 b for every column of b (in place). No allocation for b with at most kSmallRhs columns (the time
// step's case); more columns (forming A^-1 R) go through the blocked, packed kernels, which allocate their
// workspace, and are split over `threads` by columns. The same bits either way.
inline constexpr int kSmallRhs = 8;
void Solve(const Lu& lu, Eigen::Ref<Eigen::MatrixXd> b, int threads = 2);

// y = A x (or A^T x with transpose), a dense matrix-vector product. No allocation, one thread. Without transpose
// y_i is summed in index order (as Gemm); with transpose y_j = a_j . x is summed in four interleaved partial sums
// s_l = sum over i = l mod 4 (each in index order) over the first 4 floor(n/4) rows, then (s_0 + s_1) + (s_2 +
// s_3), then the remaining rows in order: a fixed order, which lets the compiler vectorise the dot product.
void Gemv(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::VectorXd>& x,
          Eigen::Ref<Eigen::VectorXd> y, bool transpose = false);

// y1 = A x1 and y2 = (the first y2.size() rows of A) x2 in one pass over A: the same bits as the two Gemv calls,
// fewer bytes streamed (the time step's pair, BoundarySystem::SolveStep). No allocation, one thread.
void GemvPair(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::VectorXd>& x1,
              Eigen::Ref<Eigen::VectorXd> y1, const Eigen::Ref<const Eigen::VectorXd>& x2,
              Eigen::Ref<Eigen::VectorXd> y2);

// C = A B (dense), each entry's sum in index order. threads as in Factorize. Allocates packing workspace
// (a few hundred kB), not C (given, A.rows() x B.cols()). C must not alias A or B.
void Gemm(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
          Eigen::Ref<Eigen::MatrixXd> c, int threads = 2);

}  // namespace shipsim::panel::detla

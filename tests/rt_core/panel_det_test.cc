// The panel solver's deterministic mode (rt_core/panel/det_linalg.h, BoundarySystemOptions::deterministic):
// detla's blocked, packed, threaded kernels give the bits of the textbook loops (written out here independently),
// for 1 and 2 threads; they agree with Eigen/LAPACKE's LU to rounding on random and on panel matrices; the
// deterministic BoundarySystem agrees with the OpenBLAS one on a hemisphere, and its Solve/SolveStep allocate
// nothing. That the bits are also the same across CPUs is checked by tests/tools/panel_det_dispatch_test.sh.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "rt_core/panel/bvp.h"
#include "rt_core/panel/det_linalg.h"
#include "rt_core/panel/mesh.h"
#include "rt_core/panel/time_domain.h"
#include "tests/rt_core/counting_allocator.h"

namespace shipsim::panel {
namespace {

Eigen::MatrixXd RandomMatrix(int rows, int cols, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = u(gen);
  return m;
}

bool SameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
}

// The textbook right-looking LU, pivot = first entry of largest magnitude, a_ij -= l_ik u_kj one k at a time.
void TextbookLu(Eigen::MatrixXd& a, std::vector<int>& swaps) {
  const int n = static_cast<int>(a.rows());
  swaps.assign(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; ++k) {
    int p = k;
    for (int i = k + 1; i < n; ++i)
      if (std::fabs(a(i, k)) > std::fabs(a(p, k))) p = i;
    swaps[static_cast<std::size_t>(k)] = p;
    a.row(k).swap(a.row(p));
    for (int i = k + 1; i < n; ++i) a(i, k) = a(i, k) / a(k, k);
    for (int j = k + 1; j < n; ++j)
      for (int i = k + 1; i < n; ++i) a(i, j) = a(i, j) - a(i, k) * a(k, j);
  }
}

// Forward substitution with k ascending, back substitution with k descending, per column.
void TextbookSolve(const Eigen::MatrixXd& lu, const std::vector<int>& swaps, Eigen::MatrixXd& b) {
  const int n = static_cast<int>(lu.rows());
  for (int k = 0; k < n; ++k) b.row(k).swap(b.row(swaps[static_cast<std::size_t>(k)]));
  for (int c = 0; c < b.cols(); ++c) {
    for (int k = 0; k < n; ++k)
      for (int i = k + 1; i < n; ++i) b(i, c) = b(i, c) - lu(i, k) * b(k, c);
    for (int k = n - 1; k >= 0; --k) {
      b(k, c) = b(k, c) / lu(k, k);
      for (int i = 0; i < k; ++i) b(i, c) = b(i, c) - lu(i, k) * b(k, c);
    }
  }
}

GTEST_TEST(DetLinalgTest, LuAndSolveAreTheTextbookLoopsBitForBitForAnyThreadCount) {
  // 300: the recursion, the 256-deep k blocks and their remainder, partial edge tiles, threads (work > 2e6)
  for (int n : {1, 7, 37, 300}) {
    const Eigen::MatrixXd a = RandomMatrix(n, n, 17u + static_cast<unsigned>(n));
    Eigen::MatrixXd ref = a;
    std::vector<int> swaps;
    TextbookLu(ref, swaps);
    auto one = detla::Factorize(a, 1), two = detla::Factorize(a, 2);
    ASSERT_TRUE(one && two);
    EXPECT_TRUE(SameBits(one->lu, ref)) << n;
    EXPECT_TRUE(SameBits(one->lu, two->lu)) << n;
    for (int i = 0; i < n; ++i) ASSERT_EQ(one->swaps(i), swaps[static_cast<std::size_t>(i)]) << i;
    // perm: P A = L U row by row
    Eigen::MatrixXd l = Eigen::MatrixXd::Identity(n, n), u = Eigen::MatrixXd::Zero(n, n);
    l.triangularView<Eigen::StrictlyLower>() = one->lu;
    u.triangularView<Eigen::Upper>() = one->lu;
    Eigen::MatrixXd pa(n, n);
    for (int i = 0; i < n; ++i) pa.row(i) = a.row(one->perm(i));
    EXPECT_LT((pa - l * u).norm(), 1e-13 * n * a.norm()) << n;
    // right-hand sides: the unblocked path (<= kSmallRhs columns) and the blocked, threaded one (more)
    for (int m : {1, detla::kSmallRhs, 37}) {
      const Eigen::MatrixXd b = RandomMatrix(n, m, 5u);
      Eigen::MatrixXd want = b, x1 = b, x2 = b;
      TextbookSolve(ref, swaps, want);
      detla::Solve(*one, x1, 1);
      detla::Solve(*one, x2, 2);
      EXPECT_TRUE(SameBits(x1, want)) << n << " x " << m;
      EXPECT_TRUE(SameBits(x2, want)) << n << " x " << m;
    }
  }
}

GTEST_TEST(DetLinalgTest, GemmAndGemvAreTheTextbookSums) {
  const Eigen::MatrixXd a = RandomMatrix(301, 263, 1u), b = RandomMatrix(263, 130, 2u);
  Eigen::MatrixXd want(301, 130), c1(301, 130), c2(301, 130);
  for (int j = 0; j < 130; ++j)
    for (int i = 0; i < 301; ++i) {
      double s = 0.0;
      for (int k = 0; k < 263; ++k) s = s + a(i, k) * b(k, j);
      want(i, j) = s;
    }
  detla::Gemm(a, b, c1, 1);
  detla::Gemm(a, b, c2, 2);
  EXPECT_TRUE(SameBits(c1, want));
  EXPECT_TRUE(SameBits(c2, want));
  Eigen::VectorXd y(301), yt(263);
  const Eigen::VectorXd x = b.col(3), xt = RandomMatrix(301, 1, 3u);
  detla::Gemv(a, x, y);
  EXPECT_TRUE(SameBits(y, (Eigen::MatrixXd)want.col(3)));
  detla::Gemv(a, xt, yt, true);
  for (int j = 0; j < 263; ++j) {  // the documented order: four interleaved partial sums, then the tail
    double s[4] = {0, 0, 0, 0};
    for (int i = 0; i + 4 <= 301; i += 4)
      for (int l = 0; l < 4; ++l) s[l] = s[l] + a(i + l, j) * xt(i + l);
    double t = (s[0] + s[1]) + (s[2] + s[3]);
    t = t + a(300, j) * xt(300);
    ASSERT_EQ(std::bit_cast<uint64_t>(yt(j)), std::bit_cast<uint64_t>(t)) << j;
  }
  // and a block of a larger matrix (outer stride != rows), as SolveStep passes op.topRows(n_body)
  Eigen::VectorXd yb(100);
  detla::Gemv(a.topRows(100), x, yb);
  EXPECT_TRUE(SameBits(yb, (Eigen::MatrixXd)want.col(3).head(100)));
  // the fused pair: the bits of the two Gemv calls
  for (int rows2 : {0, 1, 100, 301}) {
    Eigen::VectorXd p(301), q(rows2), q_want(rows2);
    detla::GemvPair(a, x, p, xt.head(263), q);
    detla::Gemv(a.topRows(rows2), xt.head(263), q_want);
    EXPECT_TRUE(SameBits(p, y)) << rows2;
    EXPECT_TRUE(SameBits(q, q_want)) << rows2;
  }
}

Mesh Hemisphere() { return MakeHemisphere(1.0, 16, 6); }
Mesh FreeSurfaceOf(const Mesh& body) {
  FreeSurfaceSpec spec;
  spec.outer_distance_m = 6.0;
  spec.max_panel_m = 0.6;
  spec.beach_width_m = 2.0;
  return MakeFreeSurface(body, spec);
}

GTEST_TEST(DetLinalgTest, AgreesWithEigenLapackeOnRandomAndPanelMatrices) {
  const Mesh body = Hemisphere(), fs = FreeSurfaceOf(body);
  Eigen::MatrixXd pa, pr;
  AssembleBoundaryMatrices(body, fs, 4.0, 2, pa, pr);
  for (const Eigen::MatrixXd& a : {RandomMatrix(400, 400, 9u), pa}) {
    const int n = static_cast<int>(a.rows());
    const Eigen::MatrixXd b = RandomMatrix(n, 3, 4u);
    const Eigen::MatrixXd want = Eigen::PartialPivLU<Eigen::MatrixXd>(a).solve(b);
    auto lu = detla::Factorize(a);
    ASSERT_TRUE(lu);
    Eigen::MatrixXd x = b;
    detla::Solve(*lu, x);
    const double rel = (x - want).norm() / want.norm();
    std::printf("n = %d: |x_detla - x_eigen| / |x| = %.3g\n", n, rel);
    EXPECT_LT(rel, 1e-12) << n;
  }
  auto bad = detla::Factorize(Eigen::MatrixXd::Zero(3, 3));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("column 0"), std::string::npos) << bad.error();
  EXPECT_FALSE(detla::Factorize(Eigen::MatrixXd::Zero(3, 4)));
}

GTEST_TEST(DeterministicBoundarySystemTest, AgreesWithOpenBlasAndAllocatesNothingPerStep) {
  const Mesh body = Hemisphere(), fs = FreeSurfaceOf(body);
  for (SolveMode mode : {SolveMode::kOperator, SolveMode::kLu}) {
    BoundarySystemOptions blas_o, det_o;
    blas_o.mode = det_o.mode = mode;
    det_o.deterministic = true;
    auto blas = BoundarySystem::Build(body, fs, blas_o), det = BoundarySystem::Build(body, fs, det_o);
    ASSERT_TRUE(blas && det);
    EXPECT_FALSE(blas->deterministic());
    EXPECT_TRUE(det->deterministic());
    EXPECT_EQ(det->lu().rows(), 0);  // (matrixLU() asserts on an empty factorisation in Debug)
    const int n = det->size(), nb = det->n_body();
    const Eigen::MatrixXd k = RandomMatrix(n, 3, 11u);
    Eigen::MatrixXd xa(n, 3), xb(n, 3);
    blas->Solve(k, xa);
    det->Solve(k, xb);
    EXPECT_LT((xa - xb).norm(), 1e-10 * xa.norm());
    const Eigen::VectorXd k1 = k.col(0), k2 = k.col(1);
    Eigen::VectorXd x1(n), x2(nb), y1(n), y2(nb);
    blas->SolveStep(k1, k2, x1, x2);
    {
      testing::AllocationCounter counter;
      for (int rep = 0; rep < 3; ++rep) {
        det->SolveStep(k1, k2, y1, y2);
        det->Solve(k, xb);
      }
      EXPECT_EQ(counter.count(), 0);
    }
    EXPECT_LT((x1 - y1).norm(), 1e-10 * x1.norm());
    EXPECT_LT((x2 - y2).norm(), 1e-10 * x2.norm());
    // the step's x1 is Solve's first column, bit for bit (the same Gemv, or the same substitutions)
    Eigen::MatrixXd one(n, 1);
    det->Solve(k.leftCols(1), one);
    EXPECT_TRUE(SameBits(one, (Eigen::MatrixXd)y1));
  }
  // the deterministic build does not depend on the assembly/factorisation thread count
  BoundarySystemOptions o1, o2;
  o1.deterministic = o2.deterministic = true;
  o1.assembly_threads = 1;
  auto s1 = BoundarySystem::Build(body, fs, o1), s2 = BoundarySystem::Build(body, fs, o2);
  ASSERT_TRUE(s1 && s2);
  EXPECT_TRUE(SameBits(s1->solution_operator(), s2->solution_operator()));
  EXPECT_TRUE(SameBits(s1->det_lu().lu, s2->det_lu().lu));
}

GTEST_TEST(DeterministicBoundarySystemTest, TimeStepsAllocateNothingAndRepeatBitForBit) {
  const Mesh body = Hemisphere(), fs = FreeSurfaceOf(body);
  auto run = [&](SolveMode mode, long* allocations) {
    BoundarySystemOptions bo;
    bo.deterministic = true;
    bo.mode = mode;
    auto sys = BoundarySystem::Build(body, fs, bo);
    TimeDomainOptions o;
    o.dt_s = 0.05;
    o.beach_nu_max_1ps = 3.0;
    auto td = RankineTimeDomain::Create(body, fs, std::move(*sys), o);
    EXPECT_TRUE(td);
    td->SetIncidentWave({0.05, std::sqrt(9.81), 3.141592653589793, 0.0, 1.0});
    td->Step();
    std::vector<double> f;
    f.reserve(40);
    testing::AllocationCounter counter;
    for (int k = 0; k < 40; ++k) {
      td->Step();
      f.push_back(td->disturbance_force()(2));
    }
    *allocations = counter.count();
    return f;
  };
  for (SolveMode mode : {SolveMode::kOperator, SolveMode::kLu}) {
    long n1 = -1, n2 = -1;
    const auto a = run(mode, &n1), b = run(mode, &n2);
    EXPECT_EQ(n1, 0);
    EXPECT_EQ(n2, 0);
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(std::bit_cast<uint64_t>(a[k]), std::bit_cast<uint64_t>(b[k]));
    EXPECT_NE(a.back(), 0.0);
  }
}

}  // namespace
}  // namespace shipsim::panel

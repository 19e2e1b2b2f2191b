// Deterministic dense linear algebra (det_linalg.h): recursive LU and triangular solves on a packed,
// register-blocked product kernel, all in the textbook order of operations per entry.
//
// The product kernel follows the GotoBLAS layout: B in kKc x kNc blocks packed into kNr-column micro-panels (each
// value stored twice, so that one aligned load gives both lanes of a vector), A in kMc x kKc blocks packed into
// kMr-row micro-panels, and a kMr x kNr tile of C held in registers while k runs. The tile is loaded from C and
// stored back between k blocks, and every lane is one entry of C: the k loop adds (or subtracts) one product at a
// time, in index order (or reversed, for the back substitution), as the plain loop does. The vectors are GCC's
// generic vector extension of 16 bytes, which the baseline x86-64 ISA (SSE2) executes as mulpd/addpd and which
// any other target executes lane by lane with the same IEEE operations; -ffp-contract=off (rt_core) rules out
// fused multiply-adds. Nothing here reassociates a sum.
#include "rt_core/panel/det_linalg.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#ifdef __FAST_MATH__
#error "det_linalg.cc needs IEEE semantics: do not build it with -ffast-math"
#endif

namespace shipsim::panel::detla {
namespace {

typedef double V2 __attribute__((vector_size(16)));

constexpr int kMr = 4;      // micro-tile rows (two vectors)
constexpr int kNr = 4;      // micro-tile columns: 8 vector accumulators, of SSE2's 16 registers
constexpr int kKc = 256;    // k block: A micro-panel 8 kB + B micro-panel 16 kB in L1
constexpr int kMc = 128;    // rows of A per packed block (256 kB, L2)
constexpr int kNc = 512;    // columns of B per packed block (2 MB, L3)
constexpr int kLuBase = 8;  // LU panel width below which the rank-1 loop runs
constexpr int kTrsmBase = 16;
// products smaller than this many multiply-adds stay on the calling thread
constexpr double kThreadWork = 2e6;

inline V2 Load(const double* p) {
  V2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void Store(double* p, V2 v) { std::memcpy(p, &v, sizeof v); }

// Packing buffers, grown to what the products need (at most kMc x kKc and kKc x kNc pairs: 2.3 MB).
struct Workspace {
  std::vector<double> a, b;
  void Reserve(int m, int n, int k) {
    const std::size_t kc = static_cast<std::size_t>(std::min(kKc, k));
    const std::size_t mc = static_cast<std::size_t>((std::min(kMc, m) + kMr - 1) / kMr * kMr);
    const std::size_t nc = static_cast<std::size_t>((std::min(kNc, n) + kNr - 1) / kNr * kNr);
    if (a.size() < mc * kc) a.resize(mc * kc);
    if (b.size() < nc * kc * 2) b.resize(nc * kc * 2);
  }
};

// A (m x k, column-major, lda) into ceil(m / kMr) micro-panels of k x kMr values, zero-padded rows; p-th packed
// step = column (reverse ? k - 1 - p : p).
void PackA(const double* a, long lda, int m, int k, bool reverse, double* out) {
  for (int r = 0; r < m; r += kMr) {
    const int mr = std::min(kMr, m - r);
    double* o = out + static_cast<long>(r) * k;
    for (int p = 0; p < k; ++p) {
      const double* col = a + r + static_cast<long>(reverse ? k - 1 - p : p) * lda;
      double* dst = o + static_cast<long>(p) * kMr;
      if (mr == kMr) {
        for (int i = 0; i < kMr; ++i) dst[i] = col[i];
      } else {
        for (int i = 0; i < kMr; ++i) dst[i] = i < mr ? col[i] : 0.0;
      }
    }
  }
}

// B (k x n, column-major, ldb) into ceil(n / kNr) micro-panels of k x kNr pairs (each value twice).
void PackB(const double* b, long ldb, int k, int n, bool reverse, double* out) {
  for (int c = 0; c < n; c += kNr) {
    const int nr = std::min(kNr, n - c);
    double* o = out + static_cast<long>(c) * k * 2;
    for (int p = 0; p < k; ++p) {
      const long row = reverse ? k - 1 - p : p;
      double* dst = o + static_cast<long>(p) * kNr * 2;
      for (int j = 0; j < kNr; ++j) {
        const double v = j < nr ? b[row + static_cast<long>(c + j) * ldb] : 0.0;
        dst[2 * j] = v;
        dst[2 * j + 1] = v;
      }
    }
  }
}

// C tile (mr x nr of kMr x kNr) (+|-)= packed A micro-panel * packed B micro-panel over k steps.
template <bool kSub>
void MicroKernel(int k, const double* __restrict a, const double* __restrict b, double* c, long ldc, int mr,
                 int nr) {
  V2 acc[kNr][kMr / 2];
  if (mr == kMr && nr == kNr) {
    for (int j = 0; j < kNr; ++j)
      for (int i = 0; i < kMr / 2; ++i) acc[j][i] = Load(c + 2 * i + j * ldc);
  } else {
    double t[kNr][kMr] = {};
    for (int j = 0; j < nr; ++j)
      for (int i = 0; i < mr; ++i) t[j][i] = c[i + j * ldc];
    for (int j = 0; j < kNr; ++j)
      for (int i = 0; i < kMr / 2; ++i) acc[j][i] = Load(&t[j][2 * i]);
  }
  for (int p = 0; p < k; ++p) {
    const V2 a0 = Load(a + p * kMr), a1 = Load(a + p * kMr + 2);
    const double* bp = b + p * kNr * 2;
#pragma GCC unroll 4
    for (int j = 0; j < kNr; ++j) {
      const V2 bj = Load(bp + 2 * j);
      if constexpr (kSub) {
        acc[j][0] = acc[j][0] - a0 * bj;
        acc[j][1] = acc[j][1] - a1 * bj;
      } else {
        acc[j][0] = acc[j][0] + a0 * bj;
        acc[j][1] = acc[j][1] + a1 * bj;
      }
    }
  }
  if (mr == kMr && nr == kNr) {
    for (int j = 0; j < kNr; ++j)
      for (int i = 0; i < kMr / 2; ++i) Store(c + 2 * i + j * ldc, acc[j][i]);
  } else {
    double t[kNr][kMr];
    for (int j = 0; j < kNr; ++j)
      for (int i = 0; i < kMr / 2; ++i) Store(&t[j][2 * i], acc[j][i]);
    for (int j = 0; j < nr; ++j)
      for (int i = 0; i < mr; ++i) c[i + j * ldc] = t[j][i];
  }
}

// C (m x n, ldc) (+|-)= A (m x k, lda) B (k x n, ldb), each entry one product at a time with k ascending (or
// descending with reverse), on the calling thread.
template <bool kSub>
void GemmSerial(int m, int n, int k, const double* a, long lda, const double* b, long ldb, double* c, long ldc,
                bool reverse, Workspace& ws) {
  if (m <= 0 || n <= 0 || k <= 0) return;
  ws.Reserve(m, n, k);
  for (int jc = 0; jc < n; jc += kNc) {
    const int nc = std::min(kNc, n - jc);
    for (int pc = 0; pc < k; pc += kKc) {
      const int kc = std::min(kKc, k - pc);
      const int p0 = reverse ? k - pc - kc : pc;  // first original index of this k block
      PackB(b + p0 + static_cast<long>(jc) * ldb, ldb, kc, nc, reverse, ws.b.data());
      for (int ic = 0; ic < m; ic += kMc) {
        const int mc = std::min(kMc, m - ic);
        PackA(a + ic + static_cast<long>(p0) * lda, lda, mc, kc, reverse, ws.a.data());
        for (int jr = 0; jr < nc; jr += kNr) {
          const double* bp = ws.b.data() + static_cast<long>(jr) * kc * 2;
          for (int ir = 0; ir < mc; ir += kMr) {
            MicroKernel<kSub>(kc, ws.a.data() + static_cast<long>(ir) * kc, bp,
                              c + ic + ir + static_cast<long>(jc + jr) * ldc, ldc, std::min(kMr, mc - ir),
                              std::min(kNr, nc - jr));
          }
        }
      }
    }
  }
}

// Runs fn(col0, ncols) over [0, n) split into `threads` chunks (multiples of kNr), the last on the caller.
template <class Fn>
void ForColumnChunks(int n, int threads, double work, Fn&& fn) {
  int nt = std::max(1, threads);
  if (work < kThreadWork) nt = 1;
  const int tiles = (n + kNr - 1) / kNr;
  nt = std::min(nt, std::max(1, tiles));
  if (nt == 1) {
    fn(0, n);
    return;
  }
  std::vector<std::thread> pool;
  int col = 0;
  for (int t = 0; t < nt; ++t) {
    const int tiles_t = tiles / nt + (t < tiles % nt ? 1 : 0);
    const int c0 = col, c1 = std::min(n, col + tiles_t * kNr);
    col = c1;
    if (t + 1 < nt) pool.emplace_back([&fn, c0, c1] { fn(c0, c1 - c0); });
    else fn(c0, c1 - c0);
  }
  for (auto& th : pool) th.join();
}

// X = L^-1 B in place, L (n x n, lda) unit lower triangular, B (n x m, ldb): b_i -= l_ik x_k for k ascending.
void TrsmLowerUnit(int n, int m, const double* l, long lda, double* b, long ldb, Workspace* ws) {
  if (n <= kTrsmBase || ws == nullptr) {
    for (int j = 0; j < m; ++j) {
      double* x = b + static_cast<long>(j) * ldb;
      for (int k = 0; k < n; ++k) {
        const double xk = x[k];
        const double* lk = l + static_cast<long>(k) * lda;
        for (int i = k + 1; i < n; ++i) x[i] = x[i] - lk[i] * xk;
      }
    }
    return;
  }
  const int n1 = n / 2, n2 = n - n1;
  TrsmLowerUnit(n1, m, l, lda, b, ldb, ws);
  GemmSerial<true>(n2, m, n1, l + n1, lda, b, ldb, b + n1, ldb, false, *ws);
  TrsmLowerUnit(n2, m, l + n1 + static_cast<long>(n1) * lda, lda, b + n1, ldb, ws);
}

// X = U^-1 B in place, U (n x n, lda) upper triangular: b_i -= u_ik x_k for k descending, then x_i = b_i / u_ii.
void TrsmUpper(int n, int m, const double* u, long lda, double* b, long ldb, Workspace* ws) {
  if (n <= kTrsmBase || ws == nullptr) {
    for (int j = 0; j < m; ++j) {
      double* x = b + static_cast<long>(j) * ldb;
      for (int k = n - 1; k >= 0; --k) {
        const double* uk = u + static_cast<long>(k) * lda;
        const double xk = x[k] / uk[k];
        x[k] = xk;
        for (int i = 0; i < k; ++i) x[i] = x[i] - uk[i] * xk;
      }
    }
    return;
  }
  const int n1 = n / 2, n2 = n - n1;
  TrsmUpper(n2, m, u + n1 + static_cast<long>(n1) * lda, lda, b + n1, ldb, ws);
  GemmSerial<true>(n1, m, n2, u + static_cast<long>(n1) * lda, lda, b + n1, ldb, b, ldb, true, *ws);
  TrsmUpper(n1, m, u, lda, b, ldb, ws);
}

void SwapRows(double* a, long lda, int ncols, int r0, int r1) {
  if (r0 == r1) return;
  for (int j = 0; j < ncols; ++j) std::swap(a[r0 + j * lda], a[r1 + j * lda]);
}

// Row interchanges swaps[k0..k1) (absolute rows) on ncols columns at a.
void ApplySwaps(double* a, long lda, int ncols, const int* swaps, int k0, int k1) {
  for (int k = k0; k < k1; ++k) SwapRows(a, lda, ncols, k, swaps[k]);
}

struct LuState {
  double* a;
  long lda;
  int* swaps;
  int threads;
  int zero_pivot = -1;  // first column with a zero pivot
};

// Factorises the m x n panel whose top-left entry is (r, r) (m >= n, rows r .. r+m-1, columns r .. r+n-1).
// Swaps are recorded absolutely and applied to the panel's columns only (the caller applies them elsewhere).
void LuRec(LuState& s, int r, int m, int n) {
  double* a = s.a + r + static_cast<long>(r) * s.lda;
  const long lda = s.lda;
  if (n <= kLuBase) {
    for (int k = 0; k < n; ++k) {
      double* ck = a + static_cast<long>(k) * lda;
      int p = k;
      double best = std::fabs(ck[k]);
      for (int i = k + 1; i < m; ++i) {
        const double v = std::fabs(ck[i]);
        if (v > best) best = v, p = i;
      }
      s.swaps[r + k] = r + p;
      SwapRows(a, lda, n, k, p);
      const double piv = ck[k];
      if (piv == 0.0) {
        if (s.zero_pivot < 0) s.zero_pivot = r + k;
        continue;
      }
      for (int i = k + 1; i < m; ++i) ck[i] = ck[i] / piv;
      for (int j = k + 1; j < n; ++j) {
        double* cj = a + static_cast<long>(j) * lda;
        const double ukj = cj[k];
        for (int i = k + 1; i < m; ++i) cj[i] = cj[i] - ck[i] * ukj;
      }
    }
    return;
  }
  const int n1 = n / 2, n2 = n - n1;
  LuRec(s, r, m, n1);
  // right block: its share of the swaps, U12 = L11^-1 A12, A22 -= L21 U12, column chunks in parallel
  double* a12 = a + static_cast<long>(n1) * lda;
  const double work = static_cast<double>(m) * n1 * n2;
  ForColumnChunks(n2, s.threads, work, [&](int c0, int nc) {
    double* blk = a12 + static_cast<long>(c0) * lda;
    for (int k = 0; k < n1; ++k) SwapRows(blk, lda, nc, k, s.swaps[r + k] - r);
    Workspace ws;
    TrsmLowerUnit(n1, nc, a, lda, blk, lda, &ws);
    GemmSerial<true>(m - n1, nc, n1, a + n1, lda, blk, lda, blk + n1, lda, false, ws);
  });
  LuRec(s, r + n1, m - n1, n2);
  // the right half's swaps on the left half's columns
  for (int k = n1; k < n; ++k) SwapRows(a, lda, n1, k, s.swaps[r + k] - r);
}

}  // namespace

std::expected<Lu, std::string> Factorize(Eigen::MatrixXd a, int threads) {
  if (a.rows() != a.cols())
    return std::unexpected("detla::Factorize: the matrix is " + std::to_string(a.rows()) + " x " +
                           std::to_string(a.cols()) + ", not square");
  const int n = static_cast<int>(a.rows());
  Lu out;
  out.swaps.resize(n);
  out.perm.resize(n);
  if (n > 0) {
    LuState s{a.data(), static_cast<long>(a.outerStride()), out.swaps.data(), std::max(1, threads)};
    LuRec(s, 0, n, n);
    if (s.zero_pivot >= 0)
      return std::unexpected("detla::Factorize: zero pivot in column " + std::to_string(s.zero_pivot) +
                             " (the matrix is singular)");
  }
  for (int i = 0; i < n; ++i) out.perm(i) = i;
  for (int k = 0; k < n; ++k) std::swap(out.perm(k), out.perm(out.swaps(k)));
  out.lu = std::move(a);
  return out;
}

void Solve(const Lu& lu, Eigen::Ref<Eigen::MatrixXd> b, int threads) {
  const int n = lu.n(), m = static_cast<int>(b.cols());
  if (b.rows() != n || m == 0 || n == 0) return;
  const double* l = lu.lu.data();
  const long lda = lu.lu.outerStride(), ldb = b.outerStride();
  if (m <= kSmallRhs) {  // no workspace, no threads: the plain loops, the same operations as the blocked path
    ApplySwaps(b.data(), ldb, m, lu.swaps.data(), 0, n);
    // forward: column k of L once for all right-hand sides
    for (int k = 0; k < n; ++k) {
      const double* lk = l + static_cast<long>(k) * lda;
      for (int j = 0; j < m; ++j) {
        double* x = b.data() + static_cast<long>(j) * ldb;
        const double xk = x[k];
        for (int i = k + 1; i < n; ++i) x[i] = x[i] - lk[i] * xk;
      }
    }
    for (int k = n - 1; k >= 0; --k) {
      const double* uk = l + static_cast<long>(k) * lda;
      for (int j = 0; j < m; ++j) {
        double* x = b.data() + static_cast<long>(j) * ldb;
        const double xk = x[k] / uk[k];
        x[k] = xk;
        for (int i = 0; i < k; ++i) x[i] = x[i] - uk[i] * xk;
      }
    }
    return;
  }
  double* bd = b.data();
  ForColumnChunks(m, threads, static_cast<double>(n) * n * m, [&](int c0, int nc) {
    double* blk = bd + static_cast<long>(c0) * ldb;
    ApplySwaps(blk, ldb, nc, lu.swaps.data(), 0, n);
    Workspace ws;
    TrsmLowerUnit(n, nc, l, lda, blk, ldb, &ws);
    TrsmUpper(n, nc, l, lda, blk, ldb, &ws);
  });
}

void Gemv(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::VectorXd>& x,
          Eigen::Ref<Eigen::VectorXd> y, bool transpose) {
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  const long lda = a.outerStride();
  const double* ad = a.data();
  const double* xd = x.data();
  double* yd = y.data();
  if (!transpose) {
    // y_i = ((0 + a_i0 x_0) + a_i1 x_1) + ...: four columns per pass over y
    for (int i = 0; i < m; ++i) yd[i] = 0.0;
    int k = 0;
    for (; k + 4 <= n; k += 4) {
      const double* c0 = ad + static_cast<long>(k) * lda;
      const double* c1 = c0 + lda;
      const double* c2 = c1 + lda;
      const double* c3 = c2 + lda;
      const double x0 = xd[k], x1 = xd[k + 1], x2 = xd[k + 2], x3 = xd[k + 3];
      for (int i = 0; i < m; ++i) yd[i] = (((yd[i] + c0[i] * x0) + c1[i] * x1) + c2[i] * x2) + c3[i] * x3;
    }
    for (; k < n; ++k) {
      const double* c0 = ad + static_cast<long>(k) * lda;
      const double x0 = xd[k];
      for (int i = 0; i < m; ++i) yd[i] = yd[i] + c0[i] * x0;
    }
    return;
  }
  // y_j = a_j . x: partial sums s_l over i = l mod 4 (two vectors), then (s0 + s1) + (s2 + s3), then the tail
  const int m4 = m - m % 4;
  for (int j = 0; j < n; ++j) {
    const double* c = ad + static_cast<long>(j) * lda;
    V2 s01 = {0.0, 0.0}, s23 = {0.0, 0.0};
    for (int i = 0; i < m4; i += 4) {
      s01 = s01 + Load(c + i) * Load(xd + i);
      s23 = s23 + Load(c + i + 2) * Load(xd + i + 2);
    }
    double s = (s01[0] + s01[1]) + (s23[0] + s23[1]);
    for (int i = m4; i < m; ++i) s = s + c[i] * xd[i];
    yd[j] = s;
  }
}

void GemvPair(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::VectorXd>& x1,
              Eigen::Ref<Eigen::VectorXd> y1, const Eigen::Ref<const Eigen::VectorXd>& x2,
              Eigen::Ref<Eigen::VectorXd> y2) {
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  const int m2 = static_cast<int>(std::min<Eigen::Index>(y2.size(), a.rows()));
  const long lda = a.outerStride();
  const double* ad = a.data();
  const double* u = x1.data();
  const double* v = x2.data();
  double* p = y1.data();
  double* q = y2.data();
  for (int i = 0; i < m; ++i) p[i] = 0.0;
  for (int i = 0; i < m2; ++i) q[i] = 0.0;
  // per entry the operations of Gemv: four columns per pass, k ascending
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    const double* c0 = ad + static_cast<long>(k) * lda;
    const double* c1 = c0 + lda;
    const double* c2 = c1 + lda;
    const double* c3 = c2 + lda;
    const double u0 = u[k], u1 = u[k + 1], u2 = u[k + 2], u3 = u[k + 3];
    const double v0 = v[k], v1 = v[k + 1], v2 = v[k + 2], v3 = v[k + 3];
    for (int i = 0; i < m2; ++i) {
      const double a0 = c0[i], a1 = c1[i], a2 = c2[i], a3 = c3[i];
      p[i] = (((p[i] + a0 * u0) + a1 * u1) + a2 * u2) + a3 * u3;
      q[i] = (((q[i] + a0 * v0) + a1 * v1) + a2 * v2) + a3 * v3;
    }
    for (int i = m2; i < m; ++i) p[i] = (((p[i] + c0[i] * u0) + c1[i] * u1) + c2[i] * u2) + c3[i] * u3;
  }
  for (; k < n; ++k) {
    const double* c0 = ad + static_cast<long>(k) * lda;
    for (int i = 0; i < m2; ++i) {
      p[i] = p[i] + c0[i] * u[k];
      q[i] = q[i] + c0[i] * v[k];
    }
    for (int i = m2; i < m; ++i) p[i] = p[i] + c0[i] * u[k];
  }
}

void Gemm(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
          Eigen::Ref<Eigen::MatrixXd> c, int threads) {
  const int m = static_cast<int>(a.rows()), k = static_cast<int>(a.cols()), n = static_cast<int>(b.cols());
  c.setZero();
  if (m == 0 || n == 0 || k == 0) return;
  const double* ad = a.data();
  const double* bd = b.data();
  double* cd = c.data();
  const long lda = a.outerStride(), ldb = b.outerStride(), ldc = c.outerStride();
  ForColumnChunks(n, threads, static_cast<double>(m) * n * k, [&](int c0, int nc) {
    Workspace ws;
    GemmSerial<false>(m, nc, k, ad, lda, bd + static_cast<long>(c0) * ldb, ldb, cd + static_cast<long>(c0) * ldc,
                      ldc, false, ws);
  });
}

}  // namespace shipsim::panel::detla

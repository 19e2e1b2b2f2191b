#include "rt_core/panel/bvp.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <thread>
#include <vector>

#include "rt_core/panel/influence.h"

namespace shipsim::panel {
namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void AssembleBoundaryMatrices(const Mesh& body, const Mesh& fs, double far_ratio, int threads, Eigen::MatrixXd& a,
                              Eigen::MatrixXd& r, const ProgressFn& progress) {
  const int nb = body.size(), nf = fs.size(), n = nb + nf;
  a.resize(n, n);
  r.resize(n, n);
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // Column j is one source panel: fill it for every collocation row. Columns are independent: split them over the
  // threads; each thread writes its own columns (column-major storage: no false sharing to speak of).
  std::atomic<int> next{0}, done{0};
  const std::thread::id caller = std::this_thread::get_id();
  auto worker = [&] {
    for (;;) {
      const int j = next.fetch_add(1);
      if (j >= n) return;
      const bool j_body = j < nb;
      const Mesh& mj = j_body ? body : fs;
      const Panel& pj = mj.panels[static_cast<std::size_t>(j_body ? j : j - nb)];
      for (int i = 0; i < n; ++i) {
        const Panel& pi = i < nb ? body.panels[static_cast<std::size_t>(i)]
                                 : fs.panels[static_cast<std::size_t>(i - nb)];
        Influence inf;
        if (i == j) {
          inf = PanelInfluenceExact(mj, pj, pi.centroid);
          inf.dipole = 0;  // principal value on the panel itself
        } else {
          inf = PanelInfluence(mj, pj, pi.centroid, far_ratio);
        }
        const double self = i == j ? kTwoPi : 0.0;
        // Out of the fluid: -n on the body (stored normals point into the fluid there), +n on the free surface.
        if (j_body) {  // phi_j unknown, phin_j known: 2 pi phi_i + ... - D phi_j ... ; see bvp.h
          a(i, j) = self - inf.dipole;
          r(i, j) = -inf.source;
        } else {       // phi_z_j unknown, phi_j known
          a(i, j) = -inf.source;
          r(i, j) = -(self + inf.dipole);
        }
      }
      const int d = done.fetch_add(1) + 1;
      // progress only from the calling thread: callbacks need not be thread-safe
      if (progress && std::this_thread::get_id() == caller && (d % 256 == 0 || d == n))
        progress("influence", static_cast<double>(d) / n);
    }
  };
  std::vector<std::thread> pool;
  const int nt = std::max(1, threads);
  for (int t = 1; t < nt; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (progress) progress("influence", 1.0);
}

std::expected<BoundarySystem, std::string> BoundarySystem::Build(const Mesh& body, const Mesh& fs,
                                                                 const BoundarySystemOptions& options,
                                                                 const ProgressFn& progress) {
  if (body.size() == 0) return std::unexpected("the body mesh has no panels");
  if (options.max_rhs < 1) return std::unexpected("max_rhs must be at least 1");
  if (!(options.far_ratio >= 1.0)) return std::unexpected("far_ratio must be at least 1 (exact within that many diameters)");
  BoundarySystem s;
  s.n_body_ = body.size();
  s.n_fs_ = fs.size();
  Eigen::MatrixXd a;
  auto t0 = std::chrono::steady_clock::now();
  AssembleBoundaryMatrices(body, fs, options.far_ratio, options.assembly_threads, a, s.r_, progress);
  s.timings_.assembly_s = Seconds(t0);
  if (progress) progress("LU factorisation", 0.0);
  s.deterministic_ = options.deterministic;
  s.threads_ = std::max(1, options.assembly_threads);
  t0 = std::chrono::steady_clock::now();
  if (s.deterministic_) {
    auto lu = detla::Factorize(std::move(a), s.threads_);
    if (!lu) return std::unexpected("the boundary matrix is singular (degenerate panels?): " + lu.error());
    s.det_lu_ = std::move(*lu);
  } else {
    s.lu_.compute(a);
  }
  s.timings_.factor_s = Seconds(t0);
  // A singular or badly posed system shows as a vanishing pivot.
  const Eigen::MatrixXd& m = s.deterministic_ ? s.det_lu_.lu : s.lu_.matrixLU();
  double min_pivot = std::abs(m(0, 0)), max_pivot = min_pivot;
  for (int i = 1; i < m.rows(); ++i) {
    min_pivot = std::min(min_pivot, std::abs(m(i, i)));
    max_pivot = std::max(max_pivot, std::abs(m(i, i)));
  }
  if (!(min_pivot > 1e-13 * max_pivot)) return std::unexpected("the boundary matrix is singular (degenerate panels?)");
  if (progress) progress("LU factorisation", 1.0);
  s.mode_ = SolveMode::kLu;
  if (options.mode == SolveMode::kOperator) s.FormOperator(progress);
  s.work_.resize(s.size(), std::max(options.max_rhs, 6));
  return s;
}

std::expected<BoundarySystem, std::string> BoundarySystem::FromOperator(int n_body, int n_fs, Eigen::MatrixXd op,
                                                                        const BoundarySystemOptions& options) {
  if (n_body < 1 || n_fs < 0) return std::unexpected("a system needs body panels");
  if (options.max_rhs < 1) return std::unexpected("max_rhs must be at least 1");
  const Eigen::Index n = n_body + n_fs;
  if (op.rows() != n || op.cols() != n)
    return std::unexpected("the operator is " + std::to_string(op.rows()) + " x " + std::to_string(op.cols()) +
                           ", the meshes need " + std::to_string(n) + " x " + std::to_string(n));
  if (!op.allFinite()) return std::unexpected("the operator has a non-finite entry");
  BoundarySystem s;
  s.n_body_ = n_body;
  s.n_fs_ = n_fs;
  s.deterministic_ = options.deterministic;
  s.threads_ = std::max(1, options.assembly_threads);
  s.op_ = std::move(op);
  s.mode_ = SolveMode::kOperator;
  s.work_.resize(s.size(), std::max(options.max_rhs, 6));
  return s;
}

namespace {
// FNV-1a over 64-bit words with two seeds and primes: not cryptographic, a change detector.
struct Hash128 {
  uint64_t a = 0xcbf29ce484222325ull, b = 0x84222325cbf29ce4ull;
  void Word(uint64_t w) {
    a = (a ^ w) * 0x100000001b3ull;
    b = (b ^ (w + 0x9e3779b97f4a7c15ull)) * 0x00000100000001b3ull * 0xff51afd7ed558ccdull;
    b ^= b >> 29;
  }
  void Double(double x) {
    uint64_t w;
    std::memcpy(&w, &x, sizeof w);
    Word(w);
  }
};
void HashMesh(Hash128& h, const Mesh& m) {
  h.Word(static_cast<uint64_t>(m.size()));
  for (const Panel& p : m.panels) {
    for (int v : p.v) h.Word(static_cast<uint64_t>(static_cast<int64_t>(v)));
    for (int i = 0; i < 3; ++i) h.Double(p.centroid(i));
    for (int i = 0; i < 3; ++i) h.Double(p.normal(i));
    h.Double(p.area_m2);
    h.Double(p.diameter_m);
    for (int i = 0; i < 9; ++i) h.Double(p.second_moment(i));
  }
}
}  // namespace

std::string BoundarySystemFingerprint(const Mesh& body, const Mesh& free_surface,
                                      const BoundarySystemOptions& options) {
  Hash128 h;
  HashMesh(h, body);
  HashMesh(h, free_surface);
  h.Double(options.far_ratio);
  h.Word(options.mode == SolveMode::kOperator ? 1 : 0);
  h.Word(options.deterministic ? 1 : 0);
  char out[33];
  std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(h.a),
                static_cast<unsigned long long>(h.b));
  return out;
}

void BoundarySystem::FormOperator(const ProgressFn& progress) {
  if (mode_ == SolveMode::kOperator) return;
  if (progress) progress("solution operator", 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  if (deterministic_) {
    op_ = std::move(r_);
    detla::Solve(det_lu_, op_, threads_);
  } else {
    op_ = lu_.solve(r_);
  }
  timings_.operator_s = Seconds(t0);
  r_.resize(0, 0);  // R is folded into the operator; the LU factors stay for lu() (tests, diagnostics)
  mode_ = SolveMode::kOperator;
  if (progress) progress("solution operator", 1.0);
}

std::size_t BoundarySystem::memory_bytes() const {
  return sizeof(double) * static_cast<std::size_t>(r_.size() + lu_.rows() * lu_.cols() + det_lu_.lu.size() +
                                                    op_.size() + work_.size());
}

void BoundarySystem::Substitute(const Eigen::Ref<const Eigen::MatrixXd>& w, Eigen::Ref<Eigen::MatrixXd> x) const {
  // x = U^-1 L^-1 P w, in place in x (no temporaries: solveInPlace on the preallocated block)
  if (deterministic_) {
    x = w;
    // detla's unblocked path (no workspace) for up to kSmallRhs columns; the bits do not depend on the grouping
    for (Eigen::Index c = 0; c < x.cols(); c += detla::kSmallRhs)
      detla::Solve(det_lu_, x.middleCols(c, std::min<Eigen::Index>(detla::kSmallRhs, x.cols() - c)), 1);
    return;
  }
  x = lu_.permutationP() * w;
  lu_.matrixLU().triangularView<Eigen::UnitLower>().solveInPlace(x);
  lu_.matrixLU().triangularView<Eigen::Upper>().solveInPlace(x);
}

void BoundarySystem::SolveStep(const Eigen::Ref<const Eigen::VectorXd>& k1, const Eigen::Ref<const Eigen::VectorXd>& k2,
                               Eigen::Ref<Eigen::VectorXd> x1, Eigen::Ref<Eigen::VectorXd> x2_body) {
  if (mode_ == SolveMode::kOperator) {
    if (deterministic_) {
      detla::GemvPair(op_, k1, x1, k2, x2_body);  // one pass over the operator
      return;
    }
    x1.noalias() = op_ * k1;
    x2_body.noalias() = op_.topRows(n_body_) * k2;
    return;
  }
  auto k = work_.leftCols(2);
  k.col(0) = k1;
  k.col(1) = k2;
  auto w = work_.rightCols(2);  // the workspace has at least 6 columns: see Build
  if (deterministic_) {
    detla::GemvPair(r_, k1, w.col(0), k2, w.col(1));
  } else {
    w.noalias() = r_ * k;
  }
  Substitute(w, k);
  x1 = k.col(0);
  x2_body = k.col(1).head(n_body_);
}

void BoundarySystem::Solve(const Eigen::Ref<const Eigen::MatrixXd>& known, Eigen::Ref<Eigen::MatrixXd> unknown) {
  const Eigen::Index m = known.cols();
  // contract (bvp.h): m <= the workspace, no aliasing; violations would corrupt memory, so they stop here
  if (m > work_.cols() || known.rows() != size() || unknown.rows() != size() || unknown.cols() != m ||
      known.data() == unknown.data())
    std::abort();
  if (mode_ == SolveMode::kOperator) {
    if (deterministic_) {
      for (Eigen::Index c = 0; c < m; ++c) detla::Gemv(op_, known.col(c), unknown.col(c));
    } else {
      unknown.noalias() = op_ * known;
    }
    return;
  }
  auto w = work_.leftCols(m);
  if (deterministic_) {
    for (Eigen::Index c = 0; c < m; ++c) detla::Gemv(r_, known.col(c), w.col(c));
  } else {
    w.noalias() = r_ * known;
  }
  Substitute(w, unknown);
}

}  // namespace shipsim::panel

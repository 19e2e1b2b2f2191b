// The mixed boundary-value problem of the linear Rankine panel method: Green's second identity
// with Rankine sources 1/r on the body and the free surface, collocated at panel centroids,
//
//   2 pi phi_i = sum_j [ S_ij dphi/dn_j - D_ij phi_j ]     (n out of the fluid; S, D from influence.h),
//
// Neumann on the body (dphi/dn known, phi unknown) and Dirichlet on the free surface (phi known from the
// time-stepped free-surface conditions, phi_z unknown), as in WISH. In the unknowns x = [phi_body; phi_z_fs] and
// the knowns k = [phin_body; phi_fs] (phin along the stored panel normal: out of the body, +z on the free surface)
// it reads A x = R k. The panels are fixed in the body frame, so A and R are constant in time: A is factorised once
// (partial-pivoting LU, Eigen on OpenBLAS/LAPACKE). Each time step then solves for one or more right-hand sides.
//
// Two ways to solve a step, chosen at build time (both are exact to rounding; the benchmark reports both):
//  * kLu:       x = A^-1 (R k): one matrix product with R and one LU forward/back substitution per step.
//  * kOperator: x = (A^-1 R) k with A^-1 R formed once from the LU: one matrix product per step, half the memory
//               traffic of kLu (the step is memory-bound: it streams N^2 doubles once).
//
// Deterministic mode (BoundarySystemOptions::deterministic): the factorisation, A^-1 R, the substitutions and the
// step's products go through detla (det_linalg.h) instead of Eigen on OpenBLAS, whose kernels depend on the CPU
// (OPENBLAS_CORETYPE): the same bits on every x86-64 for the same meshes (the assembly's transcendentals are
// dmath's in both modes). Slower to build (bench/bench_panel gives the factors); a step streams no more than the
// OpenBLAS path's (one fused pass, see SolveStep), on one thread.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <expected>
#include <functional>
#include <string>

#include "rt_core/panel/det_linalg.h"
#include "rt_core/panel/mesh.h"

namespace shipsim::panel {

enum class SolveMode { kLu, kOperator };

struct BoundarySystemOptions {
  double far_ratio = 4.0;        // exact influence within far_ratio * panel diameter, multipole beyond
  SolveMode mode = SolveMode::kOperator;
  int assembly_threads = 2;
  int max_rhs = 8;               // columns of the preallocated workspace (Solve accepts up to this many)
  bool deterministic = false;    // detla instead of OpenBLAS/LAPACKE: CPU-independent bits (see above)
};

// Progress of a long build: (stage, fraction 0..1), called on the thread that called Build.
using ProgressFn = std::function<void(const char* stage, double fraction)>;

class BoundarySystem {
 public:
  struct Timings {
    double assembly_s = 0, factor_s = 0, operator_s = 0;
  };

  // Assembles and factorises. Fails (with the reason) on an empty body or a singular matrix.
  static std::expected<BoundarySystem, std::string> Build(const Mesh& body, const Mesh& free_surface,
                                                          const BoundarySystemOptions& options = {},
                                                          const ProgressFn& progress = {});

  // A kOperator system from its solution operator A^-1 R (size() x size(), body rows and columns first), one built
  // before and kept (tools/session/panel_cache.h keeps them on disk, keyed by BoundarySystemFingerprint): no
  // assembly, no factorisation. The steps use the operator alone, so the results have the bits of the system it
  // came from. lu(), det_lu() and rhs_matrix() are empty; options.deterministic must be the original's (the
  // fingerprint holds it). Fails on a shape that does not match or a non-finite entry.
  static std::expected<BoundarySystem, std::string> FromOperator(int n_body, int n_fs, Eigen::MatrixXd op,
                                                                 const BoundarySystemOptions& options = {});

  int n_body() const { return n_body_; }
  int n_fs() const { return n_fs_; }
  int size() const { return n_body_ + n_fs_; }
  SolveMode mode() const { return mode_; }
  bool deterministic() const { return deterministic_; }
  const Timings& timings() const { return timings_; }
  std::size_t memory_bytes() const;

  // known: size() x m (m <= max(max_rhs, 6)) = [phin_body; phi_fs]; unknown (same shape, not the same storage)
  // receives [phi_body; phi_z_fs]. No allocation: the products go to BLAS (to detla, one column at a time, when
  // deterministic(); column j then has the bits SolveStep gives x1 for the same k1) on preallocated storage. A
  // shape or aliasing violation aborts (it would corrupt memory otherwise; it is a programming error, not input).
  void Solve(const Eigen::Ref<const Eigen::MatrixXd>& known, Eigen::Ref<Eigen::MatrixXd> unknown);

  // The time step's pair: x1 = A^-1 R k1 in full, and of x2 = A^-1 R k2 only the body rows (the pressure needs
  // phi_t on the body, not its normal derivative on the free surface). In kOperator mode that is one matrix-vector
  // product with the operator and one with its body rows: N^2 (1 + n_body / N) doubles streamed, each through
  // BLAS gemv (on this machine gemv streams at about twice the rate of a two-column gemm, bench/bench_panel).
  // deterministic(): both in one pass over the operator (detla::GemvPair, one thread), N^2 doubles streamed.
  void SolveStep(const Eigen::Ref<const Eigen::VectorXd>& k1, const Eigen::Ref<const Eigen::VectorXd>& k2,
                 Eigen::Ref<Eigen::VectorXd> x1, Eigen::Ref<Eigen::VectorXd> x2_body);

  // kLu -> kOperator: forms A^-1 R from the factors and drops R (Build does this for kOperator).
  void FormOperator(const ProgressFn& progress = {});

  // The assembled matrices (for tests and the benchmark). lu() is empty when deterministic(), det_lu() otherwise.
  const Eigen::MatrixXd& rhs_matrix() const { return r_; }
  const Eigen::PartialPivLU<Eigen::MatrixXd>& lu() const { return lu_; }
  const detla::Lu& det_lu() const { return det_lu_; }
  const Eigen::MatrixXd& solution_operator() const { return op_; }  // A^-1 R (kOperator), else empty

 private:
  void Substitute(const Eigen::Ref<const Eigen::MatrixXd>& w, Eigen::Ref<Eigen::MatrixXd> x) const;  // kLu

  int n_body_ = 0, n_fs_ = 0;
  SolveMode mode_ = SolveMode::kOperator;
  bool deterministic_ = false;
  int threads_ = 2;
  Eigen::MatrixXd r_;          // R (kLu) ; emptied in kOperator mode after forming op_
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  detla::Lu det_lu_;           // instead of lu_ when deterministic_
  Eigen::MatrixXd op_;         // A^-1 R (kOperator)
  Eigen::MatrixXd work_;       // size() x max_rhs
  Timings timings_;
};

// What a system's operator depends on, as 32 hex digits (two independent 64-bit hashes): the meshes' panels (every
// vertex index, centroid, normal, area, diameter and second moment, bit for bit), far_ratio, mode and
// deterministic. Not the code: a cache adds its own version of the assembly (tools/session/panel_cache.h).
std::string BoundarySystemFingerprint(const Mesh& body, const Mesh& free_surface,
                                      const BoundarySystemOptions& options);

// Assembles A and R (exposed for tests): rows/cols ordered body panels first, then free-surface panels.
void AssembleBoundaryMatrices(const Mesh& body, const Mesh& free_surface, double far_ratio, int threads,
                              Eigen::MatrixXd& a, Eigen::MatrixXd& r, const ProgressFn& progress = {});

}  // namespace shipsim::panel

#include "rt_core/seakeeping/reduced_order.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

#include "rt_core/det_math.h"

namespace shipsim::seakeeping {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr size_t kBetaLookupBins = 1440;  // quarter-degree bins over the circle

bool Ascending(const std::vector<double>& v) {
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return false;
    if (i > 0 && !(v[i] > v[i - 1])) return false;
  }
  return !v.empty();
}

double Zero(double v) { return std::isfinite(v) ? v : 0.0; }

// the last index i with axis[i] <= x (0 if x < axis[0]) and the weight towards i + 1, clamped at both ends
struct Lin {
  int32_t i = 0;
  double w = 0;
  bool clamped = false;
};
// sin and cos of the components' phases, four at a time: Cody–Waite reduction by pi/2 in three parts (fdlibm's
// __ieee754_rem_pio2 constants; exact for |x| < 2^20 pi/2 = 1.6e6 rad, i.e. omega t for a day and more) and
// fdlibm's kernel polynomials on [-pi/4, pi/4]; +, -, * and the round-to-nearest of a magic-number addition only
// (-ffp-contract=off), in GCC vector extensions (SSE2 pairs on a baseline x86-64, AVX when enabled: the same
// element-wise IEEE operations in the same order, so the same bits whatever the width). Error about 1 ulp: the
// motions are reported, not integrated. The quadrant is read from the low bits of the magic-number sum
// (1.5 * 2^52 + n holds n mod 4 in its low bits).
using V4d = double __attribute__((vector_size(32)));
using V4i = int64_t __attribute__((vector_size(32)));
using V4u = uint64_t __attribute__((vector_size(32)));
__attribute__((always_inline)) inline void PhasorSinCos4(const V4d& x, V4d* s_out, V4d* c_out) noexcept {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2_1 = 1.57079632673412561417e+00, kPio2_2 = 6.07710050630396597660e-11,
                   kPio2_3 = 2.02226624871116645580e-21;
  constexpr double kMagic = 6755399441055744.0;
  const V4d t = x * kTwoOverPi + kMagic;
  const V4d n = t - kMagic;
  const V4d r = ((x - n * kPio2_1) - n * kPio2_2) - n * kPio2_3;
  const V4d z = r * r;
  const V4d sr = r + r * z *
                         (-1.66666666666666324348e-01 +
                          z * (8.33333333332248946124e-03 +
                               z * (-1.98412698298579493134e-04 +
                                    z * (2.75573137070700676789e-06 +
                                         z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const V4d cr = 1.0 - 0.5 * z +
                 z * z *
                     (4.16666666666666019037e-02 +
                      z * (-1.38888888888741095749e-03 +
                           z * (2.48015872894767294178e-05 +
                                z * (-2.75573143513906633035e-07 +
                                     z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const V4u q = (V4u)t;  // a vector cast reinterprets the bits (GCC)
  const V4u odd = -(q & 1u);                     // all ones where the quadrant is odd: sin <-> cos
  const V4u si = (V4u)sr, ci = (V4u)cr;
  const V4u s = (ci & odd) | (si & ~odd), c = (si & odd) | (ci & ~odd);
  const V4u sign_s = (q & 2u) << 62, sign_c = ((q + 1u) & 2u) << 62;  // the sign bit where negated
  const V4u so = s ^ sign_s, co = c ^ sign_c;
  *s_out = (V4d)so;
  *c_out = (V4d)co;
}

// The AVX2/baseline clones are chosen by an ifunc resolver while the dynamic loader relocates the program; under
// ThreadSanitizer that resolver is instrumented and runs before the sanitizer's runtime is up (it crashed there), so
// a TSan build compiles the baseline only (same bits: the clones differ in instruction selection, not in results).
#if defined(__SANITIZE_THREAD__)
#define SHIPSIM_SIMD_CLONES
#else
#define SHIPSIM_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#endif

// A cos(theta), A sin(theta) of n components (rounded up to a multiple of 4; the arrays have the room) with
// theta = k xi - omega t + phase: the superposition's inner loop. Compiled twice (target_clones: AVX2 and the
// baseline), chosen at load time by the CPU: the same IEEE operations element by element (no FMA: AVX2 does not
// imply it, and -ffp-contract=off), so the same bits either way.
// Returns the sum of the n A cos(theta) (the elevation of these components), lanes summed in a fixed order.
SHIPSIM_SIMD_CLONES double Phasors(size_t n, const double* kf, const double* wf,
                                                                const double* ph, const double* am, double xi,
                                                                double t_s, double* sn, double* cs) noexcept {
  V4d eta = {0, 0, 0, 0};
  const V4i lane = {0, 1, 2, 3};
  for (size_t j = 0; j < n; j += 4) {
    V4d kv, wv, pv, av;
    std::memcpy(&kv, kf + j, sizeof kv);
    std::memcpy(&wv, wf + j, sizeof wv);
    std::memcpy(&pv, ph + j, sizeof pv);
    std::memcpy(&av, am + j, sizeof av);
    const V4d theta = kv * xi - wv * t_s + pv;
    V4d sv, cv;
    PhasorSinCos4(theta, &sv, &cv);
    sv *= av;
    cv *= av;
    std::memcpy(sn + j, &sv, sizeof sv);
    std::memcpy(cs + j, &cv, sizeof cv);
    const V4i valid = (lane + static_cast<int64_t>(j)) < static_cast<int64_t>(n);  // all ones in lanes < n
    eta += (V4d)((V4i)cv & valid);
  }
  return ((eta[0] + eta[1]) + eta[2]) + eta[3];
}

// acc[k] += sum over nodes i in [lo, hi] of r[i * 12 + k] * (coef P_re[i] for even k, coef P_im[i] for odd k): the RAO
// (6 complex, re/im interleaved) times the gathered phasors, so that Re(RAO P) of dof d is acc[2d] - acc[2d + 1].
// Three four-lane vectors; compiled for AVX2 and the baseline like Phasors (the same bits).
SHIPSIM_SIMD_CLONES void RaoTimesPhasors(const double* r, const double* pr,
                                                                      const double* pim, size_t lo, size_t hi,
                                                                      double coef, double* acc) noexcept {
  V4d a0, a1, a2;
  std::memcpy(&a0, acc, sizeof a0);
  std::memcpy(&a1, acc + 4, sizeof a1);
  std::memcpy(&a2, acc + 8, sizeof a2);
  for (size_t i = lo; i <= hi; ++i) {
    const double qre = coef * pr[i], qim = coef * pim[i];
    const V4d q = {qre, qim, qre, qim};
    V4d r0, r1, r2;
    std::memcpy(&r0, r + i * 12, sizeof r0);
    std::memcpy(&r1, r + i * 12 + 4, sizeof r1);
    std::memcpy(&r2, r + i * 12 + 8, sizeof r2);
    a0 += r0 * q;
    a1 += r1 * q;
    a2 += r2 * q;
  }
  std::memcpy(acc, &a0, sizeof a0);
  std::memcpy(acc + 4, &a1, sizeof a1);
  std::memcpy(acc + 8, &a2, sizeof a2);
}

Lin LinearBracket(const std::vector<double>& axis, double x) noexcept {
  Lin r;
  const size_t n = axis.size();
  if (n == 1) {
    r.clamped = x != axis[0];
    return r;
  }
  if (!(x > axis.front())) {  // also NaN
    r.clamped = x < axis.front() || !(x == x);
    return r;
  }
  if (x >= axis.back()) {
    r.i = static_cast<int32_t>(n - 2);
    r.w = 1;
    r.clamped = x > axis.back();
    return r;
  }
  const size_t hi = static_cast<size_t>(std::upper_bound(axis.begin(), axis.end(), x) - axis.begin());  // axis[hi] > x
  r.i = static_cast<int32_t>(hi - 1);
  r.w = (x - axis[hi - 1]) / (axis[hi] - axis[hi - 1]);
  return r;
}

}  // namespace

std::expected<ReducedOrderSeakeeping, std::string> ReducedOrderSeakeeping::Build(const HydroDatabase& db) {
  if (!Ascending(db.forward_speed_mps)) return std::unexpected("forward_speed: empty, not finite or not ascending");
  if (!Ascending(db.wave_direction_rad)) return std::unexpected("wave_direction: empty, not finite or not ascending");
  if (db.wave_direction_rad.front() < 0 || db.wave_direction_rad.back() >= kTwoPi)
    return std::unexpected("wave_direction: outside [0, 2 pi)");
  {  // the tick interpolates around the whole circle: a table that covers one side only would be read across the gap
    double gap = db.wave_direction_rad.front() + kTwoPi - db.wave_direction_rad.back();
    for (size_t i = 1; i < db.nb(); ++i) gap = std::max(gap, db.wave_direction_rad[i] - db.wave_direction_rad[i - 1]);
    if (gap > kMaxDirectionGapRad * (1 + 1e-12))
      return std::unexpected("wave_direction: a gap of " + std::to_string(gap * 180 / std::numbers::pi) +
                             " deg between directions (at most 90 deg around the whole circle): the database "
                             "does not cover every relative heading a turning ship meets");
  }
  if (!Ascending(db.omega_radps)) return std::unexpected("omega: empty, not finite or not ascending");
  if (!(db.omega_radps.front() > 0)) return std::unexpected("omega: not positive");
  const size_t n = db.ns() * db.nb() * db.nw() * kHydroDof;
  const bool drift = db.has_drift(), rao = db.has_rao();
  if (drift && db.drift.size() != n) return std::unexpected("drift_force: size does not match the axes");
  if (rao && db.rao.size() != n) return std::unexpected("rao: size does not match the axes");
  if (!drift && !rao) return std::unexpected("the database has neither drift forces nor RAOs");

  ReducedOrderSeakeeping r;
  r.speed_ = db.forward_speed_mps;
  r.beta_ = db.wave_direction_rad;
  r.omega_ = db.omega_radps;
  const double rx = db.motion_reference_m[0], ry = db.motion_reference_m[1], rz = db.motion_reference_m[2];
  const size_t cells = db.ns() * db.nb() * db.nw();
  if (drift) {
    r.has_drift_ = true;
    bool roll = false;
    for (size_t c = 0; c < cells; ++c) roll = roll || std::isfinite(db.drift[c * 6 + 3]);
    r.has_roll_drift_ = roll;
    r.drift_.resize(cells * 4);
    for (size_t c = 0; c < cells; ++c) {
      const double* d = &db.drift[c * 6];
      const double fx = Zero(d[0]), fy = Zero(d[1]), fz = Zero(d[2]);
      // about the body origin: M_O = M_ref + ref x F
      const double mx = roll ? Zero(d[3]) + (ry * fz - rz * fy) : 0.0;
      const double mz = Zero(d[5]) + (rx * fy - ry * fx);
      r.drift_[c * 4 + 0] = fx;
      r.drift_[c * 4 + 1] = fy;
      r.drift_[c * 4 + 2] = mx;
      r.drift_[c * 4 + 3] = mz;
    }
  }
  if (rao) {
    r.has_rao_ = true;
    r.rao_.resize(cells * 6);
    for (size_t c = 0; c < cells; ++c) {
      const std::complex<double>* q = &db.rao[c * 6];
      std::complex<double> x[6];
      for (int d = 0; d < 6; ++d) x[d] = std::isfinite(q[d].real()) && std::isfinite(q[d].imag()) ? q[d] : 0.0;
      // translation at the origin: xi_ref + theta x (O - ref) = xi_ref - theta x ref
      const std::complex<double> tx = x[3], ty = x[4], tz = x[5];
      r.rao_[c * 6 + 0] = x[0] - (ty * rz - tz * ry);
      r.rao_[c * 6 + 1] = x[1] - (tz * rx - tx * rz);
      r.rao_[c * 6 + 2] = x[2] - (tx * ry - ty * rx);
      r.rao_[c * 6 + 3] = tx;
      r.rao_[c * 6 + 4] = ty;
      r.rao_[c * 6 + 5] = tz;
    }
  }
  // heading lookup: per bin the last node at or below the bin's start (-1: before the first node)
  r.beta_lookup_.resize(kBetaLookupBins);
  r.beta_lookup_scale_ = static_cast<double>(kBetaLookupBins) / kTwoPi;
  int32_t node = -1;
  for (size_t k = 0; k < kBetaLookupBins; ++k) {
    const double start = static_cast<double>(k) / r.beta_lookup_scale_;
    while (node + 1 < static_cast<int32_t>(r.beta_.size()) && r.beta_[static_cast<size_t>(node + 1)] <= start) ++node;
    r.beta_lookup_[k] = node;
  }
  return r;
}

// The bracket of x on a linear (speed or frequency) axis: LinearBracket's cell, the upper node i + 1 unless the axis
// has a single node.
ReducedOrderSeakeeping::Bracket ReducedOrderSeakeeping::AxisBracket(const std::vector<double>& axis,
                                                                    double x) noexcept {
  const Lin l = LinearBracket(axis, x);
  Bracket b;
  b.i = l.i;
  b.j = axis.size() > 1 ? l.i + 1 : l.i;
  b.w = l.w;
  b.clamped = l.clamped;
  return b;
}

ReducedOrderSeakeeping::Bracket ReducedOrderSeakeeping::SpeedBracket(double u) const noexcept {
  return AxisBracket(speed_, u);
}

ReducedOrderSeakeeping::Bracket ReducedOrderSeakeeping::FrequencyBracket(double omega) const noexcept {
  return AxisBracket(omega_, omega);
}

ReducedOrderSeakeeping::Bracket ReducedOrderSeakeeping::HeadingBracket(double beta) const noexcept {
  Bracket b;
  const int32_t nb = static_cast<int32_t>(beta_.size());
  if (nb == 1) return b;
  double x = std::fmod(beta, kTwoPi);  // exact
  if (x < 0) x += kTwoPi;
  if (!(x >= 0) || x >= kTwoPi) x = 0;  // also NaN (a diverged heading): no out-of-range cast below
  size_t bin = static_cast<size_t>(x * beta_lookup_scale_);
  if (bin >= kBetaLookupBins) bin = kBetaLookupBins - 1;
  int32_t i = beta_lookup_[bin];
  while (i + 1 < nb && beta_[static_cast<size_t>(i + 1)] <= x) ++i;
  double lo, hi;
  if (i < 0) {  // before the first node: between the last (- 2 pi) and the first
    b.i = nb - 1;
    b.j = 0;
    lo = beta_.back() - kTwoPi;
    hi = beta_.front();
  } else if (i == nb - 1) {  // after the last node: between it and the first (+ 2 pi)
    b.i = nb - 1;
    b.j = 0;
    lo = beta_.back();
    hi = beta_.front() + kTwoPi;
  } else {
    b.i = i;
    b.j = i + 1;
    lo = beta_[static_cast<size_t>(i)];
    hi = beta_[static_cast<size_t>(i + 1)];
  }
  b.w = (x - lo) / (hi - lo);
  return b;
}

std::array<double, 4> ReducedOrderSeakeeping::DriftSeakeeping(double u_mps, double beta_rad,
                                                             double omega_radps) const noexcept {
  std::array<double, 4> out{};
  if (!has_drift_) return out;
  const Bracket s = SpeedBracket(u_mps), b = HeadingBracket(beta_rad), w = FrequencyBracket(omega_radps);
  const size_t nbv = nb(), nwv = nw();
  auto at = [&](int32_t si, int32_t bi, int32_t wi, int d) {
    return drift_[((static_cast<size_t>(si) * nbv + static_cast<size_t>(bi)) * nwv + static_cast<size_t>(wi)) * 4 +
                  static_cast<size_t>(d)];
  };
  for (int d = 0; d < 4; ++d) {
    double v = 0;
    const int32_t ss[2] = {s.i, s.j}, bb[2] = {b.i, b.j}, ww[2] = {w.i, w.j};
    const double fs[2] = {1 - s.w, s.w}, fb[2] = {1 - b.w, b.w}, fw[2] = {1 - w.w, w.w};
    for (int a = 0; a < 2; ++a)
      for (int c = 0; c < 2; ++c)
        for (int e = 0; e < 2; ++e) v += fs[a] * fb[c] * fw[e] * at(ss[a], bb[c], ww[e], d);
    out[static_cast<size_t>(d)] = v;
  }
  return out;
}

std::array<std::complex<double>, 6> ReducedOrderSeakeeping::Rao(double u_mps, double beta_rad,
                                                                double omega_radps) const noexcept {
  std::array<std::complex<double>, 6> out{};
  if (!has_rao_) return out;
  const Bracket s = SpeedBracket(u_mps), b = HeadingBracket(beta_rad), w = FrequencyBracket(omega_radps);
  const size_t nbv = nb(), nwv = nw();
  const int32_t ss[2] = {s.i, s.j}, bb[2] = {b.i, b.j}, ww[2] = {w.i, w.j};
  const double fs[2] = {1 - s.w, s.w}, fb[2] = {1 - b.w, b.w}, fw[2] = {1 - w.w, w.w};
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c)
      for (int e = 0; e < 2; ++e) {
        const double f = fs[a] * fb[c] * fw[e];
        const size_t base =
            ((static_cast<size_t>(ss[a]) * nbv + static_cast<size_t>(bb[c])) * nwv + static_cast<size_t>(ww[e])) * 6;
        for (size_t d = 0; d < 6; ++d) out[d] += f * rao_[base + d];
      }
  return out;
}

PreparedSea::PreparedSea(const ReducedOrderSeakeeping& rom)
    : drift_sum_(rom.ns() * rom.nb() * 4),
      iw_(kMaxWaveFrequencies),
      ww_(kMaxWaveFrequencies),
      pr_(rom.nw()),
      pi_(rom.nw()),
      cos_(kMaxWaveFrequencies + kSeaStatePad),
      sin_(kMaxWaveFrequencies + kSeaStatePad) {}

void ReducedOrderSeakeeping::Prepare(const SeaState& sea, PreparedSea* out) const noexcept {
  PreparedSea& p = *out;
  p.ready_ = false;
  p.frequency_clamps_ = 0;
  if (p.iw_.size() < kMaxWaveFrequencies || p.drift_sum_.size() != ns() * nb() * 4 || p.pr_.size() != nw())
    return;  // not constructed for this model
  const size_t nf = sea.n_frequencies;
  int32_t lo = static_cast<int32_t>(nw()), hi = 0;
  for (size_t j = 0; j < nf; ++j) {
    const Bracket w = FrequencyBracket(sea.omega_radps[j]);
    p.iw_[j] = w.i;
    p.ww_[j] = w.w;
    if (w.clamped) ++p.frequency_clamps_;
    lo = std::min(lo, w.i);
    hi = std::max(hi, w.j);
  }
  p.iw_lo_ = lo;
  p.iw_hi_ = hi;
  std::fill(p.drift_sum_.begin(), p.drift_sum_.end(), 0.0);
  if (has_drift_) {
    const size_t nbv = nb(), nwv = nw();
    for (size_t s = 0; s < ns(); ++s)
      for (size_t b = 0; b < nbv; ++b) {
        const double* d = &drift_[(s * nbv + b) * nwv * 4];
        double* acc = &p.drift_sum_[(s * nbv + b) * 4];
        for (size_t j = 0; j < nf; ++j) {
          const double a2 = sea.amplitude_m[j] * sea.amplitude_m[j];
          const size_t i0 = static_cast<size_t>(p.iw_[j]);
          const size_t i1 = nwv > 1 ? i0 + 1 : i0;
          const double w1 = p.ww_[j], w0 = 1 - w1;
          for (size_t k = 0; k < 4; ++k) acc[k] += a2 * (w0 * d[i0 * 4 + k] + w1 * d[i1 * 4 + k]);
        }
      }
  }
  p.ready_ = nf > 0;
}

SeakeepingOutput ReducedOrderSeakeeping::Evaluate(const SeaState& sea, PreparedSea& p, const Kinematics& k,
                                                  double amplitude_scale, bool motions) const noexcept {
  SeakeepingOutput out;
  if (sea.n == 0 || !p.ready_) return out;
  if (sea.n_frequencies == 1 && sea.n_directions == 1) {
    const waves::PlaneWave& w = sea.waves[0];
    const PlaneVelocity v = PlaneVelocityFrom(k.u_mps, k.v_mps, k.psi_rad, dmath::Cos(k.phi_rad));
    out.encounter_frequency_radps = w.omega_radps - w.k_1pm * (v.x_mps * sea.cos_to[0] + v.y_mps * sea.sin_to[0]);
    out.relative_heading_rad = WrapTwoPi(k.psi_rad - w.to_rad);
  }
  const Bracket s = SpeedBracket(k.u_mps);
  out.speed_clamped = s.clamped;
  const size_t nbv = nb(), nwv = nw(), nd = sea.n_directions, nf = sea.n_frequencies;
  const double fs0 = 1 - s.w, fs1 = s.w;

  // drift: per direction of the sea, the frequency-summed table interpolated in speed and heading
  if (has_drift_) {
    double f[4] = {0, 0, 0, 0};
    for (size_t m = 0; m < nd; ++m) {
      const Bracket b = HeadingBracket(k.psi_rad - sea.direction_to_rad[m]);
      const double wgt = sea.direction_weight[m];
      const double c00 = fs0 * (1 - b.w) * wgt, c01 = fs0 * b.w * wgt, c10 = fs1 * (1 - b.w) * wgt,
                   c11 = fs1 * b.w * wgt;
      const double* g00 = &p.drift_sum_[(static_cast<size_t>(s.i) * nbv + static_cast<size_t>(b.i)) * 4];
      const double* g01 = &p.drift_sum_[(static_cast<size_t>(s.i) * nbv + static_cast<size_t>(b.j)) * 4];
      const double* g10 = &p.drift_sum_[(static_cast<size_t>(s.j) * nbv + static_cast<size_t>(b.i)) * 4];
      const double* g11 = &p.drift_sum_[(static_cast<size_t>(s.j) * nbv + static_cast<size_t>(b.j)) * 4];
      for (int d = 0; d < 4; ++d) f[d] += c00 * g00[d] + c01 * g01[d] + c10 * g10[d] + c11 * g11[d];
    }
    const double a2 = amplitude_scale * amplitude_scale;
    // seakeeping (Fx, Fy, Mx, Mz) -> maneuvering (X, Y, K, N) = (Fx, -Fy, Mx, -Mz): frames.h
    out.drift = ManeuveringForces((Vector6d() << f[0], f[1], 0, f[2], 0, f[3]).finished()) * a2;
  }

  // first-order motions. Per direction m of the sea, the components' phasors A_jm e^{i theta_jm} are gathered onto
  // the table's frequency nodes with the frequency-interpolation weights, P_m[w] = sum_j c_jw A_jm e^{i theta_jm}
  // (the interpolation is linear, so sum_j Re(RAO(omega_j) A e^{i theta}) = sum_w Re(RAO[w] P_m[w])); then the RAO
  // at the nodes, interpolated in speed and heading, multiplies P_m: the per-component work does not depend on
  // the six degrees of freedom.
  if (motions) {
    double q[6] = {0, 0, 0, 0, 0, 0};
    double acc[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    double eta = 0;
    const size_t lo = static_cast<size_t>(p.iw_lo_), hi = static_cast<size_t>(p.iw_hi_);
    double* pr = p.pr_.data();
    double* pim = p.pi_.data();
    double* cs = p.cos_.data();
    double* sn = p.sin_.data();
    for (size_t m = 0; m < nd; ++m) {
      const double cm = sea.cos_to[m], sm = sea.sin_to[m];
      const double xi = k.x_m * cm + k.y_m * sm;  // earth position along the direction of travel
      // the phase as waves::Phase computes it, k (x cos + y sin) - omega t + phase, four components at a time
      // (the arrays' padding takes the last group's spare lanes); A cos, A sin
      eta += Phasors(nf, sea.k_1pm.data(), sea.omega_radps.data(), sea.phase_dm.data() + m * nf,
                     sea.amplitude_dm.data() + m * nf, xi, k.t_s, sn, cs);
      if (!has_rao_) continue;
      for (size_t i = lo; i <= hi; ++i) pr[i] = 0, pim[i] = 0;
      // the sea's frequencies ascend, so the lower node changes rarely: sum in registers per node interval
      // (two sets of accumulators, even and odd members of a pair, so that the additions overlap)
      size_t cur = static_cast<size_t>(p.iw_[0]);
      double a0r = 0, a0i = 0, a1r = 0, a1i = 0, b0r = 0, b0i = 0, b1r = 0, b1i = 0;
      auto flush = [&] {
        pr[cur] += a0r + b0r, pim[cur] += a0i + b0i;
        const size_t c1 = nwv > 1 ? cur + 1 : cur;
        pr[c1] += a1r + b1r, pim[c1] += a1i + b1i;
        a0r = a0i = a1r = a1i = b0r = b0i = b1r = b1i = 0;
      };
      const int32_t* iw = p.iw_.data();
      const double* ww = p.ww_.data();
      for (size_t j = 0; j < nf;) {
        const size_t i0 = static_cast<size_t>(iw[j]);
        if (i0 != cur) {
          flush();
          cur = i0;
        }
        {
          const double w1 = ww[j], w0 = 1 - w1;
          a0r += w0 * cs[j], a0i += w0 * sn[j];
          a1r += w1 * cs[j], a1i += w1 * sn[j];
        }
        if (j + 1 < nf && static_cast<size_t>(iw[j + 1]) == cur) {
          const double w1 = ww[j + 1], w0 = 1 - w1;
          b0r += w0 * cs[j + 1], b0i += w0 * sn[j + 1];
          b1r += w1 * cs[j + 1], b1i += w1 * sn[j + 1];
          j += 2;
        } else {
          j += 1;
        }
      }
      flush();
      const Bracket b = HeadingBracket(k.psi_rad - sea.direction_to_rad[m]);
      const double c00 = fs0 * (1 - b.w), c01 = fs0 * b.w, c10 = fs1 * (1 - b.w), c11 = fs1 * b.w;
      const std::complex<double>* r00 = &rao_[(static_cast<size_t>(s.i) * nbv + static_cast<size_t>(b.i)) * nwv * 6];
      const std::complex<double>* r01 = &rao_[(static_cast<size_t>(s.i) * nbv + static_cast<size_t>(b.j)) * nwv * 6];
      const std::complex<double>* r10 = &rao_[(static_cast<size_t>(s.j) * nbv + static_cast<size_t>(b.i)) * nwv * 6];
      const std::complex<double>* r11 = &rao_[(static_cast<size_t>(s.j) * nbv + static_cast<size_t>(b.j)) * nwv * 6];
      // sum over the four (speed, heading) corners of c Re(RAO_corner[w] P[w]): per node and corner, 4 flops per dof
      const std::complex<double>* corner[4] = {r00, r01, r10, r11};
      const double coef[4] = {c00, c01, c10, c11};
      for (int cn = 0; cn < 4; ++cn) {
        if (coef[cn] == 0) continue;
        const double* r = reinterpret_cast<const double*>(corner[cn]);  // re, im interleaved ([complex.numbers])
        RaoTimesPhasors(r, pr, pim, lo, hi, coef[cn], acc);
      }
    }
    for (size_t d = 0; d < 6; ++d) q[d] = acc[2 * d] - acc[2 * d + 1];  // Re(RAO P) = Re R Re P - Im R Im P
    Vector6d sk;
    sk << q[0], q[1], q[2], q[3], q[4], q[5];
    out.motions = ManeuveringFromSeakeeping(sk) * amplitude_scale;
    out.elevation_m = eta * amplitude_scale;
  }
  return out;
}

}  // namespace shipsim::seakeeping

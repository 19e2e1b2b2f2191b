#include "rt_core/det_math.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

// This file must be compiled with -ffp-contract=off (rt_core/CMakeLists.txt): a fused multiply-add changes the bits.
#ifdef __FAST_MATH__
#error "det_math.cc needs IEEE semantics: do not build it with -ffast-math"
#endif

namespace shipsim::dmath {
namespace {

// pi/2 in three parts, the first two with 33 significant bits so that k * part is exact for |k| < 2^20
// (Cody & Waite 1980); the constants were split from 110 decimal digits of pi.
constexpr double kPio2_1 = 0x1.921fb544p+0;
constexpr double kPio2_2 = 0x1.0b4611a6p-34;
constexpr double kPio2_3 = 0x1.3198a2e037073p-69;
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
constexpr double kReductionLimit = 0x1p19 * 1.5707963267948966;  // |k| <= 2^19 below this
// beyond: pi/2 in four 24-bit parts and a fifth, k * part exact for |k| < 2^29
constexpr double kPio2L1 = 0x1.921fb6p+0, kPio2L2 = -0x1.777a5cp-25, kPio2L3 = -0x1.ee59dap-50;
constexpr double kPio2L4 = 0x1.98a2ep-77, kPio2L5 = 0x1.b839a252049c1p-104;
constexpr double kLongReductionLimit = 0x1p29 * 1.5707963267948966;  // 843,314,856 rad
// beyond that (134 million turns): x mod (2 pi rounded to double), an absolute error up to 4e-17 |x|
constexpr double kTwoPi = 0x1.921fb54442d18p+2;

constexpr double kPio4Hi = 0x1.921fb54442d18p-1, kPio4Lo = 0x1.1a62633145c07p-55;
constexpr double kPio2Hi = 0x1.921fb54442d18p+0, kPio2Lo = 0x1.1a62633145c07p-54;
constexpr double kPiHi = 0x1.921fb54442d18p+1, kPiLo = 0x1.1a62633145c07p-53;
// tan(pi/8) rounded to double, and atan of that double in two parts (not pi/8 itself: the double is not tan(pi/8))
constexpr double kTanPi8 = 0x1.a827999fcef32p-2;
constexpr double kAtanTanPi8Hi = 0x1.921fb54442d18p-2, kAtanTanPi8Lo = 0x1.c398861b78b55p-59;
constexpr double kTanPi16 = 0.198912367379658, kTan3Pi16 = 0.6681786379192989;

// ln 2 with 40 significant bits (k * kLn2Hi exact for |k| < 2^13) and the rest
constexpr double kLn2Hi = 0x1.62e42fefa4p-1, kLn2Lo = -0x1.8432a1b0e2634p-43;
constexpr double kInvLn2 = 0x1.71547652b82fep+0;
constexpr double kExpOverflow = 709.782712893384;     // ln(DBL_MAX)
constexpr double kExpUnderflow = -745.1332191019412;  // below: rounds to +0
// Log: log(1 + f) = 2 atanh(s), s = f / (2 + f), |s| <= 0.1716 for 1 + f in [sqrt(2)/2, sqrt(2)); the series
// 2 atanh(s) = 2 s + s R(s^2), R(z) = sum_{k>=1} 2 z^k / (2k + 1), coefficients 2/(2k+1) correctly rounded,
// truncated after z^11 (the rest is below 2e-19 of the result); the grouping as in fdlibm's e_log.c (Sun 1993)
constexpr double kL[] = {0.6666666666666666,  0.4,                 0.2857142857142857,  0.2222222222222222,
                         0.18181818181818182, 0.15384615384615385, 0.13333333333333333, 0.11764705882352941,
                         0.10526315789473684, 0.09523809523809523, 0.08695652173913043};
constexpr double kSqrtHalf = 0x1.6a09e667f3bcdp-1;

// Taylor coefficients, correctly rounded: (-1)^n / (2n+1)! for sin, (-1)^n / (2n)! for cos, 1/n! for exp,
// (-1)^n / (2n+1) for atan. The truncation errors on the reduced ranges are below 1e-19 relative.
constexpr double kS[] = {-0.16666666666666666,     0.008333333333333333,   -0.0001984126984126984,
                         2.7557319223985893e-06,   -2.505210838544172e-08, 1.6059043836821613e-10,
                         -7.647163731819816e-13,   2.8114572543455206e-15};
constexpr double kC[] = {0.041666666666666664,   -0.001388888888888889,  2.48015873015873e-05,
                         -2.755731922398589e-07, 2.08767569878681e-09,   -1.1470745597729725e-11,
                         4.779477332387385e-14,  -1.5619206968586225e-16};
constexpr double kE[] = {0.5,                    0.16666666666666666,  0.041666666666666664,  0.008333333333333333,
                         0.001388888888888889,   0.0001984126984126984, 2.48015873015873e-05, 2.7557319223985893e-06,
                         2.755731922398589e-07,  2.505210838544172e-08, 2.08767569878681e-09, 1.6059043836821613e-10};
constexpr double kA[] = {-0.3333333333333333,  0.2,   -0.14285714285714285, 0.1111111111111111,
                         -0.09090909090909091, 0.07692307692307693, -0.06666666666666667, 0.058823529411764705,
                         -0.05263157894736842, 0.047619047619047616, -0.043478260869565216, 0.04};

template <size_t N>
double Horner(const double (&c)[N], double z) {
  double p = c[N - 1];
  for (size_t i = N - 1; i-- > 0;) p = c[i] + z * p;
  return p;
}

// |r| <= pi/4 (a little more after rounding)
double SinKernel(double r) {
  const double z = r * r;
  return r + r * z * Horner(kS, z);
}
double CosKernel(double r) {
  const double z = r * r;
  const double h = 0.5 * z, w = 1.0 - h;
  // (1 - w) - h recovers the rounding error of w
  return w + (((1.0 - w) - h) + z * z * Horner(kC, z));
}

// Below this |x| the reduction's k is 0 and r = x exactly (x * 2/pi + 0.5 < 0.9966 rounds below 1, and
// x - (+0 * part) = x): heel and rudder angles skip the multiplications and floor of the general path.
constexpr double kNoReductionLimit = 0.78;

// x = k pi/2 + r; returns k mod 4
inline int Reduce(double x, double* r) {
  if (std::fabs(x) < kNoReductionLimit) {
    *r = x;
    return 0;
  }
  if (std::fabs(x) >= kLongReductionLimit) x = std::fmod(x, kTwoPi);  // fmod is exact; kTwoPi is not 2 pi
  const double k = std::floor(x * kTwoOverPi + 0.5);
  if (std::fabs(x) < kReductionLimit) {
    *r = ((x - k * kPio2_1) - k * kPio2_2) - k * kPio2_3;
  } else {
    *r = ((((x - k * kPio2L1) - k * kPio2L2) - k * kPio2L3) - k * kPio2L4) - k * kPio2L5;
  }
  const long n = static_cast<long>(k);
  return static_cast<int>(n & 3);
}

// atan(t) for 0 <= t <= 1. (Forming the reduced arguments from the numerator and denominator instead of the rounded
// quotient was tried: no better, 2.5 ulp at worst.)
double Atan01(double t) {
  auto series = [](double u) { return u + u * (u * u) * Horner(kA, u * u); };
  if (t <= kTanPi16) return series(t);
  if (t <= kTan3Pi16) return kAtanTanPi8Hi + (kAtanTanPi8Lo + series((t - kTanPi8) / (1.0 + t * kTanPi8)));
  return kPio4Hi + (kPio4Lo + series((t - 1.0) / (t + 1.0)));
}

// sin(q pi/2 + r): the quadrant picks the kernel and the sign; cos(x) = sin(x + pi/2) is quadrant q + 1
[[gnu::always_inline]] inline double SinOfQuadrant(int q, double r) {
  switch (q & 3) {
    case 0: return SinKernel(r);
    case 1: return CosKernel(r);
    case 2: return -SinKernel(r);
    default: return -CosKernel(r);
  }
}

}  // namespace

void SinCos(double x, double* sin_out, double* cos_out) noexcept {
  if (!std::isfinite(x)) {
    *sin_out = *cos_out = x - x;  // NaN
    return;
  }
  if (std::fabs(x) < 0x1p-27) {  // sin x = x and cos x = 1 to within half an ulp
    *sin_out = x;
    *cos_out = 1.0;
    return;
  }
  double r;
  const int q = Reduce(x, &r);
  // each kernel once, then the quadrant's choice and signs: the same values as SinOfQuadrant(q), (q + 1)
  const double s = SinKernel(r), c = CosKernel(r);
  switch (q) {
    case 0: *sin_out = s, *cos_out = c; break;
    case 1: *sin_out = c, *cos_out = -s; break;
    case 2: *sin_out = -s, *cos_out = -c; break;
    default: *sin_out = -c, *cos_out = s; break;
  }
}

double Sin(double x) noexcept {
  if (!std::isfinite(x)) return x - x;
  if (std::fabs(x) < 0x1p-27) return x;
  double r;
  const int q = Reduce(x, &r);
  return SinOfQuadrant(q, r);
}

double Cos(double x) noexcept {
  if (!std::isfinite(x)) return x - x;
  if (std::fabs(x) < 0x1p-27) return 1.0;
  double r;
  const int q = Reduce(x, &r);
  return SinOfQuadrant(q + 1, r);
}

double Exp(double x) noexcept {
  if (std::isnan(x)) return x + x;
  if (x > kExpOverflow) return std::numeric_limits<double>::infinity();
  if (x < kExpUnderflow) return 0.0;
  if (std::fabs(x) < 0x1p-54) return 1.0 + x;
  const double k = std::floor(x * kInvLn2 + 0.5);
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;  // |r| <= ln2/2 (a little more after rounding)
  const double p = r + r * r * Horner(kE, r);       // exp(r) - 1
  const int n = static_cast<int>(k);
  // 1 + p is in [0.70, 1.42]: times 2^n it is a normal double for these n, so the product by 2^n (built from its
  // bits) is exact, the same value ldexp gives without ldexp's call; ldexp keeps the overflow and subnormal ends
  if (n >= -1021 && n <= 1023) return (1.0 + p) * std::bit_cast<double>(static_cast<uint64_t>(n + 1023) << 52);
  return std::ldexp(1.0 + p, n);
}

double Atan2(double y, double x) noexcept {
  if (std::isnan(x) || std::isnan(y)) return x + y;
  const double ax = std::fabs(x), ay = std::fabs(y);
  double a;
  if (ay == 0.0) {
    a = std::signbit(x) ? kPiHi : 0.0;  // atan2(±0, -0 or x < 0) = ±pi, atan2(±0, +0 or x > 0) = ±0
  } else if (ax == 0.0) {
    a = kPio2Hi;
  } else if (std::isinf(ax) && std::isinf(ay)) {
    a = std::signbit(x) ? 3.0 * kPio4Hi : kPio4Hi;
  } else if (std::isinf(ax)) {
    a = std::signbit(x) ? kPiHi : 0.0;
  } else if (std::isinf(ay)) {
    a = kPio2Hi;
  } else {
    const bool swap = ay > ax;
    a = swap ? Atan01(ax / ay) : Atan01(ay / ax);
    if (swap) a = (kPio2Hi - a) + kPio2Lo;
    if (std::signbit(x)) a = (kPiHi - a) + kPiLo;
  }
  return std::copysign(a, y);
}

double Log(double x) noexcept {
  if (std::isnan(x)) return x + x;
  if (x == 0.0) return -std::numeric_limits<double>::infinity();
  if (x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(x)) return x;
  int k = 0;
  if (x < std::numeric_limits<double>::min()) {  // subnormal: scale into the normal range (exact)
    x *= 0x1p54;
    k = -54;
  }
  // x = 2^k m, m in [sqrt(2)/2, sqrt(2)), from the bits (exact)
  uint64_t bits = std::bit_cast<uint64_t>(x);
  k += static_cast<int>((bits >> 52) & 0x7ff) - 1023;
  bits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;  // m in [1, 2)
  double m = std::bit_cast<double>(bits);
  if (m >= 2.0 * kSqrtHalf) {
    m *= 0.5;
    ++k;
  }
  const double f = m - 1.0;  // exact (Sterbenz)
  if (f == 0.0) return k * kLn2Hi + k * kLn2Lo;
  const double s = f / (2.0 + f), z = s * s;
  const double r = z * Horner(kL, z);
  const double hfsq = 0.5 * f * f;
  const double dk = k;
  // k ln2 + log(1 + f), log(1 + f) = f - (hfsq - s (hfsq + R)); k * kLn2Hi exact for |k| < 2^13
  return dk * kLn2Hi - ((hfsq - (s * (hfsq + r) + dk * kLn2Lo)) - f);
}

}  // namespace shipsim::dmath

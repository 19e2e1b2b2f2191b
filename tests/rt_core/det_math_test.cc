// rt_core/det_math.h: accuracy against the x87 long-double functions (64-bit significand, a reference 2^11 times
// finer than the double results), IEEE special values, and a pinned checksum of the output bits.
// Whether trajectories are independent of glibc's CPU dispatch is checked end to end by
// tests/tools/det_math_dispatch_test.sh, which reruns scenarios with glibc's FMA/AVX2 variants switched off.
#include "rt_core/det_math.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace shipsim::dmath {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// error of a double result against a long-double reference, in units of the double ulp at the reference
double UlpError(double got, long double ref) {
  const double r = static_cast<double>(ref);
  if (r == 0) return got == 0 ? 0 : kInf;
  const double ulp = std::nextafter(std::fabs(r), kInf) - std::fabs(r);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - ref) / ulp);
}

// a deterministic sweep: n points spread over [lo, hi] with an irrational stride, plus the end points
template <typename F>
void Sweep(double lo, double hi, int n, F f) {
  double u = 0.5;
  for (int i = 0; i < n; ++i) {
    u += 0.6180339887498949;
    u -= std::floor(u);
    f(lo + (hi - lo) * u);
  }
  f(lo);
  f(hi);
}

struct Worst {
  double err = 0, at = 0;
  void Add(double e, double x) {
    if (e > err) err = e, at = x;
  }
};

TEST(DetMathTest, SinCosAccurateOverTheRangesTheSimulatorUses) {
  // headings after many turns, heel and rudder angles, and beyond the Cody-Waite limit (fmod path)
  struct Range {
    double lo, hi, max_ulp;
  };
  // the reduction's own rounding shows beyond a few hundred turns: 1.5 ulp to 1,000 rad, 2.5 ulp to 800,000 rad
  for (const auto& [lo, hi, max_ulp] : {Range{-1.0, 1.0, 1.5}, Range{-10.0, 10.0, 1.5}, Range{-1e3, 1e3, 1.5},
                                        Range{-8e5, 8e5, 2.5}, Range{1e-9, 1e-3, 1.0}}) {
    Worst ws, wc;
    Sweep(lo, hi, 200000, [&](double x) {
      ws.Add(UlpError(Sin(x), sinl(static_cast<long double>(x))), x);
      wc.Add(UlpError(Cos(x), cosl(static_cast<long double>(x))), x);
      double s, c;
      SinCos(x, &s, &c);
      EXPECT_EQ(std::bit_cast<uint64_t>(s), std::bit_cast<uint64_t>(Sin(x))) << x;
      EXPECT_EQ(std::bit_cast<uint64_t>(c), std::bit_cast<uint64_t>(Cos(x))) << x;
    });
    std::printf("sin on [%g, %g]: worst %.3f ulp at %.17g; cos: %.3f ulp at %.17g\n", lo, hi, ws.err, ws.at, wc.err,
                wc.at);
    EXPECT_LE(ws.err, max_ulp) << "sin on [" << lo << ", " << hi << "], worst at " << ws.at;
    EXPECT_LE(wc.err, max_ulp) << "cos on [" << lo << ", " << hi << "], worst at " << wc.at;
  }
}

TEST(DetMathTest, SinCosNearMultiplesOfHalfPiKeepRelativeAccuracy) {
  // the reduction's cancellation: sin(k pi) and cos((k + 1/2) pi) are tiny, the result must stay accurate
  for (int k = -2000; k <= 2000; ++k) {
    const double x = k * std::numbers::pi;
    const double y = (k + 0.5) * std::numbers::pi;
    EXPECT_LE(UlpError(Sin(x), sinl(static_cast<long double>(x))), 2.0) << "sin(" << k << " pi)";
    EXPECT_LE(UlpError(Cos(y), cosl(static_cast<long double>(y))), 2.0) << "cos((" << k << " + 1/2) pi)";
  }
}

TEST(DetMathTest, ExpWithinOneUlpIncludingSubnormalResults) {
  for (const auto& [lo, hi] : {std::pair{-1.0, 1.0}, {-50.0, 50.0}, {-700.0, 709.0}, {-1e-6, 1e-6}}) {
    Worst w;
    Sweep(lo, hi, 200000, [&](double x) { w.Add(UlpError(Exp(x), expl(static_cast<long double>(x))), x); });
    std::printf("exp on [%g, %g]: worst %.3f ulp at %.17g\n", lo, hi, w.err, w.at);
    EXPECT_LE(w.err, 1.0) << "exp on [" << lo << ", " << hi << "], worst at " << w.at;
  }
  // subnormal results: one rounding in ldexp, so within one subnormal step
  for (double x = -744.0; x < -708.5; x += 0.37) {
    const long double ref = expl(static_cast<long double>(x));
    EXPECT_LE(std::fabs(static_cast<long double>(Exp(x)) - ref),
              static_cast<long double>(std::numeric_limits<double>::denorm_min()) + 2.3e-16L * ref)
        << x;
  }
}

TEST(DetMathTest, Atan2WithinTwoUlpInEveryQuadrant) {
  Worst w;
  for (double y : {-3.0, -1.0, -0.3, -1e-5, 1e-5, 0.2, 1.0, 7.0}) {
    Sweep(-20.0, 20.0, 40000, [&](double x) {
      w.Add(UlpError(Atan2(y, x), atan2l(static_cast<long double>(y), static_cast<long double>(x))), x);
      w.Add(UlpError(Atan2(x, y), atan2l(static_cast<long double>(x), static_cast<long double>(y))), x);
    });
  }
  std::printf("atan2: worst %.3f ulp at x = %.17g\n", w.err, w.at);
  EXPECT_LE(w.err, 2.0) << "worst at x = " << w.at;
  // the MMG drift angle's own range: u > 0, |v| << u
  Worst d;
  Sweep(-0.5, 0.5, 100000, [&](double v) { d.Add(UlpError(Atan2(-v, 7.5), atan2l(-v, 7.5L)), v); });
  EXPECT_LE(d.err, 2.0) << "worst at v = " << d.at;
}

TEST(DetMathTest, SpecialValuesAsAnnexF) {
  EXPECT_TRUE(std::isnan(Sin(kNan)) && std::isnan(Sin(kInf)) && std::isnan(Cos(-kInf)) && std::isnan(Exp(kNan)));
  EXPECT_TRUE(std::signbit(Sin(-0.0)) && Sin(-0.0) == 0);
  EXPECT_EQ(Cos(0.0), 1.0);
  EXPECT_EQ(Exp(0.0), 1.0);
  EXPECT_EQ(Exp(-kInf), 0.0);
  EXPECT_EQ(Exp(kInf), kInf);
  EXPECT_EQ(Exp(710.0), kInf);
  EXPECT_EQ(Exp(-746.0), 0.0);
  EXPECT_LE(UlpError(Exp(1.0), expl(1.0L)), 1.0);
  // atan2: every signed-zero and infinite combination, as C's atan2
  for (double y : {0.0, -0.0, 1.0, -1.0, kInf, -kInf}) {
    for (double x : {0.0, -0.0, 2.0, -2.0, kInf, -kInf}) {
      const double got = Atan2(y, x), want = std::atan2(y, x);
      EXPECT_EQ(std::bit_cast<uint64_t>(got), std::bit_cast<uint64_t>(want)) << "atan2(" << y << ", " << x << ")";
    }
  }
  EXPECT_TRUE(std::isnan(Atan2(kNan, 1.0)) && std::isnan(Atan2(1.0, kNan)));
}

TEST(DetMathTest, IntPowIsRepeatedSquaring) {
  EXPECT_EQ(IntPow(175.0, 3), 175.0 * 175.0 * 175.0);
  EXPECT_EQ(IntPow(2.0, 10), 1024.0);
  EXPECT_EQ(IntPow(3.0, 0), 1.0);
  EXPECT_EQ(IntPow(2.0, -2), 0.25);
  EXPECT_LE(UlpError(IntPow(175.3, 5), powl(static_cast<long double>(175.3), 5)), 2.0);
}

// The bits themselves: a change here (a coefficient, the evaluation order, FP contraction switched on by a
// compiler flag) changes every trajectory, so recorded sessions stop replaying against the new build. If the change
// is intended, take the new value and say so in the commit (tools_run_golden_test needs a new hash too).
TEST(DetMathTest, OutputBitsArePinned) {
  uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&](double v) {
    const uint64_t b = std::bit_cast<uint64_t>(v);
    for (int i = 0; i < 8; ++i) h = (h ^ ((b >> (8 * i)) & 0xff)) * 0x100000001b3ull;
  };
  Sweep(-40.0, 40.0, 20000, [&](double x) {
    double s, c;
    SinCos(x, &s, &c);
    mix(s), mix(c), mix(Exp(x * 0.25)), mix(Atan2(x, 3.0 - 0.1 * x));
  });
  EXPECT_EQ(h, 0x6f1c2a1dba151a51ull) << std::hex << "checksum 0x" << h;
}

}  // namespace
}  // namespace shipsim::dmath

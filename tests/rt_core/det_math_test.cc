// rt_core/det_math.h: accuracy against the x87 long-double functions (and, for Log, against glibc's) (64-bit significand, a reference 2^11 times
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
    if (!(e <= err)) err = e, at = x;  // a NaN error counts as the worst
  }
};

TEST(DetMathTest, SinCosAccurateOverTheRangesTheSimulatorUses) {
  // headings after many turns, heel and rudder angles, and beyond the Cody-Waite limit (fmod path)
  struct Range {
    double lo, hi, max_ulp;
  };
  // the reduction's own rounding shows beyond a few hundred turns; the second reduction starts at 2^19 pi/2
  // (823,550 rad), the fmod path at 2^29 pi/2 (843,314,857 rad)
  for (const auto& [lo, hi, max_ulp] :
       {Range{-1.0, 1.0, 1.1}, Range{-10.0, 10.0, 1.5}, Range{-1e3, 1e3, 1.6}, Range{-8e5, 8e5, 2.5},
        Range{8.2e5, 8.3e5, 2.5}, Range{-8.4e8, 8.4e8, 2.5}, Range{1e-9, 1e-3, 1.0}}) {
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

TEST(DetMathTest, SinCosAcrossTheReductionLimitsAndBeyond) {
  // the doubles around the switch to the second reduction: no jump, no sign error (sin of k pi is tiny there)
  double x = 0x1p19 * 1.5707963267948966;
  for (int i = 0; i < 40; ++i) x = std::nextafter(x, 0.0);
  for (int i = 0; i < 80; ++i, x = std::nextafter(x, kInf)) {
    EXPECT_LE(UlpError(Sin(x), sinl(static_cast<long double>(x))), 2.5) << std::hexfloat << x;
    EXPECT_LE(UlpError(Cos(x), cosl(static_cast<long double>(x))), 2.5) << std::hexfloat << x;
  }
  // from 2^29 pi/2 rad (134 million turns) the argument is reduced modulo 2 pi rounded to double: only an absolute
  // error bound, 4e-17 |x|, holds there (a relative one fails near multiples of pi)
  Sweep(0x1p29 * 1.5707963267948966, 1e15, 20000, [](double x) {
    EXPECT_LE(std::fabs(static_cast<long double>(Sin(x)) - sinl(static_cast<long double>(x))), 4e-17L * x + 1e-16L)
        << x;
  });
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
  // the doubles next to the overflow and underflow thresholds (glibc's)
  for (double x : {0x1.62e42fefa39efp+9, std::nextafter(0x1.62e42fefa39efp+9, 0.0), -0x1.74910d52d3051p+9,
                   -0x1.74910d52d3052p+9}) {
    const long double ref = expl(static_cast<long double>(x));
    EXPECT_LE(std::fabs(static_cast<long double>(Exp(x)) - ref),
              static_cast<long double>(std::numeric_limits<double>::denorm_min()) + 2.3e-16L * ref)
        << std::hexfloat << x;
  }
  EXPECT_EQ(Exp(std::nextafter(0x1.62e42fefa39efp+9, kInf)), kInf);
  // subnormal results: one rounding in ldexp, so within one subnormal step
  for (double x = -744.0; x < -708.5; x += 0.37) {
    const long double ref = expl(static_cast<long double>(x));
    EXPECT_LE(std::fabs(static_cast<long double>(Exp(x)) - ref),
              static_cast<long double>(std::numeric_limits<double>::denorm_min()) + 2.3e-16L * ref)
        << x;
  }
}

TEST(DetMathTest, Atan2WithinTwoAndAHalfUlpInEveryQuadrant) {
  Worst w;
  for (double y : {-3.0, -1.0, -0.3, -1e-5, 1e-5, 0.2, 1.0, 7.0}) {
    Sweep(-20.0, 20.0, 40000, [&](double x) {
      w.Add(UlpError(Atan2(y, x), atan2l(static_cast<long double>(y), static_cast<long double>(x))), x);
      w.Add(UlpError(Atan2(x, y), atan2l(static_cast<long double>(x), static_cast<long double>(y))), x);
    });
  }
  std::printf("atan2: worst %.3f ulp at x = %.17g\n", w.err, w.at);
  EXPECT_LE(w.err, 2.5) << "worst at x = " << w.at;
  // a million quotients spread over [0, 1] in both orders and all quadrants
  Worst m;
  Sweep(0.0, 1.0, 1000000, [&](double t) {
    const double y = t * 1.37, x = 1.37;
    m.Add(UlpError(Atan2(y, x), atan2l(static_cast<long double>(y), static_cast<long double>(x))), t);
    m.Add(UlpError(Atan2(-x, -y), atan2l(static_cast<long double>(-x), static_cast<long double>(-y))), t);
  });
  std::printf("atan2 over quotients in [0, 1]: worst %.3f ulp at t = %.17g\n", m.err, m.at);
  EXPECT_LE(m.err, 2.5) << "worst at t = " << m.at;
  // quotients near 1/4 and at the interval ends tan(pi/16), tan(3 pi/16), where the reductions switch
  Worst q;
  for (const double t0 : {0.25, 0.198912367379658, 0.6681786379192989, 1.0}) {
    Sweep(t0 * (1 - 1e-3), t0 * (1 + 1e-3), 20000, [&](double y) {
      for (double x : {0.2234, 1.0, 7.5e3}) {
        q.Add(UlpError(Atan2(y * x, x), atan2l(static_cast<long double>(y * x), static_cast<long double>(x))), y);
      }
    });
  }
  std::printf("atan2 near the interval ends: worst %.3f ulp at t = %.17g\n", q.err, q.at);
  EXPECT_LE(q.err, 2.5) << "worst at t = " << q.at;
  // huge and tiny magnitudes take the scaled path
  EXPECT_LE(UlpError(Atan2(1e308, 1.7e308), atan2l(1e308L, 1.7e308L)), 2.0);
  EXPECT_LE(UlpError(Atan2(3e-310, 5e-310), atan2l(static_cast<long double>(3e-310), static_cast<long double>(5e-310))),
            2.0);
  // the MMG drift angle's own range: u > 0, |v| << u
  Worst d;
  Sweep(-0.5, 0.5, 100000, [&](double v) { d.Add(UlpError(Atan2(-v, 7.5), atan2l(-v, 7.5L)), v); });
  EXPECT_LE(d.err, 2.0) << "worst at v = " << d.at;
}

TEST(DetMathTest, LogWithinOneUlpAndNoFurtherThanOneUlpFromGlibc) {
  // the panel integrals' log((ra + rb + l) / (ra + rb - l)) sees arguments from just above 1 (far panels) to
  // large (a collocation point near an edge); the whole double range, the subnormals, and the doubles next to 1
  Worst w, g;
  auto check = [&](double x) {
    const double got = Log(x);
    w.Add(UlpError(got, logl(static_cast<long double>(x))), x);
    // glibc's log is correctly rounded in practice: the two differ by at most one ulp of the result
    const double want = std::log(x);
    const double ulp = std::nextafter(std::fabs(want), kInf) - std::fabs(want);
    g.Add(want == 0 ? std::fabs(got) : std::fabs(got - want) / ulp, x);
  };
  for (const auto& [lo, hi] : {std::pair{0.5, 2.0}, {1.0, 1.001}, {0.999, 1.0}, {1.0, 1e3}, {1e-300, 1e-290},
                               {1e290, 1.7e308}, {5e-324, 2.2e-308}}) {
    Sweep(lo, hi, 200000, check);
  }
  double x = 1.0;
  for (int i = 0; i < 2000; ++i) x = std::nextafter(x, 0.0);
  for (int i = 0; i < 4000; ++i, x = std::nextafter(x, kInf)) check(x);
  std::printf("log: worst %.3f ulp against logl at %.17g; worst %.3f ulp from glibc at %.17g\n", w.err, w.at, g.err,
              g.at);
  EXPECT_LE(w.err, 1.0) << "worst at " << w.at;
  EXPECT_LE(g.err, 1.0) << "worst at " << g.at;
  // exact where the logarithm is: log 1 = +0, and powers of two are k ln 2 rounded once
  EXPECT_EQ(std::bit_cast<uint64_t>(Log(1.0)), std::bit_cast<uint64_t>(0.0));
  for (int k : {-1074, -1022, -1, 1, 2, 10, 1023}) EXPECT_EQ(Log(std::ldexp(1.0, k)), std::log(std::ldexp(1.0, k))) << k;
  EXPECT_EQ(Log(0.0), -kInf);
  EXPECT_EQ(Log(-0.0), -kInf);
  EXPECT_EQ(Log(kInf), kInf);
  EXPECT_TRUE(std::isnan(Log(-1.0)) && std::isnan(Log(-kInf)) && std::isnan(Log(kNan)));
}

TEST(DetMathTest, SpecialValuesAsAnnexF) {
  EXPECT_TRUE(std::isnan(Sin(kNan)) && std::isnan(Sin(kInf)) && std::isnan(Cos(-kInf)) && std::isnan(Cos(kNan)) &&
              std::isnan(Exp(kNan)));
  double s = 0, c = 0;
  SinCos(kNan, &s, &c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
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
  EXPECT_TRUE(std::isnan(IntPow(2.0, -2)));  // not supported
  EXPECT_TRUE(std::isnan(IntPow(2.0, std::numeric_limits<int>::min())));
  EXPECT_LE(UlpError(IntPow(175.3, 5), powl(static_cast<long double>(175.3), 5)), 2.0);
  static_assert(IntPow(3.0, 4) == 81.0);
}

// The bits themselves: a change here (a coefficient, the evaluation order, FP contraction switched on by a
// compiler flag) changes every trajectory, so recorded sessions stop replaying against the new build. If the change
// is intended, take the new value and say so in the commit (tools_run_golden_test needs a new hash too).
// Step() computes the heel's sine and cosine with one SinCos where the kinematics used Cos and the restoring moment
// Sin: the values must be the same bits, on every path (no reduction below 0.78 rad, Cody-Waite, the long and the
// fmod reductions, tiny and special arguments).
TEST(DetMathTest, SinCosIsSinAndCosBitForBit) {
  long differ = 0;
  auto check = [&](double x) {
    double s, c;
    SinCos(x, &s, &c);
    const bool same = std::bit_cast<uint64_t>(s) == std::bit_cast<uint64_t>(Sin(x)) &&
                      std::bit_cast<uint64_t>(c) == std::bit_cast<uint64_t>(Cos(x));
    if (!same && differ++ < 5) ADD_FAILURE() << std::hexfloat << "SinCos differs from Sin, Cos at " << x;
  };
  for (const auto& [lo, hi] : {std::pair{-0.8, 0.8}, {-10.0, 10.0}, {-1e6, 1e6}, {8.4e8, 8.5e8}, {-1e-7, 1e-7}}) {
    Sweep(lo, hi, 20000, check);
  }
  for (double x : {0.78, 0.7853981633974483, 1.5707963267948966, 3.141592653589793, 0x1p-27}) {
    double y = x;
    for (int i = 0; i < 200; ++i) y = std::nextafter(y, 0.0);
    for (int i = 0; i < 400; ++i, y = std::nextafter(y, kInf)) check(y), check(-y);
  }
  for (double x : {0.0, -0.0, kInf, -kInf, kNan, 1e300, 5e-324}) check(x);
  EXPECT_EQ(differ, 0);
}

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
    mix(Sin(x * 2.5e4)), mix(Cos(x * 2.5e7)), mix(Exp(x * 17.7)), mix(Atan2(x * 1e-3, 1.0 + x * x));
  });
  EXPECT_EQ(h, 0xfdcdad9a71920d67ull) << std::hex << "checksum 0x" << h;
}

TEST(DetMathTest, LogOutputBitsArePinned) {  // as OutputBitsArePinned: a change changes every panel matrix
  uint64_t h = 0xcbf29ce484222325ull;
  Sweep(1e-3, 1e3, 20000, [&](double x) {
    const uint64_t b = std::bit_cast<uint64_t>(Log(x)) ^ (std::bit_cast<uint64_t>(Log(1.0 + x * 1e-9)) << 1);
    for (int i = 0; i < 8; ++i) h = (h ^ ((b >> (8 * i)) & 0xff)) * 0x100000001b3ull;
  });
  EXPECT_EQ(h, 0x6e7647771b4c006cull) << std::hex << "checksum 0x" << h;
}

}  // namespace
}  // namespace shipsim::dmath

#pragma once
// Elementary functions that return the same bits on every IEEE-754 machine.
//
// glibc picks its sin, cos, exp, pow and atan2 at load time by the CPU (FMA/AVX2 variants on newer x86-64, SSE2
// on older ones and in a qemu TCG guest); the variants differ in the last bit for a small fraction of arguments
// (docs/maneuvering.md gives the measurement). One such bit in the heading or the
// drift angle is enough to make a trajectory recorded on one machine (a HIL rig, the qemu VM of tests/vcan) differ
// from its replay on another. Everything whose result feeds the simulated state uses these instead of <cmath>.
//
// The functions are plain polynomial evaluations after Cody–Waite argument reduction, in this file's translation
// unit compiled with -ffp-contract=off, so the operations and their order are fixed: only +, -, *, /, sqrt,
// floor, fmod and ldexp, which IEEE 754 defines exactly. Accurate to a few ulp, special values (NaN, ±inf, ±0)
// as C's Annex F; tests/rt_core/det_math_test.cc asserts the bounds, docs/maneuvering.md states them.
//
// Changing a coefficient or the evaluation order changes the bits of every trajectory: recorded sessions then no
// longer replay bit-identical against the new build. The test pins a checksum of the outputs for that reason.
#include <limits>

#ifdef SHIPSIM_DMATH_IS_GLIBC
// Benchmark-only switch (bench/step_glibc.cc): the same code compiled a second time with glibc's functions behind
// the dmath names, so that bench_step measures the step on both in one run. Never defined in the simulator.
#include <cmath>
namespace shipsim::dmath_glibc {
inline double Sin(double x) noexcept { return std::sin(x); }
inline double Cos(double x) noexcept { return std::cos(x); }
inline void SinCos(double x, double* sin_out, double* cos_out) noexcept { ::sincos(x, sin_out, cos_out); }
inline double Exp(double x) noexcept { return std::exp(x); }
inline double Atan2(double y, double x) noexcept { return std::atan2(y, x); }
inline double Log(double x) noexcept { return std::log(x); }
}  // namespace shipsim::dmath_glibc
namespace shipsim::dmath {
using namespace shipsim::dmath_glibc;
#else
namespace shipsim::dmath {

double Sin(double x) noexcept;
double Cos(double x) noexcept;
// exactly Sin(x) and Cos(x), bit for bit (Step() relies on it to share one call; det_math_test checks it)
void SinCos(double x, double* sin_out, double* cos_out) noexcept;
double Exp(double x) noexcept;
double Atan2(double y, double x) noexcept;
// natural logarithm: -inf at ±0, NaN below 0, +inf at +inf; subnormal arguments included
double Log(double x) noexcept;
#endif

// x^n by repeated squaring, n >= 0 (NaN for n < 0): multiplications only, in a fixed order
constexpr double IntPow(double x, int n) noexcept {
  if (n < 0) return std::numeric_limits<double>::quiet_NaN();
  double result = 1.0, base = x;
  for (unsigned k = static_cast<unsigned>(n); k != 0; k >>= 1) {
    if (k & 1u) result *= base;
    base *= base;
  }
  return result;
}

}  // namespace shipsim::dmath

// Branch-free e^x for array loops that the compiler vectorises (glibc's scalar exp does not).
// Reduction x = n ln 2 + r with |r| <= ln 2 / 2 (Cody–Waite, as in fast_math.h), then the Taylor polynomial of
// degree 13 in r (truncation < 2e-16 relative), scaled by 2^n built from the exponent bits.
// Inputs below −700 are clamped to −700 (result ≈ 1e-304, i.e. 0 for every sum it enters);
// inputs must be <= 700. Agrees with std::exp to a few ulp on [−700, 700].
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "wsd/core/fast_math.h"

namespace wsd {

inline double FastExp(double x) {
  constexpr double kLog2e = 1.4426950408889634074;
  constexpr double kShifter = 6755399441055744.0 + 1023.0;  // 1.5·2^52 + bias: rounds, and adds the bias
  x = x < -700.0 ? -700.0 : x;
  const double shifted = MulAdd(x, kLog2e, kShifter);
  const double n = shifted - kShifter;
#ifdef __FMA__
  constexpr double kLn2High = 0.693147180559945286227;  // ln 2 rounded to double
  constexpr double kLn2Low = 2.319046813846299558e-17;  // ln 2 − kLn2High
  double r = std::fma(-n, kLn2High, x);
  r = std::fma(-n, kLn2Low, r);
#else
  // A 32-bit head makes n · head exact for |n| < 2^21, so no fused product is needed.
  constexpr double kLn2Head = 6.93147180369123816490e-01;  // ln 2 to 32 bits
  constexpr double kLn2Tail = 1.90821492927058770002e-10;
  const double r = (x - n * kLn2Head) - n * kLn2Tail;
#endif
  double p = 1.0 / 6227020800.0;  // 1/13!
  p = MulAdd(p, r, 1.0 / 479001600.0);
  p = MulAdd(p, r, 1.0 / 39916800.0);
  p = MulAdd(p, r, 1.0 / 3628800.0);
  p = MulAdd(p, r, 1.0 / 362880.0);
  p = MulAdd(p, r, 1.0 / 40320.0);
  p = MulAdd(p, r, 1.0 / 5040.0);
  p = MulAdd(p, r, 1.0 / 720.0);
  p = MulAdd(p, r, 1.0 / 120.0);
  p = MulAdd(p, r, 1.0 / 24.0);
  p = MulAdd(p, r, 1.0 / 6.0);
  p = MulAdd(p, r, 0.5);
  p = MulAdd(p, r, 1.0);
  p = MulAdd(p, r, 1.0);
  // The low mantissa bits of `shifted` hold n + 1023; moved into the exponent field they give 2^n.
  std::uint64_t bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  bits <<= 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

}  // namespace wsd

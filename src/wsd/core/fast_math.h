// Branch-free sin and cos for array loops that the compiler vectorises (glibc's scalar sincos
// does not). Cody–Waite reduction by π/2 (with FMA, or a short head constant without), then Taylor polynomials on |r|
// <= π/4 of degree 17 (sin) and 18 (cos), whose truncation error (< 1e-19) is far below double rounding: the result
// agrees with std::sin / std::cos to a few ulp for |x| <= 1e4.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace wsd {

// a·b + c, fused where the target has FMA (-march=native on this machine's CPUs); otherwise a
// multiply and an add, since glibc's software fma is far slower than both. Polynomial evaluation
// (Horner) needs no fused product for its accuracy.
inline double MulAdd(double a, double b, double c) {
#ifdef __FMA__
  return std::fma(a, b, c);
#else
  return a * b + c;
#endif
}

struct SinCos {
  double sin, cos;
};

// Returns by value: output pointers would make the locals addressable and block vectorisation.
inline SinCos FastSinCos(double x) {
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kRound = 6755399441055744.0;    // 1.5 · 2^52: adding it rounds to an integer
  const double shifted = x * kTwoOverPi + kRound;  // its low mantissa bits hold q mod 2^51
  const double q = shifted - kRound;
#ifdef __FMA__
  constexpr double kPiOver2High = 1.5707963267948966;       // π/2 rounded to double
  constexpr double kPiOver2Low = 6.123233995736766036e-17;  // π/2 − kPiOver2High
  double r = std::fma(-q, kPiOver2High, x);
  r = std::fma(-q, kPiOver2Low, r);
#else
  // A 33-bit head makes q · head exact for |q| < 2^20, so no fused product is needed.
  constexpr double kPiOver2Head = 1.57079632673412561417;  // π/2 to 33 bits
  constexpr double kPiOver2Tail = 6.07710050650619224932e-11;
  const double r = (x - q * kPiOver2Head) - q * kPiOver2Tail;
#endif
  const double r2 = r * r;
  // sin r = r Σ (−1)^n r^{2n} / (2n+1)!,  cos r = Σ (−1)^n r^{2n} / (2n)!
  double s = 1.0 / 355687428096000.0;  // 1/17!
  s = MulAdd(s, r2, -1.0 / 1307674368000.0);
  s = MulAdd(s, r2, 1.0 / 6227020800.0);
  s = MulAdd(s, r2, -1.0 / 39916800.0);
  s = MulAdd(s, r2, 1.0 / 362880.0);
  s = MulAdd(s, r2, -1.0 / 5040.0);
  s = MulAdd(s, r2, 1.0 / 120.0);
  s = MulAdd(s, r2, -1.0 / 6.0);
  s = MulAdd(s * r2, r, r);
  double c = -1.0 / 6402373705728000.0;  // −1/18!
  c = MulAdd(c, r2, 1.0 / 20922789888000.0);
  c = MulAdd(c, r2, -1.0 / 87178291200.0);
  c = MulAdd(c, r2, 1.0 / 479001600.0);
  c = MulAdd(c, r2, -1.0 / 3628800.0);
  c = MulAdd(c, r2, 1.0 / 40320.0);
  c = MulAdd(c, r2, -1.0 / 720.0);
  c = MulAdd(c, r2, 1.0 / 24.0);
  c = MulAdd(c, r2, -0.5);
  c = MulAdd(c, r2, 1.0);
  // Quadrant n = q mod 4:  (sin, cos) of x = (s, c), (c, −s), (−s, −c), (−c, s).
  std::int64_t bits;
  std::memcpy(&bits, &shifted, sizeof bits);  // (no floor: it would block vectorisation)
  const std::int64_t n = bits & 3;
  const double sin_base = (n & 1) ? c : s;
  const double cos_base = (n & 1) ? s : c;
  return {(n & 2) ? -sin_base : sin_base, ((n + 1) & 2) ? -cos_base : cos_base};
}

}  // namespace wsd

// Branch-free sin, cos, exp and atan2 for the array loops of the native kernels (kernels/, which the
// compiler vectorises; glibc's scalar sincos and exp do not vectorise).
//
// The definitions differ with the target (fused multiply-adds where it has FMA), so they live in
// an inline namespace named after that choice: a translation unit built for this CPU and one built
// for baseline x86-64 each get their own copy, and the linker never merges the two (one
// definition per name, docs/architecture.md, "Build").
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#ifdef __FMA__
#define WSD_FAST_MATH_VARIANT fused
#else
#define WSD_FAST_MATH_VARIANT unfused
#endif

namespace wsd {
inline namespace WSD_FAST_MATH_VARIANT {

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

// sin x and cos x, to a few ulp of std::sin / std::cos for |x| <= 1e4: Cody–Waite reduction by
// π/2 (with FMA, or a short head constant without), then Taylor polynomials on |r| <= π/4 of
// degree 17 (sin) and 18 (cos), whose truncation error (< 1e-19) is far below double rounding.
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

// e^x, to a few ulp of std::exp on [−700, 700]: reduction x = n ln 2 + r with |r| <= ln 2 / 2
// (Cody–Waite, as above), then the Taylor polynomial of degree 13 in r (truncation < 2e-16
// relative), scaled by 2^n built from the exponent bits. Inputs below −700 are clamped to −700
// (result ≈ 1e-304, i.e. 0 for every sum it enters); inputs must be <= 700.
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

// atan2(y, x) ∈ [−π, π], to ~1e-15 absolute of std::atan2 (atan2(0, 0) = 0), branch-free: with
// a = min(|x|, |y|) / max(|x|, |y|) ∈ [0, 1], atan a = π/4 + atan((a − 1)/(a + 1)) when a > tan(π/8),
// so the Taylor series Σ (−1)^k u^{2k+1} / (2k + 1) runs on |u| <= tan(π/8) = 0.4142, where 20 terms
// leave a truncation below 1e-17 (u^41 / 41); then the octant's reflections.
inline double FastAtan2(double y, double x) {
  constexpr double kTanPiOver8 = 0.41421356237309504880;
  const double ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
  const double big = ax > ay ? ax : ay, small = ax > ay ? ay : ax;
  const double a = big > 0.0 ? small / big : 0.0;
  const bool shifted = a > kTanPiOver8;
  const double u = shifted ? (a - 1.0) / (a + 1.0) : a;
  const double u2 = u * u;
  double p = -1.0 / 39.0;
  p = MulAdd(p, u2, 1.0 / 37.0);
  p = MulAdd(p, u2, -1.0 / 35.0);
  p = MulAdd(p, u2, 1.0 / 33.0);
  p = MulAdd(p, u2, -1.0 / 31.0);
  p = MulAdd(p, u2, 1.0 / 29.0);
  p = MulAdd(p, u2, -1.0 / 27.0);
  p = MulAdd(p, u2, 1.0 / 25.0);
  p = MulAdd(p, u2, -1.0 / 23.0);
  p = MulAdd(p, u2, 1.0 / 21.0);
  p = MulAdd(p, u2, -1.0 / 19.0);
  p = MulAdd(p, u2, 1.0 / 17.0);
  p = MulAdd(p, u2, -1.0 / 15.0);
  p = MulAdd(p, u2, 1.0 / 13.0);
  p = MulAdd(p, u2, -1.0 / 11.0);
  p = MulAdd(p, u2, 1.0 / 9.0);
  p = MulAdd(p, u2, -1.0 / 7.0);
  p = MulAdd(p, u2, 1.0 / 5.0);
  p = MulAdd(p, u2, -1.0 / 3.0);
  double angle = MulAdd(p * u2, u, u);  // atan u
  angle = shifted ? angle + 0.78539816339744830962 : angle;
  angle = ay > ax ? 1.57079632679489661923 - angle : angle;
  angle = x < 0 ? 3.14159265358979323846 - angle : angle;
  return y < 0 ? -angle : angle;
}

}  // namespace WSD_FAST_MATH_VARIANT
}  // namespace wsd

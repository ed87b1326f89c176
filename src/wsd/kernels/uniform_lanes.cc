#include "wsd/kernels/uniform_lanes.h"

#if defined(__AVX512F__) && defined(__AVX512DQ__)
#include <immintrin.h>
#if defined(__GNUC__) && !defined(__clang__)
// GCC 12's AVX-512 shift, rotate and unpack intrinsics merge into _mm512_undefined_*(), which
// -Wmaybe-uninitialized reports at every inlined call: a false positive, that source is never read.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#endif

namespace wsd {
namespace {

constexpr double kUnit = 0x1.0p-53;  // 2^-53: 53 random bits to [0, 1)

#if defined(__AVX512F__) && defined(__AVX512DQ__)
// The eight generators, one per 64-bit element.
struct Lanes {
  __m512i s0, s1, s2, s3;
  // One xoshiro256++ step of every lane: its next 64 random bits.
  __m512i Next() {
    const __m512i result = _mm512_add_epi64(_mm512_rol_epi64(_mm512_add_epi64(s0, s3), 23), s0);
    const __m512i t = _mm512_slli_epi64(s1, 17);
    s2 = _mm512_xor_si512(s2, s0);
    s3 = _mm512_xor_si512(s3, s1);
    s1 = _mm512_xor_si512(s1, s2);
    s0 = _mm512_xor_si512(s0, s3);
    s2 = _mm512_xor_si512(s2, t);
    s3 = _mm512_rol_epi64(s3, 45);
    return result;
  }
};

// lower + width · u for the next uniform u of every lane (this file is built with
// -ffp-contract=off: a product and a sum, as Xoshiro256 and JointSampleSource round them).
__m512d NextValue(Lanes* lanes, __m512d lower, __m512d width) {
  const __m512d u = _mm512_mul_pd(_mm512_cvtepi64_pd(_mm512_srli_epi64(lanes->Next(), 11)), _mm512_set1_pd(kUnit));
  return _mm512_add_pd(lower, _mm512_mul_pd(width, u));
}

// v[k][l] → v[l][k] for an 8 × 8 block (k: step, l: lane) in three rounds of shuffles.
void Transpose(__m512d v[8]) {
  const __m512i pairs_low = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
  const __m512i pairs_high = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  const __m512i halves_low = _mm512_set_epi64(11, 10, 9, 8, 3, 2, 1, 0);
  const __m512i halves_high = _mm512_set_epi64(15, 14, 13, 12, 7, 6, 5, 4);
  __m512d t[8], u[8];
  for (int k = 0; k < 8; k += 2) {
    t[k] = _mm512_unpacklo_pd(v[k], v[k + 1]);
    t[k + 1] = _mm512_unpackhi_pd(v[k], v[k + 1]);
  }
  for (int k = 0; k < 8; k += 4) {  // u[k..k+3]: lanes {0, 4}, {2, 6}, {1, 5}, {3, 7} of steps k ... k+3
    u[k] = _mm512_permutex2var_pd(t[k], pairs_low, t[k + 2]);
    u[k + 1] = _mm512_permutex2var_pd(t[k], pairs_high, t[k + 2]);
    u[k + 2] = _mm512_permutex2var_pd(t[k + 1], pairs_low, t[k + 3]);
    u[k + 3] = _mm512_permutex2var_pd(t[k + 1], pairs_high, t[k + 3]);
  }
  const int lane_of[4][2] = {{0, 4}, {2, 6}, {1, 5}, {3, 7}};
  for (int j = 0; j < 4; ++j) {
    v[lane_of[j][0]] = _mm512_permutex2var_pd(u[j], halves_low, u[j + 4]);
    v[lane_of[j][1]] = _mm512_permutex2var_pd(u[j], halves_high, u[j + 4]);
  }
}
#endif

}  // namespace

#if defined(__AVX512F__) && defined(__AVX512DQ__)
static_assert(kUniformLanes == 8, "one generator per 64-bit element of a 512-bit register");

void DrawUniformLanes(std::uint64_t* state, int lanes, int count, double lower, double width, double* const* out) {
  Lanes generators{_mm512_loadu_si512(state), _mm512_loadu_si512(state + 8), _mm512_loadu_si512(state + 16),
                   _mm512_loadu_si512(state + 24)};
  const __m512d lower_v = _mm512_set1_pd(lower), width_v = _mm512_set1_pd(width);
  int s = 0;
  for (; s + 8 <= count; s += 8) {
    __m512d block[8];
    for (int k = 0; k < 8; ++k) block[k] = NextValue(&generators, lower_v, width_v);
    Transpose(block);
    for (int l = 0; l < lanes; ++l) _mm512_storeu_pd(out[l] + s, block[l]);
  }
  for (; s < count; ++s) {
    alignas(64) double value[8];
    _mm512_store_pd(value, NextValue(&generators, lower_v, width_v));
    for (int l = 0; l < lanes; ++l) out[l][s] = value[l];
  }
  _mm512_storeu_si512(state, generators.s0);
  _mm512_storeu_si512(state + 8, generators.s1);
  _mm512_storeu_si512(state + 16, generators.s2);
  _mm512_storeu_si512(state + 24, generators.s3);
}
#else
// Without AVX-512: the lanes one after the other, only those in use.
void DrawUniformLanes(std::uint64_t* state, int lanes, int count, double lower, double width, double* const* out) {
  constexpr int L = kUniformLanes;
  for (int l = 0; l < lanes; ++l) {
    std::uint64_t s0 = state[l], s1 = state[L + l], s2 = state[2 * L + l], s3 = state[3 * L + l];
    for (int s = 0; s < count; ++s) {
      const std::uint64_t sum = s0 + s3;
      const std::uint64_t result = ((sum << 23) | (sum >> 41)) + s0;
      const std::uint64_t t = s1 << 17;
      s2 ^= s0;
      s3 ^= s1;
      s1 ^= s2;
      s0 ^= s3;
      s2 ^= t;
      s3 = (s3 << 45) | (s3 >> 19);
      out[l][s] = lower + width * (static_cast<double>(static_cast<std::int64_t>(result >> 11)) * kUnit);
    }
    state[l] = s0;
    state[L + l] = s1;
    state[2 * L + l] = s2;
    state[3 * L + l] = s3;
  }
}
#endif

}  // namespace wsd

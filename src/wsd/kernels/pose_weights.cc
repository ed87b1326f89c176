#include "wsd/kernels/pose_weights.h"

#include <cmath>
#include <cstring>

#include "wsd/kernels/fast_math.h"

namespace wsd {
namespace {

// Eight doubles in one vector register (AVX-512; two or four narrower registers elsewhere): the
// frame, the Gram matrix and the factorisation of eight configurations stay in registers.
typedef double Vec __attribute__((vector_size(64)));
constexpr int kLanes = 8;

long Padded(int count) { return (static_cast<long>(count) + kLanes - 1) / kLanes * kLanes; }

inline Vec Load(const double* p) {
  Vec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline Vec Broadcast(double value) { return Vec{} + value; }

// det G of the symmetric Rows × Rows matrix whose lower triangle is packed row by row
// (gram[i (i + 1) / 2 + j], j <= i), by LDLᵀ without pivoting; a pivot <= 0 counts as 0.
template <int Rows>
inline Vec GramDeterminant(const Vec* gram) {
  Vec l[Rows][Rows], d[Rows];
  Vec determinant = Broadcast(1.0);
  const Vec zero = Vec{};
  for (int j = 0; j < Rows; ++j) {
    Vec pivot = gram[j * (j + 1) / 2 + j];
    for (int k = 0; k < j; ++k) pivot -= l[j][k] * l[j][k] * d[k];
    pivot = pivot > zero ? pivot : zero;
    const Vec inverse = pivot > zero ? 1.0 / pivot : zero;
    determinant *= pivot;
    d[j] = pivot;
    for (int i = j + 1; i < Rows; ++i) {
      Vec sum = gram[i * (i + 1) / 2 + j];
      for (int k = 0; k < j; ++k) sum -= l[i][k] * l[j][k] * d[k];
      l[i][j] = sum * inverse;
    }
  }
  return determinant;
}

template <int Rows>
void WalkChain(const FrameChainView& chain, const double* angle, int stride, int count, const double* cosines,
               const double* sines, double* x, double* y, double* z, double* weight, double* const* rotation) {
  constexpr int kGram = Rows * (Rows + 1) / 2;
  const long padded = Padded(count);
  for (long block = 0; block < padded; block += kLanes) {
    Vec r[9], o[3];
    for (int e = 0; e < 9; ++e) r[e] = Broadcast(chain.base_rotation[e]);
    for (int a = 0; a < 3; ++a) o[a] = Broadcast(chain.base_translation[a]);
    Vec gram[kGram] = {};
    for (int i = 0; i < chain.joints; ++i) {
      const bool revolute = chain.revolute[i] != 0.0;
      // The axis z_i (column 2 of the frame) and the Plücker column of joint i.
      const Vec zx = r[2], zy = r[5], zz = r[8];
      Vec column[Rows];
      if constexpr (Rows == 6) {
        if (revolute) {
          column[0] = o[1] * zz - o[2] * zy;
          column[1] = o[2] * zx - o[0] * zz;
          column[2] = o[0] * zy - o[1] * zx;
          column[3] = zx;
          column[4] = zy;
          column[5] = zz;
        } else {
          column[0] = zx;
          column[1] = zy;
          column[2] = zz;
          column[3] = column[4] = column[5] = Vec{};
        }
      } else {
        column[0] = o[1] * zz - o[2] * zy;
        column[1] = o[2] * zx - o[0] * zz;
        column[2] = zz;
      }
      for (int a = 0; a < Rows; ++a)
        for (int b = 0; b <= a; ++b) gram[a * (a + 1) / 2 + b] += column[a] * column[b];
      // The motion: F ← F · Rz(q + offset), or F ← F · Tz(q + offset).
      if (revolute) {
        const Vec c = Load(cosines + i * padded + block), s = Load(sines + i * padded + block);
        for (int row = 0; row < 3; ++row) {
          const Vec first = r[row * 3], second = r[row * 3 + 1];
          r[row * 3] = first * c + second * s;
          r[row * 3 + 1] = second * c - first * s;
        }
      } else {
        Vec slide;
        for (int lane = 0; lane < kLanes; ++lane)
          slide[lane] = block + lane < count ? angle[i * static_cast<long>(stride) + block + lane] : 0.0;
        slide += chain.offset[i];
        for (int row = 0; row < 3; ++row) o[row] += slide * r[row * 3 + 2];
      }
      // The link: F ← F · L_i.
      const double* t = chain.link_translation + 3 * i;
      const double* link = chain.link_rotation + 9 * i;
      for (int row = 0; row < 3; ++row) {
        const Vec a0 = r[row * 3], a1 = r[row * 3 + 1], a2 = r[row * 3 + 2];
        o[row] += a0 * t[0] + a1 * t[1] + a2 * t[2];
        for (int col = 0; col < 3; ++col) r[row * 3 + col] = a0 * link[col] + a1 * link[3 + col] + a2 * link[6 + col];
      }
    }
    const double* tool = chain.tool;
    Vec p[3];
    for (int row = 0; row < 3; ++row)
      p[row] = o[row] + r[row * 3] * tool[0] + r[row * 3 + 1] * tool[1] + r[row * 3 + 2] * tool[2];
    const Vec determinant = GramDeterminant<Rows>(gram);
    const int lanes = static_cast<int>(count - block < kLanes ? count - block : kLanes);
    for (int lane = 0; lane < lanes; ++lane) {
      x[block + lane] = p[0][lane];
      y[block + lane] = p[1][lane];
      z[block + lane] = chain.planar ? 0.0 : p[2][lane];
      weight[block + lane] = determinant[lane];
    }
    if (rotation != nullptr)
      for (int e = 0; e < 9; ++e)
        for (int lane = 0; lane < lanes; ++lane) rotation[e][block + lane] = r[e][lane];
  }
#pragma omp simd
  for (int s = 0; s < count; ++s) weight[s] = std::sqrt(weight[s]);
}

}  // namespace

long PoseWeightScratchSize(int joints, int count) { return 2L * joints * Padded(count); }

void PoseWeights(const FrameChainView& chain, const double* angle, int stride, int count, double* scratch, double* x,
                 double* y, double* z, double* weight, double* const* rotation) {
  const long padded = Padded(count);
  double* cosines = scratch;
  double* sines = scratch + chain.joints * padded;
  for (int i = 0; i < chain.joints; ++i) {
    const double* q = angle + i * static_cast<long>(stride);
    double* __restrict c = cosines + i * padded;
    double* __restrict s = sines + i * padded;
    const double offset = chain.offset[i];
#pragma omp simd
    for (int k = 0; k < count; ++k) {
      const SinCos value = FastSinCos(q[k] + offset);
      c[k] = value.cos;
      s[k] = value.sin;
    }
    for (long k = count; k < padded; ++k) {
      c[k] = 1.0;
      s[k] = 0.0;
    }
  }
  if (chain.planar) {
    WalkChain<3>(chain, angle, stride, count, cosines, sines, x, y, z, weight, rotation);
  } else {
    WalkChain<6>(chain, angle, stride, count, cosines, sines, x, y, z, weight, rotation);
  }
}

}  // namespace wsd

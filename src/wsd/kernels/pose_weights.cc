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

inline void Store(double* p, Vec v) { std::memcpy(p, &v, sizeof v); }

inline Vec Broadcast(double value) { return Vec{} + value; }

// det G of the symmetric N × N matrix whose lower triangle is packed row by row
// (gram[i (i + 1) / 2 + j], j <= i), by division-free elimination: step k replaces the trailing
// block by q_k B − b bᵀ (q_k its pivot), which is α_k = q_0 ⋯ q_k times the Schur complement, so the
// true pivots are q_k / α_{k−1} and det G = Π_k q_k / Π_{k<N−1} α_k — one division in all (an
// LDLᵀ takes N − 1, which cost more than the rest). The pivots of a positive definite G are
// positive; a pivot <= 0, which only round-off at a singularity gives, makes det G = 0. Entries
// grow like G^(2^k): harmless in double for N <= 6 and any arm between micrometres and kilometres.
template <int N>
inline Vec GramDeterminant(const Vec* gram) {
  Vec m[N][N];
  for (int i = 0; i < N; ++i)
    for (int j = 0; j <= i; ++j) m[i][j] = gram[i * (i + 1) / 2 + j];
  const Vec zero = Vec{};
  Vec numerator = Broadcast(1.0), denominator = Broadcast(1.0), alpha = Broadcast(1.0);
  Vec positive = Broadcast(1.0);  // 1 while every pivot is positive, else 0
  for (int k = 0; k < N; ++k) {
    const Vec pivot = m[k][k];
    positive = pivot > zero ? positive : zero;
    numerator *= pivot;
    if (k < N - 1) {
      alpha *= pivot;
      denominator *= alpha;
    }
    for (int i = k + 1; i < N; ++i)
      for (int j = k + 1; j <= i; ++j) m[i][j] = pivot * m[i][j] - m[i][k] * m[j][k];
  }
  const Vec determinant = numerator / denominator;
  return positive > zero && denominator > zero ? determinant : zero;
}

// F ← F · L for a link of rotation `link` (row-major) and translation t. Zero translation entries
// are skipped, and a twist-only link Rx(β) (entries 4, 7 = cos β, sin β) mixes only columns 1 and
// 2: nothing for β = 0, a signed swap for β = ±90° (|cos β| < 1e-15, as DH twists of ±90° give).
inline void ApplyLink(bool twist_only, const double* link, const double* t, Vec* r, Vec* o) {
  for (int a = 0; a < 3; ++a)
    if (t[a] != 0.0)
      for (int row = 0; row < 3; ++row) o[row] += r[row * 3 + a] * t[a];
  if (!twist_only) {
    for (int row = 0; row < 3; ++row) {
      const Vec a0 = r[row * 3], a1 = r[row * 3 + 1], a2 = r[row * 3 + 2];
      for (int col = 0; col < 3; ++col) r[row * 3 + col] = a0 * link[col] + a1 * link[3 + col] + a2 * link[6 + col];
    }
    return;
  }
  const double c = link[4], s = link[7];  // Rx(β) = [1 0 0; 0 c −s; 0 s c]
  if (c == 1.0 && s == 0.0) return;
  for (int row = 0; row < 3; ++row) {
    const Vec a1 = r[row * 3 + 1], a2 = r[row * 3 + 2];
    if (std::abs(c) < 1e-15) {
      r[row * 3 + 1] = s > 0 ? a2 : -a2;
      r[row * 3 + 2] = s > 0 ? -a1 : a1;
    } else {
      r[row * 3 + 1] = a1 * c + a2 * s;
      r[row * 3 + 2] = a2 * c - a1 * s;
    }
  }
}

// Rows = PoseRows; Square: n = Rows and joint 1 revolute, when det J = ± the (Rows − 1)-minor of
// columns 2 … n without the ω_z row (column 1 being [0; e_z]), so G is (Rows − 1) × (Rows − 1).
template <int Rows, bool Square>
void WalkChain(const FrameChainView& chain, const double* angle, int stride, int count, const double* cosines,
               const double* sines, double* x, double* y, double* z, double* weight, double* const* rotation) {
  constexpr int kDim = Square ? Rows - 1 : Rows;
  constexpr int kGram = kDim * (kDim + 1) / 2;
  const long padded = Padded(count);
  const bool base_moves = [&] {
    for (int e = 0; e < 9; ++e)
      if (chain.base_rotation[e] != (e % 4 == 0 ? 1.0 : 0.0)) return true;
    return chain.base_translation[0] != 0.0 || chain.base_translation[1] != 0.0 || chain.base_translation[2] != 0.0;
  }();
  // Column 1 in the frame after joint 1's motion: [0; e_z] (revolute; planar: ω_z = 1) or [e_z; 0].
  const int first_entry = Rows == 3 || chain.revolute[0] != 0.0 ? Rows - 1 : 2;
  // Slide of lane `lane` of prismatic joint i.
  const auto slide_of = [&](int i, long block) {
    Vec slide;
    for (int lane = 0; lane < kLanes; ++lane)
      slide[lane] = block + lane < count ? angle[i * static_cast<long>(stride) + block + lane] : 0.0;
    return slide + chain.offset[i];
  };
  for (long block = 0; block < padded; block += kLanes) {
    Vec r[9], o[3];
    for (int e = 0; e < 9; ++e) r[e] = Broadcast(chain.link_rotation[e]);
    for (int a = 0; a < 3; ++a) o[a] = Broadcast(chain.link_translation[a]);
    Vec gram[kGram] = {};
    if constexpr (!Square) gram[first_entry * (first_entry + 1) / 2 + first_entry] = Broadcast(1.0);
    // Square: the n − 1 = kDim columns are kept and their Gram matrix formed after the walk, when
    // the frame no longer holds registers.
    Vec kept[Square ? kDim : 1][kDim];
    for (int i = 1; i < chain.joints; ++i) {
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
      if constexpr (Square) {
        for (int a = 0; a < kDim; ++a) kept[i - 1][a] = column[a];
      } else {
        for (int a = 0; a < kDim; ++a)
          for (int b = 0; b <= a; ++b) gram[a * (a + 1) / 2 + b] += column[a] * column[b];
      }
      // The motion: F ← F · Rz(q + offset), or F ← F · Tz(q + offset).
      if (revolute) {
        const Vec c = Load(cosines + i * padded + block), s = Load(sines + i * padded + block);
        for (int row = 0; row < 3; ++row) {
          const Vec first = r[row * 3], second = r[row * 3 + 1];
          r[row * 3] = first * c + second * s;
          r[row * 3 + 1] = second * c - first * s;
        }
      } else {
        const Vec slide = slide_of(i, block);
        for (int row = 0; row < 3; ++row) o[row] += slide * r[row * 3 + 2];
      }
      ApplyLink(chain.twist_only[i] != 0.0, chain.link_rotation + 9 * i, chain.link_translation + 3 * i, r, o);
    }
    if constexpr (Square) {
      for (int j = 0; j < kDim; ++j)
        for (int a = 0; a < kDim; ++a)
          for (int b = 0; b <= a; ++b) gram[a * (a + 1) / 2 + b] += kept[j][a] * kept[j][b];
    }
    const Vec determinant = GramDeterminant<kDim>(gram);
    // The tool point, then everything through M_1(q_1) and the base: p ← B M_1 p, R ← B_R M_1 R.
    const double* tool = chain.tool;
    Vec p[3];
    for (int row = 0; row < 3; ++row) p[row] = o[row];
    for (int a = 0; a < 3; ++a)
      if (tool[a] != 0.0)
        for (int row = 0; row < 3; ++row) p[row] += r[row * 3 + a] * tool[a];
    if (chain.revolute[0] != 0.0) {
      const Vec c = Load(cosines + block), s = Load(sines + block);
      const Vec px = p[0], py = p[1];
      p[0] = c * px - s * py;
      p[1] = s * px + c * py;
      if (rotation != nullptr) {
        for (int col = 0; col < 3; ++col) {
          const Vec a = r[col], b = r[3 + col];
          r[col] = c * a - s * b;
          r[3 + col] = s * a + c * b;
        }
      }
    } else {
      p[2] += slide_of(0, block);
    }
    if (base_moves) {
      const double* b = chain.base_rotation;
      const Vec q0 = p[0], q1 = p[1], q2 = p[2];
      for (int row = 0; row < 3; ++row)
        p[row] = q0 * b[row * 3] + q1 * b[row * 3 + 1] + q2 * b[row * 3 + 2] + chain.base_translation[row];
      if (rotation != nullptr) {
        for (int col = 0; col < 3; ++col) {
          const Vec a0 = r[col], a1 = r[3 + col], a2 = r[6 + col];
          for (int row = 0; row < 3; ++row)
            r[row * 3 + col] = a0 * b[row * 3] + a1 * b[row * 3 + 1] + a2 * b[row * 3 + 2];
        }
      }
    }
    Vec root;
    for (int lane = 0; lane < kLanes; ++lane) root[lane] = std::sqrt(determinant[lane]);
    const int lanes = static_cast<int>(count - block < kLanes ? count - block : kLanes);
    if (lanes == kLanes) {
      Store(x + block, p[0]);
      Store(y + block, p[1]);
      Store(z + block, chain.planar ? Vec{} : p[2]);
      Store(weight + block, root);
      if (rotation != nullptr)
        for (int e = 0; e < 9; ++e) Store(rotation[e] + block, r[e]);
    } else {
      for (int lane = 0; lane < lanes; ++lane) {
        x[block + lane] = p[0][lane];
        y[block + lane] = p[1][lane];
        z[block + lane] = chain.planar ? 0.0 : p[2][lane];
        weight[block + lane] = root[lane];
      }
      if (rotation != nullptr)
        for (int e = 0; e < 9; ++e)
          for (int lane = 0; lane < lanes; ++lane) rotation[e][block + lane] = r[e][lane];
    }
  }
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
  const bool square = chain.joints == PoseRows(chain) && chain.revolute[0] != 0.0;
  if (chain.planar) {
    (square ? WalkChain<3, true> : WalkChain<3, false>)(chain, angle, stride, count, cosines, sines, x, y, z, weight,
                                                        rotation);
  } else {
    (square ? WalkChain<6, true> : WalkChain<6, false>)(chain, angle, stride, count, cosines, sines, x, y, z, weight,
                                                        rotation);
  }
}

}  // namespace wsd

#include "wsd/kernels/polynomial_log_density.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wsd/kernels/fast_math.h"

namespace wsd {
namespace {

constexpr int kVectors = 4;  // vectors of points per block: independent Horner chains

// Eight doubles in one vector register (an AVX-512 register; two or four narrower ones elsewhere), so
// that the Horner accumulators stay in registers: a chain through memory would add a store-to-load
// forwarding delay to every multiply-add.
typedef double Vec __attribute__((vector_size(64)));
constexpr int kVecLanes = 8;

// Σ c_k z^k for V vectors of points (z[a][v]), coefficients in Horner order, into out[v].
template <int Dim, int V>
inline void HornerVectors(int order, const double* horner, const Vec (*z)[V], Vec* out) {
  Vec ax[V] = {};
  int position = 0;
  for (int i = order; i >= 0; --i) {
    Vec ay[V] = {};
    for (int j = order - i; j >= 0; --j) {
      if constexpr (Dim == 2) {
        const double c = horner[position++];
        for (int v = 0; v < V; ++v) ay[v] = ay[v] * z[1][v] + c;
      } else {
        Vec az[V];
        const double top = horner[position++];
        for (int v = 0; v < V; ++v) az[v] = Vec{} + top;
        for (int l = order - i - j - 1; l >= 0; --l) {
          const double c = horner[position++];
          for (int v = 0; v < V; ++v) az[v] = az[v] * z[2][v] + c;
        }
        for (int v = 0; v < V; ++v) ay[v] = ay[v] * z[1][v] + az[v];
      }
    }
    for (int v = 0; v < V; ++v) ax[v] = ax[v] * z[0][v] + ay[v];
  }
  for (int v = 0; v < V; ++v) out[v] = ax[v];
}

// z = T (x − center) when x is inside the support (true), else z = 0 (false).
template <int Dim>
inline bool Standardise(const PolynomialDensityView& d, const double* x, double* z) {
  bool inside = true;
  for (int a = 0; a < Dim; ++a) inside = inside && x[a] >= d.lower[a] && x[a] <= d.upper[a];
  for (int a = 0; a < Dim; ++a) {
    double sum = 0.0;
    for (int b = 0; b < Dim; ++b) sum = MulAdd(d.transform[a * Dim + b], inside ? x[b] - d.center[b] : 0.0, sum);
    z[a] = sum;
  }
  return inside;
}

template <int Dim>
double LogDensityAt(const PolynomialDensityView& d, const double* point) {
  double z[Dim];
  if (!Standardise<Dim>(d, point, z)) return -std::numeric_limits<double>::infinity();
  Vec lanes[Dim][1] = {};
  for (int a = 0; a < Dim; ++a) lanes[a][0][0] = z[a];
  Vec value[1];
  HornerVectors<Dim, 1>(d.order, d.horner, lanes, value);
  return value[0][0] - d.log_normalizer;
}

template <int Dim>
void LogDensityBlocks(const PolynomialDensityView& d, const double* const* columns, long long count, double* out,
                      double* const* gradient) {
  constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
  constexpr int kBlock = kVectors * kVecLanes;
  for (long long start = 0; start < count; start += kBlock) {
    const int lanes = static_cast<int>(std::min<long long>(kBlock, count - start));
    Vec z[Dim][kVectors];
    bool inside[kBlock];
    for (int lane = 0; lane < kBlock; ++lane) {
      double x[Dim], lane_z[Dim];
      for (int a = 0; a < Dim; ++a) x[a] = lane < lanes ? columns[a][start + lane] : d.center[a];
      inside[lane] = Standardise<Dim>(d, x, lane_z);
      for (int a = 0; a < Dim; ++a) z[a][lane / kVecLanes][lane % kVecLanes] = lane_z[a];
    }
    Vec value[kVectors];
    HornerVectors<Dim, kVectors>(d.order, d.horner, z, value);
    for (int lane = 0; lane < lanes; ++lane) {
      out[start + lane] = inside[lane] ? value[lane / kVecLanes][lane % kVecLanes] - d.log_normalizer : kMinusInfinity;
    }
    if (gradient == nullptr) continue;
    Vec partial[Dim][kVectors] = {};
    for (int a = 0; a < Dim && d.order >= 1; ++a)
      HornerVectors<Dim, kVectors>(d.order - 1, d.derivative_horner[a], z, partial[a]);
    // ∂/∂x_b = Σ_a T_ab ∂/∂z_a.
    for (int b = 0; b < Dim; ++b) {
      for (int lane = 0; lane < lanes; ++lane) {
        double sum = 0.0;
        for (int a = 0; a < Dim; ++a) sum += d.transform[a * Dim + b] * partial[a][lane / kVecLanes][lane % kVecLanes];
        gradient[b][start + lane] = inside[lane] ? sum : 0.0;
      }
    }
  }
}

struct Interval {
  double lo, hi;
};

inline Interval Times(const Interval& u, const Interval& v) {
  const double a = u.lo * v.lo, b = u.lo * v.hi, c = u.hi * v.lo, e = u.hi * v.hi;
  return {std::min(std::min(a, b), std::min(c, e)), std::max(std::max(a, b), std::max(c, e))};
}

inline Interval Plus(const Interval& u, const Interval& v) { return {u.lo + v.lo, u.hi + v.hi}; }

// The interval Horner scheme of HornerVectors over one box.
Interval HornerInterval(int dim, int order, const double* horner, const Interval* z) {
  Interval ax{0.0, 0.0};
  int position = 0;
  for (int i = order; i >= 0; --i) {
    Interval ay{0.0, 0.0};
    for (int j = order - i; j >= 0; --j) {
      Interval inner{horner[position], horner[position]};
      ++position;
      if (dim == 3) {
        for (int l = order - i - j - 1; l >= 0; --l, ++position) {
          inner = Plus(Times(inner, z[2]), Interval{horner[position], horner[position]});
        }
      }
      ay = Plus(Times(ay, z[1]), inner);
    }
    ax = Plus(Times(ax, z[0]), ay);
  }
  return ax;
}

}  // namespace

void HornerExponent(int dim, int order, int position, int* exponent) {
  int index = 0;
  for (int i = order; i >= 0; --i) {
    for (int j = order - i; j >= 0; --j) {
      if (dim == 2) {
        if (index++ == position) {
          exponent[0] = i, exponent[1] = j;
          return;
        }
        continue;
      }
      for (int l = order - i - j; l >= 0; --l) {
        if (index++ == position) {
          exponent[0] = i, exponent[1] = j, exponent[2] = l;
          return;
        }
      }
    }
  }
}

void PolynomialLogDensities(const PolynomialDensityView& density, const double* const* columns, long long count,
                            double* out, double* const* gradient) {
  if (density.dim == 2) {
    LogDensityBlocks<2>(density, columns, count, out, gradient);
  } else {
    LogDensityBlocks<3>(density, columns, count, out, gradient);
  }
}

double PolynomialLogDensityAt(const PolynomialDensityView& density, const double* point) {
  return density.dim == 2 ? LogDensityAt<2>(density, point) : LogDensityAt<3>(density, point);
}

double PolynomialAt(int dim, int order, const double* horner, const double* z) {
  // The block evaluation's arithmetic in lane 0, so that one point and a batch agree to the bit.
  Vec lanes[3][1] = {};
  for (int a = 0; a < dim; ++a) lanes[a][0][0] = z[a];
  Vec value[1];
  if (dim == 2) {
    HornerVectors<2, 1>(order, horner, lanes, value);
  } else {
    HornerVectors<3, 1>(order, horner, lanes, value);
  }
  return value[0][0];
}

double PolynomialUpperBound(int dim, int order, const double* horner, const double* lo, const double* hi) {
  Interval z[3] = {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
  for (int a = 0; a < dim; ++a) z[a] = {lo[a], hi[a]};
  if (dim == 2) z[2] = {0.0, 0.0};
  return HornerInterval(dim, order, horner, z).hi;
}

}  // namespace wsd

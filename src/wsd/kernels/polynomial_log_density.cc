#include "wsd/kernels/polynomial_log_density.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wsd/kernels/fast_math.h"

namespace wsd {
namespace {

constexpr int kLanes = 16;  // points per vectorised block

// Σ c_k z^k for Lanes points (z[a][lane]), coefficients in Horner order, into out.
template <int Dim, int Lanes>
inline void HornerLanes(int order, const double* horner, const double (*z)[Lanes], double* out) {
  double ax[Lanes] = {};
  int position = 0;
  for (int i = order; i >= 0; --i) {
    double ay[Lanes] = {};
    for (int j = order - i; j >= 0; --j) {
      if constexpr (Dim == 2) {
        const double c = horner[position++];
#pragma omp simd
        for (int lane = 0; lane < Lanes; ++lane) ay[lane] = MulAdd(ay[lane], z[1][lane], c);
      } else {
        double az[Lanes];
        const double top = horner[position++];
        for (int lane = 0; lane < Lanes; ++lane) az[lane] = top;
        for (int l = order - i - j - 1; l >= 0; --l) {
          const double c = horner[position++];
#pragma omp simd
          for (int lane = 0; lane < Lanes; ++lane) az[lane] = MulAdd(az[lane], z[2][lane], c);
        }
#pragma omp simd
        for (int lane = 0; lane < Lanes; ++lane) ay[lane] = MulAdd(ay[lane], z[1][lane], az[lane]);
      }
    }
#pragma omp simd
    for (int lane = 0; lane < Lanes; ++lane) ax[lane] = MulAdd(ax[lane], z[0][lane], ay[lane]);
  }
  for (int lane = 0; lane < Lanes; ++lane) out[lane] = ax[lane];
}

template <int Dim>
void LogDensityBlocks(const PolynomialDensityView& d, const double* const* columns, long long count, double* out,
                      double* const* gradient) {
  constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
  double x[Dim][kLanes], z[Dim][kLanes], value[kLanes];
  bool inside[kLanes];
  double partial[Dim][kLanes];
  for (long long start = 0; start < count; start += kLanes) {
    const int lanes = static_cast<int>(std::min<long long>(kLanes, count - start));
    for (int a = 0; a < Dim; ++a) {
      for (int lane = 0; lane < kLanes; ++lane) x[a][lane] = lane < lanes ? columns[a][start + lane] : d.center[a];
    }
    for (int lane = 0; lane < kLanes; ++lane) {
      bool in = true;
      for (int a = 0; a < Dim; ++a) in = in && x[a][lane] >= d.lower[a] && x[a][lane] <= d.upper[a];
      inside[lane] = in;
    }
    for (int a = 0; a < Dim; ++a) {
#pragma omp simd
      for (int lane = 0; lane < kLanes; ++lane) {
        double sum = 0.0;
        for (int b = 0; b < Dim; ++b) {
          const double offset = inside[lane] ? x[b][lane] - d.center[b] : 0.0;
          sum = MulAdd(d.transform[a * Dim + b], offset, sum);
        }
        z[a][lane] = sum;
      }
    }
    HornerLanes<Dim, kLanes>(d.order, d.horner, z, value);
    for (int lane = 0; lane < lanes; ++lane)
      out[start + lane] = inside[lane] ? value[lane] - d.log_normalizer : kMinusInfinity;
    if (gradient == nullptr) continue;
    for (int a = 0; a < Dim; ++a) {
      if (d.order == 0) {
        for (int lane = 0; lane < kLanes; ++lane) partial[a][lane] = 0.0;
      } else {
        HornerLanes<Dim, kLanes>(d.order - 1, d.derivative_horner[a], z, partial[a]);
      }
    }
    // ∂/∂x_b = Σ_a T_ab ∂/∂z_a.
    for (int b = 0; b < Dim; ++b) {
      for (int lane = 0; lane < lanes; ++lane) {
        double sum = 0.0;
        for (int a = 0; a < Dim; ++a) sum += d.transform[a * Dim + b] * partial[a][lane];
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

// The interval Horner scheme of HornerLanes over one box.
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

double PolynomialAt(int dim, int order, const double* horner, const double* z) {
  const double lanes[3][1] = {{z[0]}, {z[1]}, {dim == 3 ? z[2] : 0.0}};
  double value[1];
  if (dim == 2) {
    HornerLanes<2, 1>(order, horner, lanes, value);
  } else {
    HornerLanes<3, 1>(order, horner, lanes, value);
  }
  return value[0];
}

double PolynomialUpperBound(int dim, int order, const double* horner, const double* lo, const double* hi) {
  Interval z[3] = {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
  for (int a = 0; a < dim; ++a) z[a] = {lo[a], hi[a]};
  if (dim == 2) z[2] = {0.0, 0.0};
  return HornerInterval(dim, order, horner, z).hi;
}

}  // namespace wsd

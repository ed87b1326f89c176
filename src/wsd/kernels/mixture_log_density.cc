#include "wsd/kernels/mixture_log_density.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "wsd/kernels/fast_math.h"

namespace wsd {
namespace {

constexpr long long kBlock = 256;  // points per vectorised block
constexpr int kStackTerms = 512;   // ℓ_i values MixtureLogDensityAt keeps on the stack

// The row pointers as a local array: read through the MixtureRows reference inside a vectorised
// loop, GCC gathers every coefficient instead of loading them contiguously (2× slower per point).
struct LocalRows {
  explicit LocalRows(const MixtureRows& mixture) {
    for (int j = 0; j < MixtureRowCount(3); ++j) row[j] = mixture.row[j];
  }
  const double* row[MixtureRowCount(3)];
};

// ℓ_i of component i at the point (x, y, z); coordinates past Dim are ignored.
template <int Dim>
inline double LogTerm(const double* const* rows, long long i, double x, double y, double z) {
  const double dx = x - rows[0][i];
  if constexpr (Dim == 1) {
    const double u0 = rows[1][i] * dx;
    return rows[2][i] - 0.5 * u0 * u0;
  } else if constexpr (Dim == 2) {
    const double dy = y - rows[1][i];
    const double u0 = rows[2][i] * dx, u1 = rows[3][i] * dx + rows[4][i] * dy;
    return rows[5][i] - 0.5 * (u0 * u0 + u1 * u1);
  } else {
    const double dy = y - rows[1][i], dz = z - rows[2][i];
    const double u0 = rows[3][i] * dx, u1 = rows[4][i] * dx + rows[5][i] * dy;
    const double u2 = rows[6][i] * dx + rows[7][i] * dy + rows[8][i] * dz;
    return rows[9][i] - 0.5 * (u0 * u0 + u1 * u1 + u2 * u2);
  }
}

// ℓ_i for `count` points of one block into out[i * stride + n], vectorised over the points.
template <int Dim>
void ComponentTerms(const MixtureRows& mixture, const double* const* columns, long long count, long long stride,
                    double* out) {
  const double* x = columns[0];
  const double* y = Dim > 1 ? columns[1] : columns[0];
  const double* z = Dim > 2 ? columns[2] : columns[0];
  const LocalRows rows(mixture);
  for (int i = 0; i < mixture.size; ++i) {
    double* row = out + i * stride;
#pragma omp simd
    for (long long n = 0; n < count; ++n) row[n] = LogTerm<Dim>(rows.row, i, x[n], y[n], z[n]);
  }
}

template <int Dim>
double LogDensityAt(const MixtureRows& mixture, const double* point) {
  const double x = point[0], y = point[Dim > 1 ? 1 : 0], z = point[Dim > 2 ? 2 : 0];
  double stack_terms[kStackTerms];
  std::vector<double> heap_terms;
  double* terms = stack_terms;
  if (mixture.size > kStackTerms) {
    heap_terms.resize(mixture.size);
    terms = heap_terms.data();
  }
  const LocalRows rows(mixture);
#pragma omp simd
  for (int i = 0; i < mixture.size; ++i) terms[i] = LogTerm<Dim>(rows.row, i, x, y, z);
  // A plain loop, not `omp simd reduction(max)`: OpenMP starts that reduction at the least finite
  // double, so clang returned -DBL_MAX instead of -inf at a point infinitely far from every component.
  double peak = -INFINITY;
  for (int i = 0; i < mixture.size; ++i) peak = terms[i] > peak ? terms[i] : peak;
  double sum = 0.0;
#pragma omp simd reduction(+ : sum)
  for (int i = 0; i < mixture.size; ++i) sum += FastExp(terms[i] - peak);
  return peak + std::log(sum);
}

template <int Dim>
void LogDensities(const MixtureRows& mixture, const double* const* columns, long long count, double* out, double* gamma,
                  long long gamma_stride) {
  std::vector<double> terms(mixture.size * kBlock);
  double peak[kBlock], sum[kBlock];
  for (long long begin = 0; begin < count; begin += kBlock) {
    const long long n_block = std::min(kBlock, count - begin);
    const double* block[3] = {columns[0] + begin, columns[Dim > 1 ? 1 : 0] + begin, columns[Dim > 2 ? 2 : 0] + begin};
    ComponentTerms<Dim>(mixture, block, n_block, kBlock, terms.data());
    std::fill(peak, peak + n_block, -INFINITY);
    std::fill(sum, sum + n_block, 0.0);
    for (int i = 0; i < mixture.size; ++i) {
      const double* row = &terms[i * kBlock];
#pragma omp simd
      for (long long n = 0; n < n_block; ++n) peak[n] = std::max(peak[n], row[n]);
    }
    for (int i = 0; i < mixture.size; ++i) {
      double* row = &terms[i * kBlock];
#pragma omp simd
      for (long long n = 0; n < n_block; ++n) {
        row[n] = FastExp(row[n] - peak[n]);
        sum[n] += row[n];
      }
    }
    for (long long n = 0; n < n_block; ++n) out[begin + n] = peak[n] + std::log(sum[n]);
    if (gamma == nullptr) continue;
    for (long long n = 0; n < n_block; ++n) sum[n] = 1.0 / sum[n];
    for (int i = 0; i < mixture.size; ++i) {
      const double* row = &terms[i * kBlock];
      double* target = gamma + i * gamma_stride + begin;
#pragma omp simd
      for (long long n = 0; n < n_block; ++n) target[n] = row[n] * sum[n];
    }
  }
}

}  // namespace

double MixtureLogDensityAt(const MixtureRows& mixture, const double* point) {
  if (mixture.dim == 1) return LogDensityAt<1>(mixture, point);
  if (mixture.dim == 2) return LogDensityAt<2>(mixture, point);
  return LogDensityAt<3>(mixture, point);
}

void MixtureLogDensities(const MixtureRows& mixture, const double* const* columns, long long count, double* out,
                         double* gamma, long long gamma_stride) {
  if (mixture.dim == 1) LogDensities<1>(mixture, columns, count, out, gamma, gamma_stride);
  if (mixture.dim == 2) LogDensities<2>(mixture, columns, count, out, gamma, gamma_stride);
  if (mixture.dim == 3) LogDensities<3>(mixture, columns, count, out, gamma, gamma_stride);
}

}  // namespace wsd

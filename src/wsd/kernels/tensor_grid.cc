#include "wsd/kernels/tensor_grid.h"

#include <vector>

#include "wsd/kernels/fast_math.h"

namespace wsd {
namespace {

// Σ_i a[i] b[i] over n entries.
inline double Dot(const double* a, const double* b, int n) {
  double sum = 0.0;
#pragma omp simd reduction(+ : sum)
  for (int i = 0; i < n; ++i) sum += a[i] * b[i];
  return sum;
}

// y[i] += alpha x[i] over n entries.
inline void Axpy(double alpha, const double* x, double* y, long long n) {
#pragma omp simd
  for (long long i = 0; i < n; ++i) y[i] += alpha * x[i];
}

}  // namespace

void TensorExpand(int dim, int order, int nodes, const double* table, const double* coefficients, double* f) {
  const int n = nodes, side = order + 1;
  const long long plane = static_cast<long long>(n) * n;
  if (dim == 2) {
    // S[k0][i1] = Σ_{k1} c[k0][k1] t_{k1}(i1), then f[i0][i1] = Σ_{k0} t_{k0}(i0) S[k0][i1].
    std::vector<double> s(static_cast<std::size_t>(side) * n, 0.0);
    for (int k0 = 0; k0 <= order; ++k0) {
      for (int k1 = 0; k1 <= order - k0; ++k1) Axpy(coefficients[k0 * side + k1], table + k1 * n, &s[k0 * n], n);
    }
    for (long long i = 0; i < plane; ++i) f[i] = 0.0;
    for (int i0 = 0; i0 < n; ++i0) {
      for (int k0 = 0; k0 <= order; ++k0) Axpy(table[k0 * n + i0], &s[k0 * n], f + i0 * n, n);
    }
    return;
  }
  // S1[k0][k1][i2] = Σ_{k2} c[k0][k1][k2] t_{k2}(i2); S2[k0][i1][i2] = Σ_{k1} t_{k1}(i1) S1[k0][k1][i2];
  // f[i0][i1][i2] = Σ_{k0} t_{k0}(i0) S2[k0][i1][i2].
  std::vector<double> s1(static_cast<std::size_t>(side) * side * n, 0.0);
  for (int k0 = 0; k0 <= order; ++k0) {
    for (int k1 = 0; k1 <= order - k0; ++k1) {
      double* row = &s1[(static_cast<std::size_t>(k0) * side + k1) * n];
      for (int k2 = 0; k2 <= order - k0 - k1; ++k2) {
        Axpy(coefficients[(k0 * side + k1) * side + k2], table + k2 * n, row, n);
      }
    }
  }
  std::vector<double> s2(static_cast<std::size_t>(side) * plane, 0.0);
  for (int k0 = 0; k0 <= order; ++k0) {
    for (int i1 = 0; i1 < n; ++i1) {
      double* row = &s2[k0 * plane + static_cast<long long>(i1) * n];
      for (int k1 = 0; k1 <= order - k0; ++k1) {
        Axpy(table[k1 * n + i1], &s1[(static_cast<std::size_t>(k0) * side + k1) * n], row, n);
      }
    }
  }
  for (long long i = 0; i < plane * n; ++i) f[i] = 0.0;
  for (int i0 = 0; i0 < n; ++i0) {
    for (int k0 = 0; k0 <= order; ++k0) Axpy(table[k0 * n + i0], &s2[k0 * plane], f + i0 * plane, plane);
  }
}

void TensorContract(int dim, int degree, int nodes, const double* table, const double* q, double* moments) {
  const int n = nodes, side = degree + 1;
  const long long cube = dim == 2 ? static_cast<long long>(side) * side : static_cast<long long>(side) * side * side;
  for (long long i = 0; i < cube; ++i) moments[i] = 0.0;
  if (dim == 2) {
    // A[i0][k1] = Σ_{i1} q[i0][i1] t_{k1}(i1), then G[k0][k1] = Σ_{i0} t_{k0}(i0) A[i0][k1].
    std::vector<double> a(static_cast<std::size_t>(n) * side);
    for (int i0 = 0; i0 < n; ++i0) {
      for (int k1 = 0; k1 <= degree; ++k1)
        a[i0 * side + k1] = Dot(q + static_cast<long long>(i0) * n, table + k1 * n, n);
    }
    for (int i0 = 0; i0 < n; ++i0) {
      for (int k0 = 0; k0 <= degree; ++k0)
        Axpy(table[k0 * n + i0], &a[i0 * side], moments + k0 * side, degree - k0 + 1);
    }
    return;
  }
  // A[i0][i1][k2] = Σ_{i2} q t_{k2}(i2); B[i0][k1][k2] = Σ_{i1} t_{k1}(i1) A; G[k0][k1][k2] = Σ_{i0} t_{k0}(i0) B.
  const long long rows = static_cast<long long>(n) * n;
  std::vector<double> a(static_cast<std::size_t>(rows) * side);
  for (long long r = 0; r < rows; ++r) {
    for (int k2 = 0; k2 <= degree; ++k2) a[r * side + k2] = Dot(q + r * n, table + k2 * n, n);
  }
  std::vector<double> b(static_cast<std::size_t>(n) * side * side, 0.0);
  for (int i0 = 0; i0 < n; ++i0) {
    double* block = &b[static_cast<std::size_t>(i0) * side * side];
    for (int i1 = 0; i1 < n; ++i1) {
      const double* row = &a[(static_cast<long long>(i0) * n + i1) * side];
      for (int k1 = 0; k1 <= degree; ++k1) Axpy(table[k1 * n + i1], row, block + k1 * side, degree - k1 + 1);
    }
  }
  for (int i0 = 0; i0 < n; ++i0) {
    const double* block = &b[static_cast<std::size_t>(i0) * side * side];
    for (int k0 = 0; k0 <= degree; ++k0) {
      const double t = table[k0 * n + i0];
      for (int k1 = 0; k1 <= degree - k0; ++k1) {
        Axpy(t, block + k1 * side, moments + (k0 * side + k1) * side, degree - k0 - k1 + 1);
      }
    }
  }
}

double ExpWeights(int dim, int nodes, const double* weights, const double* f, double shift, double* q) {
  const int n = nodes;
  const long long outer = dim == 2 ? n : static_cast<long long>(n) * n;
  double total = 0.0;
  for (long long r = 0; r < outer; ++r) {
    const double w = dim == 2 ? weights[r] : weights[r / n] * weights[r % n];
    const double* f_row = f + r * n;
    double* q_row = q + r * n;
    double row_sum = 0.0;
#pragma omp simd reduction(+ : row_sum)
    for (int i = 0; i < n; ++i) {
      q_row[i] = w * weights[i] * FastExp(f_row[i] - shift);
      row_sum += q_row[i];
    }
    total += row_sum;
  }
  return total;
}

}  // namespace wsd

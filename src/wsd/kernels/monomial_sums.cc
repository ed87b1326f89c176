#include "wsd/kernels/monomial_sums.h"

namespace wsd {

void AccumulateMonomialSums(const double* x, const double* y, const double* z, int count, int dim, int order,
                            const std::array<int, 3>* exponents, int size, int stride, double* powers, double* sums,
                            double* squares) {
  const double* coordinate[3] = {x, y, z};
  for (int axis = 0; axis < dim; ++axis) {
    double* base = powers + axis * (order + 1) * stride;
    for (int s = 0; s < count; ++s) base[s] = 1.0;
    for (int e = 1; e <= order; ++e) {
      double* current = base + e * stride;
      const double* previous = current - stride;
      for (int s = 0; s < count; ++s) current[s] = previous[s] * coordinate[axis][s];
    }
  }
  const double* ones = powers;  // x^0: also stands in for the powers of a missing axis
  for (int index = 0; index < size; ++index) {
    const std::array<int, 3>& k = exponents[index];
    const double* px = powers + (0 * (order + 1) + k[0]) * stride;
    const double* py = powers + (1 * (order + 1) + k[1]) * stride;
    const double* pz = dim == 3 ? powers + (2 * (order + 1) + k[2]) * stride : ones;
    double sum = 0.0, square = 0.0;
#pragma omp simd reduction(+ : sum, square)
    for (int s = 0; s < count; ++s) {
      const double value = px[s] * py[s] * pz[s];
      sum += value;
      square += value * value;
    }
    sums[index] += sum;
    squares[index] += square;
  }
}

}  // namespace wsd

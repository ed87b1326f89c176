#include "wsd/kernels/monomial_sums.h"

namespace wsd {

void AccumulateMonomialSums(const double* x, const double* y, const double* z, const double* weights, int count,
                            int dim, int order, const std::array<int, 3>* exponents, int size, int stride,
                            double* powers, double* sums, double* squares, double* cross) {
  // powers[(axis (order + 1) + e) stride + s] = w_s^[axis = 0] coordinate_axis(x_s)^e; a missing
  // axis keeps its row e = 0 of ones.
  const double* coordinate[3] = {x, y, z};
  for (int axis = 0; axis < 3; ++axis) {
    double* base = powers + axis * (order + 1) * stride;
    for (int s = 0; s < count; ++s) base[s] = axis == 0 && weights != nullptr ? weights[s] : 1.0;
    if (axis >= dim) continue;
    for (int e = 1; e <= order; ++e) {
      double* current = base + e * stride;
      const double* previous = current - stride;
      for (int s = 0; s < count; ++s) current[s] = previous[s] * coordinate[axis][s];
    }
  }
  for (int index = 0; index < size; ++index) {
    const std::array<int, 3>& k = exponents[index];
    const double* px = powers + (0 * (order + 1) + k[0]) * stride;
    const double* py = powers + (1 * (order + 1) + k[1]) * stride;
    const double* pz = powers + (2 * (order + 1) + (dim == 3 ? k[2] : 0)) * stride;
    double sum = 0.0, square = 0.0;
    if (squares == nullptr) {
#pragma omp simd reduction(+ : sum)
      for (int s = 0; s < count; ++s) sum += px[s] * py[s] * pz[s];
    } else if (cross != nullptr) {
      double weighted = 0.0;
#pragma omp simd reduction(+ : sum, square, weighted)
      for (int s = 0; s < count; ++s) {
        const double value = px[s] * py[s] * pz[s];
        sum += value;
        square += value * value;
        weighted += value * weights[s];
      }
      squares[index] += square;
      cross[index] += weighted;
    } else {
#pragma omp simd reduction(+ : sum, square)
      for (int s = 0; s < count; ++s) {
        const double value = px[s] * py[s] * pz[s];
        sum += value;
        square += value * value;
      }
      squares[index] += square;
    }
    sums[index] += sum;
  }
}

}  // namespace wsd

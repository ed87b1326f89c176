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
  // Four monomials per pass over the points: one accumulator per monomial and sum, so each sum is
  // reduced as it is alone while the four hide each other's add latency. With GCC 12 the sums are
  // the one-monomial loop's to the bit (compared on every variant, natively and portably); clang
  // vectorises the wider loop in another order.
  auto row = [&](int index, int axis) {
    const int e = axis < dim ? exponents[index][axis] : 0;
    return powers + (axis * (order + 1) + e) * stride;
  };
  int index = 0;
  for (; index + 4 <= size; index += 4) {
    const double *x0 = row(index, 0), *y0 = row(index, 1), *z0 = row(index, 2);
    const double *x1 = row(index + 1, 0), *y1 = row(index + 1, 1), *z1 = row(index + 1, 2);
    const double *x2 = row(index + 2, 0), *y2 = row(index + 2, 1), *z2 = row(index + 2, 2);
    const double *x3 = row(index + 3, 0), *y3 = row(index + 3, 1), *z3 = row(index + 3, 2);
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, q0 = 0.0, q1 = 0.0, q2 = 0.0, q3 = 0.0;
    double c0 = 0.0, c1 = 0.0, c2 = 0.0, c3 = 0.0;
    if (squares == nullptr) {
#pragma omp simd reduction(+ : s0, s1, s2, s3)
      for (int s = 0; s < count; ++s) {
        s0 += x0[s] * y0[s] * z0[s];
        s1 += x1[s] * y1[s] * z1[s];
        s2 += x2[s] * y2[s] * z2[s];
        s3 += x3[s] * y3[s] * z3[s];
      }
    } else if (cross != nullptr) {
#pragma omp simd reduction(+ : s0, s1, s2, s3, q0, q1, q2, q3, c0, c1, c2, c3)
      for (int s = 0; s < count; ++s) {
        const double v0 = x0[s] * y0[s] * z0[s], v1 = x1[s] * y1[s] * z1[s];
        const double v2 = x2[s] * y2[s] * z2[s], v3 = x3[s] * y3[s] * z3[s];
        s0 += v0;
        s1 += v1;
        s2 += v2;
        s3 += v3;
        q0 += v0 * v0;
        q1 += v1 * v1;
        q2 += v2 * v2;
        q3 += v3 * v3;
        c0 += v0 * weights[s];
        c1 += v1 * weights[s];
        c2 += v2 * weights[s];
        c3 += v3 * weights[s];
      }
    } else {
#pragma omp simd reduction(+ : s0, s1, s2, s3, q0, q1, q2, q3)
      for (int s = 0; s < count; ++s) {
        const double v0 = x0[s] * y0[s] * z0[s], v1 = x1[s] * y1[s] * z1[s];
        const double v2 = x2[s] * y2[s] * z2[s], v3 = x3[s] * y3[s] * z3[s];
        s0 += v0;
        s1 += v1;
        s2 += v2;
        s3 += v3;
        q0 += v0 * v0;
        q1 += v1 * v1;
        q2 += v2 * v2;
        q3 += v3 * v3;
      }
    }
    const double sum[4] = {s0, s1, s2, s3}, square[4] = {q0, q1, q2, q3}, weighted[4] = {c0, c1, c2, c3};
    for (int q = 0; q < 4; ++q) {
      sums[index + q] += sum[q];
      if (squares != nullptr) squares[index + q] += square[q];
      if (cross != nullptr) cross[index + q] += weighted[q];
    }
  }
  for (; index < size; ++index) {
    const double *px = row(index, 0), *py = row(index, 1), *pz = row(index, 2);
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

// The accumulation loop of Monte Carlo moments (moments/monte_carlo_backend.h): for one batch of
// points, the sums of every monomial x^k = x^kx y^ky z^kz and of its square,
//   sums[m] += Σ_s x_s^k(m),   squares[m] += Σ_s (x_s^k(m))²,
// vectorised over the points. A native kernel (docs/architecture.md, "Build"): no Eigen.
#pragma once

#include <array>

namespace wsd {

// Points x[s], y[s], z[s] for s < count (z is read only when dim == 3); `size` monomials with
// exponents[m] (each entry <= order). powers: scratch of 3 (order + 1) stride doubles, stride >=
// count, laid out powers[(axis (order + 1) + e) stride + s].
void AccumulateMonomialSums(const double* x, const double* y, const double* z, int count, int dim, int order,
                            const std::array<int, 3>* exponents, int size, int stride, double* powers, double* sums,
                            double* squares);

}  // namespace wsd

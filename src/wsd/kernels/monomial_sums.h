// The monomial sums of sample and quadrature moments (the Monte Carlo and cut-joint back ends of
// moments/): for points x_s = (x_s, y_s, z_s) with weights w_s, and every monomial
// x^k = x^kx y^ky z^kz of a list,
//   sums[m] += Σ_s w_s x_s^k(m),   squares[m] += Σ_s (w_s x_s^k(m))²,   cross[m] += Σ_s w_s² x_s^k(m)
// (the last for the standard error of a weighted mean, Σ w x^k / Σ w), vectorised over the points. A native kernel
// (docs/architecture.md, "Build"): no Eigen.
#pragma once

#include <array>

namespace wsd {

// Points x[s], y[s], z[s] for s < count (z is read only when dim == 3); weights: w_s, or null for
// w_s = 1; squares, cross: null to skip them (cross needs weights and squares). `size` monomials with exponents[m]
// (each entry <= order). powers: scratch of 3 (order + 1) stride doubles, stride >= count.
void AccumulateMonomialSums(const double* x, const double* y, const double* z, const double* weights, int count,
                            int dim, int order, const std::array<int, 3>* exponents, int size, int stride,
                            double* powers, double* sums, double* squares, double* cross = nullptr);

}  // namespace wsd

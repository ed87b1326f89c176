// The log-density of an exponential-polynomial (maximum-entropy) density in r = 2 or 3 dimensions
// (docs/mathematics.md, "Maximum-entropy density"; docs/formats.md, "Max-entropy density"):
//     z = T (x − center),   log p(x) = Σ_{|k| <= D} c_k z^k − log_normalizer   inside the support box,
//     log p(x) = −∞ outside it (and at a point with a coordinate that is not finite),
// evaluated by nested Horner schemes, vectorised over blocks of points. A native kernel
// (docs/architecture.md, "Build"): plain arrays, no Eigen.
#pragma once

namespace wsd {

// The number of coefficients of a polynomial of total degree <= order in dim variables.
constexpr int PolynomialTermCount(int dim, int order) {
  return dim == 2 ? (order + 1) * (order + 2) / 2 : (order + 1) * (order + 2) * (order + 3) / 6;
}

// The Horner order of the coefficients: exponent k visited by k_0 = D … 0, then k_1 = D − k_0 … 0,
// then (dim 3) k_2 = D − k_0 − k_1 … 0. HornerExponent(dim, order, j, k) writes the j-th exponent.
void HornerExponent(int dim, int order, int position, int* exponent);

struct PolynomialDensityView {
  int dim = 0;
  int order = 0;
  const double* horner = nullptr;  // PolynomialTermCount(dim, order) coefficients in Horner order
  // dim partial derivatives ∂/∂z_a, each PolynomialTermCount(dim, order − 1) coefficients in Horner
  // order (order >= 1); needed only for gradients.
  const double* const* derivative_horner = nullptr;
  const double* center = nullptr;     // dim values
  const double* transform = nullptr;  // dim × dim, row-major
  const double* lower = nullptr;      // the support box in x
  const double* upper = nullptr;
  double log_normalizer = 0.0;
};

// log p for `count` points, coordinate a of point n at columns[a][n], into out[n]; with gradient !=
// null also ∂ log p / ∂x_a into gradient[a][n] (0 outside the support).
void PolynomialLogDensities(const PolynomialDensityView& density, const double* const* columns, long long count,
                            double* out, double* const* gradient);

// log p at one point (dim values): the arithmetic of PolynomialLogDensities, to the bit.
double PolynomialLogDensityAt(const PolynomialDensityView& density, const double* point);

// Σ c_k z^k at one point z (dim values), coefficients in Horner order.
double PolynomialAt(int dim, int order, const double* horner, const double* z);

// An upper bound of Σ c_k z^k over the box lo <= z <= hi (interval arithmetic on the Horner scheme).
double PolynomialUpperBound(int dim, int order, const double* horner, const double* lo, const double* hi);

}  // namespace wsd

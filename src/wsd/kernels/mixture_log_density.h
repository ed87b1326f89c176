// The log-density kernel of a Gaussian mixture in r = 1, 2 or 3 dimensions (gmm/gaussian_mixture.h):
//     ℓ_i(x) = c_i − ½ ‖L_i⁻¹ (x − μ_i)‖²,   log p(x) = m + log Σ_i e^{ℓ_i − m},   m = max_i ℓ_i,
// and the responsibilities γ_i(x) = e^{ℓ_i − log p(x)}. A native kernel (docs/architecture.md,
// "Build"): the mixture arrives as plain coefficient rows, no Eigen.
#pragma once

namespace wsd {

// Coefficient-major rows of a mixture of `size` components: row j (size values, one per
// component) is coefficient j — the r mean coordinates, the lower triangle of L⁻¹ row by row
// (r(r+1)/2 rows), then c_i; MixtureRowCount(r) rows in all.
constexpr int MixtureRowCount(int dim) { return dim + dim * (dim + 1) / 2 + 1; }
struct MixtureRows {
  int dim = 0;
  int size = 0;
  const double* row[MixtureRowCount(3)] = {};
};

// log p at one point (dim values), vectorised over the components; no allocation up to 512 of them.
double MixtureLogDensityAt(const MixtureRows& mixture, const double* point);

// log p for `count` points, coordinate a of point n at columns[a][n] (a < dim), into out[n];
// with gamma != null also γ_i into gamma[i * gamma_stride + n]. Vectorised over blocks of points.
void MixtureLogDensities(const MixtureRows& mixture, const double* const* columns, long long count, double* out,
                         double* gamma, long long gamma_stride);

}  // namespace wsd

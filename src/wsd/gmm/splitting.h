// Splitting a Gaussian into 2r children that keep its mean and covariance exactly (docs/mathematics.md, "Gaussian
// mixtures from moments").
//
// For a component (w, μ, Σ) with Cholesky factor S (S Sᵀ = Σ) the sigma points are
// χ_j^± = μ ± √r S e_j, j = 1 … r. Each child has mean μ + β(χ − μ) = μ ± β√r S e_j, covariance
// (1 − β²) Σ and weight w / (2r), 0 < β < 1. Mean: the ± pairs cancel. Covariance: within
// (1 − β²) Σ plus between Σ_j 2 · (1/2r) · β² r S e_j e_jᵀ Sᵀ = β² Σ, total Σ.
// Splitting every component of a mixture s times from one Gaussian gives (2r)^s components.
#pragma once

#include <string>

#include "wsd/gmm/gaussian_mixture.h"

namespace wsd {

// β outside (0, 1) is an InputError naming `source` and `key` (e.g. "command line", "--beta").
void ValidateSplitBeta(double beta, const std::string& source, const std::string& key);

GaussianMixture SplitMixture(const GaussianMixture& mixture, double beta);

}  // namespace wsd

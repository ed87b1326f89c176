// `batch`: the prior batch mixture (a baseline of docs/mathematics.md, "Gaussian mixtures from moments"). Each joint
// range [lo_i, hi_i] is cut into b equal batches; for every combination (j_1, …, j_n) of batches, one Gaussian with the
// exact mean and covariance (recursion §1.1, D = 2) of the end-effector point when joint i is
// uniform on its batch j_i, and weight b^{−n}. Since the joints are independent and uniform, the
// mixture of the b^n conditional laws is the workspace law itself; only the Gaussian shape of
// each is an approximation. b^n components (Fig. 1 of the paper).
#pragma once

#include <string>

#include "wsd/gmm/gaussian_mixture.h"
#include "wsd/kinematics/chain.h"

namespace wsd {

inline constexpr long long kMaxBatchComponents = 100000;

// b < 1 or b^n > kMaxBatchComponents is an InputError naming source and key.
void ValidateBatches(const Chain& chain, long long batches, const std::string& source, const std::string& key);

GaussianMixture BatchMixture(const Chain& chain, int batches);

}  // namespace wsd

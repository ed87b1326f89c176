// The orthonormal tensor Legendre basis of the maximum-entropy density (docs/mathematics.md,
// "Maximum-entropy density") on the standardised box z ∈ [−1, 1]^r, r = 2 or 3:
//     P̂_n(t) = √(2n + 1) P_n(t),   ½ ∫_{−1}^{1} P̂_m P̂_n dt = δ_mn,   φ_k(z) = Π_a P̂_{k_a}(z_a),
// one function per multi-index |k| <= D, indexed as MonomialBasis(r, D) indexes monomials (φ_0 = 1).
// The maps between the basis and monomials are exact linear maps:
//     basis moments  E[φ_k] = Σ_{j <= k} Π_a ℓ_{k_a j_a} E[z^j]        (P̂_n(t) = Σ_j ℓ_{nj} t^j)
//     monomials      Σ_k λ_k φ_k(z) = Σ_j c_j z^j,   c_j = Σ_{k >= j} λ_k Π_a ℓ_{k_a j_a}
// and the products of two basis functions are sums of basis functions of degree <= |k| + |k'|:
//     P̂_m P̂_n = Σ_{l = |m − n|, step 2}^{m + n} γ_{mnl} P̂_l,   γ_{mnl} = ½ ∫ P̂_m P̂_n P̂_l dt,
// so E[φ_k φ_k'] = Σ_l Π_a γ_{k_a k'_a l_a} E[φ_l] — the Hessian of the dual from moments of degree 2D.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "wsd/core/monomials.h"

namespace wsd {

class LegendreBasis {
 public:
  LegendreBasis(int dim, int order);  // dim 2 or 3, 1 <= order <= kMaxMomentOrder

  int dim() const { return functions_.dim(); }
  int order() const { return functions_.order(); }
  int size() const { return functions_.size(); }
  const MonomialBasis& functions() const { return functions_; }

  // ℓ_{nj}: the coefficient of t^j in P̂_n(t), n <= 2·order.
  double Coefficient(int n, int j) const { return coefficients_[n * (2 * order() + 1) + j]; }
  // γ_{mnl} for m, n <= order, l <= 2·order.
  double Product(int m, int n, int l) const;

  // E[φ_k] for every |k| <= order from the raw moments of z (order >= this basis' order).
  Eigen::VectorXd BasisMoments(const Eigen::VectorXd& raw_moments, const MonomialBasis& raw_basis) const;
  // The monomial coefficients c_j (indexed by functions()) of Σ_k λ_k φ_k.
  Eigen::VectorXd ToMonomials(const Eigen::VectorXd& lambda) const;

  // P̂_0 … P̂_degree at `nodes`, row-major: table[d · nodes.size() + i] (the layout of kernels/tensor_grid.h).
  static std::vector<double> Table(int degree, const std::vector<double>& nodes);

 private:
  MonomialBasis functions_;
  std::vector<double> coefficients_;  // (2D + 1) × (2D + 1)
  std::vector<double> products_;      // (D + 1) × (D + 1) × (2D + 1)
};

}  // namespace wsd

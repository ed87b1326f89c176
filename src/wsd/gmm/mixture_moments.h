// Raw moments of Gaussians and Gaussian mixtures in closed form, to any order (docs/mathematics.md, "Gaussian mixtures
// from moments").
//
// For x ~ N(μ, Σ) the raw moments E[x^k] obey, for every axis i,
//     E[x^{k+e_i}] = μ_i E[x^k] + Σ_j Σ_ij k_j E[x^{k−e_j}],
// (Stein's identity E[(x − μ) g(x)] = Σ E[∇g]), starting from E[x^0] = 1. A mixture's moments are
// the weighted sum of its components'. The recursion is a fixed plan per monomial basis, and the
// evaluation is templated on the scalar so that the moment-fit residual (moment_residual.h) runs it
// on autodiff Jets as well as on doubles.
#pragma once

#include <vector>

#include "wsd/core/monomials.h"
#include "wsd/gmm/gaussian_mixture.h"
#include "wsd/moments/moment_set.h"

namespace wsd {

// Each monomial k (|k| >= 1) is built from k = k' + e_axis, k' its parent:
//   m[k] = μ_axis m[k'] + Σ_j Σ_axis,j k'_j m[k' − e_j]   (terms with k'_j = 0 are dropped).
class GaussianMomentPlan {
 public:
  explicit GaussianMomentPlan(const MonomialBasis& basis);

  const MonomialBasis& basis() const { return basis_; }

  // out[index] = E[x^k] for every monomial of the basis; mean has r entries, covariance r × r
  // row-major. T is double or an autodiff scalar.
  template <typename T>
  void Evaluate(const T* mean, const T* covariance, T* out) const {
    const int r = basis_.dim();
    out[0] = T(1.0);
    for (const Step& step : steps_) {
      T value = mean[step.axis] * out[step.parent];
      for (const Term& term : step.terms)
        value += T(term.coefficient) * covariance[step.axis * r + term.axis] * out[term.source];
      out[step.index] = value;
    }
  }

 private:
  struct Term {
    int axis;
    double coefficient;  // k'_j
    int source;          // index of k' − e_j
  };
  struct Step {
    int index, parent, axis;
    std::vector<Term> terms;
  };
  MonomialBasis basis_;
  std::vector<Step> steps_;
};

// E[x^k] of one Gaussian for every |k| <= order.
MomentSet GaussianMoments(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance, int order);
// Σ_i w_i E_i[x^k] for every |k| <= order.
MomentSet MixtureMoments(const GaussianMixture& mixture, int order);

}  // namespace wsd

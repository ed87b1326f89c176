// The moment-fit residual of AGM-HOM (docs/mathematics.md, "Gaussian mixtures from moments"), one definition templated
// on the scalar: the Ceres fitter and the NLopt fitter both take the value and the Jacobian from Linearize, which
// differentiates the same template (per component with autodiff Jets, through the softmax by hand).
//
// Parameters of a K-component mixture in r dimensions, P = 1 + r + r(r+1)/2 per component, block c:
//     [a_c, μ_c (r values), ℓ_c (lower triangle of L_c row by row, diagonal entries stored as log L_jj)]
// with weights w_c = e^{a_c} / Σ_j e^{a_j} (softmax: on the simplex by construction) and
// Σ_c = L_c L_cᵀ (positive definite by construction), r <= 3. Residuals, one per monomial 1 <= |k| <= D:
//     ρ_k = √ω_{|k|} (Σ_c w_c E_c[x^k] − m_k),   objective  F = Σ_k ρ_k².
// Default order weights ω_d = 1 / (2d − 1)!!: a standard normal's degree-d moments are of size
// √E[z^{2d}] ~ √((2d − 1)!!), so every order counts about equally in standardised coordinates.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "wsd/gmm/gaussian_mixture.h"
#include "wsd/gmm/mixture_moments.h"
#include "wsd/moments/moment_set.h"

namespace wsd {

// ω_d = 1 / (2d − 1)!! for d = 1 … order (element d − 1).
std::vector<double> DefaultOrderWeights(int order);

class MomentResidual {
 public:
  // `target` holds the moments to match (in the fit's coordinates); order_weights has one entry
  // per order 1 … target.order(), each > 0.
  MomentResidual(const MomentSet& target, int components, std::vector<double> order_weights);

  int dim() const { return dim_; }
  int components() const { return components_; }
  int block_size() const { return 1 + dim_ + dim_ * (dim_ + 1) / 2; }
  int parameter_count() const { return components_ * block_size(); }
  int residual_count() const { return plan_.basis().size() - 1; }

  // Number of shape parameters per component, q = r + r(r+1)/2: the block without its logit.
  int shape_size() const { return block_size() - 1; }

  // E_c[x^k] for every monomial of the basis (element 0 is E[1] = 1) of the component with shape
  // parameters `shape` = [μ_c, ℓ_c]: Σ_c = L_c L_cᵀ, then the recursion of mixture_moments.h.
  // T is double or an autodiff scalar. This and the softmax in Evaluate are the whole residual.
  template <typename T>
  void ComponentMoments(const T* shape, T* out) const {
    using std::exp;
    const int r = dim_;
    T factor[9], covariance[9];
    for (int i = 0; i < r; ++i) {
      for (int j = 0; j < r; ++j) factor[i * r + j] = T(0.0);
    }
    int next = r;
    for (int i = 0; i < r; ++i) {
      for (int j = 0; j <= i; ++j, ++next) factor[i * r + j] = i == j ? exp(shape[next]) : shape[next];
    }
    for (int i = 0; i < r; ++i) {
      for (int j = 0; j <= i; ++j) {
        T sum(0.0);
        for (int l = 0; l <= j; ++l) sum += factor[i * r + l] * factor[j * r + l];
        covariance[i * r + j] = covariance[j * r + i] = sum;
      }
    }
    plan_.Evaluate(shape, covariance, out);
  }

  // ρ at `params` (parameter_count values) into `residuals` (residual_count values).
  template <typename T>
  void Evaluate(const T* params, T* residuals) const {
    const int m = plan_.basis().size();
    std::vector<T> mixture(m, T(0.0)), component(m), weights(components_);
    SoftmaxWeights(params, weights.data());
    for (int c = 0; c < components_; ++c) {
      ComponentMoments(params + c * block_size() + 1, component.data());
      for (int k = 1; k < m; ++k) mixture[k] += weights[c] * component[k];
    }
    for (int k = 1; k < m; ++k) residuals[k - 1] = T(scales_[k]) * (mixture[k] - T(target_[k]));
  }

  // w_c = e^{a_c − a_max} / Σ_j e^{a_j − a_max}: the softmax of the logits, shifted by the largest
  // so that no exponential overflows (the shift cancels, also in the derivatives).
  template <typename T>
  void SoftmaxWeights(const T* params, T* weights) const {
    using std::exp;
    int top = 0;
    for (int c = 1; c < components_; ++c) {
      if (params[c * block_size()] > params[top * block_size()]) top = c;
    }
    const T shift = params[top * block_size()];
    T normaliser(0.0);
    for (int c = 0; c < components_; ++c) normaliser += (weights[c] = exp(params[c * block_size()] - shift));
    for (int c = 0; c < components_; ++c) weights[c] /= normaliser;
  }

  // F at `params`.
  double Objective(const double* params) const;
  // Residuals (residual_count) and, when `jacobian` is not null, ∂ρ/∂θ row-major
  // (residual_count × parameter_count). Component c's moments depend on its own shape only, so the
  // Jacobian is built one component at a time: forward-mode autodiff of ComponentMoments (q lanes)
  // gives ∂E_c/∂(μ_c, ℓ_c), and the softmax ∂w_c/∂a_j = w_c (δ_cj − w_j) gives the logit columns:
  //     ∂ρ_k/∂a_c = √ω_{|k|} w_c (E_c[x^k] − M_k),   ∂ρ_k/∂(μ_c, ℓ_c) = √ω_{|k|} w_c ∂E_c[x^k]/∂(μ_c, ℓ_c),
  // M_k = Σ_j w_j E_j[x^k]. Cost ∝ K (one q-lane pass per component), not K² as for the whole vector.
  void Linearize(const double* params, double* residuals, double* jacobian) const;

  // The parameter vector of a mixture of this dimension and size, and back.
  Eigen::VectorXd Encode(const GaussianMixture& mixture) const;
  // Positions, within one block, of the log L_jj entries (j = 0 … r − 1).
  std::vector<int> LogDiagonalOffsets() const {
    std::vector<int> offsets;
    for (int i = 0; i < dim_; ++i) offsets.push_back(1 + dim_ + i * (i + 1) / 2 + i);
    return offsets;
  }
  GaussianMixture Decode(const double* params) const;

 private:
  int dim_, components_;
  GaussianMomentPlan plan_;
  Eigen::VectorXd target_;
  std::vector<double> scales_;  // √ω_{|k|} per monomial
};

}  // namespace wsd

#include "wsd/gmm/moment_residual.h"

#include <ceres/jet.h>

#include <Eigen/Cholesky>

#include "wsd/core/errors.h"

namespace wsd {
namespace {

constexpr int kMaxShape = 9;  // shape parameters of a 3-D component: 3 mean + 6 factor entries
using ShapeJet = ceres::Jet<double, kMaxShape>;

}  // namespace

std::vector<double> DefaultOrderWeights(int order) {
  std::vector<double> weights;
  double double_factorial = 1.0;
  for (int d = 1; d <= order; ++d) {
    double_factorial *= 2 * d - 1;
    weights.push_back(1.0 / double_factorial);
  }
  return weights;
}

MomentResidual::MomentResidual(const MomentSet& target, int components, std::vector<double> order_weights)
    : dim_(target.dim()), components_(components), plan_(target.basis()), target_(target.values()) {
  WSD_CHECK(components >= 1, "at least one component");
  WSD_CHECK(dim_ >= 1 && dim_ <= 3, "mixtures have 1, 2 or 3 dimensions");
  WSD_CHECK(static_cast<int>(order_weights.size()) == target.order(), "one order weight per order");
  for (int k = 0; k < target.size(); ++k) {
    const int degree = Degree(target.basis().exponent(k));
    scales_.push_back(degree == 0 ? 0.0 : std::sqrt(order_weights[degree - 1]));
  }
}

double MomentResidual::Objective(const double* params) const {
  Eigen::VectorXd residuals(residual_count());
  Evaluate(params, residuals.data());
  return residuals.squaredNorm();
}

void MomentResidual::Linearize(const double* params, double* residuals, double* jacobian) const {
  if (jacobian == nullptr) {
    Evaluate(params, residuals);
    return;
  }
  const int m = plan_.basis().size(), n = parameter_count(), q = shape_size(), p = block_size();
  // Per component: moments and their derivatives in lanes 0 … q − 1, and the weight.
  std::vector<ShapeJet> shape(q), moments(static_cast<size_t>(components_) * m);
  std::vector<double> weights(components_);
  SoftmaxWeights(params, weights.data());
  std::vector<double> mixture(m, 0.0);
  for (int c = 0; c < components_; ++c) {
    const double* block = params + c * p;
    for (int j = 0; j < q; ++j) shape[j] = ShapeJet(block[1 + j], j);
    ShapeJet* out = &moments[static_cast<size_t>(c) * m];
    ComponentMoments(shape.data(), out);
    for (int k = 1; k < m; ++k) mixture[k] += weights[c] * out[k].a;
  }
  for (int k = 1; k < m; ++k) {
    residuals[k - 1] = scales_[k] * (mixture[k] - target_[k]);
    double* row = jacobian + static_cast<size_t>(k - 1) * n;
    for (int c = 0; c < components_; ++c) {
      const ShapeJet& moment = moments[static_cast<size_t>(c) * m + k];
      const double scale = scales_[k] * weights[c];
      row[c * p] = scale * (moment.a - mixture[k]);
      for (int j = 0; j < q; ++j) row[c * p + 1 + j] = scale * moment.v[j];
    }
  }
}

Eigen::VectorXd MomentResidual::Encode(const GaussianMixture& mixture) const {
  WSD_CHECK(mixture.dim() == dim_ && mixture.size() == components_, "mixture shape matches the residual");
  Eigen::VectorXd params(parameter_count());
  for (int c = 0; c < components_; ++c) {
    const GaussianComponent& component = mixture.component(c);
    double* block = params.data() + c * block_size();
    block[0] = std::log(std::max(component.weight, 1e-300));
    for (int i = 0; i < dim_; ++i) block[1 + i] = component.mean[i];
    const Eigen::MatrixXd factor = Eigen::LLT<Eigen::MatrixXd>(component.covariance).matrixL();
    int next = 1 + dim_;
    for (int i = 0; i < dim_; ++i) {
      for (int j = 0; j <= i; ++j, ++next) block[next] = i == j ? std::log(factor(i, i)) : factor(i, j);
    }
  }
  return params;
}

GaussianMixture MomentResidual::Decode(const double* params) const {
  std::vector<double> weights(components_);
  SoftmaxWeights(params, weights.data());
  std::vector<GaussianComponent> components;
  for (int c = 0; c < components_; ++c) {
    const double* block = params + c * block_size();
    GaussianComponent component{weights[c], Eigen::VectorXd(dim_), Eigen::MatrixXd(dim_, dim_)};
    Eigen::MatrixXd factor = Eigen::MatrixXd::Zero(dim_, dim_);
    for (int i = 0; i < dim_; ++i) component.mean[i] = block[1 + i];
    int next = 1 + dim_;
    for (int i = 0; i < dim_; ++i) {
      for (int j = 0; j <= i; ++j, ++next) factor(i, j) = i == j ? std::exp(block[next]) : block[next];
    }
    component.covariance = factor * factor.transpose();
    components.push_back(std::move(component));
  }
  return GaussianMixture(std::move(components), "fitted mixture");
}

}  // namespace wsd

#include "wsd/gmm/moment_residual.h"

#include <Eigen/Cholesky>
#include <ceres/dynamic_autodiff_cost_function.h>

#include "wsd/core/errors.h"

namespace wsd {
namespace {

constexpr int kStride = 10;  // derivative lanes per autodiff pass (one 3-D component block)

// The adapter from Ceres' calling convention to the residual template.
struct ResidualFunctor {
  const MomentResidual* residual;
  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    residual->Evaluate(parameters[0], residuals);
    return true;
  }
};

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
  ceres::DynamicAutoDiffCostFunction<ResidualFunctor, kStride> cost(new ResidualFunctor{this});
  cost.AddParameterBlock(parameter_count());
  cost.SetNumResiduals(residual_count());
  const double* parameter_blocks[] = {params};
  double* jacobians[] = {jacobian};
  cost.Evaluate(parameter_blocks, residuals, jacobians);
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
  double normaliser = 0.0;
  for (int c = 0; c < components_; ++c) normaliser += std::exp(params[c * block_size()]);
  std::vector<GaussianComponent> components;
  for (int c = 0; c < components_; ++c) {
    const double* block = params + c * block_size();
    GaussianComponent component{std::exp(block[0]) / normaliser, Eigen::VectorXd(dim_), Eigen::MatrixXd(dim_, dim_)};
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

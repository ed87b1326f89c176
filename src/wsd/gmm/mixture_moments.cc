#include "wsd/gmm/mixture_moments.h"

namespace wsd {

GaussianMomentPlan::GaussianMomentPlan(const MonomialBasis& basis) : basis_(basis) {
  for (int index = 1; index < basis.size(); ++index) {
    const Exponent& k = basis.exponent(index);
    int axis = 0;
    while (k[axis] == 0) ++axis;
    Exponent parent = k;
    --parent[axis];
    Step step{index, basis.Index(parent), axis, {}};
    for (int j = 0; j < basis.dim(); ++j) {
      if (parent[j] == 0) continue;
      Exponent source = parent;
      --source[j];
      step.terms.push_back({j, static_cast<double>(parent[j]), basis.Index(source)});
    }
    steps_.push_back(std::move(step));
  }
}

MomentSet GaussianMoments(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance, int order) {
  MomentSet moments(static_cast<int>(mean.size()), order);
  const GaussianMomentPlan plan(moments.basis());
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major = covariance;
  plan.Evaluate(mean.data(), row_major.data(), moments.values().data());
  return moments;
}

MomentSet MixtureMoments(const GaussianMixture& mixture, int order) {
  MomentSet moments(mixture.dim(), order);
  const GaussianMomentPlan plan(moments.basis());
  moments.values().setZero();
  Eigen::VectorXd component(moments.size());
  for (const GaussianComponent& c : mixture.components()) {
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major = c.covariance;
    plan.Evaluate(c.mean.data(), row_major.data(), component.data());
    moments.values() += c.weight * component;
  }
  return moments;
}

}  // namespace wsd

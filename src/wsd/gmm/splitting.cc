#include "wsd/gmm/splitting.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "wsd/core/errors.h"

namespace wsd {

void ValidateSplitBeta(double beta, const std::string& source, const std::string& key) {
  if (!(beta > 0.0 && beta < 1.0))
    throw InputError(source, key, ToText(beta), "the split factor beta must lie in (0, 1)");
}

GaussianMixture SplitMixture(const GaussianMixture& mixture, double beta) {
  WSD_CHECK(beta > 0.0 && beta < 1.0, "beta in (0, 1)");
  const int r = mixture.dim();
  std::vector<GaussianComponent> children;
  for (const GaussianComponent& c : mixture.components()) {
    const Eigen::MatrixXd factor = Eigen::LLT<Eigen::MatrixXd>(c.covariance).matrixL();
    const Eigen::MatrixXd covariance = (1.0 - beta * beta) * c.covariance;
    for (int j = 0; j < r; ++j) {
      const Eigen::VectorXd step = beta * std::sqrt(static_cast<double>(r)) * factor.col(j);
      for (double sign : {1.0, -1.0}) children.push_back({c.weight / (2 * r), c.mean + sign * step, covariance});
    }
  }
  return GaussianMixture(std::move(children));
}

}  // namespace wsd

// scalar_field.h against the mixture density from its definition,
//     p(x) = Σ_i w_i (2π)^{-3/2} |Σ_i|^{-1/2} exp(−½ (x − μ_i)ᵀ Σ_i⁻¹ (x − μ_i)),
// evaluated directly in long double (inverse and determinant by LU, no Cholesky factor, no
// log-sum-exp), and MaximiseLogField against the closed-form maximum of one Gaussian.
#include "wsd/planning/scalar_field.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "wsd/core/rng.h"

namespace wsd {
namespace {

Eigen::Matrix3d RandomCovariance(Xoshiro256* random) {
  Eigen::Matrix3d a;
  for (int i = 0; i < 9; ++i) a.data()[i] = random->Uniform() - 0.5;
  return 0.05 * a * a.transpose() + 0.01 * Eigen::Matrix3d::Identity();
}

long double DirectLogDensity(const GaussianMixture& mixture, const Eigen::Vector3d& x) {
  long double sum = 0.0L;
  for (const GaussianComponent& c : mixture.components()) {
    const Eigen::Matrix3d covariance = c.covariance;
    const Eigen::Vector3d d = x - Eigen::Vector3d(c.mean);
    const long double quadratic = d.dot(covariance.inverse() * d);
    sum += c.weight * std::exp(-0.5L * quadratic) /
           (std::pow(2.0L * static_cast<long double>(M_PI), 1.5L) *
            std::sqrt(static_cast<long double>(covariance.determinant())));
  }
  return std::log(sum);
}

TEST(ScalarFieldTest, AMixtureFieldIsTheMixtureFromItsDefinition) {
  Xoshiro256 random(23);
  std::vector<GaussianComponent> components;
  for (int i = 0; i < 7; ++i) {
    const Eigen::Vector3d mean(random.Uniform() - 0.5, random.Uniform() - 0.5, random.Uniform());
    components.push_back({0.1 + random.Uniform(), mean, RandomCovariance(&random)});
  }
  double total = 0.0;
  for (const GaussianComponent& c : components) total += c.weight;
  for (GaussianComponent& c : components) c.weight /= total;
  const GaussianMixture mixture(components);
  const WorkspaceDensityField density(std::make_shared<MixtureDensity>(mixture));
  for (int trial = 0; trial < 2000; ++trial) {
    // Near the mass and far out (up to ~40 σ, where a double sum would underflow).
    const double spread = trial % 2 ? 1.0 : 8.0;
    const Eigen::Vector3d x(spread * (random.Uniform() - 0.5), spread * (random.Uniform() - 0.5),
                            spread * (random.Uniform() - 0.5));
    const long double expected = DirectLogDensity(mixture, x);
    ASSERT_TRUE(std::isfinite(static_cast<double>(expected))) << trial;
    EXPECT_NEAR(density.LogValue(x), static_cast<double>(expected),
                1e-11 * (1.0 + std::fabs(static_cast<double>(expected))))
        << trial;
  }
}

TEST(ScalarFieldTest, MaximumOfOneGaussianIsItsPeak) {
  Xoshiro256 random(4);
  const Eigen::Vector3d mean(0.1, -0.2, 0.3);
  const Eigen::Matrix3d covariance = RandomCovariance(&random);
  const auto density = std::make_shared<WorkspaceDensityField>(
      std::make_shared<MixtureDensity>(GaussianMixture({{1.0, mean, covariance}})));
  const double peak = -1.5 * std::log(2.0 * M_PI) - 0.5 * std::log(covariance.determinant());
  const Eigen::VectorXd lo = Eigen::Vector3d(-1.0, -1.0, -1.0), hi = Eigen::Vector3d(1.0, 1.0, 1.0);
  Eigen::VectorXd argmax;
  const double found =
      MaximiseLogField([&](const Eigen::VectorXd& u) { return density->LogValue(u); }, lo, hi, 4000, 9, &argmax);
  EXPECT_LE(found, peak + 1e-12);
  EXPECT_NEAR(found, peak, 1e-6);
  EXPECT_LT((argmax - mean).norm(), 1e-3);
  const NormalisedField normalised(density, found);
  EXPECT_NEAR(normalised.LogNormalised(mean), 0.0, 1e-6);
  EXPECT_LE(normalised.LogNormalised(mean), 0.0);  // clamped: never above the found maximum
  const Eigen::Vector3d away = mean + Eigen::Vector3d(0.3, 0.0, 0.0);
  EXPECT_NEAR(normalised.LogNormalised(away), density->LogValue(away) - found, 1e-15);
}

}  // namespace
}  // namespace wsd

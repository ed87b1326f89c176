#include "wsd/density/accuracy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "wsd/gmm/gaussian_mixture.h"

namespace wsd {
namespace {

GaussianMixture Gaussian2d(double mean_x, double variance) {
  return GaussianMixture({{1.0, Eigen::Vector2d(mean_x, 0.0), variance * Eigen::Matrix2d::Identity()}});
}

TEST(GridDensity, HistogramIntegratesToOneAndMatchesTheSamplingDensity) {
  const GaussianMixture m = Gaussian2d(0.0, 1.0);
  const Eigen::MatrixXd samples = m.Sample(400000, 3);
  const GridDensity grid = GridDensity::FromSamples(samples, 40, 0.5);
  EXPECT_NEAR(grid.density().sum() * grid.cell_volume(), 1.0, 1e-12);
  // At the centre cell the histogram estimates the density to ~2 % (√(count) ≈ 60 per cell there).
  const Eigen::MatrixXd origin = Eigen::MatrixXd::Zero(1, 2);
  EXPECT_NEAR(std::exp(grid.LogDensities(origin)[0]), m.Density(Eigen::Vector2d::Zero()),
              0.03 * m.Density(Eigen::Vector2d::Zero()));
}

TEST(Accuracy, HeldOutLogLikelihoodMatchesTheNegativeEntropy) {
  const GaussianMixture m = Gaussian2d(0.0, 0.5);
  const Eigen::MatrixXd reference = m.Sample(200000, 9);
  // E[log p] = −H = −(1 + log 2π + log det Σ / 2 · 2) / … for r = 2: −(1 + log(2π σ²)).
  const double expected = -(1.0 + std::log(2.0 * M_PI * 0.5));
  const double ll = HeldOutLogLikelihood([&](const Eigen::MatrixXd& x) { return m.LogDensities(x); }, reference);
  EXPECT_NEAR(ll, expected, 5.0 * 1.0 / std::sqrt(200000.0));  // Var[log p] = r/2 = 1
}

TEST(Accuracy, GridMetricsAgreeWithClosedFormsForShiftedGaussians) {
  const GaussianMixture reference_law = Gaussian2d(0.0, 1.0), model = Gaussian2d(0.5, 1.0);
  const Eigen::MatrixXd reference = reference_law.Sample(1000000, 17);
  const DensityAccuracy same =
      MeasureAccuracy([&](const Eigen::MatrixXd& x) { return reference_law.LogDensities(x); }, reference, 30);
  const DensityAccuracy shifted =
      MeasureAccuracy([&](const Eigen::MatrixXd& x) { return model.LogDensities(x); }, reference, 30);
  // Closed forms for N(0, I) vs N(δ e_x, I), δ = 0.5: KL = δ²/2, H² = 1 − exp(−δ²/8), TV = 2Φ(δ/2) − 1.
  EXPECT_NEAR(shifted.kl, 0.125, 0.01);
  EXPECT_NEAR(shifted.hellinger, std::sqrt(1.0 - std::exp(-0.25 / 8.0)), 0.01);
  EXPECT_NEAR(shifted.total_variation, std::erf(0.25 / std::sqrt(2.0)), 0.01);
  // The true law scores near zero (grid and sampling noise only) and better than the shifted one.
  EXPECT_LT(same.kl, 0.01);
  EXPECT_LT(same.hellinger, shifted.hellinger);
  EXPECT_LT(same.ise, shifted.ise);
  EXPECT_GT(same.log_likelihood, shifted.log_likelihood);
}

}  // namespace
}  // namespace wsd

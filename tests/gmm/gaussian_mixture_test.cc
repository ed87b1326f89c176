#include "wsd/gmm/gaussian_mixture.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/core/rng.h"
#include "wsd/gmm/mixture_moments.h"
#include "wsd/gmm/splitting.h"

namespace wsd {
namespace {

GaussianMixture TwoDimensional() {
  Eigen::Matrix2d a, b;
  a << 0.5, 0.2, 0.2, 0.3;
  b << 0.2, -0.05, -0.05, 0.4;
  return GaussianMixture({{0.3, Eigen::Vector2d(-1.0, 0.5), a}, {0.7, Eigen::Vector2d(1.0, -0.2), b}});
}

GaussianMixture ThreeDimensional() {
  Eigen::Matrix3d a, b;
  a << 0.5, 0.1, 0.0, 0.1, 0.3, 0.05, 0.0, 0.05, 0.2;
  b << 0.2, 0.0, -0.05, 0.0, 0.4, 0.1, -0.05, 0.1, 0.3;
  return GaussianMixture({{0.4, Eigen::Vector3d(-0.5, 0.5, 0.2), a}, {0.6, Eigen::Vector3d(0.6, -0.2, -0.3), b}});
}

// Direct formula, no precomputation: Σ w (2π)^{-r/2} |Σ|^{-1/2} exp(−½ dᵀ Σ⁻¹ d).
double DirectDensity(const GaussianMixture& m, const Eigen::VectorXd& x) {
  double p = 0.0;
  for (const GaussianComponent& c : m.components()) {
    const Eigen::VectorXd d = x - c.mean;
    p += c.weight * std::exp(-0.5 * d.dot(c.covariance.inverse() * d)) /
         std::sqrt(std::pow(2.0 * M_PI, m.dim()) * c.covariance.determinant());
  }
  return p;
}

TEST(GaussianMixture, BatchedLogDensityMatchesTheDirectFormula) {
  const GaussianMixture m = ThreeDimensional();
  Eigen::MatrixXd points = m.Sample(20000, 3);  // > one parallel chunk
  points.row(0) << 30.0, -40.0, 25.0;           // far out: log-sum-exp must not underflow
  const Eigen::VectorXd log_density = m.LogDensities(points);
  for (int s = 1; s < points.rows(); s += 97) {
    EXPECT_NEAR(log_density[s], std::log(DirectDensity(m, points.row(s).transpose())), 1e-12);
  }
  EXPECT_TRUE(std::isfinite(log_density[0]));
  EXPECT_LT(log_density[0], -1000.0);
}

// A point whose quadratic form overflows (1e200 from every mean) has p = 0 exactly: log p is -inf
// in the one-point and the batched path alike, never the least finite double.
TEST(GaussianMixture, APointInfinitelyFarOutHasLogDensityMinusInfinity) {
  const GaussianMixture m = ThreeDimensional();
  const Eigen::Vector3d far(1e200, 0.0, 0.0);
  EXPECT_EQ(m.LogDensity(far), -INFINITY);
  EXPECT_EQ(m.LogDensities(far.transpose())[0], -INFINITY);
  EXPECT_EQ(m.Density(far), 0.0);
}

TEST(GaussianMixture, DensityIntegratesToOneOnAGrid) {
  const GaussianMixture m = TwoDimensional();
  const int n = 400;
  const double lo = -6.0, hi = 6.0, h = (hi - lo) / n;
  Eigen::MatrixXd grid(n * n, 2);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) grid.row(i * n + j) << lo + (i + 0.5) * h, lo + (j + 0.5) * h;
  }
  EXPECT_NEAR(m.Densities(grid).sum() * h * h, 1.0, 1e-6);
}

TEST(GaussianMixture, SliceAndMarginalMatchDirectIntegration) {
  const GaussianMixture m = ThreeDimensional();
  const double z0 = 0.1;
  const GaussianMixture::Slice slice = m.SliceAt(2, z0);
  for (const Eigen::Vector2d& xy :
       {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-0.7, 0.9), Eigen::Vector2d(1.1, -0.4)}) {
    EXPECT_NEAR(slice.scale * slice.conditional.Density(xy), DirectDensity(m, Eigen::Vector3d(xy[0], xy[1], z0)),
                1e-12);
  }
  // The marginal over (x, z) against ∫ p dy by the midpoint rule.
  const GaussianMixture marginal = m.Marginal({0, 2});
  const int n = 2000;
  const double lo = -8.0, hi = 8.0, h = (hi - lo) / n;
  for (const Eigen::Vector2d& xz : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.8, -0.5)}) {
    double integral = 0.0;
    for (int j = 0; j < n; ++j) integral += DirectDensity(m, Eigen::Vector3d(xz[0], lo + (j + 0.5) * h, xz[1])) * h;
    EXPECT_NEAR(marginal.Density(xz), integral, 1e-9);
  }
}

TEST(MixtureMoments, MatchMonteCarloSamplesWithinZScoreBounds) {
  const GaussianMixture m = ThreeDimensional();
  const int order = 4;
  const MomentSet exact = MixtureMoments(m, order);
  const long long n = 400000;
  const Eigen::MatrixXd samples = m.Sample(n, 11);
  for (int index = 1; index < exact.size(); ++index) {
    const Exponent& k = exact.basis().exponent(index);
    const Eigen::ArrayXd monomial =
        samples.col(0).array().pow(k[0]) * samples.col(1).array().pow(k[1]) * samples.col(2).array().pow(k[2]);
    const double mean = monomial.mean();
    const double stderr_ = std::sqrt((monomial - mean).square().sum() / (n - 1) / n);
    EXPECT_LT(std::abs(mean - exact.values()[index]), 5.0 * stderr_) << k[0] << k[1] << k[2];
  }
}

TEST(Splitting, PreservesMeanAndCovarianceForRandomComponents) {
  Xoshiro256 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int r = 1 + trial % 3;
    Eigen::MatrixXd a(r, r);
    for (int i = 0; i < r * r; ++i) a.data()[i] = rng.Normal();
    Eigen::VectorXd mean(r);
    for (int i = 0; i < r; ++i) mean[i] = 3.0 * rng.Normal();
    const GaussianMixture parent({{1.0, mean, a * a.transpose() + 0.1 * Eigen::MatrixXd::Identity(r, r)}});
    const double beta = 0.05 + 0.9 * rng.Uniform();
    const GaussianMixture children = SplitMixture(parent, beta);
    ASSERT_EQ(children.size(), 2 * r);
    EXPECT_LT((children.Mean() - parent.Mean()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((children.Covariance() - parent.Covariance()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Splitting, RejectsBetaOutsideTheOpenUnitInterval) {
  for (double beta : {0.0, 1.0, -0.2, 1.5}) EXPECT_THROW(ValidateSplitBeta(beta, "command line", "--beta"), InputError);
  EXPECT_NO_THROW(ValidateSplitBeta(0.5, "command line", "--beta"));
}

// EM's E-step kernel against the direct formula per component: γ_ni = w_i N_i(x_n) / p(x_n), over
// more points than one parallel chunk and a split (12-component) mixture, so every code path runs.
TEST(GaussianMixture, ResponsibilitiesMatchTheDirectFormula) {
  const GaussianMixture mixture = SplitMixture(ThreeDimensional(), 0.6);
  const Eigen::MatrixXd points = mixture.Sample(20000, 17);
  Eigen::MatrixXd gamma;
  Eigen::VectorXd log_densities;
  mixture.Responsibilities(points, &gamma, &log_densities);
  ASSERT_EQ(gamma.rows(), points.rows());
  ASSERT_EQ(gamma.cols(), mixture.size());
  EXPECT_LT((log_densities - mixture.LogDensities(points)).cwiseAbs().maxCoeff(), 1e-12);
  for (long long n = 0; n < points.rows(); n += 97) {
    const Eigen::VectorXd x = points.row(n).transpose();
    const double p = DirectDensity(mixture, x);
    EXPECT_NEAR(log_densities[n], std::log(p), 1e-10) << n;
    for (int i = 0; i < mixture.size(); ++i) {
      const GaussianMixture one({{1.0, mixture.component(i).mean, mixture.component(i).covariance}});
      EXPECT_NEAR(gamma(n, i), mixture.component(i).weight * DirectDensity(one, x) / p, 1e-12) << n << " " << i;
    }
  }
  EXPECT_LT((gamma.rowwise().sum().array() - 1.0).abs().maxCoeff(), 1e-12);
}

TEST(MixtureJson, RoundTripsAndRejectsBadMixtures) {
  const GaussianMixture m = ThreeDimensional();
  const GaussianMixture back = GaussianMixture::FromJson(m.ToJson(), "test.json");
  ASSERT_EQ(back.size(), m.size());
  EXPECT_EQ(back.component(1).covariance, m.component(1).covariance);
  const std::string good =
      R"({"dim": 2, "components": [{"weight": 1.0, "mean": [0, 0], "covariance": [[1, 0], [0, 1]]}]})";
  EXPECT_NO_THROW(GaussianMixture::FromJson(good, "m.json"));
  auto expect_key = [](const std::string& text, const std::string& key) {
    try {
      GaussianMixture::FromJson(text, "m.json");
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& error) {
      EXPECT_EQ(error.source(), "m.json");
      EXPECT_EQ(error.key(), key) << error.what();
    }
  };
  expect_key(R"({"dim": 2, "components": [{"weight": -0.5, "mean": [0, 0], "covariance": [[1, 0], [0, 1]]},
                                          {"weight": 1.5, "mean": [0, 0], "covariance": [[1, 0], [0, 1]]}]})",
             "components[0].weight");
  expect_key(R"({"dim": 2, "components": [{"weight": 1.0, "mean": [0, 0], "covariance": [[1, 2], [2, 1]]}]})",
             "components[0].covariance");
  expect_key(R"({"dim": 2, "components": [{"weight": 1.0, "mean": [0, 0, 0], "covariance": [[1, 0], [0, 1]]}]})",
             "components[0].mean");
  expect_key(R"({"dim": 3, "components": [{"weight": 1.0, "mean": [0, 0, 0], "covariance": [[1, 0], [0, 1]]}]})",
             "components[0].covariance");
  expect_key(R"({"dim": 2, "components": [{"weight": 0.5, "mean": [0, 0], "covariance": [[1, 0], [0, 1]]}]})",
             "components[*].weight");
  // Syntax errors name the position (nlohmann's 1-based index of the byte it stopped at), never the text.
  expect_key("{not json", "byte 3");
  expect_key("[1, 2, 3, x]", "byte 11");
}

}  // namespace
}  // namespace wsd

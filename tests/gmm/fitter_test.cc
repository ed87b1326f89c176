#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/gmm/agm_hom.h"
#include "wsd/gmm/batch_mixture.h"
#include "wsd/gmm/em.h"
#include "wsd/gmm/mixture_fitter.h"
#include "wsd/gmm/mixture_moments.h"
#include "wsd/gmm/moment_residual.h"
#include "wsd/gmm/splitting.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/affine_moments.h"
#include "wsd/moments/moment_recursion.h"

namespace wsd {
namespace {

GaussianMixture OneDimensional(double w0, double m0, double v0, double m1, double v1) {
  return GaussianMixture({{w0, Eigen::VectorXd::Constant(1, m0), Eigen::MatrixXd::Constant(1, 1, v0)},
                          {1.0 - w0, Eigen::VectorXd::Constant(1, m1), Eigen::MatrixXd::Constant(1, 1, v1)}});
}

class FitterConformance : public ::testing::TestWithParam<std::string> {};

// Two well-separated 1-D components: 5 parameters, orders 1 … 6 give 6 equations.
TEST_P(FitterConformance, RecoversAKnownMixtureFromItsExactMoments) {
  const GaussianMixture truth = OneDimensional(0.3, -1.5, 0.25, 1.0, 0.36);
  const MomentSet target = MixtureMoments(truth, 6);
  const GaussianMixture start = OneDimensional(0.45, -1.2, 0.4, 0.8, 0.5);
  FitOptions options;
  options.max_iterations = 5000;
  options.max_evaluations = 20000;
  options.function_tolerance = 1e-14;
  FitSummary summary;
  const GaussianMixture fitted = MixtureFitter::Create(GetParam(), options)->Fit(target, start, &summary);
  EXPECT_LT(summary.final_residual, 1e-3 * summary.initial_residual);
  const int low = fitted.component(0).mean[0] < fitted.component(1).mean[0] ? 0 : 1;
  const double tolerance = GetParam().rfind("nlopt:LN_", 0) == 0 ? 2e-2 : 1e-4;
  EXPECT_NEAR(fitted.component(low).weight, 0.3, tolerance);
  EXPECT_NEAR(fitted.component(low).mean[0], -1.5, tolerance);
  EXPECT_NEAR(fitted.component(1 - low).mean[0], 1.0, tolerance);
  EXPECT_NEAR(fitted.component(low).covariance(0, 0), 0.25, tolerance);
  EXPECT_NEAR(fitted.component(1 - low).covariance(0, 0), 0.36, tolerance);
}

// On ur10e, order 4, depth 1: the fit reduces the residual below the initial split's.
TEST_P(FitterConformance, ReducesTheUr10eResidualBelowTheSplit) {
  const Chain chain = ResolveRobot("ur10e");
  const MomentSet moments = ChainMoments(chain, 4, UniformCharacteristics(chain, 4));
  AgmHomOptions options;
  options.depth = 1;
  options.fitter = GetParam();
  options.fit.max_evaluations = 1000;
  const AgmHomResult result = FitAgmHom(moments, options);
  ASSERT_EQ(result.mixture.size(), 6);
  EXPECT_LT(result.fits[0].final_residual, result.fits[0].initial_residual);
  // The fitted mixture still has the target's mean and covariance (to the fit's accuracy).
  EXPECT_LT((result.mixture.Mean() - moments.Mean()).norm(), 0.05);
}

// With the target already standardised, the fit's coordinates are the target's, so every fitted
// component's Cholesky diagonal must respect the floor (checked by an independent factorisation).
TEST_P(FitterConformance, KeepsCholeskyDiagonalAboveTheFloor) {
  const Chain chain = ResolveRobot("planar-3");
  const MomentSet raw = ChainMoments(chain, 4, UniformCharacteristics(chain, 4));
  const Eigen::MatrixXd lower = Eigen::LLT<Eigen::MatrixXd>(raw.Covariance()).matrixL();
  const Eigen::MatrixXd inverse = lower.inverse();
  const MomentSet standardised = AffineMoments(raw, inverse, -inverse * raw.Mean());
  AgmHomOptions options;
  options.depth = 1;
  options.fitter = GetParam();
  options.fit.max_evaluations = 3000;
  options.fit.min_cholesky_diagonal = 0.3;
  const AgmHomResult result = FitAgmHom(standardised, options);
  for (int c = 0; c < result.mixture.size(); ++c) {
    const Eigen::MatrixXd factor = Eigen::LLT<Eigen::MatrixXd>(result.mixture.component(c).covariance).matrixL();
    for (int j = 0; j < factor.rows(); ++j) EXPECT_GE(factor(j, j), 0.3 * (1.0 - 1e-6)) << "component " << c;
  }
}

// The softmax is invariant to a common shift of the logits; a large one must not overflow.
TEST(MomentResidual, WeightsSurviveLargeLogits) {
  const GaussianMixture mixture = OneDimensional(0.3, -1.5, 0.25, 1.0, 0.36);
  const MomentResidual residual(MixtureMoments(mixture, 4), 2, DefaultOrderWeights(4));
  Eigen::VectorXd params = residual.Encode(mixture);
  for (int c = 0; c < 2; ++c) params[c * residual.block_size()] += 1000.0;
  const GaussianMixture decoded = residual.Decode(params.data());
  EXPECT_NEAR(decoded.component(0).weight, 0.3, 1e-12);
  EXPECT_NEAR(decoded.component(1).weight, 0.7, 1e-12);
  Eigen::VectorXd residuals(residual.residual_count());
  residual.Linearize(params.data(), residuals.data(), nullptr);
  EXPECT_LT(residuals.norm(), 1e-12);
}

TEST(MixtureFitter, TheLmAliasIsListedAndIsCeres) {
  const std::vector<std::string> names = MixtureFitter::Names();
  EXPECT_NE(std::find(names.begin(), names.end(), "ceres:lm"), names.end());
  EXPECT_EQ(MixtureFitter::Create("ceres:lm")->name(), "ceres");
}

INSTANTIATE_TEST_SUITE_P(AllFitters, FitterConformance, ::testing::ValuesIn(MixtureFitter::Names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name;
                           for (char c : info.param) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

// The per-component Jacobian (autodiff of each component's moments, softmax by hand) against
// central differences of the residual values, in 1, 2 and 3 dimensions, with unequal weights.
TEST(MomentResidual, JacobianMatchesFiniteDifferencesInEveryDimension) {
  for (int r = 1; r <= 3; ++r) {
    Eigen::Matrix3d a;
    a << 0.5, 0.1, 0.0, 0.1, 0.3, 0.05, 0.0, 0.05, 0.2;
    const Eigen::Vector3d m0(-0.5, 0.5, 0.2), m1(0.6, -0.2, -0.3);
    const GaussianMixture start(
        {{0.4, m0.head(r), a.topLeftCorner(r, r)}, {0.6, m1.head(r), 0.5 * a.topLeftCorner(r, r)}});
    std::vector<GaussianComponent> children = SplitMixture(start, 0.5).components();
    for (size_t c = 0; c < children.size(); ++c) children[c].weight *= 1.0 + 0.1 * static_cast<double>(c);
    double total = 0.0;
    for (const GaussianComponent& c : children) total += c.weight;
    for (GaussianComponent& c : children) c.weight /= total;
    const GaussianMixture point(children);
    const MomentResidual residual(MixtureMoments(start, 4), point.size(), DefaultOrderWeights(4));
    const Eigen::VectorXd params = residual.Encode(point);
    const int m = residual.residual_count(), n = residual.parameter_count();
    Eigen::VectorXd value(m), plain(m);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(m, n);
    residual.Linearize(params.data(), value.data(), jacobian.data());
    residual.Linearize(params.data(), plain.data(), nullptr);
    EXPECT_LT((value - plain).cwiseAbs().maxCoeff(), 1e-14) << r;
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd plus = params, minus = params, r_plus(m), r_minus(m);
      plus[j] += h;
      minus[j] -= h;
      residual.Linearize(plus.data(), r_plus.data(), nullptr);
      residual.Linearize(minus.data(), r_minus.data(), nullptr);
      const Eigen::VectorXd central = (r_plus - r_minus) / (2.0 * h);
      EXPECT_LT((central - jacobian.col(j)).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + jacobian.col(j).cwiseAbs().maxCoeff()))
          << "r = " << r << ", parameter " << j;
    }
  }
}

TEST(MixtureFitter, RejectsUnknownNamesListingTheValidOnes) {
  try {
    MixtureFitter::Create("levmar");
    ADD_FAILURE();
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "name");
    EXPECT_EQ(error.source(), "");
    EXPECT_NE(error.problem().find("ceres:lm"), std::string::npos);
    EXPECT_NE(error.problem().find("nlopt:LN_BOBYQA"), std::string::npos);
  }
  try {
    MixtureFitter::Create("nlopt:LD_NOPE");
    ADD_FAILURE();
  } catch (const InputError& error) {
    EXPECT_NE(error.problem().find("LD_SLSQP"), std::string::npos);
  }
}

TEST(Em, RecoversAKnownMixtureAndNeverDecreasesTheLikelihood) {
  Eigen::Matrix2d a, b;
  a << 0.05, 0.01, 0.01, 0.03;
  b << 0.04, -0.01, -0.01, 0.06;
  const GaussianMixture truth({{0.35, Eigen::Vector2d(-1.0, 0.5), a}, {0.65, Eigen::Vector2d(1.0, -0.5), b}});
  EmOptions options;
  options.components = 2;
  options.tolerance = 1e-9;
  options.covariance_floor = 0.0;
  options.max_iterations = 200;
  const EmResult result = FitEm(truth.Sample(50000, 21), options);
  for (size_t i = 1; i < result.log_likelihood.size(); ++i) {
    EXPECT_GE(result.log_likelihood[i], result.log_likelihood[i - 1] - 1e-12) << i;
  }
  const int first = result.mixture.component(0).mean[0] < 0.0 ? 0 : 1;
  const GaussianComponent& low = result.mixture.component(first);
  const GaussianComponent& high = result.mixture.component(1 - first);
  // Sampling error of N = 5e4: weights ±0.002, means ±0.002, covariances ±5e-4 (several σ).
  EXPECT_NEAR(low.weight, 0.35, 0.01);
  EXPECT_LT((low.mean - Eigen::Vector2d(-1.0, 0.5)).norm(), 0.01);
  EXPECT_LT((high.mean - Eigen::Vector2d(1.0, -0.5)).norm(), 0.01);
  EXPECT_LT((low.covariance - a).cwiseAbs().maxCoeff(), 3e-3);
  EXPECT_LT((high.covariance - b).cwiseAbs().maxCoeff(), 3e-3);
}

TEST(BatchMixture, HasBToTheNComponentsAndTheExactMeanAndCovariance) {
  const Chain chain = ResolveRobot("planar-3");
  const MomentSet exact = ChainMoments(chain, 2, UniformCharacteristics(chain, 2));
  const GaussianMixture batch = BatchMixture(chain, 3);
  EXPECT_EQ(batch.size(), 27);
  // Law of total variance: the b^n conditional Gaussians reproduce the overall mean and covariance.
  EXPECT_LT((batch.Mean() - exact.Mean()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((batch.Covariance() - exact.Covariance()).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace wsd

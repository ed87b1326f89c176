// The density family's conformance suite: every entry of DensityMethods().Names(), on a small
// planar arm, gives a normalised density (a Monte Carlo integral over a box holding the workspace)
// that explains held-out workspace samples better than the uniform density on that box; and the
// registry's errors name the key.
#include "wsd/density/density_method.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {
namespace {

// Small options so that every method runs in well under a second.
OptionValues SmallOptions(const std::string& method) {
  if (method == "agm-hom") return {{"depth", 1LL}};
  if (method == "em") return {{"components", 3LL}, {"samples", 3000LL}};
  if (method == "histogram") return {{"cells", 16LL}, {"samples", 20000LL}};
  return {};
}

TEST(DensityMethods, NamesAreTheSixMethods) {
  EXPECT_EQ(DensityMethods().Names(),
            (std::vector<std::string>{"agm-hom", "gaussian", "batch", "em", "histogram", "maxent"}));
}

TEST(DensityMethods, EveryMethodIsANormalisedDensityThatBeatsTheUniformBox) {
  const Chain chain = ResolveRobot("planar-3");
  const Eigen::MatrixXd held_out = SampleWorkspace(chain, 20000, 77);
  // The box [−R, R]² with R the reach holds the whole workspace; the integrals run over a box
  // three times as wide, which also holds the mixtures' Gaussian tails (> 4 standard deviations).
  const Eigen::MatrixXd far = SampleWorkspace(chain, 200000, 5);
  const double reach = 1.05 * far.rowwise().norm().maxCoeff();
  const double area = 4.0 * reach * reach, wide_area = 9.0 * area;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(-3.0 * reach, 3.0 * reach);
  const int n = 200000;
  Eigen::MatrixXd box(n, 2);
  for (int i = 0; i < n; ++i) box.row(i) = Eigen::RowVector2d(uniform(rng), uniform(rng));

  for (const std::string& name : DensityMethods().Names()) {
    SCOPED_TRACE(name);
    const auto method = DensityMethods().Create(DensityMethods().Select(name, SmallOptions(name)));
    method->Validate(chain);
    const DensityEstimate estimate = method->Estimate(chain, &far);
    const Density& density = *estimate.density;
    EXPECT_EQ(density.dim(), 2);
    EXPECT_GE(density.components(), 1);
    // The single-point log-density is the batched one, and a mixture's is its mixture's.
    const Eigen::VectorXd batched = density.LogDensities(held_out.topRows(50));
    for (int i = 0; i < 50; ++i) EXPECT_NEAR(density.LogDensity(held_out.row(i).transpose()), batched[i], 1e-12);
    if (density.mixture() != nullptr) {
      EXPECT_EQ(density.mixture()->size(), density.components());
      EXPECT_NEAR((density.mixture()->LogDensities(held_out.topRows(50)) - batched).cwiseAbs().maxCoeff(), 0.0, 1e-12);
    }
    // ∫ p ≈ wide_area · mean p(u), u uniform on the wide box, within 5 standard errors.
    const Eigen::ArrayXd p = density.LogDensities(box).array().exp();
    const double integral = wide_area * p.mean();
    const double error = wide_area * std::sqrt((p - p.mean()).square().mean() / n);
    EXPECT_NEAR(integral, 1.0, 5.0 * error + 1e-3);
    // The uniform density on the reach box scores −log(area); every method knows more (≈ 0.45 nats).
    const double log_likelihood = density.LogDensities(held_out).mean();
    EXPECT_GT(log_likelihood, -std::log(area) + 0.25);
  }
}

TEST(DensityMethods, RejectBadOptions) {
  const Chain chain = ResolveRobot("planar-3");
  EXPECT_THROW(CreateDensityMethod(chain, "agm-hom", {{"depth", 0LL}}), InputError);
  EXPECT_THROW(CreateDensityMethod(chain, "agm-hom", {{"beta", 1.0}}), InputError);
  EXPECT_THROW(CreateDensityMethod(chain, "agm-hom", {{"fitter", std::string("simplex")}}), InputError);
  EXPECT_THROW(CreateDensityMethod(chain, "kde"), InputError);
  EXPECT_THROW(CreateDensityMethod(chain, "batch", {{"batches", 0LL}}), InputError);
  EXPECT_THROW(CreateDensityMethod(chain, "em", {{"components", 10LL}, {"samples", 9LL}}), InputError);
  EXPECT_NO_THROW(CreateDensityMethod(chain, "em", {{"components", 10LL}, {"samples", 10LL}}));
  EXPECT_THROW(CreateDensityMethod(chain, "maxent", {{"moments", std::string("kde")}}), InputError);
  EXPECT_THROW(CreateDensityMethod(chain, "maxent", {{"solver", std::string("bfgs")}}), InputError);
  EXPECT_THROW(CreateDensityMethod(chain, "maxent", {{"order", 13LL}}), InputError);
  EXPECT_THROW(CreateDensityMethod(chain, "maxent", {{"cells", 900LL}}), InputError);
}

TEST(DensityMethods, ErrorsNameTheKey) {
  try {
    DensityMethods().Select("em", OptionValues{{"order", 4LL}});
    FAIL() << "an option of another method was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "order");
  }
  const Chain chain = ResolveRobot("ur10e");
  const auto config = [](const std::string& text) { return ConfigNode::Parse(text, "plan.yaml")["density"]; };
  try {
    DensityMethodFromConfig(config("density: {method: histogramm, cells: 8}"), chain);
    FAIL() << "an unknown method served a density map";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "plan.yaml");
    EXPECT_EQ(error.key(), "density.method");
  }
  try {
    DensityMethodFromConfig(config("density: {method: batch, batches: 10}"), chain);
    FAIL() << "10^6 batch components were accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "density.batches");
  }
  try {
    DensityMethodFromConfig(config("density: {method: em, seed: -1}"), chain);
    FAIL() << "a negative seed was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "density.seed");
  }
  const auto em = DensityMethodFromConfig(config("density: {method: em, components: 5, samples: 900}"), chain);
  EXPECT_EQ(em->selection().name, "em");
  EXPECT_EQ(em->selection().options.Int("components"), 5);
  EXPECT_EQ(em->selection().options.Int("samples"), 900);
  // Any method serves a density map, the histogram too; a missing map is the paper's density.
  EXPECT_EQ(DensityMethodFromConfig(config("density: {method: histogram, cells: 8}"), chain)
                ->selection()
                .options.Int("cells"),
            8);
  const auto paper = DensityMethodFromConfig(config("other: 1"), chain);
  EXPECT_EQ(paper->selection().name, "agm-hom");
  EXPECT_EQ(paper->matched_order(), 4);
  EXPECT_EQ(paper->selection().options.Int("depth"), 2);
}

}  // namespace
}  // namespace wsd

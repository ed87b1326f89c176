// The maximum-entropy density against independent computations: a truncated Gaussian's closed form,
// moments recomputed by an independent tensor rule in x, the convexity of the dual, the grid checks,
// non-realisable moments, exact sampling against quadrature moments, the file round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "wsd/core/interrupt.h"
#include "wsd/density/maxent_density.h"
#include "wsd/density/maxent_sampler.h"
#include "wsd/kernels/polynomial_log_density.h"
#include "wsd/kinematics/reach_box.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/exact_backend.h"
#include "wsd/moments/monte_carlo_backend.h"
#include "wsd/moments/quadrature_rules.h"

namespace wsd {
namespace {

// Raw moments of x to `order` of a density on its support box, by an n-node Gauss–Legendre tensor
// rule in x evaluating log p with the density's own file formula (not the solver's Legendre tables).
MomentSet QuadratureMoments(const MaxEntDensity& density, int order, int nodes) {
  const int dim = density.dim();
  const QuadratureRule rule = GaussLegendreRule(nodes);
  long long count = 1;
  for (int a = 0; a < dim; ++a) count *= nodes;
  Eigen::MatrixXd points(count, dim);
  Eigen::VectorXd weights(count);
  for (long long p = 0; p < count; ++p) {
    long long rest = p;
    double w = 1.0;
    for (int a = dim - 1; a >= 0; --a) {
      const int i = static_cast<int>(rest % nodes);
      rest /= nodes;
      const double half = 0.5 * (density.upper()[a] - density.lower()[a]);
      points(p, a) = density.lower()[a] + half * (1.0 + rule.points(0, i));
      w *= 2.0 * half * rule.weights[i];
    }
    weights[p] = w;
  }
  const Eigen::VectorXd mass = weights.array() * density.LogDensities(points).array().exp();
  // powers[a](p, e) = x_a^e at point p.
  std::vector<Eigen::MatrixXd> powers(dim, Eigen::MatrixXd::Ones(count, order + 1));
  for (int a = 0; a < dim; ++a) {
    for (int e = 1; e <= order; ++e) powers[a].col(e) = powers[a].col(e - 1).cwiseProduct(points.col(a));
  }
  MomentSet moments(dim, order);
  for (int k = 0; k < moments.size(); ++k) {
    const Exponent& e = moments.basis().exponent(k);
    Eigen::VectorXd monomial = mass.cwiseProduct(powers[0].col(e[0])).cwiseProduct(powers[1].col(e[1]));
    if (dim == 3) monomial = monomial.cwiseProduct(powers[2].col(e[2]));
    moments.values()[k] = monomial.sum();
  }
  return moments;
}

TEST(MaxEntDensity, OrderTwoMomentsOfATruncatedGaussianGiveThatGaussian) {
  // p(z) ∝ exp(−½ (z − μ)ᵀ Σ⁻¹ (z − μ)) on [−1, 1]³ is the maximum-entropy density of its own moments
  // up to order 2; its moments come from a fine tensor rule, its exponent's coefficients in closed form.
  const Eigen::Vector3d mu(0.1, -0.05, 0.2);
  Eigen::Matrix3d sigma;
  sigma << 0.09, 0.02, 0.0, 0.02, 0.16, -0.03, 0.0, -0.03, 0.12;
  const Eigen::Matrix3d precision = sigma.inverse();
  const QuadratureRule rule = GaussLegendreRule(80);
  const MonomialBasis raw_basis(3, 2);
  Eigen::VectorXd raw = Eigen::VectorXd::Zero(raw_basis.size());
  double total = 0.0;
  for (int i = 0; i < rule.size(); ++i) {
    for (int j = 0; j < rule.size(); ++j) {
      for (int l = 0; l < rule.size(); ++l) {
        const Eigen::Vector3d z(rule.points(0, i), rule.points(0, j), rule.points(0, l));
        const double w =
            rule.weights[i] * rule.weights[j] * rule.weights[l] * std::exp(-0.5 * (z - mu).dot(precision * (z - mu)));
        total += w;
        for (int k = 0; k < raw_basis.size(); ++k) {
          const Exponent& e = raw_basis.exponent(k);
          raw[k] += w * std::pow(z[0], e[0]) * std::pow(z[1], e[1]) * std::pow(z[2], e[2]);
        }
      }
    }
  }
  raw /= total;
  const LegendreBasis basis(3, 2);
  const MaxEntSolution solution = SolveMaxEnt(basis, basis.BasisMoments(raw, raw_basis), {});
  ASSERT_TRUE(solution.ok()) << solution.message;
  const Eigen::VectorXd c = basis.ToMonomials(solution.lambda);
  const Eigen::Vector3d linear = precision * mu;
  for (int a = 0; a < 3; ++a) {
    Exponent e{0, 0, 0};
    e[a] = 1;
    EXPECT_NEAR(c[raw_basis.Index(e)], linear[a], 1e-7 * linear.norm()) << "z_" << a;
    for (int b = a; b < 3; ++b) {
      Exponent q{0, 0, 0};
      ++q[a];
      ++q[b];
      const double expected = a == b ? -0.5 * precision(a, a) : -precision(a, b);
      EXPECT_NEAR(c[raw_basis.Index(q)], expected, 1e-7 * precision.norm()) << "z_" << a << " z_" << b;
    }
  }
}

class MaxEntRobotTest : public ::testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(MaxEntRobotTest, ReproducesTheExactMomentsOnAnIndependentFinerRule) {
  const Chain chain = ResolveRobot(GetParam().first);
  MaxEntOptions options;
  options.order = GetParam().second;
  const MaxEntFit fit = FitMaxEntDensity(chain, options);
  ASSERT_TRUE(fit.solution.ok()) << fit.solution.message;
  ASSERT_TRUE(fit.density.has_value());
  // The dual falls at every Newton step (up to its rounding).
  for (std::size_t i = 1; i < fit.solution.dual.size(); ++i) {
    EXPECT_LE(fit.solution.dual[i], fit.solution.dual[i - 1] + 1e-13 * (1.0 + std::abs(fit.solution.dual[i - 1])));
  }
  // The grid stopped after a refinement that changed log Z by less than its tolerance, and the
  // accepted fit keeps its mass on a rule finer than the validation rule.
  EXPECT_GT(fit.solution.validation_nodes, fit.solution.nodes);
  EXPECT_LE(fit.solution.mass_change, 1e-8);
  const LegendreBasis basis(chain.task_dim(), options.order);
  const MaxEntQuadrature finer = EvaluateMaxEnt(basis, fit.solution.lambda, 2 * fit.solution.validation_nodes);
  EXPECT_NEAR(finer.log_partition, fit.solution.log_partition, 1e-9);
  const int nodes = 2 * fit.solution.validation_nodes;
  const MomentSet recomputed = QuadratureMoments(*fit.density, options.order, nodes);
  EXPECT_NEAR(recomputed.values()[0], 1.0, 1e-9) << "mass";
  const MomentSet exact = ExactBackend().Compute(chain, options.order).moments;
  const std::vector<double> errors = MaxRelativeErrorPerOrder(recomputed, exact);
  for (std::size_t d = 0; d < errors.size(); ++d) EXPECT_LE(errors[d], 1e-8) << "order " << d + 1;
}

INSTANTIATE_TEST_SUITE_P(Arms, MaxEntRobotTest,
                         ::testing::Values(std::make_pair("ur10e", 6), std::make_pair("planar-3", 8)),
                         [](const auto& info) {
                           std::string name =
                               std::string(info.param.first) + "_order" + std::to_string(info.param.second);
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

TEST(MaxEntDensity, AnUnderResolvedFitIsCaughtOnTheFinerRule) {
  MaxEntOptions options;
  options.order = 8;
  options.solver.nodes = 9;
  const MaxEntFit fit = FitMaxEntDensity(ResolveRobot("ur10e"), options);
  EXPECT_FALSE(fit.solution.ok());
  EXPECT_FALSE(fit.density.has_value());
  EXPECT_FALSE(fit.solution.message.empty());
}

TEST(MaxEntDensity, NonRealisableMomentsFailWithoutANumberThatIsNotFinite) {
  // A negative variance: E[z_0²] < E[z_0]².
  const LegendreBasis basis(2, 4);
  const MonomialBasis raw_basis(2, 4);
  Eigen::VectorXd raw = Eigen::VectorXd::Zero(raw_basis.size());
  raw[0] = 1.0;
  raw[raw_basis.Index(1, 0)] = 0.5;
  raw[raw_basis.Index(2, 0)] = 0.1;
  raw[raw_basis.Index(0, 2)] = 0.3;
  raw[raw_basis.Index(4, 0)] = 0.05;
  raw[raw_basis.Index(0, 4)] = 0.2;
  const MaxEntSolution negative = SolveMaxEnt(basis, basis.BasisMoments(raw, raw_basis), {});
  EXPECT_EQ(negative.termination, MaxEntTermination::kNotRealisable) << negative.message;
  EXPECT_TRUE(negative.lambda.allFinite());
  // Monte Carlo moments of 40 samples at order 12: the moment matrix has rank <= 40 < 84.
  MaxEntOptions options;
  options.order = 12;
  options.moments = "monte-carlo";
  options.samples = 40;
  const MaxEntFit fit = FitMaxEntDensity(ResolveRobot("ur10e"), options);
  EXPECT_FALSE(fit.solution.ok());
  EXPECT_FALSE(fit.density.has_value());
  EXPECT_FALSE(fit.solution.message.empty());
}

// Every NLopt solver offered converges with the default tolerances (one stall rule for every
// solver: before, 1 of 27 NLopt fits succeeded) to Newton's density: the same λ, and log-densities
// at workspace points that agree far below the grid's tolerance.
TEST(MaxEntDensity, EveryNloptSolverSolvesTheSameDualWithTheDefaultTolerances) {
  for (const char* robot : {"planar-3", "ur10e"}) {
    const Chain chain = ResolveRobot(robot);
    MaxEntOptions options;
    options.order = 6;
    const MaxEntFit newton = FitMaxEntDensity(chain, options);
    ASSERT_TRUE(newton.density.has_value()) << newton.solution.message;
    const Eigen::MatrixXd points = SampleWorkspace(chain, 2000, 9);
    const double newton_mean = newton.density->LogDensities(points).mean();
    for (const std::string& solver : MaxEntSolverNames()) {
      if (solver == "newton") continue;
      options.solver.solver = solver;
      const MaxEntFit fit = FitMaxEntDensity(chain, options);
      ASSERT_TRUE(fit.density.has_value()) << robot << " " << solver << ": " << fit.solution.message;
      EXPECT_LT((newton.solution.lambda - fit.solution.lambda).cwiseAbs().maxCoeff(), 1e-3) << robot << " " << solver;
      EXPECT_NEAR(fit.density->LogDensities(points).mean(), newton_mean, 1e-6) << robot << " " << solver;
    }
  }
  const std::vector<std::string> names = MaxEntSolverNames();
  EXPECT_EQ(std::count(names.begin(), names.end(), "nlopt:LD_MMA"), 0);
}

// The automatic rule moves to a finer rule when the Hessian is not positive definite on a coarse
// one (planar-64 at order 4 failed on the 12-node rule), and a fixed rule at the largest allowed
// size is checked on a finer rule (before, --cells 800 was checked on 800 nodes and always failed).
TEST(MaxEntDensity, TheRulesWorkWhereTheyAreDocumented) {
  MaxEntOptions options;
  options.order = 4;
  const MaxEntFit fine = FitMaxEntDensity(ResolveRobot("planar-64"), options);
  EXPECT_TRUE(fine.solution.ok()) << fine.solution.message;
  EXPECT_GT(fine.solution.nodes, 2 * options.order + 4);
  for (const char* robot : {"planar-3", "ur10e"}) {
    const Chain chain = ResolveRobot(robot);
    options.solver.nodes = MaxEntMaxNodes(chain.task_dim());
    const MaxEntFit largest = FitMaxEntDensity(chain, options);
    EXPECT_TRUE(largest.solution.ok()) << robot << ": " << largest.solution.message;
    EXPECT_GT(largest.solution.validation_nodes, largest.solution.nodes);
    EXPECT_LE(largest.solution.validation_nodes, MaxEntMaxCheckNodes(chain.task_dim()));
  }
}

TEST(MaxEntDensity, FileRoundTripGivesTheSameLogDensities) {
  MaxEntOptions options;
  options.order = 4;
  const MaxEntFit fit = FitMaxEntDensity(ResolveRobot("ur10e"), options);
  ASSERT_TRUE(fit.density.has_value()) << fit.solution.message;
  const MaxEntDensity read = MaxEntDensity::FromJson(fit.density->ToJson(), "test");
  const Eigen::MatrixXd points = SampleWorkspace(ResolveRobot("ur10e"), 1000, 5);
  const Eigen::VectorXd a = fit.density->LogDensities(points), b = read.LogDensities(points);
  for (int n = 0; n < points.rows(); ++n) EXPECT_EQ(a[n], b[n]);
  EXPECT_THROW(MaxEntDensity::FromJson("{\"method\": \"maxent\", \"dimension\": 4}", "bad.json"), InputError);
}

// Each moment of order <= 2 of `count` draws within 5 standard errors of the density's own moments
// (an independent tensor rule in x).
void ExpectSampleMoments(const MaxEntDensity& density, long long count, const std::string& label) {
  const Eigen::MatrixXd samples = density.Sample(count, 3);
  const MomentSet expected = QuadratureMoments(density, 2, density.dim() == 2 ? 200 : 64);
  for (int k = 1; k < expected.size(); ++k) {
    const Exponent& e = expected.basis().exponent(k);
    Eigen::VectorXd values = Eigen::VectorXd::Ones(count);
    for (int a = 0; a < density.dim(); ++a) values.array() *= samples.col(a).array().pow(e[a]);
    const double mean = values.mean();
    const double error = std::sqrt((values.array() - mean).square().sum() / (count - 1) / count);
    EXPECT_LT(std::abs(mean - expected.values()[k]), 5.0 * error) << label << ": " << e[0] << e[1] << e[2];
  }
  EXPECT_EQ(samples, density.Sample(count, 3)) << label;
}

TEST(MaxEntDensity, SamplesHaveTheDensitysMoments) {
  for (const int order : {4, 8}) {
    MaxEntOptions options;
    options.order = order;
    const MaxEntFit fit = FitMaxEntDensity(ResolveRobot("ur10e"), options);
    ASSERT_TRUE(fit.density.has_value()) << fit.solution.message;
    ExpectSampleMoments(*fit.density, 100000, "ur10e order " + std::to_string(order));
  }
}

// A transform that is not diagonal maps the support box onto a parallelogram in z: the sampler
// draws from the box around it and refuses the points outside the support. The density here is
// planar-3's polynomial in rotated coordinates, normalised by quadrature.
TEST(MaxEntDensity, SamplesOfARotatedTransformHaveTheDensitysMoments) {
  MaxEntOptions options;
  options.order = 4;
  const MaxEntFit fit = FitMaxEntDensity(ResolveRobot("planar-3"), options);
  ASSERT_TRUE(fit.density.has_value()) << fit.solution.message;
  const MaxEntDensity& d = *fit.density;
  Eigen::Matrix2d rotation;
  rotation << std::cos(0.5), -std::sin(0.5), std::sin(0.5), std::cos(0.5);
  const Eigen::MatrixXd transform = rotation * d.transform();
  const MaxEntDensity unnormalised(2, 4, d.center(), transform, d.lower(), d.upper(), d.coefficients(),
                                   d.log_normalizer());
  const double mass = QuadratureMoments(unnormalised, 0, 400).values()[0];
  const MaxEntDensity rotated(2, 4, d.center(), transform, d.lower(), d.upper(), d.coefficients(),
                              d.log_normalizer() + std::log(mass));
  ExpectSampleMoments(rotated, 100000, "rotated");
  EXPECT_NO_THROW(MaxEntDensity::FromJson(rotated.ToJson(), "rotated.json"));
}

// f = −10⁶ (z_0² + z_1²), a Gaussian of standard deviation 7·10⁻⁴ in z: the refined envelope draws
// it (the sample variance within 5 standard errors of 1 / (2·10⁶)), and an envelope held to its
// first 64 cells accepts about 1 proposal in 10⁵, so sampling gives up, naming the density, after
// at most 1000 proposals per draw instead of running for ever.
TEST(MaxEntEnvelope, RefinesForANarrowDensityAndGivesUpNamingItWhenItCannot) {
  const int dim = 2, order = 2;
  std::vector<double> horner(PolynomialTermCount(dim, order), 0.0);
  for (int position = 0; position < static_cast<int>(horner.size()); ++position) {
    int k[3] = {0, 0, 0};
    HornerExponent(dim, order, position, k);
    if ((k[0] == 2 && k[1] == 0) || (k[0] == 0 && k[1] == 2)) horner[position] = -1e6;
  }
  std::vector<std::vector<double>> derivatives(2, std::vector<double>(PolynomialTermCount(dim, 1), 0.0));
  for (int position = 0; position < PolynomialTermCount(dim, 1); ++position) {
    int k[3] = {0, 0, 0};
    HornerExponent(dim, 1, position, k);
    if (k[0] == 1) derivatives[0][position] = -2e6;
    if (k[1] == 1) derivatives[1][position] = -2e6;
  }
  const Eigen::Vector2d lo(-1.0, -1.0), hi(1.0, 1.0);
  const auto anywhere = [](const double*) { return true; };
  const MaxEntEnvelope refined(dim, order, horner, derivatives, lo, hi);
  const long long count = 20000;
  const Eigen::MatrixXd z = refined.Sample(count, 4, "narrow.json", anywhere);
  const double variance = 1.0 / (2e6);
  for (int a = 0; a < dim; ++a) {
    const double sample_variance = z.col(a).squaredNorm() / count;
    EXPECT_LT(std::abs(sample_variance - variance), 5.0 * variance * std::sqrt(2.0 / count)) << a;
  }
  const MaxEntEnvelope coarse(dim, order, horner, derivatives, lo, hi, 64);
  try {
    coarse.Sample(100, 4, "narrow.json", anywhere);
    ADD_FAILURE() << "sampling a coarse envelope of a narrow density did not give up";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("narrow.json"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("sampling gave up"), std::string::npos) << error.what();
  }
}

// Sampling is a long call: it checks the host's interrupt (core/interrupt.h) while it builds its
// envelope and between chunks of proposals, as Monte Carlo moments do (Python: Ctrl-C).
TEST(MaxEntDensity, SamplingStopsWhenTheHostInterrupts) {
  MaxEntOptions options;
  options.order = 4;
  const MaxEntFit fit = FitMaxEntDensity(ResolveRobot("planar-3"), options);
  ASSERT_TRUE(fit.density.has_value()) << fit.solution.message;
  SetInterruptCheck([] { return true; });
  EXPECT_THROW(fit.density->Sample(1000000, 1), Interrupted);
  SetInterruptCheck(nullptr);
  EXPECT_EQ(fit.density->Sample(10, 1).rows(), 10);
}

// The reader refuses a density that is not one: a transform that cannot be inverted (sample()
// returned NaN), a centre of 1e308 (NaN log-densities), a coefficient of 1e308 (log p = +∞) and a
// log_normalizer off by 10⁻³ — each checked by one quadrature pass — while a change within the
// normalisation tolerance (10⁻⁸) is read.
TEST(MaxEntDensity, TheReaderRefusesDensitiesThatAreInconsistent) {
  MaxEntOptions options;
  options.order = 6;
  const MaxEntFit fit = FitMaxEntDensity(ResolveRobot("ur10e"), options);
  ASSERT_TRUE(fit.density.has_value()) << fit.solution.message;
  const nlohmann::json file = nlohmann::json::parse(fit.density->ToJson());
  auto expect_refused = [&](const std::function<void(nlohmann::json&)>& change, const std::string& key,
                            const std::string& fragment) {
    nlohmann::json changed = file;
    change(changed);
    try {
      MaxEntDensity::FromJson(changed.dump(), "hostile.json");
      ADD_FAILURE() << key << ": accepted";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("hostile.json: " + key), std::string::npos) << message;
      EXPECT_NE(message.find(fragment), std::string::npos) << message;
    }
  };
  expect_refused(
      [](nlohmann::json& f) {
        f["transform"] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
      },
      "transform", "invertible");
  expect_refused(
      [](nlohmann::json& f) {
        f["transform"] = {{1, 0, 0}, {1, 0, 0}, {0, 0, 1}};
      },
      "transform", "invertible");
  expect_refused([](nlohmann::json& f) { f["center"][0] = 1e308; }, "log_normalizer", "integrates to");
  expect_refused([](nlohmann::json& f) { f["coefficients"][5] = 1e308; }, "coefficients", "not finite");
  expect_refused([](nlohmann::json& f) { f["log_normalizer"] = f["log_normalizer"].get<double>() + 1e-3; },
                 "log_normalizer", "integrates to 0.999");
  nlohmann::json close = file;
  close["log_normalizer"] = close["log_normalizer"].get<double>() + 1e-8;
  EXPECT_NO_THROW(MaxEntDensity::FromJson(close.dump(), "close.json"));
}

TEST(ReachBox, HoldsEverySampledPointAndIsTightForAPlanarArm) {
  for (const char* name : {"ur10e", "planar-3", "configs/robots/panda.yaml"}) {
    const Chain chain = ResolveRobot(
        std::string(name).find('/') == std::string::npos ? name : std::string(WSD_SOURCE_DIR) + "/" + name);
    const ReachBox box = ChainReachBox(chain);
    const Eigen::MatrixXd samples = SampleWorkspace(chain, 100000, 8);
    for (int a = 0; a < chain.task_dim(); ++a) {
      EXPECT_LE(box.lower[a], samples.col(a).minCoeff()) << name;
      EXPECT_GE(box.upper[a], samples.col(a).maxCoeff()) << name;
    }
  }
  // planar-2: links of 0.5 m at ±180°: the reach disc of radius 1, so the box [−1, 1]².
  const ReachBox planar = ChainReachBox(ResolveRobot("planar-2"));
  for (int a = 0; a < 2; ++a) {
    EXPECT_NEAR(planar.lower[a], -1.0, 1e-8);
    EXPECT_NEAR(planar.upper[a], 1.0, 1e-8);
  }
  // One joint over [0°, 90°] of a 1 m link along +y at θ = 0: x ∈ [−1, 0], y ∈ [0, 1].
  const Chain quarter = Chain::Planar("quarter", {[] {
                                        Joint joint = PlanarJoint(1.0);
                                        joint.lower = 0.0;
                                        joint.upper = M_PI / 2;
                                        return joint;
                                      }()});
  const ReachBox arc = ChainReachBox(quarter);
  EXPECT_NEAR(arc.lower[0], -1.0, 1e-8);
  EXPECT_NEAR(arc.upper[0], 0.0, 1e-8);
  EXPECT_NEAR(arc.lower[1], 0.0, 1e-8);
  EXPECT_NEAR(arc.upper[1], 1.0, 1e-8);
}

}  // namespace
}  // namespace wsd

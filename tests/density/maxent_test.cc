// The maximum-entropy density against independent computations: a truncated Gaussian's closed form,
// moments recomputed by an independent tensor rule in x, the convexity of the dual, the grid checks,
// non-realisable moments, exact sampling against quadrature moments, the file round trip.
#include <gtest/gtest.h>

#include <cmath>

#include "wsd/density/maxent_density.h"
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

TEST(MaxEntDensity, NloptSolvesTheSameDual) {
  const Chain chain = ResolveRobot("planar-3");
  MaxEntOptions options;
  options.order = 4;
  const MaxEntFit newton = FitMaxEntDensity(chain, options);
  options.solver.solver = "nlopt:LD_LBFGS";
  options.solver.gradient_tolerance = 1e-8;
  const MaxEntFit lbfgs = FitMaxEntDensity(chain, options);
  ASSERT_TRUE(newton.solution.ok()) << newton.solution.message;
  ASSERT_TRUE(lbfgs.solution.ok()) << lbfgs.solution.message;
  EXPECT_LT((newton.solution.lambda - lbfgs.solution.lambda).cwiseAbs().maxCoeff(), 1e-5);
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

TEST(MaxEntDensity, SamplesHaveTheDensitysMoments) {
  MaxEntOptions options;
  options.order = 4;
  const MaxEntFit fit = FitMaxEntDensity(ResolveRobot("ur10e"), options);
  ASSERT_TRUE(fit.density.has_value()) << fit.solution.message;
  const long long count = 100000;
  const Eigen::MatrixXd samples = fit.density->Sample(count, 3);
  const MomentSet expected = QuadratureMoments(*fit.density, 2, 64);
  // Each moment of order <= 2 of the sample within 5 standard errors of the density's.
  for (int k = 1; k < expected.size(); ++k) {
    const Exponent& e = expected.basis().exponent(k);
    Eigen::VectorXd values = Eigen::VectorXd::Ones(count);
    for (int a = 0; a < 3; ++a) values.array() *= samples.col(a).array().pow(e[a]);
    const double mean = values.mean();
    const double error = std::sqrt((values.array() - mean).square().sum() / (count - 1) / count);
    EXPECT_LT(std::abs(mean - expected.values()[k]), 5.0 * error) << e[0] << e[1] << e[2];
  }
  EXPECT_EQ(samples, fit.density->Sample(count, 3));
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

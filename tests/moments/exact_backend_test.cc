// `exact` against closed forms (one link, two links by hand), against 1-D numerical integration,
// and against Monte Carlo within a z-score bound.
#include "wsd/moments/exact_backend.h"

#include <gtest/gtest.h>

#include "wsd/core/config_node.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {
namespace {

constexpr double kDeg = M_PI / 180.0;

Chain Planar(const std::vector<double>& lengths, const std::vector<std::pair<double, double>>& limits_deg) {
  std::vector<Joint> joints;
  for (size_t i = 0; i < lengths.size(); ++i) {
    Joint joint = PlanarJoint(lengths[i]);
    joint.lower = limits_deg[i].first * kDeg;
    joint.upper = limits_deg[i].second * kDeg;
    joints.push_back(joint);
  }
  return Chain::Planar("planar", joints);
}

// E[cos kθ], E[sin kθ] for θ ~ U[lo, hi].
double MeanCos(int k, double lo, double hi) { return (std::sin(k * hi) - std::sin(k * lo)) / (k * (hi - lo)); }
double MeanSin(int k, double lo, double hi) { return (std::cos(k * lo) - std::cos(k * hi)) / (k * (hi - lo)); }

TEST(ExactBackendTest, SingleLinkMatchesClosedForm) {
  // x = ℓ(−sin θ, cos θ), θ ~ U[lo, hi].
  const double length = 0.7, lo = -20 * kDeg, hi = 75 * kDeg;
  const MomentSet m = ExactBackend().Compute(Planar({length}, {{-20, 75}}), 2).moments;
  const double c2 = MeanCos(2, lo, hi), s2 = MeanSin(2, lo, hi);
  EXPECT_NEAR(m(1, 0), -length * MeanSin(1, lo, hi), 1e-15);
  EXPECT_NEAR(m(0, 1), length * MeanCos(1, lo, hi), 1e-15);
  EXPECT_NEAR(m(2, 0), length * length * (0.5 - 0.5 * c2), 1e-15);
  EXPECT_NEAR(m(0, 2), length * length * (0.5 + 0.5 * c2), 1e-15);
  EXPECT_NEAR(m(1, 1), -length * length * 0.5 * s2, 1e-15);
}

TEST(ExactBackendTest, SingleLinkHighOrdersMatchNumericalIntegration) {
  const double lo = -100 * kDeg, hi = 35 * kDeg;
  const int order = 10;
  const MomentSet m = ExactBackend().Compute(Planar({1.3}, {{-100, 35}}), order).moments;
  // Composite Simpson over θ with 20000 panels: error ~1e-16 for these smooth integrands.
  const int panels = 20000;
  const double h = (hi - lo) / panels;
  for (int index = 0; index < m.size(); ++index) {
    const Exponent& k = m.basis().exponent(index);
    double sum = 0.0;
    for (int j = 0; j <= panels; ++j) {
      const double theta = lo + j * h;
      const double f = std::pow(-1.3 * std::sin(theta), k[0]) * std::pow(1.3 * std::cos(theta), k[1]);
      sum += f * (j == 0 || j == panels ? 1 : (j % 2 ? 4 : 2));
    }
    EXPECT_NEAR(m.values()[index], sum * h / 3.0 / (hi - lo), 1e-12) << k[0] << "," << k[1];
  }
}

TEST(ExactBackendTest, TwoLinkOrdersOneAndTwoMatchHandDerivation) {
  const double l1 = 0.6, l2 = 0.35;
  const double a1 = -30 * kDeg, b1 = 80 * kDeg, a2 = 10 * kDeg, b2 = 140 * kDeg;
  const MomentSet m = ExactBackend().Compute(Planar({l1, l2}, {{-30, 80}, {10, 140}}), 2).moments;
  // Per joint: E[s], E[c], E[s²], E[c²], E[sc].
  const double s1 = MeanSin(1, a1, b1), c1 = MeanCos(1, a1, b1), s2 = MeanSin(1, a2, b2), c2 = MeanCos(1, a2, b2);
  const double ss1 = 0.5 - 0.5 * MeanCos(2, a1, b1), cc1 = 0.5 + 0.5 * MeanCos(2, a1, b1),
               sc1 = 0.5 * MeanSin(2, a1, b1);
  const double ss2 = 0.5 - 0.5 * MeanCos(2, a2, b2), cc2 = 0.5 + 0.5 * MeanCos(2, a2, b2),
               sc2 = 0.5 * MeanSin(2, a2, b2);
  // x = −ℓ1 s1 − ℓ2 S, y = ℓ1 c1 + ℓ2 C with S = sin(θ1 + θ2) = s1c2 + c1s2, C = c1c2 − s1s2.
  const double mean_S = s1 * c2 + c1 * s2, mean_C = c1 * c2 - s1 * s2;
  const double s1_S = ss1 * c2 + sc1 * s2, c1_C = cc1 * c2 - sc1 * s2;
  const double s1_C = sc1 * c2 - ss1 * s2, c1_S = sc1 * c2 + cc1 * s2;
  const double S_S = ss1 * cc2 + 2 * sc1 * sc2 + cc1 * ss2, C_C = cc1 * cc2 - 2 * sc1 * sc2 + ss1 * ss2;
  const double S_C = 0.5 * (MeanSin(2, a1, b1) * MeanCos(2, a2, b2) + MeanCos(2, a1, b1) * MeanSin(2, a2, b2));
  EXPECT_NEAR(m(1, 0), -l1 * s1 - l2 * mean_S, 1e-14);
  EXPECT_NEAR(m(0, 1), l1 * c1 + l2 * mean_C, 1e-14);
  EXPECT_NEAR(m(2, 0), l1 * l1 * ss1 + 2 * l1 * l2 * s1_S + l2 * l2 * S_S, 1e-14);
  EXPECT_NEAR(m(0, 2), l1 * l1 * cc1 + 2 * l1 * l2 * c1_C + l2 * l2 * C_C, 1e-14);
  EXPECT_NEAR(m(1, 1), -l1 * l1 * sc1 - l1 * l2 * (s1_C + c1_S) - l2 * l2 * S_C, 1e-14);
}

// Every moment of order <= `order` within `bound` standard errors of a Monte Carlo estimate.
void ExpectMatchesMonteCarlo(const Chain& chain, int order, long long samples, double bound) {
  const MomentSet exact = ExactBackend().Compute(chain, order).moments;
  const MomentSet sampled = MonteCarloBackend(samples, 12345, Sampler::kPseudo).Compute(chain, order).moments;
  for (int i = 1; i < exact.size(); ++i) {
    const double se = sampled.standard_errors()[i];
    ASSERT_GT(se, 0.0);
    const double z = (sampled.values()[i] - exact.values()[i]) / se;
    const Exponent& k = exact.basis().exponent(i);
    EXPECT_LT(std::fabs(z), bound) << chain.name() << " k = " << k[0] << k[1] << k[2] << " exact " << exact.values()[i]
                                   << " sampled " << sampled.values()[i];
  }
}

TEST(ExactBackendTest, Ur10eFullRangeMatchesMonteCarlo) {
  Chain chain = Chain::Planar("", {Joint{}});
  ASSERT_TRUE(MakePreset("ur10e", &chain));
  ExpectMatchesMonteCarlo(chain, 4, 2000000, 5.0);
}

TEST(ExactBackendTest, Ur10eNarrowAsymmetricLimitsMatchMonteCarlo) {
  const Chain chain = RobotFromConfig(ConfigNode::Parse(R"(
name: ur10e-narrow
convention: dh
joints:
  - {d: 0.1807, alpha: 90, limits: [-10, 35]}
  - {a: -0.6127, limits: [-120, -60]}
  - {a: -0.57155, limits: [20, 50]}
  - {d: 0.17415, alpha: 90, limits: [-95, -80]}
  - {d: 0.11985, alpha: -90, offset: 15, limits: [60, 100]}
  - {d: 0.11655, limits: [0, 5]}
tool: [0.02, -0.01, 0.05]
)",
                                                        "inline"));
  ExpectMatchesMonteCarlo(chain, 4, 2000000, 5.0);
}

TEST(ExactBackendTest, PlanarChainMatchesMonteCarloToOrderSix) {
  ExpectMatchesMonteCarlo(Planar({0.5, 0.3, 0.2, 0.4}, {{-90, 90}, {-170, 20}, {0, 120}, {-45, 45}}), 6, 2000000, 5.0);
}

}  // namespace
}  // namespace wsd

// Gauss–Legendre rules against their defining property (exact to degree 2m − 1, not 2m), the
// textbook nodes, and the closed-form characteristic function of a uniform joint.
#include "wsd/moments/quadrature_rules.h"

#include <gtest/gtest.h>

#include <cmath>

#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

TEST(GaussLegendreRule, IsExactToDegreeTwoMMinusOneAndNoFurther) {
  for (int nodes = 1; nodes <= 24; ++nodes) {
    const QuadratureRule rule = GaussLegendreRule(nodes);
    ASSERT_EQ(rule.size(), nodes);
    const int degree = ExactDegree(rule, 2 * nodes + 1, 1e-13);
    EXPECT_GE(degree, 2 * nodes - 1) << nodes << " nodes";
    // The degree-2m error, (m!)⁴ 2^{2m} / ((2m+1) ((2m)!)²), drops below the tolerance past m = 12.
    if (nodes <= 12) {
      EXPECT_EQ(degree, 2 * nodes - 1) << nodes << " nodes";
    }
  }
}

TEST(GaussLegendreRule, ReproducesTheTextbookNodes) {
  const QuadratureRule two = GaussLegendreRule(2);
  EXPECT_NEAR(two.points(0, 0), -1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(two.points(0, 1), 1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(two.weights[0], 0.5, 1e-15);
  const QuadratureRule three = GaussLegendreRule(3);
  EXPECT_NEAR(three.points(0, 0), -std::sqrt(0.6), 1e-15);
  EXPECT_EQ(three.points(0, 1), 0.0);
  EXPECT_NEAR(three.weights[0], 5.0 / 18.0, 1e-15);
  EXPECT_NEAR(three.weights[1], 8.0 / 18.0, 1e-15);
}

TEST(UniformBoxMoment, IsTheProductOfOneDimensionalMoments) {
  EXPECT_DOUBLE_EQ(UniformBoxMoment({2, 4, 0}), 1.0 / 15.0);
  EXPECT_EQ(UniformBoxMoment({2, 1}), 0.0);
}

// With enough nodes the per-joint rule reproduces φ(k) = e^{ik(c + o)} sin(kh)/(kh) of docs/mathematics.md, "Exact
// moment recursion".
TEST(RuleCharacteristics, ConvergeToTheUniformClosedForm) {
  Chain chain = ResolveRobot("ur10e");
  chain = chain.WithLimits({{-M_PI, M_PI}, {-1.0, 2.0}, {-0.1, 0.1}, {0.0, M_PI}, {-2.0, 0.5}, {-M_PI, M_PI}});
  const int order = 8;
  const CharacteristicTable rule = RuleCharacteristics(chain, GaussLegendreRule(30), order);
  const CharacteristicTable exact = UniformCharacteristics(chain, order);
  for (int i = 0; i < chain.dof(); ++i)
    for (int k = 0; k <= order; ++k)
      EXPECT_LT(std::abs(rule[i][k] - exact[i][k]), 1e-14) << "joint " << i << " k " << k;
}

}  // namespace
}  // namespace wsd

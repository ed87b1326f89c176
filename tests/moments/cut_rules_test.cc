// CUT rules: each rule of the table integrates every monomial up to its degree exactly, has the
// point count of its families, positive weights and points in the box; the check values of docs/mathematics.md, "CUT
// rules" (closed-form CUT4 for n = 2 … 5, the CUT6 set for n = 3) are reproduced; 1-D rules are Gauss–Legendre's; and
// the (order, n) without a positive-weight rule are pinned.
#include "wsd/moments/cut_rules.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace wsd {
namespace {

// Point count of a family from its definition: C(n, m) supports × 2^m signs (× m scaled entries).
int ExpectedPoints(const CutFamily& family, int dim) {
  if (family.kind == CutFamilyKind::kCentre) return 1;
  long long supports = 1;
  for (int j = 0; j < family.nonzeros; ++j) supports = supports * (dim - j) / (j + 1);
  const long long points = supports << family.nonzeros;
  return static_cast<int>(family.kind == CutFamilyKind::kScaledConjugate ? family.nonzeros * points : points);
}

// The table has no positive-weight rule here (see the search notes in cut_rules.cc).
bool IsGap(int order, int dim) { return order == 8 && dim == 6; }

struct OrderAndDim {
  int order, dim;
};

class CutRuleTable : public ::testing::TestWithParam<OrderAndDim> {};

TEST_P(CutRuleTable, IntegratesEveryMonomialUpToItsDegree) {
  const auto [order, dim] = GetParam();
  const CutRule* cut = FindCutRule(order, dim);
  if (IsGap(order, dim)) {
    EXPECT_EQ(cut, nullptr);
    return;
  }
  ASSERT_NE(cut, nullptr);
  const QuadratureRule& rule = cut->rule;
  EXPECT_GE(ExactDegree(rule, order + 1, 1e-12), order + 1) << DescribeCutRule(*cut);
  int points = 0;
  for (const CutFamily& family : cut->families) {
    EXPECT_EQ(family.points, ExpectedPoints(family, dim));
    EXPECT_GT(family.weight, 0.0);
    points += family.points;
  }
  EXPECT_EQ(rule.size(), points);
  EXPECT_NEAR(rule.weights.sum(), 1.0, 1e-13);
  EXPECT_GT(rule.weights.minCoeff(), 0.0);
  EXPECT_LE(rule.points.cwiseAbs().maxCoeff(), 1.0);
}

std::vector<OrderAndDim> AllCases() {
  std::vector<OrderAndDim> cases;
  for (int order : CutOrders())
    for (int dim = 1; dim <= kMaxCutDim; ++dim) cases.push_back({order, dim});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllOrdersAndDims, CutRuleTable, ::testing::ValuesIn(AllCases()),
                         [](const ::testing::TestParamInfo<OrderAndDim>& info) {
                           return "cut" + std::to_string(info.param.order) + "_n" + std::to_string(info.param.dim);
                         });

// docs/mathematics.md, "CUT rules": r1 = √((4+5n)/30), w1 = 40/(4+5n)² on the axes, r2 = √((4+5n)/(15n−12)),
// w2 = 2^{−n}(4−5n)²/(4+5n)² on the 2^n diagonals.
TEST(CutRule, Cut4MatchesTheClosedForm) {
  for (int n = 2; n <= 5; ++n) {
    const CutRule* cut = FindCutRule(4, n);
    ASSERT_NE(cut, nullptr);
    ASSERT_EQ(cut->families.size(), 2u);
    const double s = 4.0 + 5.0 * n;
    const CutFamily& axes = cut->families[0];
    const CutFamily& diagonals = cut->families[1];
    ASSERT_EQ(axes.nonzeros, 1);
    ASSERT_EQ(diagonals.nonzeros, n);
    EXPECT_NEAR(axes.radius, std::sqrt(s / 30.0), 1e-12) << n;
    EXPECT_NEAR(axes.weight, 40.0 / (s * s), 1e-12) << n;
    EXPECT_NEAR(diagonals.radius, std::sqrt(s / (15.0 * n - 12.0)), 1e-12) << n;
    EXPECT_NEAR(diagonals.weight, std::ldexp((4.0 - 5.0 * n) * (4.0 - 5.0 * n) / (s * s), -n), 1e-12) << n;
  }
}

// The closed form needs r1 = √(34/30) > 1 at n = 6: no CUT4 on axes and diagonals inside the box.
TEST(CutRule, Cut4AxesAndDiagonalsLeaveTheBoxInSixDimensions) {
  const std::vector<CutFamilySpec> layout = {{CutFamilyKind::kConjugate, 1}, {CutFamilyKind::kConjugate, 6}};
  EXPECT_FALSE(SolveCutLayout(4, 6, layout).has_value());
  EXPECT_TRUE(SolveCutLayout(4, 5, {{CutFamilyKind::kConjugate, 1}, {CutFamilyKind::kConjugate, 5}}).has_value());
}

// docs/mathematics.md, "CUT rules", check value: uniform CUT6, n = 3, 35 points; radii (axes, diagonals, m = 2
// conjugates, second diagonals) ≈ (0.92819, 0.59082, 0.92213, 1), weights ≈ (0.036405, 0.061823,
// 0.012048, 0.002), centre weight 1 − the rest.
TEST(CutRule, Cut6ReproducesTheThreeDimensionalCheckValues) {
  const CutRule* cut = FindCutRule(6, 3);
  ASSERT_NE(cut, nullptr);
  EXPECT_EQ(cut->rule.size(), 35);
  double radius[4] = {0, 0, 0, 0}, weight[4] = {0, 0, 0, 0}, centre = -1.0;
  for (const CutFamily& family : cut->families) {
    if (family.kind == CutFamilyKind::kCentre) {
      centre = family.weight;
      continue;
    }
    const int slot = family.nonzeros == 1 ? 0 : family.nonzeros == 2 ? 2 : family.radius == 1.0 ? 3 : 1;
    radius[slot] = family.radius;
    weight[slot] = family.weight;
  }
  const double expected_radius[4] = {0.92819, 0.59082, 0.92213, 1.0};
  const double expected_weight[4] = {0.036405, 0.061823, 0.012048, 0.002};
  for (int slot = 0; slot < 4; ++slot) {
    EXPECT_NEAR(radius[slot], expected_radius[slot], 6e-6) << slot;
    EXPECT_NEAR(weight[slot], expected_weight[slot], 6e-7) << slot;
  }
  EXPECT_NEAR(centre, 1.0 - 6 * weight[0] - 8 * weight[1] - 12 * weight[2] - 8 * weight[3], 1e-14);
}

// In one dimension every family is ±r: the (K/2 + 1)-point rule exact to degree K + 1 is unique,
// the Gauss–Legendre rule.
TEST(CutRule, OneDimensionalRulesAreGaussLegendre) {
  for (int order : CutOrders()) {
    const CutRule* cut = FindCutRule(order, 1);
    ASSERT_NE(cut, nullptr);
    const QuadratureRule legendre = GaussLegendreRule(order / 2 + 1);
    ASSERT_EQ(cut->rule.size(), legendre.size());
    std::vector<std::pair<double, double>> nodes;
    for (int j = 0; j < cut->rule.size(); ++j) nodes.push_back({cut->rule.points(0, j), cut->rule.weights[j]});
    std::sort(nodes.begin(), nodes.end());
    for (int j = 0; j < legendre.size(); ++j) {
      EXPECT_NEAR(nodes[j].first, legendre.points(0, j), 1e-12) << order;
      EXPECT_NEAR(nodes[j].second, legendre.weights[j], 1e-12) << order;
    }
  }
}

TEST(CutRule, OutsideTheTableThereIsNoRule) {
  EXPECT_EQ(FindCutRule(4, kMaxCutDim + 1), nullptr);
  EXPECT_EQ(FindCutRule(10, 2), nullptr);
}

}  // namespace
}  // namespace wsd

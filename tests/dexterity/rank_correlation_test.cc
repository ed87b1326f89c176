// Spearman's ρ against its closed form 1 − 6 Σ d² / (n (n² − 1)) on untied data, and the tie rule.
#include "wsd/dexterity/rank_correlation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "wsd/core/rng.h"

namespace wsd {
namespace {

TEST(RankCorrelationTest, AverageRanksOfTies) {
  const std::vector<double> ranks = AverageRanks({3.0, 1.0, 3.0, 2.0, 3.0});
  const std::vector<double> expected = {4.0, 1.0, 4.0, 2.0, 4.0};
  EXPECT_EQ(ranks, expected);
}

TEST(RankCorrelationTest, MatchesTheClosedFormOnUntiedData) {
  Xoshiro256 rng(3);
  const int n = 200;
  std::vector<double> a(n), b(n);
  for (int k = 0; k < n; ++k) {
    a[k] = rng.Uniform();
    b[k] = a[k] + 0.5 * rng.Normal();
  }
  // Independent ranks by counting smaller values.
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    int rank_a = 1, rank_b = 1;
    for (int m = 0; m < n; ++m) {
      rank_a += a[m] < a[k] ? 1 : 0;
      rank_b += b[m] < b[k] ? 1 : 0;
    }
    sum += static_cast<double>(rank_a - rank_b) * (rank_a - rank_b);
  }
  EXPECT_NEAR(SpearmanCorrelation(a, b), 1.0 - 6.0 * sum / (n * (static_cast<double>(n) * n - 1.0)), 1e-12);
}

TEST(RankCorrelationTest, MonotoneMapsGiveOneAndMinusOne) {
  std::vector<double> a, up, down;
  for (int k = 0; k < 50; ++k) {
    a.push_back(0.1 * k - 2.0);
    up.push_back(std::exp(a.back()));
    down.push_back(-a.back() * a.back() * a.back());
  }
  EXPECT_NEAR(SpearmanCorrelation(a, up), 1.0, 1e-12);
  EXPECT_NEAR(SpearmanCorrelation(a, down), -1.0, 1e-12);
  EXPECT_TRUE(std::isnan(SpearmanCorrelation(a, std::vector<double>(50, 1.0))));
}

}  // namespace
}  // namespace wsd

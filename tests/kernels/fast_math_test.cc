#include "wsd/kernels/fast_math.h"

#include <gtest/gtest.h>

#include "wsd/core/rng.h"

namespace wsd {
namespace {

TEST(FastMathTest, SinCosAgreesWithLibmToAFewUlp) {
  Xoshiro256 random(11);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = (random.Uniform() - 0.5) * 2.0 * (i % 2 ? 10.0 : 1000.0);
    const auto [s, c] = FastSinCos(x);
    worst = std::max({worst, std::fabs(s - std::sin(x)), std::fabs(c - std::cos(x))});
  }
  EXPECT_LT(worst, 1e-13);
  for (double x : {0.0, M_PI / 4, M_PI / 2, M_PI, -M_PI, 3 * M_PI / 2}) {
    const auto [s, c] = FastSinCos(x);
    EXPECT_NEAR(s, std::sin(x), 1e-15);
    EXPECT_NEAR(c, std::cos(x), 1e-15);
  }
}

}  // namespace
}  // namespace wsd

namespace wsd {
namespace {

TEST(FastAtan2Test, MatchesTheLibraryInEveryOctantAndOnTheAxes) {
  Xoshiro256 random(17);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = 2 * random.Uniform() - 1, x = 2 * random.Uniform() - 1;
    worst = std::max(worst, std::abs(FastAtan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LT(worst, 1e-15);  // a few ulp of values up to π
  for (const auto& [y, x] : std::vector<std::pair<double, double>>{
           {0, 1}, {1, 0}, {0, -1}, {-1, 0}, {1, 1}, {-1, -1}, {1e-300, 1}, {1, 1e-300}, {0.4142135623730950, 1}})
    EXPECT_NEAR(FastAtan2(y, x), std::atan2(y, x), 1e-15) << y << ", " << x;
  EXPECT_EQ(FastAtan2(0.0, 0.0), 0.0);
}

}  // namespace
}  // namespace wsd

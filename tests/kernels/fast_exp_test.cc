// FastExp (kernels/fast_math.h) against std::exp over its stated domain [−700, 700] with its stated error
// (a few ulp: here at most 4 ulp relative, 4 · 2^-52), and its clamp below −700.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "wsd/core/rng.h"
#include "wsd/kernels/fast_math.h"

namespace wsd {
namespace {

constexpr double kBound = 4.0 * std::numeric_limits<double>::epsilon();

double RelativeError(double x) { return std::fabs(FastExp(x) - std::exp(x)) / std::exp(x); }

TEST(FastExpTest, AgreesWithStdExpToAFewUlpOverItsDomain) {
  Xoshiro256 random(5);
  double worst = 0.0;
  for (int i = 0; i < 400000; ++i) {
    // Half the points over the whole domain, half on [−2, 2] where the reduction is trivial.
    const double x = i % 2 ? 1400.0 * random.Uniform() - 700.0 : 4.0 * random.Uniform() - 2.0;
    worst = std::max(worst, RelativeError(x));
  }
  EXPECT_LE(worst, kBound);
  for (double x :
       {-700.0, -699.999, -1.0, -0.5 * M_LN2, -1e-300, 0.0, 1e-300, 0.5 * M_LN2, M_LN2, 1.0, 10.0, 699.999, 700.0}) {
    EXPECT_LE(RelativeError(x), kBound) << x;
  }
  EXPECT_EQ(FastExp(0.0), 1.0);
  // Across each reduction boundary (x = (n + ½) ln 2) the result stays monotone.
  for (int n = -20; n <= 20; ++n) {
    const double edge = (n + 0.5) * M_LN2;
    EXPECT_LE(FastExp(std::nextafter(edge, -INFINITY)), FastExp(std::nextafter(edge, INFINITY))) << n;
  }
}

TEST(FastExpTest, InputsBelowTheDomainAreClampedToMinus700) {
  EXPECT_EQ(FastExp(-700.5), FastExp(-700.0));
  EXPECT_EQ(FastExp(-1e6), FastExp(-700.0));
  EXPECT_EQ(FastExp(-INFINITY), FastExp(-700.0));
  EXPECT_GT(FastExp(-1e6), 0.0);
  EXPECT_LE(std::fabs(FastExp(-1e6) - std::exp(-700.0)) / std::exp(-700.0), kBound);
}

}  // namespace
}  // namespace wsd

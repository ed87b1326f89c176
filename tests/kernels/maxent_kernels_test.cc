// The separable tensor-grid sums and the exponential-polynomial log-density kernel against
// brute-force sums, a naive evaluation and finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "wsd/core/rng.h"
#include "wsd/kernels/polynomial_log_density.h"
#include "wsd/kernels/tensor_grid.h"

namespace wsd {
namespace {

// A random table of degree `degree` at `nodes` nodes.
std::vector<double> RandomTable(int degree, int nodes, Xoshiro256& rng) {
  std::vector<double> table((degree + 1) * nodes);
  for (double& t : table) t = 2.0 * rng.Uniform() - 1.0;
  return table;
}

long long Power(int base, int exponent) {
  long long p = 1;
  for (int i = 0; i < exponent; ++i) p *= base;
  return p;
}

class TensorGridTest : public ::testing::TestWithParam<int> {};

TEST_P(TensorGridTest, ExpandAndContractEqualBruteForceSums) {
  const int dim = GetParam(), order = 4, degree = 7, n = 5;
  Xoshiro256 rng(3);
  const std::vector<double> table = RandomTable(degree, n, rng);
  const int side = order + 1, moment_side = degree + 1;
  std::vector<double> c(Power(side, dim));
  for (double& value : c) value = 2.0 * rng.Uniform() - 1.0;
  const long long points = Power(n, dim);
  std::vector<double> f(points), q(points);
  for (double& value : q) value = rng.Uniform();
  TensorExpand(dim, order, n, table.data(), c.data(), f.data());
  std::vector<double> moments(Power(moment_side, dim));
  TensorContract(dim, degree, n, table.data(), q.data(), moments.data());
  auto t = [&](int d, int i) { return table[d * n + i]; };
  for (long long p = 0; p < points; ++p) {
    const int i0 = static_cast<int>(dim == 2 ? p / n : p / (n * n)),
              i1 = static_cast<int>(dim == 2 ? p % n : (p / n) % n);
    const int i2 = static_cast<int>(p % n);
    double expected = 0.0;
    for (int k0 = 0; k0 <= order; ++k0) {
      for (int k1 = 0; k0 + k1 <= order; ++k1) {
        if (dim == 2) {
          expected += c[k0 * side + k1] * t(k0, i0) * t(k1, i1);
          continue;
        }
        for (int k2 = 0; k0 + k1 + k2 <= order; ++k2) {
          expected += c[(k0 * side + k1) * side + k2] * t(k0, i0) * t(k1, i1) * t(k2, i2);
        }
      }
    }
    EXPECT_NEAR(f[p], expected, 1e-13) << "point " << p;
  }
  for (int k0 = 0; k0 <= degree; ++k0) {
    for (int k1 = 0; k1 < moment_side; ++k1) {
      for (int k2 = 0; k2 < (dim == 2 ? 1 : moment_side); ++k2) {
        const bool used = k0 + k1 + k2 <= degree;
        double expected = 0.0;
        for (long long p = 0; used && p < points; ++p) {
          const int i0 = static_cast<int>(dim == 2 ? p / n : p / (n * n));
          const int i1 = static_cast<int>(dim == 2 ? p % n : (p / n) % n), i2 = static_cast<int>(p % n);
          expected += q[p] * t(k0, i0) * t(k1, i1) * (dim == 2 ? 1.0 : t(k2, i2));
        }
        const long long index = dim == 2 ? k0 * moment_side + k1 : (k0 * moment_side + k1) * moment_side + k2;
        EXPECT_NEAR(moments[index], expected, 1e-12) << k0 << " " << k1 << " " << k2;
      }
    }
  }
}

TEST_P(TensorGridTest, ExpWeightsIsTheWeightedExponential) {
  const int dim = GetParam(), n = 6;
  Xoshiro256 rng(5);
  std::vector<double> weights(n), f(Power(n, dim)), q(f.size());
  for (double& w : weights) w = rng.Uniform();
  for (double& value : f) value = -30.0 * rng.Uniform();
  const double total = ExpWeights(dim, n, weights.data(), f.data(), -1.5, q.data());
  double expected_total = 0.0;
  for (long long p = 0; p < static_cast<long long>(f.size()); ++p) {
    double w = weights[p % n] * weights[(p / n) % n];
    if (dim == 3) w *= weights[p / (n * n)];
    const double expected = w * std::exp(f[p] + 1.5);
    EXPECT_NEAR(q[p], expected, 1e-15 * expected);
    expected_total += expected;
  }
  EXPECT_NEAR(total, expected_total, 1e-14 * expected_total);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, TensorGridTest, ::testing::Values(2, 3));

// Σ c_k z^k by powers, the exponents visited in Horner order.
double NaivePolynomial(int dim, int order, const std::vector<double>& horner, const double* z) {
  double sum = 0.0;
  for (int position = 0; position < static_cast<int>(horner.size()); ++position) {
    int k[3] = {0, 0, 0};
    HornerExponent(dim, order, position, k);
    sum += horner[position] * std::pow(z[0], k[0]) * std::pow(z[1], k[1]) * (dim == 3 ? std::pow(z[2], k[2]) : 1.0);
  }
  return sum;
}

class PolynomialKernelTest : public ::testing::TestWithParam<int> {};

TEST_P(PolynomialKernelTest, LogDensityGradientAndBoundAgreeWithIndependentEvaluations) {
  const int dim = GetParam(), order = 6;
  Xoshiro256 rng(11);
  std::vector<double> horner(PolynomialTermCount(dim, order));
  for (double& c : horner) c = 2.0 * rng.Uniform() - 1.0;
  // The partial derivatives' Horner arrays from the same exponent list.
  std::vector<std::vector<double>> derivative(dim, std::vector<double>(PolynomialTermCount(dim, order - 1), 0.0));
  for (int position = 0; position < static_cast<int>(horner.size()); ++position) {
    int k[3] = {0, 0, 0};
    HornerExponent(dim, order, position, k);
    for (int a = 0; a < dim; ++a) {
      if (k[a] == 0) continue;
      int lowered[3] = {k[0], k[1], k[2]};
      --lowered[a];
      for (int p = 0; p < PolynomialTermCount(dim, order - 1); ++p) {
        int e[3] = {0, 0, 0};
        HornerExponent(dim, order - 1, p, e);
        if (e[0] == lowered[0] && e[1] == lowered[1] && (dim == 2 || e[2] == lowered[2]))
          derivative[a][p] += k[a] * horner[position];
      }
    }
  }
  const double* derivative_rows[3] = {derivative[0].data(), derivative[1].data(),
                                      dim == 3 ? derivative[2].data() : nullptr};
  const double center[3] = {0.1, -0.2, 0.3}, lower[3] = {-1.0, -2.0, -0.5}, upper[3] = {1.2, 1.8, 1.1};
  const double transform[9] = {0.9, 0.1, 0.0, -0.2, 0.8, 0.1, 0.05, 0.0, 1.1};
  std::vector<double> transform_rows(dim * dim);
  for (int a = 0; a < dim; ++a) {
    for (int b = 0; b < dim; ++b) transform_rows[a * dim + b] = transform[a * 3 + b];
  }
  const PolynomialDensityView view{dim,   order, horner.data(), derivative_rows, center, transform_rows.data(), lower,
                                   upper, 0.7};
  const int count = 37;  // two full blocks and a partial one
  std::vector<std::vector<double>> x(dim, std::vector<double>(count));
  for (int n = 0; n < count; ++n) {
    for (int a = 0; a < dim; ++a) x[a][n] = lower[a] - 0.2 + (upper[a] - lower[a] + 0.4) * rng.Uniform();
  }
  x[0][3] = std::numeric_limits<double>::infinity();
  x[1][4] = std::numeric_limits<double>::quiet_NaN();
  const double* columns[3] = {x[0].data(), x[1].data(), dim == 3 ? x[2].data() : nullptr};
  std::vector<double> out(count);
  std::vector<std::vector<double>> gradient(dim, std::vector<double>(count));
  double* gradient_rows[3] = {gradient[0].data(), gradient[1].data(), dim == 3 ? gradient[2].data() : nullptr};
  PolynomialLogDensities(view, columns, count, out.data(), gradient_rows);
  auto log_density = [&](const double* point) {
    for (int a = 0; a < dim; ++a) {
      if (!(point[a] >= lower[a] && point[a] <= upper[a])) return -std::numeric_limits<double>::infinity();
    }
    double z[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < dim; ++a) {
      for (int b = 0; b < dim; ++b) z[a] += transform_rows[a * dim + b] * (point[b] - center[b]);
    }
    return NaivePolynomial(dim, order, horner, z) - 0.7;
  };
  int inside = 0;
  for (int n = 0; n < count; ++n) {
    double point[3] = {x[0][n], x[1][n], dim == 3 ? x[2][n] : 0.0};
    const double expected = log_density(point);
    if (!std::isfinite(expected)) {
      EXPECT_EQ(out[n], -std::numeric_limits<double>::infinity()) << n;
      continue;
    }
    ++inside;
    EXPECT_NEAR(out[n], expected, 1e-12 * (1.0 + std::abs(expected))) << n;
    for (int a = 0; a < dim; ++a) {
      const double h = 1e-6;
      double up[3] = {point[0], point[1], point[2]}, down[3] = {point[0], point[1], point[2]};
      up[a] += h;
      down[a] -= h;
      if (!std::isfinite(log_density(up)) || !std::isfinite(log_density(down))) continue;
      EXPECT_NEAR(gradient[a][n], (log_density(up) - log_density(down)) / (2 * h),
                  1e-6 * (1.0 + std::abs(gradient[a][n])));
    }
  }
  EXPECT_GT(inside, count / 3);
  // The interval bound holds at random points of a box and is finite.
  const double lo[3] = {-0.3, 0.1, -0.9}, hi[3] = {0.2, 0.6, -0.4};
  const double bound = PolynomialUpperBound(dim, order, horner.data(), lo, hi);
  for (int trial = 0; trial < 2000; ++trial) {
    double z[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < dim; ++a) z[a] = lo[a] + (hi[a] - lo[a]) * rng.Uniform();
    EXPECT_LE(PolynomialAt(dim, order, horner.data(), z), bound);
    EXPECT_NEAR(PolynomialAt(dim, order, horner.data(), z), NaivePolynomial(dim, order, horner, z), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, PolynomialKernelTest, ::testing::Values(2, 3));

}  // namespace
}  // namespace wsd

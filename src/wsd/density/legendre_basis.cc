#include "wsd/density/legendre_basis.h"

#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/moments/quadrature_rules.h"

namespace wsd {

LegendreBasis::LegendreBasis(int dim, int order) : functions_(dim, order) {
  WSD_CHECK((dim == 2 || dim == 3) && order >= 1 && order <= kMaxMomentOrder, "a 2-D or 3-D basis of order 1 … 12");
  const int top = 2 * order, side = top + 1;
  // Monomial coefficients of P_n by (n + 1) P_{n+1} = (2n + 1) t P_n − n P_{n−1}, then scaled by √(2n + 1).
  std::vector<double> plain(static_cast<std::size_t>(side) * side, 0.0);
  plain[0] = 1.0;
  if (top >= 1) plain[side + 1] = 1.0;
  for (int n = 1; n < top; ++n) {
    for (int j = 0; j <= n + 1; ++j) {
      const double up = j >= 1 ? (2.0 * n + 1.0) * plain[n * side + j - 1] : 0.0;
      plain[(n + 1) * side + j] = (up - n * plain[(n - 1) * side + j]) / (n + 1.0);
    }
  }
  coefficients_.resize(plain.size());
  for (int n = 0; n <= top; ++n) {
    for (int j = 0; j <= top; ++j) coefficients_[n * side + j] = std::sqrt(2.0 * n + 1.0) * plain[n * side + j];
  }
  // γ_{mnl} by a Gauss–Legendre rule exact to degree 4D (weights sum to 1: the ½ of the definition).
  const QuadratureRule rule = GaussLegendreRule(2 * order + 1);
  std::vector<double> nodes(rule.size());
  for (int i = 0; i < rule.size(); ++i) nodes[i] = rule.points(0, i);
  const std::vector<double> table = Table(top, nodes);
  const int count = rule.size();
  products_.assign(static_cast<std::size_t>(order + 1) * (order + 1) * side, 0.0);
  for (int m = 0; m <= order; ++m) {
    for (int n = 0; n <= order; ++n) {
      for (int l = std::abs(m - n); l <= m + n; l += 2) {
        double sum = 0.0;
        for (int i = 0; i < count; ++i)
          sum += rule.weights[i] * table[m * count + i] * table[n * count + i] * table[l * count + i];
        products_[(m * (order + 1) + n) * side + l] = sum;
      }
    }
  }
}

double LegendreBasis::Product(int m, int n, int l) const {
  return products_[(m * (order() + 1) + n) * (2 * order() + 1) + l];
}

Eigen::VectorXd LegendreBasis::BasisMoments(const Eigen::VectorXd& raw_moments, const MonomialBasis& raw_basis) const {
  WSD_CHECK(raw_basis.dim() == dim() && raw_basis.order() >= order(), "raw moments of the basis' dimension and order");
  Eigen::VectorXd moments(size());
  for (int index = 0; index < size(); ++index) {
    const Exponent& k = functions_.exponent(index);
    double sum = 0.0;
    for (int j0 = 0; j0 <= k[0]; ++j0) {
      for (int j1 = 0; j1 <= k[1]; ++j1) {
        for (int j2 = 0; j2 <= k[2]; ++j2) {
          const double weight = Coefficient(k[0], j0) * Coefficient(k[1], j1) * Coefficient(k[2], j2);
          if (weight != 0.0) sum += weight * raw_moments[raw_basis.Index(j0, j1, j2)];
        }
      }
    }
    moments[index] = sum;
  }
  return moments;
}

Eigen::VectorXd LegendreBasis::ToMonomials(const Eigen::VectorXd& lambda) const {
  WSD_CHECK(lambda.size() == size(), "one coefficient per basis function");
  Eigen::VectorXd monomials = Eigen::VectorXd::Zero(size());
  for (int index = 0; index < size(); ++index) {
    if (lambda[index] == 0.0) continue;
    const Exponent& k = functions_.exponent(index);
    for (int j0 = 0; j0 <= k[0]; ++j0) {
      for (int j1 = 0; j1 <= k[1]; ++j1) {
        for (int j2 = 0; j2 <= k[2]; ++j2) {
          const double weight = Coefficient(k[0], j0) * Coefficient(k[1], j1) * Coefficient(k[2], j2);
          if (weight != 0.0) monomials[functions_.Index(j0, j1, j2)] += lambda[index] * weight;
        }
      }
    }
  }
  return monomials;
}

std::vector<double> LegendreBasis::Table(int degree, const std::vector<double>& nodes) {
  const std::size_t n = nodes.size();
  std::vector<double> table((degree + 1) * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = nodes[i];
    double previous = 1.0, current = t;
    table[i] = 1.0;
    if (degree >= 1) table[n + i] = std::sqrt(3.0) * t;
    for (int d = 1; d < degree; ++d) {
      const double next = ((2.0 * d + 1.0) * t * current - d * previous) / (d + 1.0);
      previous = current;
      current = next;
      table[(d + 1) * n + i] = std::sqrt(2.0 * d + 3.0) * next;
    }
  }
  return table;
}

}  // namespace wsd

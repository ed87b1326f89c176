#include "wsd/moments/quadrature_rules.h"

#include <cmath>
#include <functional>

#include "wsd/core/errors.h"

namespace wsd {

QuadratureRule GaussLegendreRule(int nodes) {
  WSD_CHECK(nodes >= 1, "a Gauss-Legendre rule needs at least one node");
  QuadratureRule rule{Eigen::MatrixXd(1, nodes), Eigen::VectorXd(nodes)};
  for (int j = 0; j < (nodes + 1) / 2; ++j) {
    double x = std::cos(M_PI * (j + 0.75) / (nodes + 0.5));  // Tricomi's estimate of the j-th root
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      // P_m(x) and P_m'(x) by the three-term recurrence (k+1) P_{k+1} = (2k+1) x P_k − k P_{k−1}.
      double p = 1.0, previous = 0.0;
      for (int k = 0; k < nodes; ++k) {
        const double next = ((2 * k + 1) * x * p - k * previous) / (k + 1);
        previous = p;
        p = next;
      }
      derivative = nodes * (x * p - previous) / (x * x - 1.0);
      const double step = p / derivative;
      x -= step;
      if (std::fabs(step) < 1e-16) break;
    }
    const double weight = 1.0 / ((1.0 - x * x) * derivative * derivative);
    rule.points(0, j) = -x;
    rule.points(0, nodes - 1 - j) = x;
    rule.weights[j] = rule.weights[nodes - 1 - j] = weight;
  }
  if (nodes % 2 == 1) rule.points(0, nodes / 2) = 0.0;
  return rule;
}

double UniformBoxMoment(const std::vector<int>& exponents) {
  double value = 1.0;
  for (int e : exponents) value *= e % 2 == 1 ? 0.0 : 1.0 / (e + 1);
  return value;
}

int ExactDegree(const QuadratureRule& rule, int max_degree, double tolerance) {
  const int dim = rule.dim();
  int exact = -1;
  std::vector<int> exponents(dim, 0);
  for (int degree = 0; degree <= max_degree; ++degree) {
    bool all_exact = true;
    // Every exponent vector of total `degree`, by recursion over the coordinates.
    std::function<void(int, int)> visit = [&](int axis, int left) {
      if (axis == dim - 1) {
        exponents[axis] = left;
        double sum = 0.0;
        for (int j = 0; j < rule.size(); ++j) {
          double term = rule.weights[j];
          for (int i = 0; i < dim; ++i) term *= std::pow(rule.points(i, j), exponents[i]);
          sum += term;
        }
        if (std::fabs(sum - UniformBoxMoment(exponents)) > tolerance) all_exact = false;
        return;
      }
      for (int e = 0; e <= left && all_exact; ++e) {
        exponents[axis] = e;
        visit(axis + 1, left - e);
      }
    };
    visit(0, degree);
    if (!all_exact) break;
    exact = degree;
  }
  return exact;
}

CharacteristicTable RuleCharacteristics(const Chain& chain, const QuadratureRule& rule, int order) {
  WSD_CHECK(rule.dim() == 1, "a per-joint rule is one-dimensional");
  const std::vector<double> weights(rule.weights.data(), rule.weights.data() + rule.size());
  CharacteristicTable table;
  for (const Joint& joint : chain.joints()) {
    const double centre = 0.5 * (joint.lower + joint.upper), half_width = 0.5 * (joint.upper - joint.lower);
    std::vector<double> angles(rule.size());
    for (int j = 0; j < rule.size(); ++j) angles[j] = centre + half_width * rule.points(0, j);
    table.push_back(RuleCharacteristic(joint.type, angles, weights, joint.offset, order));
  }
  return table;
}

}  // namespace wsd

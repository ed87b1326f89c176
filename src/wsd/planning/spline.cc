#include "wsd/planning/spline.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "wsd/core/errors.h"

namespace wsd {
namespace {

// d^order/dt^order of t^power.
double MonomialDerivative(int power, int order, double t) {
  if (order > power) return 0.0;
  double value = 1.0;
  for (int i = 0; i < order; ++i) value *= power - i;
  for (int i = 0; i < power - order; ++i) value *= t;
  return value;
}

// Maps [p0, v0, a0, j0, p1, v1, a1, j1] to the 8 monomial coefficients of the septic Hermite.
Eigen::Matrix<double, 8, 8> HermiteInverse() {
  Eigen::Matrix<double, 8, 8> constraints;
  for (int end = 0; end < 2; ++end) {
    for (int order = 0; order < 4; ++order) {
      for (int power = 0; power < 8; ++power)
        constraints(4 * end + order, power) = MonomialDerivative(power, order, end);
    }
  }
  return constraints.inverse();
}

}  // namespace

JointSpline::JointSpline(const std::vector<Eigen::VectorXd>& waypoints) {
  WSD_CHECK(waypoints.size() >= 2, "a spline needs at least two waypoints");
  dof_ = static_cast<int>(waypoints[0].size());
  const int n = static_cast<int>(waypoints.size()) - 1;
  std::vector<Eigen::VectorXd> velocity(n + 1, Eigen::VectorXd::Zero(dof_));
  std::vector<Eigen::VectorXd> acceleration(n + 1, Eigen::VectorXd::Zero(dof_));
  for (int k = 1; k < n; ++k) {
    velocity[k] = 0.5 * (waypoints[k + 1] - waypoints[k - 1]);
    acceleration[k] = waypoints[k + 1] - 2.0 * waypoints[k] + waypoints[k - 1];
  }
  static const Eigen::Matrix<double, 8, 8> inverse = HermiteInverse();
  for (int k = 0; k < n; ++k) {
    Eigen::MatrixXd conditions(8, dof_);
    conditions.row(0) = waypoints[k].transpose();
    conditions.row(1) = velocity[k].transpose();
    conditions.row(2) = acceleration[k].transpose();
    conditions.row(3).setZero();
    conditions.row(4) = waypoints[k + 1].transpose();
    conditions.row(5) = velocity[k + 1].transpose();
    conditions.row(6) = acceleration[k + 1].transpose();
    conditions.row(7).setZero();
    coefficients_.push_back((inverse * conditions).transpose());
  }
}

Eigen::VectorXd JointSpline::Evaluate(double s, int order) const {
  WSD_CHECK(order >= 0 && order <= 3, "derivative order 0 … 3");
  s = std::clamp(s, 0.0, static_cast<double>(segments()));
  const int k = std::min(static_cast<int>(std::floor(s)), segments() - 1);
  const double t = s - k;
  Eigen::VectorXd basis(8);
  for (int power = 0; power < 8; ++power) basis[power] = MonomialDerivative(power, order, t);
  return coefficients_[k] * basis;
}

}  // namespace wsd

// The joint spline of docs/mathematics.md, "Planning": through the waypoints θ_0 … θ_n at knots s = 0, 1, …, n, C³
// continuous, with velocity, acceleration and jerk zero at both ends.
//
// Each segment [k, k+1] is the septic Hermite polynomial matching position, first, second and
// third derivative (in s) at both knots, so the spline is C³ by construction. Knot derivatives:
// interior  θ'_k = (θ_{k+1} − θ_{k−1}) / 2,  θ''_k = θ_{k+1} − 2θ_k + θ_{k−1},  θ'''_k = 0;
// ends      θ' = θ'' = θ''' = 0.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace wsd {

class JointSpline {
 public:
  // At least two waypoints, all of the same length.
  explicit JointSpline(const std::vector<Eigen::VectorXd>& waypoints);

  int segments() const { return static_cast<int>(coefficients_.size()); }  // n
  int dof() const { return dof_; }
  // d^order θ / ds^order at s (clamped to [0, n]); order 0 … 3.
  Eigen::VectorXd Evaluate(double s, int order = 0) const;

 private:
  int dof_;
  // Per segment: dof × 8 monomial coefficients in the local parameter t = s − k ∈ [0, 1].
  std::vector<Eigen::MatrixXd> coefficients_;
};

}  // namespace wsd

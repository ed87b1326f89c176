// The known weakness of low-order CUT, pinned: with very narrow joint ranges the end-effector
// coordinates are nearly polynomial of low degree in the joint angles, so CUT is near-exact; with
// full ±180° joints φ(k) = sin(kπ)/(kπ) is far from any low-degree polynomial rule and CUT is not.
// Reference: `exact`; error: MaxRelativeErrorPerOrder at order 4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/cut_rules.h"
#include "wsd/moments/moment_backend.h"
#include "wsd/moments/quadrature_rules.h"

namespace wsd {
namespace {

double OrderFourError(const std::string& backend, const Chain& chain) {
  const MomentSet reference = MomentBackend::Create("exact")->Compute(chain, 4).moments;
  const MomentSet estimate = MomentBackend::Create(backend)->Compute(chain, 4).moments;
  const std::vector<double> errors = MaxRelativeErrorPerOrder(estimate, reference);
  return *std::max_element(errors.begin(), errors.end());
}

Chain Ur10eWithLimits(double half_width) {
  const Chain chain = ResolveRobot("ur10e");
  return chain.WithLimits(std::vector<std::pair<double, double>>(chain.dof(), {-half_width, half_width}));
}

// The bound on the order-4 error of a 1-D rule exact to degree p (in ξ) on every joint, from the
// rule and the chain alone. Each characteristic φ_i(k) = E[e^{ik(c + hξ)}], k <= 4, is off by at
// most Δ = δ + 2 (kh)^{p+1} / (p+1)! + 8ε: δ the rule's largest residual on its own moment
// equations Σ w ξ^e = 1/(e+1), e <= p (measured here), the Taylor remainder of e^{ikhξ} beyond
// degree p for the rule and for the integral, and the rounding of the entries. A moment of order
// d is a combination of products of characteristics whose absolute coefficients sum to at most
// R^d (R = Σ |a_i| + |d_i| + ℓ_i, the reach), so to first order |Δm_k| <= n Δ R^d; the relative-error
// measure (MaxRelativeErrorPerOrder) divides by max(|m_k|, Π σ_j^{k_j}), σ_j² = E[x_j²]. The bound
// depends on the rule's achieved accuracy and on ε, not on how the build rounds.
double OrderFourBound(const QuadratureRule& rule, int exact_degree, const Chain& chain) {
  double residual = 0.0;
  for (int e = 0; e <= exact_degree; ++e) {
    double sum = 0.0;
    for (int j = 0; j < rule.size(); ++j) sum += rule.weights[j] * std::pow(rule.points(0, j), e);
    residual = std::max(residual, std::fabs(sum - UniformBoxMoment({e})));
  }
  const double h = 0.5 * (chain.joint(0).upper - chain.joint(0).lower);
  const double remainder = 2.0 * std::pow(4.0 * h, exact_degree + 1) / std::tgamma(exact_degree + 2.0);
  const double delta = residual + remainder + 8.0 * std::numeric_limits<double>::epsilon();
  double reach = 0.0;
  for (int i = 0; i < chain.dof(); ++i) reach += chain.joint(i).link.translation.cwiseAbs().sum();
  const MomentSet reference = MomentBackend::Create("exact")->Compute(chain, 4).moments;
  const double sigma[3] = {std::sqrt(reference.Value({2, 0, 0})), std::sqrt(reference.Value({0, 2, 0})),
                           std::sqrt(reference.Value({0, 0, 2}))};
  double bound = 0.0;
  for (int index = 1; index < reference.size(); ++index) {
    const Exponent& k = reference.basis().exponent(index);
    const double natural = std::pow(sigma[0], k[0]) * std::pow(sigma[1], k[1]) * std::pow(sigma[2], k[2]);
    const double degree = k[0] + k[1] + k[2];
    bound = std::max(
        bound, chain.dof() * delta * std::pow(reach, degree) / std::max(std::fabs(reference.values()[index]), natural));
  }
  return bound;
}

// ±2° (h = 0.035 rad): the degree-5 rules leave relative errors ~ h⁶-scaled, below 1e-5; the
// degree-9 rule (cut:8) is exact up to its own accuracy and rounding (OrderFourBound).
TEST(CutRange, NarrowJointsMakeLowOrderCutNearExact) {
  const Chain narrow = Ur10eWithLimits(2.0 * M_PI / 180.0);
  EXPECT_LT(OrderFourError("cut:4", narrow), 1e-5);
  EXPECT_LT(OrderFourError("cut-joint:4", narrow), 1e-5);
  EXPECT_LT(OrderFourError("cut:8", narrow), OrderFourBound(FindCutRule(8, 1)->rule, 9, narrow));  // ~7e-9
}

// Full ±180°: order-4 moments are off by tens of percent or more.
TEST(CutRange, FullRangeJointsDefeatLowOrderCut) {
  const Chain full = ResolveRobot("ur10e");
  EXPECT_GT(OrderFourError("cut:4", full), 0.5);
  EXPECT_GT(OrderFourError("cut:8", full), 0.1);
  EXPECT_GT(OrderFourError("cut-joint:4", full), 0.5);
  EXPECT_GT(OrderFourError("cut-joint:6", full), 0.5);
  // The same rule family with enough nodes is fine: Gauss–Legendre with 16 nodes per joint.
  EXPECT_LT(OrderFourError("gauss-legendre:16", full), 1e-9);
}

}  // namespace
}  // namespace wsd

// The known weakness of low-order CUT, pinned: with very narrow joint ranges the end-effector
// coordinates are nearly polynomial of low degree in the joint angles, so CUT is near-exact; with
// full ±180° joints φ(k) = sin(kπ)/(kπ) is far from any low-degree polynomial rule and CUT is not.
// Reference: `exact`; error: MaxRelativeErrorPerOrder at order 4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"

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

// The bound on |m̂_k − m_k| between the recursion with a 1-D rule exact to degree p on every
// revolute joint (m̂) and the exact recursion (m), at order d = |k|:
//  - Quadrature. For joint i, m_k = Σ_{|a| <= d} C_a φ_i(a), C_a the Fourier coefficients of
//    g(θ) = E[x^k | θ_i = θ] with the other joints under their exact law or under the rule (both
//    probability measures: the CUT weights are positive and sum to 1). |x| <= R for all joint
//    values (R: the lengths of the link, tool and base translations added up), so |g| <= R^d and,
//    by Cauchy–Schwarz and Parseval, Σ |C_a| <= √(2d + 1) R^d. Replacing the joints' laws one at a
//    time, |Δm_k| <= √(2d + 1) R^d Σ_i Δ_i exactly, where Δ_i = |φ̂_i(a) − φ_i(a)| <=
//    2 (d h_i)^{p+1} / (p+1)!: the Taylor remainder of e^{i a h ξ} beyond degree p, for the rule
//    and for the integral (the rule's exactness to degree p is cut_rules_test's).
//  - Rounding. Each joint's stage (three plane rotations, three translations, the joint's rotation)
//    rounds moments that are at most R^d by a few ulps of R^d; counted as 8ε per stage and per
//    computation (the rule's and the exact one) and carried to the base like a perturbation of
//    φ_i: 16 n ε √(2d + 1) R^d. Measured on UR10e at ±2°, every moment's error stays under
//    0.5 ε R^d, below 1/600 of this bound, in both builds (GCC -O2: at most 3e-14 relative to the
//    moment's scale; clang -O1 with the sanitizers, another rounding order: 5e-12 at k = (0, 0, 4),
//    whose scale σ_z⁴ = 2e-5 is 5e5 times below R⁴ — where a fixed 1e-12 failed).
// Either term grows with n, R^d and the rule's distance from exactness, not with how a build rounds.
double MomentErrorBound(const Chain& chain, int exact_degree, int d) {
  double reach = chain.tool().norm() + chain.base().translation.norm();
  double quadrature = 0.0;
  for (int i = 0; i < chain.dof(); ++i) {
    const Joint& joint = chain.joint(i);
    reach += joint.link.translation.norm();
    const double h = 0.5 * (joint.upper - joint.lower);
    quadrature += 2.0 * std::pow(d * h, exact_degree + 1) / std::tgamma(exact_degree + 2.0);
  }
  const double rounding = 16.0 * chain.dof() * std::numeric_limits<double>::epsilon();
  return std::sqrt(2.0 * d + 1.0) * std::pow(reach, d) * (quadrature + rounding);
}

// ±2° (h = 0.035 rad): the degree-5 rules leave relative errors ~ h⁶-scaled, below 1e-5; the
// degree-9 rule (cut:8) is exact up to rounding: every moment within MomentErrorBound.
TEST(CutRange, NarrowJointsMakeLowOrderCutNearExact) {
  const Chain narrow = Ur10eWithLimits(2.0 * M_PI / 180.0);
  EXPECT_LT(OrderFourError("cut:4", narrow), 1e-5);
  EXPECT_LT(OrderFourError("cut-joint:4", narrow), 1e-5);
  const MomentSet exact = MomentBackend::Create("exact")->Compute(narrow, 4).moments;
  const MomentSet cut = MomentBackend::Create("cut:8")->Compute(narrow, 4).moments;
  for (int index = 0; index < exact.size(); ++index) {
    const Exponent& k = exact.basis().exponent(index);
    const int d = k[0] + k[1] + k[2];
    EXPECT_LE(std::fabs(cut.values()[index] - exact.values()[index]), MomentErrorBound(narrow, 9, d))
        << "k = " << k[0] << " " << k[1] << " " << k[2];
  }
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

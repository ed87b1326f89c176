// Quadrature rules for the uniform distribution on the box [−1, 1]^n, and their use on joint angles.
//
// A rule is points ξ_j ∈ [−1, 1]^n and weights w_j with Σ_j w_j = 1 that approximate the
// expectation of a uniform random vector:  E[f(ξ)] ≈ Σ_j w_j f(ξ_j),  ξ ~ U[−1, 1]^n.
// A rule is exact to degree p when this holds with equality for every monomial of total degree
// <= p, whose expectation is  E[ξ^k] = Π_i E[ξ_i^{k_i}],  E[ξ^e] = 1/(e + 1) for even e, 0 for odd.
// On a joint with limits [lo, hi], ξ maps to the angle θ = (lo + hi)/2 + (hi − lo)/2 · ξ.
#pragma once

#include <Eigen/Core>

#include "wsd/kinematics/chain.h"
#include "wsd/moments/moment_recursion.h"

namespace wsd {

struct QuadratureRule {
  Eigen::MatrixXd points;   // dim × count, each column a point in [−1, 1]^dim
  Eigen::VectorXd weights;  // count weights, summing to 1
  int dim() const { return static_cast<int>(points.rows()); }
  int size() const { return static_cast<int>(points.cols()); }
};

// The m-node Gauss–Legendre rule (m >= 1), weights halved so they sum to 1: nodes are the roots of
// the Legendre polynomial P_m, w_j = 1 / ((1 − ξ_j²) P_m'(ξ_j)²). Exact to degree 2m − 1.
QuadratureRule GaussLegendreRule(int nodes);

// E[ξ^k] for ξ ~ U[−1, 1]^n: the exact value every rule is measured against.
double UniformBoxMoment(const std::vector<int>& exponents);

// The largest degree p such that `rule` integrates every monomial of degree <= p to within
// `tolerance` (absolute), checked up to `max_degree`; -1 when even the weights do not sum to 1.
int ExactDegree(const QuadratureRule& rule, int max_degree, double tolerance);

// The characteristic table of a chain whose joints each take the 1-D `rule` mapped to their
// limits:  φ_i(k) = Σ_j w_j e^{ik(θ_ij + o_i)},  θ_ij = c_i + h_i ξ_j  (o_i the joint offset);
// prismatic joints μ_i(k) = Σ_j w_j (q_ij + o_i)^k (moment_recursion.h).
// ChainMoments with this table is the exact recursion with quadrature in place of E[e^{ikθ}].
CharacteristicTable RuleCharacteristics(const Chain& chain, const QuadratureRule& rule, int order);

}  // namespace wsd

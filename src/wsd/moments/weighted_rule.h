// Moments of the manipulability-weighted measure (kinematics/pose_weight.h) from a deterministic
// rule over the joint box: nodes ξ_j ∈ [−1, 1]^n with weights ρ_j (Σ ρ_j = 1) mapped to the limits,
//     m_k ≈ Σ_j ρ_j w(θ_j) x(θ_j)^k / Σ_j ρ_j w(θ_j),     E[w] ≈ Σ_j ρ_j w(θ_j).
// The weighted cut-joint:K and gauss-legendre:m back ends are this sum (the recursion cannot carry
// w, which couples every joint): the CUT rule's points, or the m^n-point tensor Gauss–Legendre
// rule. w is not a polynomial in θ (a square root, with kinks where det J changes sign), so these
// rules converge slowly; monte-carlo is the weighted back end of choice.
#pragma once

#include <functional>

#include "wsd/moments/moment_backend.h"
#include "wsd/moments/quadrature_rules.h"

namespace wsd {

// Fills unit[i * stride + s] (ξ of joint i) and rho[s] for the `count` nodes first … first + count − 1.
using RuleNodes = std::function<void(long long first, int count, int stride, double* unit, double* rho)>;

// The weighted moments to `order` of a rule of `size` nodes, summed in fixed node blocks (the
// result does not depend on the thread count).
MomentResult WeightedRuleMoments(const Chain& chain, int order, long long size, const RuleNodes& nodes);

// The nodes of `rule` (an n-D rule over the joint box).
RuleNodes RuleNodesOf(const QuadratureRule& rule);
// The nodes of the tensor product of the 1-D `rule` over `dim` joints (rule.size()^dim nodes, node
// j's digit i in base rule.size() picking joint i's node).
RuleNodes TensorRuleNodes(const QuadratureRule& rule, int dim);

}  // namespace wsd

// `cut-joint:K` (K = 4, 6, 8): no recursion. One n-dimensional CUT rule of order K (n = the
// chain's joint count) over the whole joint box, the moments a weighted sum of forward kinematics
// at its points:
//     m_k ≈ Σ_j w_j x(θ_j)^k,   θ_ij = c_i + h_i ξ_ij,
// with ξ_j, w_j the CUT rule on [−1, 1]^n (cut_rules.h). Exact when x(θ)^k is a polynomial of
// degree <= K + 1 in θ, which it never is; the error is that of a degree-(K + 1) rule in n
// dimensions — small for narrow joint ranges, large for full ±180° joints.
// A chain with more joints than the rule table covers, or one for which no positive-weight rule
// exists, is an UnsupportedError (an InputError) naming the back end. Work: the rule's point count (FK evaluations).
// With the manipulability weight the same points weigh ρ_j w(θ_j) (weighted_rule.h).
#pragma once

#include "wsd/kinematics/pose_weight.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {

class CutJointBackend : public MomentBackend {
 public:
  explicit CutJointBackend(int order, SampleWeight weight = SampleWeight::kNone) : order_(order), weight_(weight) {}
  std::string name() const override { return "cut-joint:" + std::to_string(order_); }
  MomentResult Compute(const Chain& chain, int order) const override;

 private:
  int order_;
  SampleWeight weight_;
};

}  // namespace wsd

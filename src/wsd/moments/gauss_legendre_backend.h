// `gauss-legendre:m`: the exact recursion of docs/mathematics.md, "Exact moment recursion" with each joint's
// characteristic function taken from the m-node Gauss–Legendre rule on its limits instead of the closed form:
//     φ_i(k) ≈ Σ_j w_j e^{ik(c_i + h_i ξ_j + o_i)},   c_i, h_i the midpoint and half width.
// The rule is exact for polynomials of degree 2m − 1 in θ, so the error in φ_i(k) falls like
// (k h_i)^{2m} / (2m)!: fast for narrow joints, and for full ±180° joints once m ≳ e·k·π/2.
// Error source: quadrature only. Work: n·m nodes (reported as evaluations).
// With the manipulability weight: the m^n-point tensor rule over the joint box (weighted_rule.h),
// work m^n FK and weight evaluations.
#pragma once

#include "wsd/kinematics/pose_weight.h"
#include "wsd/moments/moment_backend.h"
#include "wsd/moments/quadrature_rules.h"

namespace wsd {

class GaussLegendreBackend : public MomentBackend {
 public:
  explicit GaussLegendreBackend(int nodes, SampleWeight weight = SampleWeight::kNone)
      : nodes_(nodes), weight_(weight), rule_(GaussLegendreRule(nodes)) {}
  std::string name() const override { return "gauss-legendre:" + std::to_string(nodes_); }
  MomentResult Compute(const Chain& chain, int order) const override;

 private:
  int nodes_;
  SampleWeight weight_;
  QuadratureRule rule_;
};

}  // namespace wsd

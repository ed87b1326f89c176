// `cut:K` (K = 4, 6, 8): the exact recursion of docs/mathematics.md, "Exact moment recursion" with each joint's
// characteristic function from the 1-D CUT rule of order K on its limits (the paper's choice):
//     φ_i(k) ≈ Σ_j w_j e^{ik(c_i + h_i ξ_j + o_i)}.
// In one dimension every CUT family is a pair ±r, so the generated rule (exact to degree K + 1
// with K/2 + 1 points) coincides with the (K/2 + 1)-node Gauss–Legendre rule — a fact the tests
// check. Error source: quadrature; near-exact for narrow joints, poor for full ±180° joints at
// moment orders above ~K/3 (φ(k) = sin(kπ)/(kπ) is not a low-degree polynomial in θ).
// Work: n·(K/2 + 1) nodes.
#pragma once

#include "wsd/moments/cut_rules.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {

class CutBackend : public MomentBackend {
 public:
  // `rule` is the 1-D CUT rule of order `order` (FindCutRule(order, 1)), not null.
  CutBackend(int order, const CutRule* rule) : order_(order), rule_(rule) {}
  std::string name() const override { return "cut:" + std::to_string(order_); }
  MomentResult Compute(const Chain& chain, int order) const override;

 private:
  int order_;
  const CutRule* rule_;
};

}  // namespace wsd

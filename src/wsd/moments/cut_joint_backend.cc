#include "wsd/moments/cut_joint_backend.h"

#include <vector>

#include "wsd/core/errors.h"
#include "wsd/kernels/monomial_sums.h"
#include "wsd/kinematics/batch_fk.h"
#include "wsd/moments/cut_rules.h"
#include "wsd/moments/weighted_rule.h"

namespace wsd {

MomentResult CutJointBackend::Compute(const Chain& chain, int order) const {
  const int dof = chain.dof();
  const CutRule* cut = dof <= kMaxCutDim ? FindCutRule(order_, dof) : nullptr;
  if (cut == nullptr) {
    throw UnsupportedError("", "name", name(),
                           "no positive-weight CUT rule of order " + std::to_string(order_) + " for " +
                               std::to_string(dof) + " joints (the rule table covers 1 … " +
                               std::to_string(kMaxCutDim) + " joints; see cut_rules.h)");
  }
  const QuadratureRule& rule = cut->rule;
  if (weight_ == SampleWeight::kManipulability)
    return WeightedRuleMoments(chain, order, rule.size(), RuleNodesOf(rule));
  const int count = rule.size();
  std::vector<double> theta(static_cast<size_t>(dof) * count), x(count), y(count), z(count);
  for (int i = 0; i < dof; ++i) {
    const Joint& joint = chain.joint(i);
    const double centre = 0.5 * (joint.lower + joint.upper), half_width = 0.5 * (joint.upper - joint.lower);
    for (int j = 0; j < count; ++j) theta[i * count + j] = centre + half_width * rule.points(i, j);
  }
  BatchPositions(chain, theta.data(), count, count, x.data(), y.data(), z.data());

  MomentSet moments(chain.task_dim(), order);
  const MonomialBasis& basis = moments.basis();
  // Σ_j w_j θ_j^k for every monomial but k = 0 (whose value, 1, the moment set holds).
  std::vector<double> powers(3 * static_cast<size_t>(order + 1) * count), sums(basis.size() - 1, 0.0);
  AccumulateMonomialSums(x.data(), y.data(), z.data(), rule.weights.data(), count, basis.dim(), order,
                         basis.exponents().data() + 1, basis.size() - 1, count, powers.data(), sums.data(), nullptr);
  for (int index = 1; index < basis.size(); ++index) moments.values()[index] = sums[index - 1];
  return {moments, count};
}

}  // namespace wsd

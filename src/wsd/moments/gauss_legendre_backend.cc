#include "wsd/moments/gauss_legendre_backend.h"

#include <cmath>

#include "wsd/moments/weighted_rule.h"

namespace wsd {

MomentResult GaussLegendreBackend::Compute(const Chain& chain, int order) const {
  if (weight_ == SampleWeight::kManipulability) {
    const long long size = static_cast<long long>(std::llround(std::pow(nodes_, chain.dof())));
    return WeightedRuleMoments(chain, order, size, TensorRuleNodes(rule_, chain.dof()));
  }
  return {ChainMoments(chain, order, RuleCharacteristics(chain, rule_, order)),
          static_cast<long long>(chain.dof()) * rule_.size()};
}

}  // namespace wsd

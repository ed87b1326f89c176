#include "wsd/moments/cut_backend.h"

namespace wsd {

MomentResult CutBackend::Compute(const Chain& chain, int order) const {
  return {ChainMoments(chain, order, RuleCharacteristics(chain, rule_->rule, order)),
          static_cast<long long>(chain.dof()) * rule_->rule.size()};
}

}  // namespace wsd

#include "wsd/moments/gauss_legendre_backend.h"

namespace wsd {

MomentResult GaussLegendreBackend::Compute(const Chain& chain, int order) const {
  return {ChainMoments(chain, order, RuleCharacteristics(chain, rule_, order)),
          static_cast<long long>(chain.dof()) * rule_.size()};
}

}  // namespace wsd

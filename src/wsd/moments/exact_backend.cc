#include "wsd/moments/exact_backend.h"

#include "wsd/moments/moment_recursion.h"

namespace wsd {

MomentResult ExactBackend::Compute(const Chain& chain, int order) const {
  return {ChainMoments(chain, order, UniformCharacteristics(chain, order)), 0};
}

}  // namespace wsd

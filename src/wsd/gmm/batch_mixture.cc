#include "wsd/gmm/batch_mixture.h"

#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/moments/moment_recursion.h"

namespace wsd {

void ValidateBatches(const Chain& chain, long long batches, const std::string& source, const std::string& key) {
  if (batches < 1) throw InputError(source, key, ToText(batches), "batches per joint must be >= 1");
  if (std::pow(static_cast<double>(batches), chain.dof()) > kMaxBatchComponents) {
    throw InputError(source, key, ToText(batches),
                     "b^n = " + ToText(std::pow(static_cast<double>(batches), chain.dof())) + " components for " +
                         ToText(chain.dof()) + " joints exceeds " + ToText(kMaxBatchComponents));
  }
}

GaussianMixture BatchMixture(const Chain& chain, int batches) {
  const int n = chain.dof();
  // characteristic[i][j]: joint i uniform on its batch j, orders 0 … 2.
  std::vector<CharacteristicTable> characteristic(n);
  for (int i = 0; i < n; ++i) {
    const Joint& joint = chain.joint(i);
    const double width = (joint.upper - joint.lower) / batches;
    const auto law = joint.type == JointType::kRevolute ? UniformCharacteristic : UniformRawMoments;
    for (int j = 0; j < batches; ++j) {
      characteristic[i].push_back(law(joint.lower + j * width, joint.lower + (j + 1) * width, joint.offset, 2));
    }
  }
  long long count = 1;
  for (int i = 0; i < n; ++i) count *= batches;
  std::vector<GaussianComponent> components;
  std::vector<int> batch(n, 0);
  CharacteristicTable table(n);
  for (long long combination = 0; combination < count; ++combination) {
    long long rest = combination;
    for (int i = 0; i < n; ++i, rest /= batches) table[i] = characteristic[i][rest % batches];
    const MomentSet moments = ChainMoments(chain, 2, table);
    components.push_back({1.0 / static_cast<double>(count), moments.Mean(), moments.Covariance()});
  }
  return GaussianMixture(std::move(components), "batch mixture");
}

}  // namespace wsd

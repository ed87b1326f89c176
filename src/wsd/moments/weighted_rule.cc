#include "wsd/moments/weighted_rule.h"

#include <vector>

#include "wsd/core/parallel.h"
#include "wsd/kernels/monomial_sums.h"
#include "wsd/kinematics/pose_weight.h"

namespace wsd {
namespace {

constexpr int kBlock = 256;                // nodes per structure-of-arrays batch
constexpr long long kPartNodes = 1 << 14;  // nodes per independently summed part

}  // namespace

RuleNodes RuleNodesOf(const QuadratureRule& rule) {
  return [&rule](long long first, int count, int stride, double* unit, double* rho) {
    for (int i = 0; i < rule.dim(); ++i)
      for (int s = 0; s < count; ++s) unit[i * stride + s] = rule.points(i, first + s);
    for (int s = 0; s < count; ++s) rho[s] = rule.weights[first + s];
  };
}

RuleNodes TensorRuleNodes(const QuadratureRule& rule, int dim) {
  return [&rule, dim](long long first, int count, int stride, double* unit, double* rho) {
    const int m = rule.size();
    for (int s = 0; s < count; ++s) {
      long long node = first + s;
      double weight = 1.0;
      for (int i = 0; i < dim; ++i) {
        const int digit = static_cast<int>(node % m);
        node /= m;
        unit[i * stride + s] = rule.points(0, digit);
        weight *= rule.weights[digit];
      }
      rho[s] = weight;
    }
  };
}

MomentResult WeightedRuleMoments(const Chain& chain, int order, long long size, const RuleNodes& nodes) {
  RequireWeightableChain(chain, "", "weight");
  MomentSet moments(chain.task_dim(), order);
  const MonomialBasis& basis = moments.basis();
  const int terms = basis.size(), dof = chain.dof();
  const long long parts = (size + kPartNodes - 1) / kPartNodes;
  std::vector<std::vector<double>> sums(parts, std::vector<double>(terms, 0.0));
  ParallelFor(parts, [&](long long part, int) {
    BatchPoseWeights pose_weights(chain, kBlock);
    std::vector<double> theta(dof * kBlock), rho(kBlock), x(kBlock), y(kBlock), z(kBlock), w(kBlock);
    std::vector<double> powers(3 * (order + 1) * kBlock);
    const long long end = std::min(size, (part + 1) * kPartNodes);
    for (long long first = part * kPartNodes; first < end; first += kBlock) {
      const int count = static_cast<int>(std::min<long long>(kBlock, end - first));
      nodes(first, count, kBlock, theta.data(), rho.data());
      for (int i = 0; i < dof; ++i) {
        const Joint& joint = chain.joint(i);
        const double centre = 0.5 * (joint.lower + joint.upper), half_width = 0.5 * (joint.upper - joint.lower);
        for (int s = 0; s < count; ++s) theta[i * kBlock + s] = centre + half_width * theta[i * kBlock + s];
      }
      pose_weights.Compute(theta.data(), kBlock, count, x.data(), y.data(), z.data(), w.data());
      for (int s = 0; s < count; ++s) w[s] *= rho[s];
      AccumulateMonomialSums(x.data(), y.data(), z.data(), w.data(), count, basis.dim(), order,
                             basis.exponents().data(), terms, kBlock, powers.data(), sums[part].data(), nullptr);
    }
  });
  std::vector<double> total(terms, 0.0);
  for (const std::vector<double>& part : sums)  // fixed order: reproducible totals
    for (int index = 0; index < terms; ++index) total[index] += part[index];
  const double weight = total[0];
  for (int index = 1; index < terms; ++index) moments.values()[index] = weight > 0.0 ? total[index] / weight : 0.0;
  MomentResult result{moments, size};
  result.total_weight = weight;
  return result;
}

}  // namespace wsd

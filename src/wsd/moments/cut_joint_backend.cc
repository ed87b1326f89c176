#include "wsd/moments/cut_joint_backend.h"

#include <vector>

#include "wsd/core/errors.h"
#include "wsd/kinematics/batch_fk.h"
#include "wsd/moments/cut_rules.h"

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
  // powers[axis][e * count + j] = coordinate_axis(θ_j)^e, the weight folded into axis 0.
  const double* coordinate[3] = {x.data(), y.data(), z.data()};
  std::vector<double> powers[3];
  for (int axis = 0; axis < 3; ++axis) {
    powers[axis].assign(static_cast<size_t>(order + 1) * count, 1.0);
    if (axis == 0)
      for (int j = 0; j < count; ++j) powers[0][j] = rule.weights[j];
    if (axis >= basis.dim()) continue;
    for (int e = 1; e <= order; ++e)
      for (int j = 0; j < count; ++j)
        powers[axis][e * count + j] = powers[axis][(e - 1) * count + j] * coordinate[axis][j];
  }
  for (int index = 1; index < basis.size(); ++index) {
    const Exponent& k = basis.exponent(index);
    const double* px = &powers[0][k[0] * count];
    const double* py = &powers[1][k[1] * count];
    const double* pz = &powers[2][(basis.dim() == 3 ? k[2] : 0) * count];
    double sum = 0.0;
#pragma omp simd reduction(+ : sum)
    for (int j = 0; j < count; ++j) sum += px[j] * py[j] * pz[j];
    moments.values()[index] = sum;
  }
  return {moments, count};
}

}  // namespace wsd

#include "wsd/moments/moment_recursion.h"

#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/moments/affine_moments.h"

namespace wsd {

MomentSet ChainMoments(const Chain& chain, int order, const CharacteristicTable& phi) {
  WSD_CHECK(static_cast<int>(phi.size()) == chain.dof(), "one characteristic function per joint");
  const int dim = chain.task_dim();
  MomentSet moments(dim, order);
  const MonomialBasis& basis = moments.basis();
  Eigen::VectorXd& m = moments.values();
  double tool_powers[3][2 * kMaxMomentOrder + 1];  // the tool point is deterministic: m_k = tool^k
  for (int axis = 0; axis < 3; ++axis) {
    tool_powers[axis][0] = 1.0;
    for (int e = 1; e <= order; ++e) tool_powers[axis][e] = tool_powers[axis][e - 1] * chain.tool()[axis];
  }
  for (int index = 0; index < basis.size(); ++index) {
    const Exponent& k = basis.exponent(index);
    m[index] = tool_powers[0][k[0]] * tool_powers[1][k[1]] * tool_powers[2][k[2]];
  }
  std::vector<std::complex<double>> twist(order + 1);
  for (int i = chain.dof() - 1; i >= 0; --i) {
    const Joint& joint = chain.joint(i);
    if (chain.convention() == Convention::kPlanar) {
      TranslateMoments(basis, 1, joint.length, &m);
    } else {
      if (joint.alpha != 0.0) {
        for (int k = 0; k <= order; ++k) twist[k] = std::polar(1.0, k * joint.alpha);
        RotateMomentsInPlane(basis, 1, 2, twist, &m);
      }
      TranslateMoments(basis, 0, joint.a, &m);
      TranslateMoments(basis, 2, joint.d, &m);
    }
    RotateMomentsInPlane(basis, 0, 1, phi[i], &m);
  }
  return moments;
}

std::vector<std::complex<double>> UniformCharacteristic(double lower, double upper, double shift, int order) {
  const double centre = 0.5 * (lower + upper) + shift;
  const double half_width = 0.5 * (upper - lower);
  std::vector<std::complex<double>> phi(order + 1);
  for (int k = 0; k <= order; ++k) {
    const double x = k * half_width;
    const double sinc = x == 0.0 ? 1.0 : std::sin(x) / x;
    phi[k] = std::polar(1.0, k * centre) * sinc;
  }
  return phi;
}

std::vector<std::complex<double>> RuleCharacteristic(const std::vector<double>& angles,
                                                     const std::vector<double>& weights, double shift, int order) {
  WSD_CHECK(angles.size() == weights.size(), "one weight per node");
  std::vector<std::complex<double>> phi(order + 1, 0.0);
  for (size_t j = 0; j < angles.size(); ++j) {
    for (int k = 0; k <= order; ++k) phi[k] += weights[j] * std::polar(1.0, k * (angles[j] + shift));
  }
  return phi;
}

CharacteristicTable UniformCharacteristics(const Chain& chain, int order) {
  CharacteristicTable table;
  for (const Joint& joint : chain.joints()) {
    const double shift = chain.convention() == Convention::kDh ? joint.offset : 0.0;
    table.push_back(UniformCharacteristic(joint.lower, joint.upper, shift, order));
  }
  return table;
}

}  // namespace wsd

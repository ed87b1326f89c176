#include "wsd/moments/moment_recursion.h"

#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/core/monomials.h"
#include "wsd/moments/affine_moments.h"

namespace wsd {
namespace {

// Moments of L p for the fixed link L p = Rz(γ) Rx(β) Rz(δ) p + t, in place; zero steps are skipped.
void ApplyLink(const MonomialBasis& basis, const RigidLink& link, std::vector<std::complex<double>>* scratch,
               Eigen::VectorXd* m) {
  auto rotate = [&](int u, int v, double angle) {
    if (angle == 0.0) return;
    for (int k = 0; k <= basis.order(); ++k) (*scratch)[k] = std::polar(1.0, k * angle);
    RotateMomentsInPlane(basis, u, v, *scratch, m);
  };
  rotate(0, 1, link.delta);
  rotate(1, 2, link.beta);
  rotate(0, 1, link.gamma);
  TranslateMoments(basis, 0, link.translation.x(), m);
  TranslateMoments(basis, 2, link.translation.z(), m);
  TranslateMoments(basis, 1, link.translation.y(), m);
}

}  // namespace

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
  std::vector<std::complex<double>> scratch(order + 1);
  std::vector<double> shift_moments(order + 1);
  for (int i = chain.dof() - 1; i >= 0; --i) {
    const Joint& joint = chain.joint(i);
    ApplyLink(basis, joint.link, &scratch, &m);
    if (joint.type == JointType::kRevolute) {
      RotateMomentsInPlane(basis, 0, 1, phi[i], &m);
    } else {
      for (int e = 0; e <= order; ++e) shift_moments[e] = phi[i][e].real();
      ShiftMomentsRandomly(basis, 2, shift_moments, &m);
    }
  }
  if (!chain.base().IsIdentity()) ApplyLink(basis, chain.base(), &scratch, &m);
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

std::vector<std::complex<double>> UniformRawMoments(double lower, double upper, double shift, int order) {
  const double centre = 0.5 * (lower + upper) + shift;
  const double half_width = 0.5 * (upper - lower);
  std::vector<std::complex<double>> mu(order + 1);
  for (int e = 0; e <= order; ++e) {
    double sum = 0.0;
    for (int j = 0; j <= e; j += 2) sum += Binomial(e, j) * std::pow(centre, e - j) * std::pow(half_width, j) / (j + 1);
    mu[e] = sum;
  }
  return mu;
}

std::vector<std::complex<double>> RuleCharacteristic(JointType type, const std::vector<double>& values,
                                                     const std::vector<double>& weights, double shift, int order) {
  WSD_CHECK(values.size() == weights.size(), "one weight per node");
  std::vector<std::complex<double>> phi(order + 1, 0.0);
  for (size_t j = 0; j < values.size(); ++j) {
    const double q = values[j] + shift;
    double power = 1.0;
    for (int k = 0; k <= order; ++k) {
      if (type == JointType::kRevolute) {
        phi[k] += weights[j] * std::polar(1.0, k * q);
      } else {
        phi[k] += weights[j] * power;
        power *= q;
      }
    }
  }
  return phi;
}

CharacteristicTable UniformCharacteristics(const Chain& chain, int order) {
  CharacteristicTable table;
  for (const Joint& joint : chain.joints()) {
    table.push_back(joint.type == JointType::kRevolute
                        ? UniformCharacteristic(joint.lower, joint.upper, joint.offset, order)
                        : UniformRawMoments(joint.lower, joint.upper, joint.offset, order));
  }
  return table;
}

}  // namespace wsd

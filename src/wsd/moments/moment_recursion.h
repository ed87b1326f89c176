// The exact moment recursion (docs/robots.md, "The exact recursion on general chains"), distal to base.
//
// With p_n = tool and  p_{i−1} = M_i(q_i + o_i)(L_i p_i)  (chain.h), q_i is independent of p_i, so
// the raw moments of p_{i−1} follow from those of p_i by the fixed link L_i (plane rotations by its
// Euler angles, then axis translations) and the joint's motion:
//  - revolute: a random rotation about z whose only input is the characteristic function
//    φ_i(k) = E[e^{ik(θ_i + o_i)}];
//  - prismatic: a random translation s = q_i + o_i along z, independent of p_i, whose only input is
//    the raw moments μ_i(e) = E[s^e]:  E[(z + s)^k ⋯] = Σ_j C(k, j) μ_i(k − j) E[z^j ⋯].
// Finally the base transform. Cost O(n · M²) for M monomials. Given exact φ and μ the result carries
// rounding error only; given them from a quadrature rule it carries that rule's error — which is
// how the quadrature back ends work.
#pragma once

#include <complex>
#include <vector>

#include "wsd/kinematics/chain.h"
#include "wsd/moments/moment_set.h"

namespace wsd {

// Per joint i and k = 0 … order: revolute phi[i][k] = E[e^{ik(θ_i + o_i)}]; prismatic
// phi[i][k] = E[(q_i + o_i)^k] (real).
using CharacteristicTable = std::vector<std::vector<std::complex<double>>>;

// Raw moments of the end-effector point up to `order`, for any order 0 … 2·kMaxMomentOrder.
MomentSet ChainMoments(const Chain& chain, int order, const CharacteristicTable& phi);

// θ ~ U[lower, upper] shifted by `shift`:  φ(k) = e^{ik(c + shift)} · sin(kh)/(kh), c the midpoint
// and h the half width — the closed form (e^{ik·hi} − e^{ik·lo}) / (ik(hi − lo)) without cancellation.
std::vector<std::complex<double>> UniformCharacteristic(double lower, double upper, double shift, int order);

// s = q + shift, q ~ U[lower, upper]:  E[s^e] = Σ_{j even} C(e, j) c^{e−j} h^j / (j + 1), c the
// midpoint plus shift and h the half width (E[ξ^j] = 1/(j + 1) for ξ ~ U[−1, 1], j even).
std::vector<std::complex<double>> UniformRawMoments(double lower, double upper, double shift, int order);

// A quadrature rule on the joint variable: revolute φ(k) = Σ_j w_j e^{ik(q_j + shift)}, prismatic
// μ(k) = Σ_j w_j (q_j + shift)^k.
std::vector<std::complex<double>> RuleCharacteristic(JointType type, const std::vector<double>& values,
                                                     const std::vector<double>& weights, double shift, int order);

// The exact table for a chain with uniform joints.
CharacteristicTable UniformCharacteristics(const Chain& chain, int order);

}  // namespace wsd

// The exact moment recursion (docs/mathematics.md, "Exact moment recursion"), distal to base.
//
// With p_n = tool and, for DH,  p_{i−1} = Rz(θ_i + o_i) (Rx(α_i) p_i + [a_i, 0, d_i]ᵀ)
// (planar: p_{i−1} = C(θ_i)([0, ℓ_i]ᵀ + p_i)), θ_i is independent of p_i, so the raw moments of
// p_{i−1} follow from those of p_i by a fixed rotation, a translation and a random rotation about
// z whose only input is the joint's characteristic function φ_i(k) = E[e^{ik(θ_i + o_i)}].
// Cost O(n · M²) for M monomials. Given exact φ the result carries rounding error only; given φ
// from a quadrature rule it carries that rule's error — which is how the quadrature back ends work.
#pragma once

#include <complex>
#include <vector>

#include "wsd/kinematics/chain.h"
#include "wsd/moments/moment_set.h"

namespace wsd {

// phi[i][k] = E[e^{ik(θ_i + o_i)}] for joint i and k = 0 … order.
using CharacteristicTable = std::vector<std::vector<std::complex<double>>>;

// Raw moments of the end-effector point up to `order`, for any order 0 … 2·kMaxMomentOrder.
MomentSet ChainMoments(const Chain& chain, int order, const CharacteristicTable& phi);

// θ ~ U[lower, upper] shifted by `shift`:  φ(k) = e^{ik(c + shift)} · sin(kh)/(kh), c the midpoint
// and h the half width — the closed form (e^{ik·hi} − e^{ik·lo}) / (ik(hi − lo)) without cancellation.
std::vector<std::complex<double>> UniformCharacteristic(double lower, double upper, double shift, int order);

// A quadrature rule on the angle: φ(k) = Σ_j w_j e^{ik(θ_j + shift)}.
std::vector<std::complex<double>> RuleCharacteristic(const std::vector<double>& angles,
                                                     const std::vector<double>& weights, double shift, int order);

// The exact table for a chain with uniform joints.
CharacteristicTable UniformCharacteristics(const Chain& chain, int order);

}  // namespace wsd

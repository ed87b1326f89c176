// Exact maps of raw moments under the steps of the moment recursion (docs/mathematics.md, "Exact moment recursion").
//
// Affine step  q = A p + t: every raw moment of q of order <= D is a fixed linear combination of
// raw moments of p of order <= D, from the multinomial expansion of Π_i (Σ_j A_ij p_j + t_i)^{k_i}.
// Used for standardisation (z = L⁻¹(x − μ)) and mapping back. Standard errors are not propagated
// (the result has stderr 0).
//
// The recursion uses two cheaper special cases of the same map, in place:
//  - translation along one axis:  E[(x_a + t)^k ⋯] = Σ_j C(k_a, j) t^{k_a − j} E[x_a^j ⋯], and with
//    a random shift s independent of p (a prismatic joint) t^e becomes E[s^e];
//  - a (random) rotation by angle θ in the coordinate plane (u, v), θ independent of p: with
//    w = u + i v, the rotation maps w → e^{iθ} w and leaves the other axis alone, so
//        E[w^a w̄^b c^k]  ↦  φ(a − b) · E[w^a w̄^b c^k],     φ(k) = E[e^{ikθ}],
//    applied degree by degree: real moments → complex moments → multiply by φ → real moments.
//    A fixed rotation (Rx(α) of a DH link) is the case φ(k) = e^{ikα}.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "wsd/moments/moment_set.h"

namespace wsd {

MomentSet AffineMoments(const MomentSet& p, const Eigen::MatrixXd& A, const Eigen::VectorXd& t);

// Moments of p + t·e_axis, in place on the value vector of `basis`.
void TranslateMoments(const MonomialBasis& basis, int axis, double t, Eigen::VectorXd* moments);

// Moments of p + s·e_axis for a random s independent of p, shift_moments[e] = E[s^e] for
// e = 0 … basis.order(), in place.
void ShiftMomentsRandomly(const MonomialBasis& basis, int axis, const std::vector<double>& shift_moments,
                          Eigen::VectorXd* moments);

// Moments of the point rotated by θ in the (u, v) plane (positive from u towards v), in place.
// phi[k] = E[e^{ikθ}] for k = 0 … basis.order() (φ(−k) = conj φ(k) since θ is real).
void RotateMomentsInPlane(const MonomialBasis& basis, int u, int v, const std::vector<std::complex<double>>& phi,
                          Eigen::VectorXd* moments);

}  // namespace wsd

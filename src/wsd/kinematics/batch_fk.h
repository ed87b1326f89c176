// Forward kinematics of the end-effector point for a batch of configurations, structure of arrays,
// written so the compiler vectorises the loop over configurations (FastSinCos, no branches).
// Computes the same point as Chain::Position, distal to base:
//   dh:     p ← Rz(θ_i + o_i) (Rx(α_i) p + [a_i, 0, d_i]ᵀ),   planar: p ← C(θ_i)([0, ℓ_i]ᵀ + p).
#pragma once

#include "wsd/kinematics/chain.h"

namespace wsd {

// theta: joint-major, angle of joint i in configuration s at theta[i * stride + s], radians.
// x, y, z: `count` outputs each (z is written as 0 for planar chains).
void BatchPositions(const Chain& chain, const double* theta, int stride, int count, double* x, double* y,
                    double* z);

}  // namespace wsd

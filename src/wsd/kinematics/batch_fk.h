// Forward kinematics of the end-effector point for a batch of configurations, structure of arrays,
// written so the compiler vectorises the loop over configurations (FastSinCos, no branches inside).
// Computes the same point as Chain::Position, distal to base: per joint the fixed link transform
// p ← R p + t, then the motion (revolute p ← Rz(q + o) p, prismatic p ← p + (q + o) e_z), and at
// the end the base transform. Links with R = Rx(β) (DH, planar) take a cheaper fused loop.
#pragma once

#include "wsd/kinematics/chain.h"

namespace wsd {

// theta: joint-major, value of joint i in configuration s at theta[i * stride + s] (radians or
// metres). x, y, z: `count` outputs each (z is written as 0 for planar chains).
void BatchPositions(const Chain& chain, const double* theta, int stride, int count, double* x, double* y, double* z);

}  // namespace wsd

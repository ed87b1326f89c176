// A box guaranteed to hold every end-effector point of a chain (docs/mathematics.md,
// "Maximum-entropy density": the support of the density).
//
// The set of tool points expressed in frame i is enclosed, distal to base, by an axis-aligned box
// and a bound r on its distance from the frame origin:
//  - a fixed transform p ↦ R p + t maps the box with centre c and half-widths h to centre R c + t and
//    half-widths |R| h (entrywise absolute values), and r to r + ‖t‖;
//  - a revolute motion Rz(θ), θ ∈ [a, b], leaves z; over a whole turn (b − a >= 2π) x and y lie in
//    [−ρ, ρ], ρ the largest xy radius of the box's corners (and <= r); otherwise the extremes of
//    x' = ρ_c cos(θ + φ_c) and y' = ρ_c sin(θ + φ_c) over θ ∈ [a, b] at the corners (ρ_c, φ_c) of
//    the box's xy rectangle bound x' and y' exactly, since a linear function of the rectangle takes
//    its extremes at corners;
//  - a prismatic motion Tz(s), s ∈ [a, b], widens z by [a, b] and r by max(|a|, |b|);
// and every axis is clipped to [−r, r]. The result is widened by 1e-9 of its size on each side
// against rounding.
#pragma once

#include <Eigen/Core>

#include "wsd/kinematics/chain.h"

namespace wsd {

struct ReachBox {
  Eigen::VectorXd lower, upper;  // task_dim() entries [m]
};

ReachBox ChainReachBox(const Chain& chain);

}  // namespace wsd

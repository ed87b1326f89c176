// Damped least squares inverse kinematics (docs/mathematics.md, "Planning"), for refinement and for general chains:
//     Δθ = (JᵀJ + λI)⁻¹ Jᵀ e,   θ ← θ + Δθ,   λ = 1e-3 by default,
// iterated from a start guess until ‖e‖ ≤ tolerance. The error e is the task error of the tool
// point: position only (3 rows of the geometric Jacobian; 2 for planar chains), or position and
// orientation (6 rows, orientation error = the rotation vector of R_target R(θ)ᵀ in the base frame).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "wsd/kinematics/chain.h"

namespace wsd {

struct DlsOptions {
  double damping = 1e-3;     // λ
  double tolerance = 1e-10;  // on ‖e‖ (metres and radians)
  int max_iterations = 100;
  bool orientation = true;  // dh chains: also match the target's orientation
};

struct DlsResult {
  Eigen::VectorXd joints;
  double error = 0.0;  // ‖e‖ at the returned joints
  int iterations = 0;
  bool converged = false;
};

// Starts at `guess`; joints are not wrapped or limit-checked.
DlsResult SolveDls(const Chain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& guess,
                   const DlsOptions& options = {});

}  // namespace wsd

// Dexterity measures of a UR-family arm (ur_ik.h) at an end-effector point (docs/mathematics.md,
// "Dexterity measures"):
//
//   reachability index  R(x) = |{R_j ∈ S : some IK branch reaches (x, R_j) within the joint limits}| / |S|
//                       over a deterministic near-uniform set S ⊂ SO(3) (SuperFibonacciRotations), as
//                       reachability / capability maps define it (Zacharias et al.; Vahrenkamp et al.);
//   branches            the number of the 8 analytic IK branches that reach the task pose (x, R_task)
//                       within the limits (branches that coincide at a singularity count separately);
//   manipulability      Yoshikawa's w = √det(J Jᵀ) (= |det J| for the 6 × 6 geometric Jacobian of
//                       Chain::Jacobian) and the inverse condition number κ⁻¹ = σ_min / σ_max, at the
//                       task pose, best over the reaching branches and on one given branch (the
//                       planner's); 0 where no (respectively not that) branch reaches it.
// A joint angle u fits the limits [lo, hi] when some representative u + 2πk lies in them.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <utility>
#include <vector>

#include "wsd/core/rng.h"
#include "wsd/kinematics/chain.h"
#include "wsd/kinematics/ur_ik.h"

namespace wsd {

// Super-Fibonacci spiral (Alexa, CVPR 2022): for i = 0 … n−1, s = i + ½, t = s / n,
//   q_i = (√t sin(2πs/φ), √t cos(2πs/φ), √(1−t) sin(2πs/ψ), √(1−t) cos(2πs/ψ)),
// φ = √2, ψ the real root of ψ⁴ = ψ + 4 (1.5337511687…); the quaternions (x, y, z, w) are close to
// uniform on S³ and hence their rotations close to Haar-uniform on SO(3). count ≥ 1.
std::vector<Eigen::Matrix3d> SuperFibonacciRotations(int count);

// A Haar-uniform rotation: the rotation of a normalised Gaussian quaternion (four Box–Muller
// normals of `random`).
Eigen::Matrix3d HaarRotation(Xoshiro256* random);

using JointLimits = std::vector<std::pair<double, double>>;

// The representative of every angle that lies within its limits (the one nearest above the lower
// limit); false when some angle has none.
bool WrapIntoLimits(const Vector6d& joints, const JointLimits& limits, Vector6d* wrapped);

struct PointDexterity {
  int branches = 0;                       // at the task pose
  double manipulability = 0.0;            // best over those branches
  double inverse_condition = 0.0;         // best over those branches
  double branch_manipulability = 0.0;     // on the given branch
  double branch_inverse_condition = 0.0;  // on the given branch
};

class UrDexterity {
 public:
  // Requires a UR-family chain; `limits` has one [lo, hi] pair per joint (radians).
  UrDexterity(const Chain& chain, JointLimits limits);

  const Chain& chain() const { return chain_; }
  const JointLimits& limits() const { return limits_; }

  // The branches reaching `pose` within the limits: solutions[b] is valid when bit b of the result is set.
  unsigned Solutions(const Eigen::Isometry3d& pose, std::array<Vector6d, UrIk::kBranches>* solutions) const;
  // Whether any branch reaches `pose` within the limits (stops at the first). The analytic IK fails
  // only on the wrist-centre radius and |cos u3| > 1, neither of which depends on the elbow sign, so
  // when every limit spans a full turn (every angle fits) only the elbow-up branches are tried.
  bool Reachable(const Eigen::Isometry3d& pose) const;
  // R(point) over `rotations` (tool-frame orientations in the base frame); requires rotations non-empty.
  double ReachabilityIndex(const Eigen::Vector3d& point, const std::vector<Eigen::Matrix3d>& rotations) const;
  // Branch count and manipulability at (point, task_rotation); `branch` in [0, 8) is the planner's.
  PointDexterity At(const Eigen::Vector3d& point, const Eigen::Matrix3d& task_rotation, int branch) const;

 private:
  Chain chain_;
  JointLimits limits_;
  UrIk ik_;
  bool full_turns_ = false;
};

}  // namespace wsd

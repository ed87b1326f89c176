// Reachability of a pose by damped least squares: the IK reference of a spatial chain without an
// analytic IK (redundant arms such as the panda), as reachability-map tools compute it (a bounded
// number of numerical IK attempts per pose).
//
// From each start q⁰ (uniform in the joint box, a fixed function of the caller's stream) it
// iterates Levenberg–Marquardt with Sugihara's damping
//     Δq = Jᵀ (J Jᵀ + (λ̄² + ½‖e‖²) I)⁻¹ e,   e = [x* − x(q);  log(R* R(q)ᵀ)],
// projects q onto the limits of every joint whose range is under a full turn, and stops when
// ‖e_x‖ and ‖e_R‖ are both below `tolerance` (reached: every joint is inside its limits), when ‖e‖
// has not fallen by 1 % over 8 iterations (stalled), or after `max_iterations`.
//
// A "reached" answer is certain up to the tolerance; "not reached" means no start converged, so the
// reference can miss poses near the workspace boundary or near singular ones (a false negative of
// the reference). The kernel is fixed-size (links precomputed, FK and Jacobian in one pass, a 6 × 6
// Cholesky): on the panda, one thread, 32 µs per pose made inside the limits and 85 µs per uniform
// pose of the reach box (bench/reach_bench.cc, BM_DlsReach).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "wsd/kinematics/chain.h"

namespace wsd {

struct DlsReachOptions {
  int starts = 8;            // attempts per pose
  int max_iterations = 100;  // per attempt
  double tolerance = 1e-6;   // on ‖e_x‖ [m] and ‖e_R‖ [rad]
  double damping = 0.02;     // λ̄
  std::uint64_t seed = 0;    // with the caller's stream: the starts
};

class DlsReach {
 public:
  // A spatial chain of revolute or prismatic joints, at most 16 of them.
  explicit DlsReach(const Chain& chain, DlsReachOptions options = {});

  // Whether some attempt reaches (position, rotation) inside the joint limits. The starts depend
  // only on (options.seed, stream): the same stream gives the same answer on any thread.
  bool Reaches(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation, std::uint64_t stream) const;

  static constexpr int kMaxJoints = 16;

 private:
  using Column = Eigen::Matrix<double, 6, 1>;
  // The tool pose at q, and the Jacobian's columns into jacobian[0 .. dof).
  void PoseAndJacobian(const double* q, Eigen::Matrix3d* rotation, Eigen::Vector3d* position, Column* jacobian) const;
  bool Attempt(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation, double* q) const;

  Chain chain_;
  DlsReachOptions options_;
  Eigen::Isometry3d base_;
  std::vector<Eigen::Isometry3d> links_;  // L_i
  std::vector<char> bounded_;             // joint i's range is under a full turn: project onto it
};

}  // namespace wsd

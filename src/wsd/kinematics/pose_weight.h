// The manipulability weight of the joint measure (docs/mathematics.md, "Reachability without
// inverse kinematics").
//
// f maps the joint box Q (volume |Q|, joints uniform) to the task group SE(d) — SE(3) for spatial
// chains, SE(2) for planar ones. J(q) is the pose Jacobian (linear velocity of the tool point and
// angular velocity ω; 6 × n, planar 3 × n with rows v_x, v_y, ω_z) and w(q) = √det(J Jᵀ),
// Yoshikawa's manipulability of the whole pose (= |det J| when n = 6, resp. 3). By the co-area
// formula, for every g,
//     ∫_Q g(f(q)) w(q) dq = ∫ ∫_{SO(d)} g(x, R) N(x, R) dR dx,
// N(x, R) the number of configurations inside the limits reaching (x, R) (for n > 6, resp. 3, the
// volume of the self-motion set), dR the Haar measure in ω coordinates: Vol SO(3) = 8π²,
// Vol SO(2) = 2π. Hence the weighted measure μ_w(A) = E_q[w 1(x(q) ∈ A)] has the density
//     dμ_w/dx = Vol(SO(d)) S(x) / |Q|,   S(x) = E_R[N(x, R)] (R Haar-uniform),
// the mean IK solution count at x: a reachability map without IK.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "wsd/kernels/pose_weights.h"
#include "wsd/kinematics/chain.h"

namespace wsd {

// What weighs each joint sample: nothing (the plain workspace measure) or w(q).
enum class SampleWeight { kNone, kManipulability };

// "none", "manipulability": the names of the `weight` option.
const std::vector<std::string>& SampleWeightNames();
const char* SampleWeightName(SampleWeight weight);
// The weight named `name`; an InputError(source, key, name) listing the names otherwise.
SampleWeight ParseSampleWeight(const std::string& name, const std::string& source, const std::string& key);

// Rows of the pose Jacobian: 3 (planar), 6 (spatial).
int PoseDimension(const Chain& chain);
// The pose Jacobian at q (planar: rows v_x, v_y, ω_z of Chain::Jacobian).
Eigen::MatrixXd PoseJacobian(const Chain& chain, const Eigen::VectorXd& q);
// w(q) = √det(J Jᵀ) of the pose Jacobian (by its singular values).
double PoseManipulability(const Chain& chain, const Eigen::VectorXd& q);
// w is identically 0 for a chain with fewer joints than PoseDimension: an
// InputError(source, key, "manipulability") naming the chain for such a chain.
void RequireWeightableChain(const Chain& chain, const std::string& source, const std::string& key);

// An upper bound on w over the joint box: det(J Jᵀ) <= (tr(J Jᵀ) / d)^d (the eigenvalues' AM–GM)
// and tr(J Jᵀ) = Σ_i |c_i|² <= n (ρ² + 1), ρ >= every joint origin's distance from the base origin
// (the Plücker columns of kernels/pose_weights.h). For fixed-point sums of w.
double ManipulabilityBound(const Chain& chain);
// The fixed-point exponent b for sums of w · 2^b over `samples` samples (and of w² · 2^2b) that
// cannot overflow 2^62: N (bound · 2^b)² <= 2^62.
int WeightScaleBits(const Chain& chain, long long samples);

// Vol SO(d) in ω coordinates: 2π (planar), 8π² (spatial).
double RotationGroupVolume(const Chain& chain);
// |Q| = Π (upper_i − lower_i) (radians, metres for prismatic joints).
double JointBoxVolume(const Chain& chain);

// Batched points and weights: the chain in the kernel's layout (kernels/pose_weights.h) with its
// scratch. One object per thread (Compute writes its scratch).
class BatchPoseWeights {
 public:
  // `capacity`: the most configurations of one Compute call.
  BatchPoseWeights(const Chain& chain, int capacity);
  BatchPoseWeights(const BatchPoseWeights&) = delete;  // the view points into this object's arrays
  BatchPoseWeights& operator=(const BatchPoseWeights&) = delete;
  // theta joint-major (theta[i * stride + s]); x, y, z, weight: `count` outputs; rotation: null or
  // 9 arrays of `count` (the tool frame's rotation, row-major entries).
  void Compute(const double* theta, int stride, int count, double* x, double* y, double* z, double* weight,
               double* const* rotation = nullptr);

 private:
  FrameChainView view_;
  int capacity_;
  std::vector<double> revolute_, offset_, twist_only_, link_rotation_, link_translation_, base_rotation_,
      base_translation_, tool_;
  std::vector<double> scratch_;
};

}  // namespace wsd

// The IK reference of the reach maps (docs/mathematics.md, "Reachability without inverse
// kinematics"): N(x, R), the number of joint configurations inside the limits that reach the pose,
// by analytic inverse kinematics. A solution's angles each count once per representative
// θ_i + 2πk inside [lower_i, upper_i] (so ±360° joints count each branch up to 2^6 times).
//  - UR family (ur_ik.h): the 8 branches;
//  - planar 3R with links along local +y and no offsets or tool (the planar-3 preset, a planar robot
//    file): the wrist point x − ℓ3 e(φ) by the two elbow branches of the 2R arm, θ3 = φ − θ1 − θ2.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "wsd/kinematics/chain.h"
#include "wsd/kinematics/ur_ik.h"
#include "wsd/reach/dls_reach.h"

namespace wsd {

class IkCounter {
 public:
  // Whether the chain has an analytic IK here; the reason in *why otherwise.
  static bool Supports(const Chain& chain, std::string* why = nullptr);
  explicit IkCounter(const Chain& chain);  // requires Supports(chain)

  // N at the tool pose (position, rotation); planar chains read x, y and the angle about z.
  double Count(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) const;
  // Σ 1/w over the same solutions (each representative counted), w = PoseManipulability: the
  // integrand of the plain workspace density's identity, p(x) = (1/|Q|) ∫ Σ 1/w dR.
  double InverseWeightSum(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) const;

 private:
  double Representatives(int joint, double angle) const;
  // visit(joints, copies) for every solution at the pose within the limits (copies: its
  // representatives); joints of a UR branch or of the planar 3R.
  template <typename Visit>
  void ForEachSolution(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation, Visit visit) const;
  Chain chain_;
  std::shared_ptr<const UrIk> ur_;
};

// The IK reference of the reach maps' comparisons: the analytic counter where the chain has one
// (N itself), otherwise damped least squares (dls_reach.h: whether N > 0) for a spatial chain of at
// least 6 joints, such as the redundant panda, whose N is a self-motion volume no IK call counts.
class IkReference {
 public:
  static bool Supports(const Chain& chain, std::string* why = nullptr);
  explicit IkReference(const Chain& chain);  // requires Supports(chain)

  bool counts() const { return analytic_.has_value(); }  // Count is defined: an analytic IK
  double Count(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) const;  // requires counts()
  // Whether the pose is reached inside the limits; `stream` picks the DLS starts (any thread, same answer).
  bool Reaches(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation, std::uint64_t stream) const;

 private:
  std::optional<IkCounter> analytic_;
  std::optional<DlsReach> numerical_;
};

}  // namespace wsd

#include "wsd/reach/ik_count.h"

#include <Eigen/Geometry>
#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/kinematics/pose_weight.h"

namespace wsd {
namespace {

bool IsPlanar3R(const Chain& chain, std::string* why) {
  const auto fail = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  if (!chain.planar() || chain.dof() != 3) return fail("not a UR-family or planar 3R chain");
  if (!chain.tool().isZero() || !chain.base().IsIdentity()) return fail("a planar 3R chain with a tool or base offset");
  for (const Joint& joint : chain.joints()) {
    if (joint.offset != 0.0 || joint.link.HasRotation() || joint.link.translation.x() != 0.0)
      return fail("a planar 3R chain whose links are not along local +y");
  }
  return true;
}

}  // namespace

bool IkCounter::Supports(const Chain& chain, std::string* why) {
  if (!chain.planar()) return UrIk::IsUrFamily(chain, why);
  return IsPlanar3R(chain, why);
}

IkCounter::IkCounter(const Chain& chain) : chain_(chain) {
  WSD_CHECK(Supports(chain), "an analytic IK for the chain");
  if (!chain.planar()) ur_ = std::make_shared<UrIk>(chain);
}

double IkCounter::Representatives(int joint, double angle) const {
  const Joint& j = chain_.joint(joint);
  const double count = std::floor((j.upper - angle) / (2 * M_PI)) - std::ceil((j.lower - angle) / (2 * M_PI)) + 1;
  return count > 0 ? count : 0.0;
}

template <typename Visit>
void IkCounter::ForEachSolution(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation, Visit visit) const {
  if (ur_) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation;
    pose.translation() = position;
    for (int branch = 0; branch < UrIk::kBranches; ++branch) {
      Vector6d joints;
      if (!ur_->Solve(pose, branch, Vector6d::Zero(), &joints)) continue;
      double product = 1.0;
      for (int i = 0; i < 6 && product > 0; ++i) product *= Representatives(i, joints[i]);
      if (product > 0) visit(Eigen::VectorXd(joints), product);
    }
    return;
  }
  // Links along +y: a point ℓ (−sin θ, cos θ) is the standard 2R form rotated by 90°, so the wrist
  // in standard coordinates is (w_y, −w_x).
  const double l1 = chain_.joint(0).link.translation.y(), l2 = chain_.joint(1).link.translation.y();
  const double l3 = chain_.joint(2).link.translation.y();
  const double phi = std::atan2(rotation(1, 0), rotation(0, 0));
  const double wx = position.x() + l3 * std::sin(phi), wy = position.y() - l3 * std::cos(phi);
  const double sx = wy, sy = -wx;
  const double c2 = (sx * sx + sy * sy - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (c2 < -1.0 || c2 > 1.0) return;
  for (double sign : {1.0, -1.0}) {
    const double t2 = sign * std::acos(c2);
    const double t1 = std::atan2(sy, sx) - std::atan2(l2 * std::sin(t2), l1 + l2 * std::cos(t2));
    const double t3 = phi - t1 - t2;
    const double product = Representatives(0, t1) * Representatives(1, t2) * Representatives(2, t3);
    if (product > 0) visit(Eigen::Vector3d(t1, t2, t3), product);
  }
}

double IkCounter::Count(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) const {
  double count = 0.0;
  ForEachSolution(position, rotation, [&](const Eigen::VectorXd&, double copies) { count += copies; });
  return count;
}

double IkCounter::InverseWeightSum(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) const {
  double sum = 0.0;
  ForEachSolution(position, rotation, [&](const Eigen::VectorXd& joints, double copies) {
    sum += copies / PoseManipulability(chain_, joints);
  });
  return sum;
}

bool IkReference::Supports(const Chain& chain, std::string* why) {
  if (IkCounter::Supports(chain, why)) return true;
  if (!chain.planar() && chain.dof() >= 6 && chain.dof() <= DlsReach::kMaxJoints) return true;
  if (why != nullptr) *why += "; and not a spatial chain of 6 to 16 joints (the damped-least-squares reference)";
  return false;
}

IkReference::IkReference(const Chain& chain) {
  if (IkCounter::Supports(chain)) {
    analytic_.emplace(chain);
  } else {
    WSD_CHECK(Supports(chain), "an IK reference for the chain");
    numerical_.emplace(chain);
  }
}

double IkReference::Count(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) const {
  WSD_CHECK(counts(), "an analytic IK");
  return analytic_->Count(position, rotation);
}

bool IkReference::Reaches(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation,
                          std::uint64_t stream) const {
  if (analytic_) return analytic_->Count(position, rotation) > 0.5;
  return numerical_->Reaches(position, rotation, stream);
}

}  // namespace wsd

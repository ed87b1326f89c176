#include "wsd/kinematics/batch_fk.h"

#include <cmath>

#include "wsd/kernels/point_transforms.h"

namespace wsd {
namespace {

// p ← R p + t for the rigid transform of `link`.
void ApplyLink(const RigidLink& link, int count, double* x, double* y, double* z) {
  const Eigen::Matrix3d r = link.Isometry().linear();
  const double row_major[9] = {r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)};
  ApplyRigid(row_major, link.translation.data(), count, x, y, z);
}

}  // namespace

void BatchPositions(const Chain& chain, const double* theta, int stride, int count, double* x, double* y, double* z) {
  const Eigen::Vector3d& tool = chain.tool();
  for (int s = 0; s < count; ++s) {
    x[s] = tool.x();
    y[s] = tool.y();
    z[s] = chain.planar() ? 0.0 : tool.z();
  }
  for (int i = chain.dof() - 1; i >= 0; --i) {
    const Joint& joint = chain.joint(i);
    const RigidLink& link = joint.link;
    const double* value = theta + static_cast<long>(i) * stride;
    const bool twist_only = link.gamma == 0.0 && link.delta == 0.0;
    if (joint.type == JointType::kRevolute && twist_only && link.beta == 0.0 && link.translation.z() == 0.0) {
      ShiftThenRotate(link.translation.x(), link.translation.y(), joint.offset, value, count, x, y);
    } else if (joint.type == JointType::kRevolute && twist_only) {
      TwistThenRotate(std::cos(link.beta), std::sin(link.beta), link.translation.data(), joint.offset, value, count, x,
                      y, z);
    } else {
      ApplyLink(link, count, x, y, z);
      if (joint.type == JointType::kRevolute) {
        Rotate(joint.offset, value, count, x, y);
      } else {
        Slide(joint.offset, value, count, z);
      }
    }
  }
  if (!chain.base().IsIdentity()) ApplyLink(chain.base(), count, x, y, z);
}

}  // namespace wsd

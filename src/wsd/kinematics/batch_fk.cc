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

// p ← Rz(q + o)(R p + t) (revolute) or p ← R p + t + (q + o) e_z (prismatic) for joint i.
void ApplyJoint(const Chain& chain, int i, const double* value, int count, double* x, double* y, double* z) {
  const Joint& joint = chain.joint(i);
  const RigidLink& link = joint.link;
  const bool twist_only = link.gamma == 0.0 && link.delta == 0.0;
  if (joint.type == JointType::kRevolute && twist_only && link.beta == 0.0 && link.translation.z() == 0.0) {
    ShiftThenRotate(link.translation.x(), link.translation.y(), joint.offset, value, count, x, y);
  } else if (joint.type == JointType::kRevolute && twist_only) {
    TwistThenRotate(std::cos(link.beta), std::sin(link.beta), link.translation.data(), joint.offset, value, count, x, y,
                    z);
  } else {
    ApplyLink(link, count, x, y, z);
    if (joint.type == JointType::kRevolute) {
      Rotate(joint.offset, value, count, x, y);
    } else {
      Slide(joint.offset, value, count, z);
    }
  }
}

}  // namespace

void BatchPositions(const Chain& chain, const double* theta, int stride, int count, double* x, double* y, double* z) {
  const Eigen::Vector3d& tool = chain.tool();
  double point[3] = {tool.x(), tool.y(), chain.planar() ? 0.0 : tool.z()};
  int joint = chain.dof() - 1;
  if (joint >= 0 && chain.joint(joint).type == JointType::kRevolute) {
    // A last revolute joint whose axis passes through the tool point (a UR wrist, a flange on the
    // axis) leaves every sample's point where it is: one evaluation at q + o = 0 (cos 1, sin 0
    // exactly), and its rotations, sines and cosines are skipped.
    double fixed[3] = {point[0], point[1], point[2]};
    const double zero_angle = -chain.joint(joint).offset;
    ApplyJoint(chain, joint, &zero_angle, 1, &fixed[0], &fixed[1], &fixed[2]);
    if (fixed[0] == 0.0 && fixed[1] == 0.0) {
      for (int axis = 0; axis < 3; ++axis) point[axis] = fixed[axis];
      --joint;
    }
  }
  for (int s = 0; s < count; ++s) {
    x[s] = point[0];
    y[s] = point[1];
    z[s] = point[2];
  }
  for (int i = joint; i >= 0; --i) ApplyJoint(chain, i, theta + static_cast<long>(i) * stride, count, x, y, z);
  if (!chain.base().IsIdentity()) ApplyLink(chain.base(), count, x, y, z);
}

}  // namespace wsd

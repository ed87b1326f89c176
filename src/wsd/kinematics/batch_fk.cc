#include "wsd/kinematics/batch_fk.h"

#include <cmath>

#include "wsd/core/fast_math.h"

namespace wsd {
namespace {

// p ← R p + t for a general rotation R.
void ApplyRigid(const Eigen::Matrix3d& r, const Eigen::Vector3d& t, int count, double* __restrict x,
                double* __restrict y, double* __restrict z) {
  const double r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2), r10 = r(1, 0), r11 = r(1, 1), r12 = r(1, 2);
  const double r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2), tx = t.x(), ty = t.y(), tz = t.z();
#pragma omp simd
  for (int s = 0; s < count; ++s) {
    const double px = x[s], py = y[s], pz = z[s];
    x[s] = r00 * px + r01 * py + r02 * pz + tx;
    y[s] = r10 * px + r11 * py + r12 * pz + ty;
    z[s] = r20 * px + r21 * py + r22 * pz + tz;
  }
}

// Revolute joint whose link is R = Rx(β), t: p ← Rz(q + o)(Rx(β) p + t), one pass.
void TwistThenRotate(const Joint& joint, const double* __restrict angle, int count, double* __restrict x,
                     double* __restrict y, double* __restrict z) {
  const double cos_a = std::cos(joint.link.beta), sin_a = std::sin(joint.link.beta);
  const Eigen::Vector3d& t = joint.link.translation;
  const double a = t.x(), b = t.y(), d = t.z(), offset = joint.offset;
#pragma omp simd
  for (int s = 0; s < count; ++s) {
    const SinCos c = FastSinCos(angle[s] + offset);
    const double px = x[s] + a;
    const double py = cos_a * y[s] - sin_a * z[s] + b;
    z[s] = sin_a * y[s] + cos_a * z[s] + d;
    x[s] = c.cos * px - c.sin * py;
    y[s] = c.sin * px + c.cos * py;
  }
}

// Revolute joint whose link is a translation in the xy plane: p ← Rz(q + o)(p + t), z untouched.
void ShiftThenRotate(const Joint& joint, const double* __restrict angle, int count, double* __restrict x,
                     double* __restrict y) {
  const double a = joint.link.translation.x(), b = joint.link.translation.y(), offset = joint.offset;
#pragma omp simd
  for (int s = 0; s < count; ++s) {
    const SinCos c = FastSinCos(angle[s] + offset);
    const double px = x[s] + a, py = y[s] + b;
    x[s] = c.cos * px - c.sin * py;
    y[s] = c.sin * px + c.cos * py;
  }
}

void Rotate(double offset, const double* __restrict angle, int count, double* __restrict x, double* __restrict y) {
#pragma omp simd
  for (int s = 0; s < count; ++s) {
    const SinCos c = FastSinCos(angle[s] + offset);
    const double px = x[s], py = y[s];
    x[s] = c.cos * px - c.sin * py;
    y[s] = c.sin * px + c.cos * py;
  }
}

}  // namespace

void BatchPositions(const Chain& chain, const double* theta, int stride, int count, double* __restrict x,
                    double* __restrict y, double* __restrict z) {
  const Eigen::Vector3d& tool = chain.tool();
  for (int s = 0; s < count; ++s) {
    x[s] = tool.x();
    y[s] = tool.y();
    z[s] = chain.planar() ? 0.0 : tool.z();
  }
  for (int i = chain.dof() - 1; i >= 0; --i) {
    const Joint& joint = chain.joint(i);
    const RigidLink& link = joint.link;
    const double* __restrict value = theta + static_cast<long>(i) * stride;
    const bool twist_only = link.gamma == 0.0 && link.delta == 0.0;
    if (joint.type == JointType::kRevolute && twist_only && link.beta == 0.0 && link.translation.z() == 0.0) {
      ShiftThenRotate(joint, value, count, x, y);
    } else if (joint.type == JointType::kRevolute && twist_only) {
      TwistThenRotate(joint, value, count, x, y, z);
    } else {
      ApplyRigid(link.Isometry().linear(), link.translation, count, x, y, z);
      if (joint.type == JointType::kRevolute) {
        Rotate(joint.offset, value, count, x, y);
      } else {
        const double offset = joint.offset;
#pragma omp simd
        for (int s = 0; s < count; ++s) z[s] += value[s] + offset;
      }
    }
  }
  if (!chain.base().IsIdentity())
    ApplyRigid(chain.base().Isometry().linear(), chain.base().translation, count, x, y, z);
}

}  // namespace wsd

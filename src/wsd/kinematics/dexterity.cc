#include "wsd/kinematics/dexterity.h"

#include <algorithm>
#include <cmath>

#include "wsd/core/errors.h"

namespace wsd {

std::vector<Eigen::Matrix3d> SuperFibonacciRotations(int count) {
  WSD_CHECK(count >= 1, "at least one rotation");
  const double phi = std::sqrt(2.0), psi = 1.533751168755204288118041;
  std::vector<Eigen::Matrix3d> rotations;
  rotations.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double s = i + 0.5, t = s / count, r = std::sqrt(t), big_r = std::sqrt(1.0 - t);
    const double alpha = 2.0 * M_PI * s / phi, beta = 2.0 * M_PI * s / psi;
    const Eigen::Quaterniond q(big_r * std::cos(beta), r * std::sin(alpha), r * std::cos(alpha),
                               big_r * std::sin(beta));
    rotations.push_back(q.normalized().toRotationMatrix());
  }
  return rotations;
}

Eigen::Matrix3d HaarRotation(Xoshiro256* random) {
  const double w = random->Normal(), x = random->Normal(), y = random->Normal(), z = random->Normal();
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

bool WrapIntoLimits(const Vector6d& joints, const JointLimits& limits, Vector6d* wrapped) {
  for (int i = 0; i < 6; ++i) {
    double angle = NearestRepresentative(joints[i], limits[i].first);
    if (angle < limits[i].first) angle += 2.0 * M_PI;
    if (angle > limits[i].second) return false;
    (*wrapped)[i] = angle;
  }
  return true;
}

UrDexterity::UrDexterity(const Chain& chain, JointLimits limits)
    : chain_(chain), limits_(std::move(limits)), ik_(chain) {
  WSD_CHECK(limits_.size() == 6, "one limit pair per joint");
  full_turns_ = std::all_of(limits_.begin(), limits_.end(),
                            [](const std::pair<double, double>& l) { return l.second - l.first >= 2.0 * M_PI; });
}

unsigned UrDexterity::Solutions(const Eigen::Isometry3d& pose, std::array<Vector6d, UrIk::kBranches>* solutions) const {
  unsigned mask = 0;
  const Vector6d reference = Vector6d::Zero();
  Vector6d joints;
  for (int branch = 0; branch < UrIk::kBranches; ++branch) {
    if (ik_.Solve(pose, branch, reference, &joints) && WrapIntoLimits(joints, limits_, &(*solutions)[branch])) {
      mask |= 1u << branch;
    }
  }
  return mask;
}

bool UrDexterity::Reachable(const Eigen::Isometry3d& pose) const {
  const Vector6d reference = Vector6d::Zero();
  Vector6d joints, wrapped;
  for (int branch = 0; branch < UrIk::kBranches; branch += full_turns_ ? 2 : 1) {
    if (ik_.Solve(pose, branch, reference, &joints) && WrapIntoLimits(joints, limits_, &wrapped)) return true;
  }
  return false;
}

double UrDexterity::ReachabilityIndex(const Eigen::Vector3d& point,
                                      const std::vector<Eigen::Matrix3d>& rotations) const {
  WSD_CHECK(!rotations.empty(), "a non-empty orientation set");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = point;
  int reached = 0;
  for (const Eigen::Matrix3d& rotation : rotations) {
    pose.linear() = rotation;
    reached += Reachable(pose) ? 1 : 0;
  }
  return static_cast<double>(reached) / rotations.size();
}

PointDexterity UrDexterity::At(const Eigen::Vector3d& point, const Eigen::Matrix3d& task_rotation, int branch) const {
  WSD_CHECK(branch >= 0 && branch < UrIk::kBranches, "branch out of range");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = point;
  pose.linear() = task_rotation;
  std::array<Vector6d, UrIk::kBranches> solutions;
  const unsigned mask = Solutions(pose, &solutions);
  PointDexterity result;
  for (int b = 0; b < UrIk::kBranches; ++b) {
    if (!(mask & (1u << b))) continue;
    const Eigen::MatrixXd jacobian = chain_.Jacobian(solutions[b]);
    const double w = Manipulability(jacobian), inverse_condition = InverseConditionNumber(jacobian);
    ++result.branches;
    result.manipulability = std::max(result.manipulability, w);
    result.inverse_condition = std::max(result.inverse_condition, inverse_condition);
    if (b == branch) {
      result.branch_manipulability = w;
      result.branch_inverse_condition = inverse_condition;
    }
  }
  return result;
}

}  // namespace wsd

#include "wsd/dexterity/measure_fields.h"

#include <algorithm>
#include <cmath>

#include "wsd/core/errors.h"

namespace wsd {

ManipulabilityField::ManipulabilityField(const Chain& chain, const Eigen::Matrix3d& task_rotation, int branch,
                                         double floor)
    : chain_(chain), ik_(chain), pose_(Eigen::Isometry3d::Identity()), branch_(branch), log_floor_(std::log(floor)) {
  WSD_CHECK(floor > 0.0, "a positive floor");
  pose_.linear() = task_rotation;
}

double ManipulabilityField::LogDensity(const Eigen::Vector3d& point) const {
  Eigen::Isometry3d pose = pose_;
  pose.translation() = point;
  Vector6d joints;
  if (!ik_.Solve(pose, branch_, Vector6d::Zero(), &joints)) return log_floor_;
  return std::max(log_floor_, std::log(Manipulability(chain_.Jacobian(joints))));
}

GridField::GridField(PlaneGrid grid, std::vector<double> values, double floor)
    : grid_(grid), values_(std::move(values)), floor_(floor) {
  WSD_CHECK(static_cast<long long>(values_.size()) == grid_.size(), "one value per grid point");
  WSD_CHECK(floor > 0.0, "a positive floor");
}

double GridField::LogDensity(const Eigen::Vector3d& point) const {
  const int nx = grid_.nx();
  const double u = (point.x() + grid_.half_width) / grid_.step, v = (point.y() + grid_.half_width) / grid_.step;
  if (!(u >= 0.0 && v >= 0.0 && u <= nx - 1 && v <= nx - 1)) return std::log(floor_);
  const int i = std::min(static_cast<int>(u), nx - 2), j = std::min(static_cast<int>(v), nx - 2);
  const double fu = u - i, fv = v - j;
  auto at = [&](int a, int b) { return values_[static_cast<long long>(b) * nx + a]; };
  const double value = (1.0 - fv) * ((1.0 - fu) * at(i, j) + fu * at(i + 1, j)) +
                       fv * ((1.0 - fu) * at(i, j + 1) + fu * at(i + 1, j + 1));
  return std::log(std::max(floor_, value));
}

std::shared_ptr<const DensityField> ReachabilityField(const Chain& chain, double joint_limit, double plane_z,
                                                      double half_width, double step, int orientations) {
  const PlaneGrid grid{plane_z, step, half_width};
  const UrDexterity dexterity(chain, JointLimits(6, {-joint_limit, joint_limit}));
  return std::make_shared<GridField>(grid, ReachabilityMap(dexterity, grid, SuperFibonacciRotations(orientations)),
                                     0.5 / orientations);
}

}  // namespace wsd

#include "wsd/dexterity/measure_fields.h"

#include <algorithm>
#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/core/parallel.h"

namespace wsd {

ManipulabilityField::ManipulabilityField(const Chain& chain, const Eigen::Matrix3d& task_rotation, int branch,
                                         double floor)
    : chain_(chain), ik_(chain), pose_(Eigen::Isometry3d::Identity()), branch_(branch), log_floor_(std::log(floor)) {
  WSD_CHECK(floor > 0.0 && chain.dof() == 6, "a positive floor and a 6-joint (UR-family) chain");
  pose_.linear() = task_rotation;
}

double ManipulabilityField::LogValue(const Eigen::Vector3d& point) const {
  Eigen::Isometry3d pose = pose_;
  pose.translation() = point;
  Vector6d joints;
  if (!ik_.Solve(pose, branch_, Vector6d::Zero(), &joints)) return log_floor_;
  // The UR Jacobian is square: √det(JJᵀ) = |det J| (an LU of a fixed 6 × 6, not Manipulability's SVD).
  const Eigen::Matrix<double, 6, 6> jacobian = chain_.Jacobian(joints);
  return std::max(log_floor_, std::log(std::abs(jacobian.determinant())));
}

GridField::GridField(PlaneGrid grid, std::vector<double> values, double floor)
    : grid_(grid), values_(std::move(values)), floor_(floor) {
  WSD_CHECK(static_cast<long long>(values_.size()) == grid_.size(), "one value per grid point");
  WSD_CHECK(floor > 0.0, "a positive floor");
}

double GridField::LogValue(const Eigen::Vector3d& point) const {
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

std::shared_ptr<const ScalarField> ReachabilityField(const Chain& chain, double joint_limit, double plane_z,
                                                     double half_width, double step, int orientations) {
  const PlaneGrid grid{plane_z, step, half_width};
  const UrDexterity dexterity(chain, JointLimits(6, {-joint_limit, joint_limit}));
  return std::make_shared<GridField>(grid, ReachabilityMap(dexterity, grid, SuperFibonacciRotations(orientations)),
                                     0.5 / orientations);
}

PlaneMeasure ManipulabilityMeasure(const TaskPlaneModel& plane) {
  const Chain& chain = plane.chain();
  const Vector6d start = plane.options().start_joints;
  const Eigen::Matrix3d rotation = chain.Pose(start).linear();
  const int branch = UrIk(chain).BranchOf(start);
  const ManipulabilityField search(chain, rotation, branch, 1e-300);
  const Eigen::Vector2d lo(plane.start().psi - M_PI, plane.rho_min()), hi(plane.start().psi + M_PI, plane.rho_max());
  const double log_max = MaximiseLogField(
      [&](const Eigen::VectorXd& u) {
        return search.LogValue(plane.Point({u[0], u[1]}));
      },
      lo, hi, 360 * 120, 1);
  PlaneMeasure measure;
  measure.max = std::exp(log_max);
  measure.field = std::make_shared<NormalisedField>(
      std::make_shared<ManipulabilityField>(chain, rotation, branch, kMeasureFloor * measure.max), log_max);
  return measure;
}

PlaneMeasure ReachabilityMeasure(const TaskPlaneModel& plane, const PlaneFieldOptions& options) {
  WSD_CHECK(options.orientations >= 1 && options.step > 0.0, "a non-empty orientation set and a positive step");
  const Chain& chain = plane.chain();
  const JointLimits limits =
      plane.options().limits.empty() ? JointLimits(6, {-2.0 * M_PI, 2.0 * M_PI}) : plane.options().limits;
  const PlaneGrid grid{plane.options().plane_z, options.step, options.step * std::ceil(plane.rho_max() / options.step)};
  const UrDexterity dexterity(chain, limits);
  const std::vector<Eigen::Matrix3d> rotations = SuperFibonacciRotations(options.orientations);
  std::vector<double> values = ReachabilityMap(dexterity, grid, rotations);
  PlaneMeasure measure;
  measure.max = *std::max_element(values.begin(), values.end());
  WSD_CHECK(measure.max > 0.0, "some grid point of the task plane reaches an orientation");
  const auto field = std::make_shared<GridField>(grid, std::move(values), 0.5 / options.orientations);
  measure.field = std::make_shared<NormalisedField>(field, std::log(measure.max));
  // The interpolation check: cell centres every `stride` cells in both directions, inside the annulus.
  const int cells = grid.nx() - 1, stride = std::max(1, cells / 24);
  std::vector<Eigen::Vector3d> centres;
  for (int j = 0; j < cells; j += stride) {
    for (int i = 0; i < cells; i += stride) {
      const Eigen::Vector3d point(-grid.half_width + (i + 0.5) * grid.step, -grid.half_width + (j + 0.5) * grid.step,
                                  grid.z);
      const double rho = point.head<2>().norm();
      if (rho >= plane.rho_min() && rho <= plane.rho_max()) centres.push_back(point);
    }
  }
  std::vector<double> errors(centres.size());
  ParallelFor(static_cast<long long>(centres.size()), [&](long long k, int) {
    const double interpolated = std::exp(field->LogValue(centres[k]));
    const double exact = std::max(dexterity.ReachabilityIndex(centres[k], rotations), 0.5 / options.orientations);
    errors[k] = std::abs(interpolated - exact);
  });
  measure.check_points = static_cast<int>(centres.size());
  for (const double error : errors) {
    measure.max_error = std::max(measure.max_error, error);
    measure.mean_error += error / std::max<size_t>(1, errors.size());
  }
  return measure;
}

}  // namespace wsd

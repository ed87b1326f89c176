#include "wsd/kinematics/dls_ik.h"

namespace wsd {
namespace {

Eigen::VectorXd TaskError(const Chain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& q,
                          bool orientation) {
  const Eigen::Isometry3d pose = chain.Pose(q);
  const int linear_rows = chain.task_dim();
  Eigen::VectorXd error(orientation ? 6 : linear_rows);
  const Eigen::Vector3d position_error = target.translation() - pose.translation();
  error.head(linear_rows) = position_error.head(linear_rows);
  if (orientation) {
    const Eigen::AngleAxisd rotation(target.linear() * pose.linear().transpose());
    error.tail<3>() = rotation.angle() * rotation.axis();
  }
  return error;
}

}  // namespace

DlsResult SolveDls(const Chain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& guess,
                   const DlsOptions& options) {
  const bool orientation = options.orientation && !chain.planar();
  DlsResult result;
  result.joints = guess;
  Eigen::VectorXd error = TaskError(chain, target, result.joints, orientation);
  const Eigen::MatrixXd damping = options.damping * Eigen::MatrixXd::Identity(chain.dof(), chain.dof());
  while (error.norm() > options.tolerance && result.iterations < options.max_iterations) {
    const auto full = chain.Jacobian(result.joints);
    const Eigen::MatrixXd jacobian = orientation ? Eigen::MatrixXd(full) : Eigen::MatrixXd(full.topRows(error.size()));
    const Eigen::MatrixXd normal = jacobian.transpose() * jacobian + damping;
    result.joints += normal.ldlt().solve(jacobian.transpose() * error);
    error = TaskError(chain, target, result.joints, orientation);
    ++result.iterations;
  }
  result.error = error.norm();
  result.converged = result.error <= options.tolerance;
  return result;
}

}  // namespace wsd

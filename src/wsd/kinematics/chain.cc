#include "wsd/kinematics/chain.h"

#include <Eigen/SVD>

#include "wsd/core/errors.h"

namespace wsd {

Chain::Chain(std::string name, Convention convention, std::vector<Joint> joints, Eigen::Vector3d tool)
    : name_(std::move(name)), convention_(convention), joints_(std::move(joints)), tool_(tool) {
  WSD_CHECK(!joints_.empty(), "a chain needs at least one joint");
  for (const Joint& joint : joints_) WSD_CHECK(joint.lower < joint.upper, "joint limits must be ordered");
}

Chain Chain::WithLimits(const std::vector<std::pair<double, double>>& limits) const {
  WSD_CHECK(static_cast<int>(limits.size()) == dof(), "one limit pair per joint");
  std::vector<Joint> joints = joints_;
  for (int i = 0; i < dof(); ++i) std::tie(joints[i].lower, joints[i].upper) = limits[i];
  return Chain(name_, convention_, joints, tool_);
}

Eigen::Isometry3d Chain::LinkTransform(int i, double theta) const {
  const Joint& joint = joints_[i];
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  if (convention_ == Convention::kPlanar) {
    transform.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
    transform.translate(Eigen::Vector3d(0.0, joint.length, 0.0));
  } else {
    transform.rotate(Eigen::AngleAxisd(theta + joint.offset, Eigen::Vector3d::UnitZ()));
    transform.translate(Eigen::Vector3d(joint.a, 0.0, joint.d));
    transform.rotate(Eigen::AngleAxisd(joint.alpha, Eigen::Vector3d::UnitX()));
  }
  return transform;
}

Eigen::Isometry3d Chain::Pose(const Eigen::VectorXd& q) const {
  WSD_CHECK(q.size() == dof(), "one angle per joint");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i) pose = pose * LinkTransform(i, q[i]);
  pose.translate(tool_);
  return pose;
}

Eigen::Vector3d Chain::Position(const Eigen::VectorXd& q) const { return Pose(q).translation(); }

Eigen::Matrix<double, 6, Eigen::Dynamic> Chain::Jacobian(const Eigen::VectorXd& q) const {
  WSD_CHECK(q.size() == dof(), "one angle per joint");
  const Eigen::Vector3d tip = Position(q);
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(6, dof());
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  // frame i-1: joint i rotates about its z
  for (int i = 0; i < dof(); ++i) {
    const Eigen::Vector3d axis = frame.linear().col(2);
    jacobian.block<3, 1>(0, i) = axis.cross(tip - frame.translation());
    jacobian.block<3, 1>(3, i) = axis;
    frame = frame * LinkTransform(i, q[i]);
  }
  return jacobian;
}

Eigen::MatrixXd Chain::TaskJacobian(const Eigen::VectorXd& q) const {
  const auto jacobian = Jacobian(q);
  if (convention_ == Convention::kPlanar) return jacobian.topRows(2);
  return jacobian;
}

double Manipulability(const Eigen::MatrixXd& jacobian) {
  // √det(JJᵀ) = Π σ_i for rows <= cols (better conditioned than the determinant); 0 for rows > cols.
  if (jacobian.rows() > jacobian.cols()) return 0.0;
  return Eigen::JacobiSVD<Eigen::MatrixXd>(jacobian).singularValues().prod();
}

double InverseConditionNumber(const Eigen::MatrixXd& jacobian) {
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(jacobian).singularValues();
  const double largest = sigma.size() ? sigma(0) : 0.0;
  if (largest <= 0.0) return 0.0;
  // With more task rows than joints, the smallest of the min(rows, cols) values counts.
  return sigma(sigma.size() - 1) / largest;
}

}  // namespace wsd

#include "wsd/kinematics/chain.h"

#include <Eigen/SVD>
#include <cmath>

#include "wsd/core/errors.h"

namespace wsd {

Eigen::Isometry3d RigidLink::Isometry() const {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.translate(translation);
  if (gamma != 0.0) transform.rotate(Eigen::AngleAxisd(gamma, Eigen::Vector3d::UnitZ()));
  if (beta != 0.0) transform.rotate(Eigen::AngleAxisd(beta, Eigen::Vector3d::UnitX()));
  if (delta != 0.0) transform.rotate(Eigen::AngleAxisd(delta, Eigen::Vector3d::UnitZ()));
  return transform;
}

bool RigidLink::IsIdentity() const { return !HasRotation() && translation.isZero(0.0); }

RigidLink RigidLink::FromIsometry(const Eigen::Isometry3d& transform) {
  RigidLink link;
  const Eigen::Matrix3d rotation = transform.linear();
  // R = Rz(γ) Rx(β) Rz(δ) has third column [sin γ sin β, −cos γ sin β, cos β]. δ is then read from
  // the remainder (Rz(γ) Rx(β))ᵀ R = Rz(δ), which keeps the product accurate even where sin β is
  // tiny and γ poorly determined (β = 0: γ = 0, δ carries the whole z rotation).
  const double sin_beta = std::hypot(rotation(0, 2), rotation(1, 2));
  link.beta = std::atan2(sin_beta, rotation(2, 2));
  link.gamma = sin_beta > 0.0 ? std::atan2(rotation(0, 2), -rotation(1, 2)) : 0.0;
  const Eigen::Matrix3d rest =
      (Eigen::AngleAxisd(link.gamma, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(link.beta, Eigen::Vector3d::UnitX()))
          .toRotationMatrix()
          .transpose() *
      rotation;
  link.delta = std::atan2(rest(1, 0), rest(0, 0));
  link.translation = transform.translation();
  return link;
}

Joint DhJoint(double d, double a, double alpha, double offset) {
  Joint joint;
  joint.offset = offset;
  joint.link.beta = alpha;
  joint.link.translation = Eigen::Vector3d(a, 0.0, d);
  return joint;
}

Joint PlanarJoint(double length) {
  Joint joint;
  joint.link.translation = Eigen::Vector3d(0.0, length, 0.0);
  return joint;
}

Chain::Chain(std::string name, std::vector<Joint> joints, Eigen::Vector3d tool, RigidLink base)
    : name_(std::move(name)), joints_(std::move(joints)), tool_(tool), base_(base) {
  WSD_CHECK(!joints_.empty(), "a chain needs at least one joint");
  for (const Joint& joint : joints_) WSD_CHECK(joint.lower < joint.upper, "joint limits must be ordered");
}

Chain Chain::Planar(std::string name, std::vector<Joint> joints, Eigen::Vector2d tool) {
  for (const Joint& joint : joints) {
    WSD_CHECK(joint.type == JointType::kRevolute && joint.link.beta == 0.0 && joint.link.translation.z() == 0.0,
              "a planar chain has revolute joints and links in the xy plane");
  }
  Chain chain(std::move(name), std::move(joints), Eigen::Vector3d(tool.x(), tool.y(), 0.0));
  chain.planar_ = true;
  return chain;
}

bool Chain::HasPrismatic() const {
  for (const Joint& joint : joints_)
    if (joint.type == JointType::kPrismatic) return true;
  return false;
}

Chain Chain::WithLimits(const std::vector<std::pair<double, double>>& limits) const {
  WSD_CHECK(static_cast<int>(limits.size()) == dof(), "one limit pair per joint");
  Chain chain = *this;
  for (int i = 0; i < dof(); ++i) std::tie(chain.joints_[i].lower, chain.joints_[i].upper) = limits[i];
  for (const Joint& joint : chain.joints_) WSD_CHECK(joint.lower < joint.upper, "joint limits must be ordered");
  return chain;
}

Eigen::Isometry3d Chain::LinkTransform(int i, double q) const {
  const Joint& joint = joints_[i];
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  if (joint.type == JointType::kRevolute) {
    transform.rotate(Eigen::AngleAxisd(q + joint.offset, Eigen::Vector3d::UnitZ()));
  } else {
    transform.translate(Eigen::Vector3d(0.0, 0.0, q + joint.offset));
  }
  transform.translate(joint.link.translation);
  if (joint.link.gamma != 0.0) transform.rotate(Eigen::AngleAxisd(joint.link.gamma, Eigen::Vector3d::UnitZ()));
  if (joint.link.beta != 0.0) transform.rotate(Eigen::AngleAxisd(joint.link.beta, Eigen::Vector3d::UnitX()));
  if (joint.link.delta != 0.0) transform.rotate(Eigen::AngleAxisd(joint.link.delta, Eigen::Vector3d::UnitZ()));
  return transform;
}

Eigen::Isometry3d Chain::Pose(const Eigen::VectorXd& q) const {
  WSD_CHECK(q.size() == dof(), "one value per joint");
  Eigen::Isometry3d pose = base_.IsIdentity() ? Eigen::Isometry3d::Identity() : base_.Isometry();
  for (int i = 0; i < dof(); ++i) pose = pose * LinkTransform(i, q[i]);
  pose.translate(tool_);
  return pose;
}

Eigen::Vector3d Chain::Position(const Eigen::VectorXd& q) const { return Pose(q).translation(); }

Eigen::Matrix<double, 6, Eigen::Dynamic> Chain::Jacobian(const Eigen::VectorXd& q) const {
  WSD_CHECK(q.size() == dof(), "one value per joint");
  const Eigen::Vector3d tip = Position(q);
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(6, dof());
  // frame before joint i's motion: joint i moves about or along its z axis
  Eigen::Isometry3d frame = base_.IsIdentity() ? Eigen::Isometry3d::Identity() : base_.Isometry();
  for (int i = 0; i < dof(); ++i) {
    const Eigen::Vector3d axis = frame.linear().col(2);
    if (joints_[i].type == JointType::kRevolute) {
      jacobian.block<3, 1>(0, i) = axis.cross(tip - frame.translation());
      jacobian.block<3, 1>(3, i) = axis;
    } else {
      jacobian.block<3, 1>(0, i) = axis;
      jacobian.block<3, 1>(3, i).setZero();
    }
    frame = frame * LinkTransform(i, q[i]);
  }
  return jacobian;
}

Eigen::MatrixXd Chain::TaskJacobian(const Eigen::VectorXd& q) const {
  const auto jacobian = Jacobian(q);
  if (planar_) return jacobian.topRows(2);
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

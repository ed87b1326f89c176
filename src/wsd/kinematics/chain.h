// A serial chain of revolute and prismatic joints (docs/robots.md, "One chain representation").
//
// One representation for every robot source: a fixed base transform B, then per joint i a motion
// M_i about (revolute) or along (prismatic) the local z axis followed by the joint's fixed link
// transform L_i to the next joint frame:
//     T_i(q_i) = M_i(q_i + o_i) · L_i,   M = Rz(θ) (revolute) or Tz(s) (prismatic),
//     end-effector point = B · T_1(q_1) ⋯ T_n(q_n) · [tool, 1]ᵀ.
// Every fixed transform is stored as  L p = Rz(γ) Rx(β) Rz(δ) p + t  (ZXZ Euler angles and a
// translation; every rigid transform has this form), so the moment recursion can apply it as plane
// rotations and axis translations. Read distal to base this is the same chain as "a fixed
// transform followed by a motion about local z" per joint (URDF's form): L_i is the origin of joint
// i+1 rotated so that its axis is z, B the origin of joint 1 (docs/robots.md, "URDF").
//  - standard DH  T_i = Rz(θ_i + o_i) Tz(d_i) Tx(a_i) Rx(α_i):  L_i = {β = α_i, t = [a_i, 0, d_i]}.
//  - planar       T_i = Rz(θ_i) Ty(ℓ_i):  L_i = {t = [0, ℓ_i, 0]}, task space r = 2 (x, y).
// Angles are radians and lengths metres inside the library (robot files are in degrees). Each joint
// variable q_i is an independent random variable, uniform over its limits [lower, upper] (the
// workspace density).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace wsd {

enum class JointType { kRevolute, kPrismatic };

// p ↦ Rz(gamma) · Rx(beta) · Rz(delta) · p + translation.
struct RigidLink {
  double gamma = 0.0, beta = 0.0, delta = 0.0;            // [rad]
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // [m]

  Eigen::Isometry3d Isometry() const;
  bool IsIdentity() const;
  bool HasRotation() const { return gamma != 0.0 || beta != 0.0 || delta != 0.0; }
  // The ZXZ decomposition of an isometry (beta in [0, π]).
  static RigidLink FromIsometry(const Eigen::Isometry3d& transform);
};

struct Joint {
  JointType type = JointType::kRevolute;
  double offset = 0.0;                 // added to q_i [rad or m]
  double lower = -M_PI, upper = M_PI;  // limits of q_i [rad or m], lower < upper; q_i ~ U[lower, upper]
  RigidLink link;                      // the fixed transform after the motion
};

// Standard DH joint (d, a [m]; alpha, offset [rad]).
Joint DhJoint(double d, double a, double alpha, double offset = 0.0);
// Planar revolute joint whose link points along local +y at θ = 0.
Joint PlanarJoint(double length);

class Chain {
 public:
  // A spatial chain (task space r = 3).
  Chain(std::string name, std::vector<Joint> joints, Eigen::Vector3d tool, RigidLink base = RigidLink());
  // A planar chain (task space r = 2): revolute joints whose links move in the xy plane
  // (links: γ, δ and t = [x, y, 0] only; β = 0), tool [x, y].
  static Chain Planar(std::string name, std::vector<Joint> joints, Eigen::Vector2d tool = Eigen::Vector2d::Zero());

  const std::string& name() const { return name_; }
  bool planar() const { return planar_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const Joint& joint(int i) const { return joints_[i]; }
  int dof() const { return static_cast<int>(joints_.size()); }
  int task_dim() const { return planar_ ? 2 : 3; }
  const Eigen::Vector3d& tool() const { return tool_; }
  const RigidLink& base() const { return base_; }
  bool HasPrismatic() const;
  // Same chain, other limits, e.g. for narrow-range experiments.
  Chain WithLimits(const std::vector<std::pair<double, double>>& limits) const;

  // Homogeneous transform of joint i (0-based) at q: T_{i+1} in the notation above.
  Eigen::Isometry3d LinkTransform(int i, double q) const;
  // Pose of the tool frame (tool point as origin, last frame's axes) in the base frame.
  Eigen::Isometry3d Pose(const Eigen::VectorXd& q) const;
  // End-effector point in the base frame (planar: z = 0).
  Eigen::Vector3d Position(const Eigen::VectorXd& q) const;
  // Geometric Jacobian of the tool point: rows 0–2 linear velocity, rows 3–5 angular velocity, both
  // in the base frame. With z and o the axis and origin of the frame before joint i's motion,
  // column i is [z × (p − o); z] for a revolute joint and [z; 0] for a prismatic one.
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jacobian(const Eigen::VectorXd& q) const;
  // The Jacobian of the task the chain serves: planar → the 2 × n linear x, y rows; spatial → 6 × n.
  Eigen::MatrixXd TaskJacobian(const Eigen::VectorXd& q) const;

 private:
  std::string name_;
  bool planar_ = false;
  std::vector<Joint> joints_;
  Eigen::Vector3d tool_;
  RigidLink base_;
};

// Yoshikawa manipulability √det(J Jᵀ) (0 at a singularity; for a square J it is |det J|).
double Manipulability(const Eigen::MatrixXd& jacobian);
// Inverse condition number σ_min / σ_max of J, in [0, 1].
double InverseConditionNumber(const Eigen::MatrixXd& jacobian);

}  // namespace wsd

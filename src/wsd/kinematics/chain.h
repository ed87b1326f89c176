// A serial chain of revolute joints (docs/mathematics.md, "Chain"; docs/formats.md, "Robot file").
//
//  planar: frame i is rotated by θ_i about z and the link vector in frame i is [0, ℓ_i]
//          (along local +y at θ = 0):  T_i = Rz(θ_i) · Ty(ℓ_i).  Task space r = 2 (x, y).
//  dh:     standard Denavit–Hartenberg  T_i = Rz(θ_i + offset_i) · Tz(d_i) · Tx(a_i) · Rx(α_i).
//          Task space r = 3.
// End-effector point = T_1 ⋯ T_n · [tool, 1]ᵀ. Angles are radians and lengths metres inside the
// library (robot files are in degrees). Each joint angle θ_i is an independent random variable,
// uniform over its limits [lower, upper] (the workspace density of docs/mathematics.md, "The method").
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace wsd {

enum class Convention { kPlanar, kDh };

struct Joint {
  double d = 0.0;       // dh: offset along z_{i-1} [m]
  double a = 0.0;       // dh: length along x_i [m]; planar: unused
  double alpha = 0.0;   // dh: twist about x_i [rad]
  double offset = 0.0;  // dh: added to θ_i [rad]
  double length = 0.0;  // planar: link length ℓ_i [m]
  double lower = -M_PI, upper = M_PI;  // joint limits [rad], lower < upper; θ ~ U[lower, upper]
};

class Chain {
 public:
  Chain(std::string name, Convention convention, std::vector<Joint> joints, Eigen::Vector3d tool);

  const std::string& name() const { return name_; }
  Convention convention() const { return convention_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const Joint& joint(int i) const { return joints_[i]; }
  int dof() const { return static_cast<int>(joints_.size()); }
  int task_dim() const { return convention_ == Convention::kPlanar ? 2 : 3; }
  const Eigen::Vector3d& tool() const { return tool_; }
  // Same chain, other limits (radians), e.g. for narrow-range experiments.
  Chain WithLimits(const std::vector<std::pair<double, double>>& limits) const;

  // Homogeneous transform of joint i (0-based) at angle theta: T_{i+1} in the notation above.
  Eigen::Isometry3d LinkTransform(int i, double theta) const;
  // Pose of the tool frame (tool point as origin, last frame's axes) in the base frame.
  Eigen::Isometry3d Pose(const Eigen::VectorXd& q) const;
  // End-effector point in the base frame (planar: z = 0).
  Eigen::Vector3d Position(const Eigen::VectorXd& q) const;
  // Geometric Jacobian of the tool point: rows 0–2 linear velocity, rows 3–5 angular velocity,
  // both in the base frame; column i is joint i's axis z_{i-1} × (p − o_{i-1}) and z_{i-1}.
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jacobian(const Eigen::VectorXd& q) const;
  // The Jacobian of the task the chain serves: planar → the 2 × n linear x, y rows; dh → 6 × n.
  Eigen::MatrixXd TaskJacobian(const Eigen::VectorXd& q) const;

 private:
  std::string name_;
  Convention convention_;
  std::vector<Joint> joints_;
  Eigen::Vector3d tool_;
};

// Yoshikawa manipulability √det(J Jᵀ) (0 at a singularity; for a square J it is |det J|).
double Manipulability(const Eigen::MatrixXd& jacobian);
// Inverse condition number σ_min / σ_max of J, in [0, 1].
double InverseConditionNumber(const Eigen::MatrixXd& jacobian);

}  // namespace wsd

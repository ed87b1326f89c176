#include "wsd/reach/dls_reach.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/core/rng.h"

namespace wsd {

DlsReach::DlsReach(const Chain& chain, DlsReachOptions options)
    : chain_(chain), options_(options), base_(chain.base().Isometry()) {
  WSD_CHECK(!chain.planar() && chain.dof() <= kMaxJoints, "a spatial chain of at most 16 joints");
  for (const Joint& joint : chain.joints()) {
    links_.push_back(joint.link.Isometry());
    bounded_.push_back(joint.type == JointType::kPrismatic || joint.upper - joint.lower < 2 * M_PI);
  }
}

void DlsReach::PoseAndJacobian(const double* q, Eigen::Matrix3d* rotation, Eigen::Vector3d* position,
                               Column* jacobian) const {
  Eigen::Vector3d axes[kMaxJoints], origins[kMaxJoints];
  Eigen::Isometry3d frame = base_;
  for (int i = 0; i < chain_.dof(); ++i) {
    const Joint& joint = chain_.joint(i);
    axes[i] = frame.linear().col(2);
    origins[i] = frame.translation();
    const double value = q[i] + joint.offset;
    if (joint.type == JointType::kRevolute) {  // frame · Rz(value): a plane rotation of the first two axes
      const double c = std::cos(value), s = std::sin(value);
      const Eigen::Vector3d x = frame.linear().col(0), y = frame.linear().col(1);
      frame.linear().col(0) = c * x + s * y;
      frame.linear().col(1) = c * y - s * x;
    } else {
      frame.translation() += value * axes[i];
    }
    frame = frame * links_[i];
  }
  *rotation = frame.linear();
  *position = frame * chain_.tool();
  for (int i = 0; i < chain_.dof(); ++i) {
    if (chain_.joint(i).type == JointType::kRevolute) {
      jacobian[i] << axes[i].cross(*position - origins[i]), axes[i];
    } else {
      jacobian[i] << axes[i], Eigen::Vector3d::Zero();
    }
  }
}

bool DlsReach::Attempt(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation, double* q) const {
  const int dof = chain_.dof();
  constexpr int kStallWindow = 8;
  double history[kStallWindow];
  Column jacobian[kMaxJoints];
  for (int iteration = 0;; ++iteration) {
    Eigen::Matrix3d r;
    Eigen::Vector3d x;
    PoseAndJacobian(q, &r, &x, jacobian);
    const Eigen::AngleAxisd turn(rotation * r.transpose());
    Column error;
    error << position - x, turn.angle() * turn.axis();
    const double position_error = error.head<3>().norm(), rotation_error = std::abs(turn.angle());
    if (position_error <= options_.tolerance && rotation_error <= options_.tolerance) return true;
    const double norm = error.norm();
    if (iteration >= options_.max_iterations) return false;
    if (iteration >= kStallWindow && norm > 0.99 * history[iteration % kStallWindow]) return false;
    history[iteration % kStallWindow] = norm;
    const double lambda_square = options_.damping * options_.damping + 0.5 * norm * norm;  // Sugihara's λ² = ½‖e‖² + λ̄²
    Eigen::Matrix<double, 6, 6> normal = lambda_square * Eigen::Matrix<double, 6, 6>::Identity();
    for (int i = 0; i < dof; ++i) normal.noalias() += jacobian[i] * jacobian[i].transpose();
    const Column y = normal.llt().solve(error);
    for (int i = 0; i < dof; ++i) {
      q[i] += jacobian[i].dot(y);
      if (!bounded_[i]) continue;
      const Joint& joint = chain_.joint(i);
      if (joint.type == JointType::kRevolute) {  // the representative in [lower, lower + 2π), then the nearer limit
        q[i] = joint.lower + std::fmod(std::fmod(q[i] - joint.lower, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
        if (q[i] > joint.upper) q[i] = q[i] - joint.upper < joint.lower + 2 * M_PI - q[i] ? joint.upper : joint.lower;
      } else {
        q[i] = std::min(std::max(q[i], joint.lower), joint.upper);
      }
    }
  }
}

bool DlsReach::Reaches(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation, std::uint64_t stream) const {
  Xoshiro256 random(options_.seed, stream);
  double q[kMaxJoints];
  for (int start = 0; start < options_.starts; ++start) {
    for (int i = 0; i < chain_.dof(); ++i)
      q[i] = chain_.joint(i).lower + (chain_.joint(i).upper - chain_.joint(i).lower) * random.Uniform();
    if (Attempt(position, rotation, q)) return true;
  }
  return false;
}

}  // namespace wsd

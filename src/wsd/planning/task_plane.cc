#include "wsd/planning/task_plane.h"

#include <algorithm>
#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/kinematics/dls_ik.h"

namespace wsd {
namespace {

constexpr double kRefineTolerance = 1e-9;

}  // namespace

TaskPlaneModel::TaskPlaneModel(const Chain& chain, const TaskPlaneOptions& options, Scene scene)
    : chain_(chain), options_(options), scene_(std::move(scene)), ik_(chain) {
  if (options_.limits.empty()) options_.limits.assign(6, {-2.0 * M_PI, 2.0 * M_PI});
  WSD_CHECK(options_.limits.size() == 6, "one limit pair per joint");
  branch_ = ik_.BranchOf(options_.start_joints);
  WSD_CHECK(branch_ >= 0, "the start configuration has no IK branch");
  start_pose_ = chain_.Pose(options_.start_joints);
  theta6_sign_ = start_pose_.linear()(2, 2) >= 0.0 ? 1.0 : -1.0;
  const Eigen::Vector3d start_point = start_pose_.translation();
  start_.psi = std::atan2(start_point.y(), start_point.x());
  start_.rho = std::hypot(start_point.x(), start_point.y());
  constexpr double kScanStep = 1e-3;
  rho_min_ = rho_max_ = start_.rho;
  Vector6d joints;
  while (rho_min_ - kScanStep > 0.0 && Joints({start_.psi, rho_min_ - kScanStep}, &joints)) rho_min_ -= kScanStep;
  while (Joints({start_.psi, rho_max_ + kScanStep}, &joints)) rho_max_ += kScanStep;
  constexpr double kTurnStep = 0.01;
  psi_min_ = psi_max_ = start_.psi;
  for (int j = 0; j < 16; ++j) {
    const double rho = rho_min_ + (rho_max_ - rho_min_) * (j + 0.5) / 16.0;
    double low = start_.psi, high = start_.psi;
    while (low - kTurnStep >= start_.psi - 2.0 * M_PI && Joints({low - kTurnStep, rho}, &joints)) low -= kTurnStep;
    while (high + kTurnStep <= start_.psi + 2.0 * M_PI && Joints({high + kTurnStep, rho}, &joints)) high += kTurnStep;
    psi_min_ = std::min(psi_min_, low);
    psi_max_ = std::max(psi_max_, high);
  }
  for (int i = 0; i < 24 && !refine_; ++i) {
    for (int j = 0; j < 16 && !refine_; ++j) {
      const PolarState state{start_.psi + 2.0 * M_PI * i / 24.0, rho_min_ + (rho_max_ - rho_min_) * (j + 0.5) / 16.0};
      if (Joints(state, &joints)) refine_ = Residual(state, joints) > kRefineTolerance;
    }
  }
}

double TaskPlaneModel::Residual(const PolarState& state, const Vector6d& joints) const {
  const Eigen::Isometry3d pose = chain_.Pose(joints);
  return std::max((pose.translation() - Point(state)).norm(),
                  (pose.linear() - start_pose_.linear()).cwiseAbs().maxCoeff());
}

double TaskPlaneModel::Area() const {
  return 0.5 * (psi_max_ - psi_min_) * (rho_max_ * rho_max_ - rho_min_ * rho_min_);
}

Eigen::Vector3d TaskPlaneModel::Point(const PolarState& state) const {
  return Eigen::Vector3d(state.rho * std::cos(state.psi), state.rho * std::sin(state.psi), options_.plane_z);
}

Eigen::Isometry3d TaskPlaneModel::Target(const PolarState& state, Vector6d* reference) const {
  Eigen::Isometry3d target = start_pose_;
  target.translation() = Point(state);
  const double turn = state.psi - start_.psi;
  *reference = options_.start_joints;
  (*reference)[0] += turn;
  (*reference)[5] -= theta6_sign_ * turn;
  return target;
}

bool TaskPlaneModel::WithinLimits(const Vector6d& joints, std::initializer_list<int> indices) const {
  return std::all_of(indices.begin(), indices.end(), [&](int i) {
    return joints[i] >= options_.limits[i].first && joints[i] <= options_.limits[i].second;
  });
}

bool TaskPlaneModel::WristJoints(const PolarState& state, Vector6d* joints, UrIk::Wrist* wrist) const {
  WSD_CHECK(!refine_, "WristJoints needs the unrefined analytic IK");
  Vector6d reference;
  const Eigen::Isometry3d target = Target(state, &reference);
  if (!ik_.SolveWrist(target, branch_, reference, wrist, joints)) return false;
  return WithinLimits(*joints, {0, 4, 5});
}

bool TaskPlaneModel::JointsFromWrist(const PolarState& state, const UrIk::Wrist& wrist, Vector6d* joints) const {
  WSD_CHECK(!refine_, "JointsFromWrist needs the unrefined analytic IK");
  Vector6d reference;
  const Eigen::Isometry3d target = Target(state, &reference);
  if (!ik_.SolveFromWrist(target, branch_, reference, wrist, joints)) return false;
  return WithinLimits(*joints, {0, 1, 2, 3, 4, 5});
}

bool TaskPlaneModel::Joints(const PolarState& state, Vector6d* joints) const {
  Vector6d reference;
  const Eigen::Isometry3d target = Target(state, &reference);
  if (!ik_.Solve(target, branch_, reference, joints)) return false;
  if (refine_ && Residual(state, *joints) > kRefineTolerance) {
    const DlsResult refined = SolveDls(chain_, target, *joints);
    if (!refined.converged) return false;
    *joints = refined.joints;
  }
  return WithinLimits(*joints, {0, 1, 2, 3, 4, 5});
}

bool TaskPlaneModel::Valid(const PolarState& state, Vector6d* joints) const {
  Vector6d solved;
  return Joints(state, joints != nullptr ? joints : &solved) && !scene_.PointInCollision(Point(state).head<2>());
}

double TaskPlaneModel::Distance(const PolarState& a, const PolarState& b) const {
  const double turn = std::abs(b.psi - a.psi);
  if (turn >= M_PI) return a.rho + b.rho;
  const double half_chord = std::sin(0.5 * turn);
  return std::sqrt((b.rho - a.rho) * (b.rho - a.rho) + 4.0 * a.rho * b.rho * half_chord * half_chord);
}

bool TaskPlaneModel::SampleMotion(const PolarState& a, const PolarState& b, std::vector<MotionSample>* samples) const {
  samples->clear();
  Vector6d joints_a, joints_b;
  return Valid(a, &joints_a) && Valid(b, &joints_b) && SampleMotion(a, joints_a, b, joints_b, samples);
}

bool TaskPlaneModel::SampleMotion(const PolarState& a, const Vector6d& joints_a, const PolarState& b,
                                  const Vector6d& joints_b, std::vector<MotionSample>* samples) const {
  // |dx/dt| ≤ √(Δρ² + (max ρ · Δψ)²) along the motion, so these steps are at most `resolution` apart.
  const double length_bound = std::hypot(b.rho - a.rho, std::max(a.rho, b.rho) * (b.psi - a.psi));
  const int steps = std::max(1, static_cast<int>(std::ceil(length_bound / options_.resolution)));
  samples->resize(steps + 1);
  (*samples)[0] = {joints_a, Point(a)};
  Vector6d joints;
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    const PolarState state{a.psi + t * (b.psi - a.psi), a.rho + t * (b.rho - a.rho)};
    Eigen::Vector3d point;
    if (k == steps) {
      joints = joints_b;
      point = Point(b);
    } else {
      if (!Joints(state, &joints)) return false;
      point = Point(state);
      if (scene_.PointInCollision(point.head<2>())) return false;
    }
    if ((joints - (*samples)[k - 1].joints).cwiseAbs().maxCoeff() > options_.max_joint_step) return false;
    (*samples)[k] = {joints, point};
  }
  return true;
}

}  // namespace wsd

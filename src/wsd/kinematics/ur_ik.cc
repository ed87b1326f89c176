#include "wsd/kinematics/ur_ik.h"

#include <cmath>

#include "wsd/core/errors.h"

namespace wsd {
namespace {

constexpr double kStructureTolerance = 1e-4;

bool Near(double value, double target) { return std::abs(value - target) < kStructureTolerance; }

// The DH link Rz(θ) Tz(d) Tx(a) Rx(α) with cos α and sin α given exactly (α ∈ {0, ±90°}).
Eigen::Isometry3d DhLink(double theta, double d, double a, double cos_alpha, double sin_alpha) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Isometry3d link;
  link.linear() << c, -s * cos_alpha, s * sin_alpha, s, c * cos_alpha, -c * sin_alpha, 0.0, sin_alpha, cos_alpha;
  link.translation() << a * c, a * s, d;
  return link;
}

// The wrist stage of UrIk::Solve: the DH angles u1, u5 and u6 (one function for Solve and
// SolveWrist, so that they agree bit for bit); false when the wrist centre is out of reach.
struct WristAngles {
  bool reached = false;
  double u1 = 0.0, u5 = 0.0, u6 = 0.0;
};

inline WristAngles SolveWristAngles(const Eigen::Isometry3d& pose, int branch, double d4, double d6,
                                    double reference_u6) {
  WristAngles angles;
  const int shoulder = branch >> 2, wrist = (branch >> 1) & 1;
  const Eigen::Matrix3d& rotation = pose.linear();
  const Eigen::Vector3d x6 = rotation.col(0), y6 = rotation.col(1), z6 = rotation.col(2);
  const Eigen::Vector3d wrist_centre = pose.translation() - d6 * z6;
  const double radius = std::hypot(wrist_centre.x(), wrist_centre.y());
  if (radius < std::abs(d4) || radius == 0.0) return angles;
  const double azimuth = std::atan2(wrist_centre.y(), wrist_centre.x());
  const double lean = std::asin(d4 / radius);
  angles.u1 = shoulder == 0 ? azimuth + lean : azimuth + M_PI - lean;
  const Eigen::Vector3d z1(std::sin(angles.u1), -std::cos(angles.u1), 0.0);
  const double cos5 = std::clamp(z6.dot(z1), -1.0, 1.0);
  angles.u5 = (wrist == 0 ? 1.0 : -1.0) * std::acos(cos5);
  const double sin5 = std::sin(angles.u5);
  if (std::abs(sin5) < 1e-12) {
    angles.u6 = reference_u6;
  } else {
    angles.u6 = std::atan2(-z1.dot(y6) / sin5, z1.dot(x6) / sin5);
  }
  angles.reached = true;
  return angles;
}

}  // namespace

double NearestRepresentative(double angle, double reference) {
  return angle + 2.0 * M_PI * std::round((reference - angle) / (2.0 * M_PI));
}

bool UrIk::IsUrFamily(const Chain& chain, std::string* why) {
  auto fail = [why](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (chain.planar() || !chain.base().IsIdentity()) return fail("not a dh chain");
  if (chain.dof() != 6) return fail("not six joints");
  for (const Joint& joint : chain.joints()) {
    const RigidLink& link = joint.link;
    if (joint.type != JointType::kRevolute || link.gamma != 0.0 || link.delta != 0.0 || link.translation.y() != 0.0)
      return fail("not a dh chain");
  }
  const double alpha[6] = {M_PI / 2, 0.0, 0.0, M_PI / 2, -M_PI / 2, 0.0};
  for (int i = 0; i < 6; ++i) {
    if (!Near(chain.joint(i).link.beta, alpha[i])) return fail("twists differ from [90, 0, 0, 90, -90, 0] degrees");
  }
  auto a = [&chain](int i) { return chain.joint(i).link.translation.x(); };
  auto d = [&chain](int i) { return chain.joint(i).link.translation.z(); };
  if (!Near(a(0), 0) || !Near(a(3), 0) || !Near(a(4), 0) || !Near(a(5), 0) || !Near(d(1), 0) || !Near(d(2), 0)) {
    return fail("needs a1 = a4 = a5 = a6 = 0 and d2 = d3 = 0");
  }
  if (Near(a(1), 0) || Near(a(2), 0)) return fail("needs nonzero a2 and a3");
  if (!Near(chain.tool().x(), 0) || !Near(chain.tool().y(), 0)) return fail("tool point off the flange z axis");
  return true;
}

UrIk::UrIk(const Chain& chain) : chain_(chain) {
  std::string why;
  WSD_CHECK(IsUrFamily(chain, &why), "UrIk needs a UR-family chain: " + why);
  d1_ = chain.joint(0).link.translation.z();
  a2_ = chain.joint(1).link.translation.x();
  a3_ = chain.joint(2).link.translation.x();
  d4_ = chain.joint(3).link.translation.z();
  d5_ = chain.joint(4).link.translation.z();
  d6_ = chain.joint(5).link.translation.z() + chain.tool().z();
  for (int i = 0; i < 6; ++i) offsets_[i] = chain.joint(i).offset;
}

// The second stage of Solve, inlined into Solve (which runs it on every call) and SolveFromWrist.
[[gnu::always_inline]] inline bool UrIk::SolveElbowStage(const Eigen::Isometry3d& pose, int branch,
                                                         const Vector6d& reference, const Wrist& wrist,
                                                         Vector6d* joints) const {
  const int elbow = branch & 1;
  Vector6d u;
  u[0] = wrist.u1;
  u[4] = wrist.u5;
  u[5] = wrist.u6;
  Eigen::Isometry3d flange = pose;
  flange.translate(Eigen::Vector3d(0.0, 0.0, -chain_.tool().z()));
  const Eigen::Isometry3d t14 = DhLink(u[0], d1_, 0.0, 0.0, 1.0).inverse() * flange *
                                DhLink(u[5], chain_.joint(5).link.translation.z(), 0.0, 1.0, 0.0).inverse() *
                                DhLink(u[4], d5_, 0.0, 0.0, -1.0).inverse();
  const double x = t14.translation().x(), y = t14.translation().y();
  const double cos3 = (x * x + y * y - a2_ * a2_ - a3_ * a3_) / (2.0 * a2_ * a3_);
  if (std::abs(cos3) > 1.0 + 1e-12) return false;
  u[2] = (elbow == 0 ? 1.0 : -1.0) * std::acos(std::clamp(cos3, -1.0, 1.0));
  u[1] = std::atan2(y, x) - std::atan2(a3_ * std::sin(u[2]), a2_ + a3_ * std::cos(u[2]));
  u[3] = std::atan2(t14.linear()(1, 0), t14.linear()(0, 0)) - u[1] - u[2];
  for (int i = 0; i < 6; ++i) (*joints)[i] = NearestRepresentative(u[i] - offsets_[i], reference[i]);
  return true;
}

bool UrIk::SolveWrist(const Eigen::Isometry3d& pose, int branch, const Vector6d& reference, Wrist* wrist,
                      Vector6d* joints) const {
  WSD_CHECK(branch >= 0 && branch < kBranches, "branch out of range");
  const WristAngles angles = SolveWristAngles(pose, branch, d4_, d6_, reference[5] + offsets_[5]);
  if (!angles.reached) return false;
  *wrist = {angles.u1, angles.u5, angles.u6};
  (*joints)[0] = NearestRepresentative(angles.u1 - offsets_[0], reference[0]);
  (*joints)[4] = NearestRepresentative(angles.u5 - offsets_[4], reference[4]);
  (*joints)[5] = NearestRepresentative(angles.u6 - offsets_[5], reference[5]);
  return true;
}

bool UrIk::Solve(const Eigen::Isometry3d& pose, int branch, const Vector6d& reference, Vector6d* joints) const {
  WSD_CHECK(branch >= 0 && branch < kBranches, "branch out of range");
  const WristAngles angles = SolveWristAngles(pose, branch, d4_, d6_, reference[5] + offsets_[5]);
  return angles.reached && SolveElbowStage(pose, branch, reference, {angles.u1, angles.u5, angles.u6}, joints);
}

bool UrIk::SolveFromWrist(const Eigen::Isometry3d& pose, int branch, const Vector6d& reference, const Wrist& wrist,
                          Vector6d* joints) const {
  WSD_CHECK(branch >= 0 && branch < kBranches, "branch out of range");
  return SolveElbowStage(pose, branch, reference, wrist, joints);
}

int UrIk::BranchOf(const Vector6d& joints) const {
  const Eigen::Isometry3d pose = chain_.Pose(joints);
  int best = -1;
  double best_deviation = 1e-3;
  for (int branch = 0; branch < kBranches; ++branch) {
    Vector6d solution;
    if (!Solve(pose, branch, joints, &solution)) continue;
    const double deviation = (solution - joints).cwiseAbs().maxCoeff();
    if (deviation < best_deviation) {
      best = branch;
      best_deviation = deviation;
    }
  }
  return best;
}

}  // namespace wsd

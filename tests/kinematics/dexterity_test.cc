// Dexterity measures against independent computations: the orientation set against the moments of
// the Haar measure, the reachability index against construction (spherical wrist), the reach and a
// brute-force count by damped least squares from many starts, manipulability against a
// finite-difference Jacobian.
#include "wsd/kinematics/dexterity.h"

#include <gtest/gtest.h>

#include "wsd/core/rng.h"
#include "wsd/kinematics/dls_ik.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

JointLimits FullTurn() { return JointLimits(6, {-M_PI, M_PI}); }

Eigen::Isometry3d PoseOf(const Eigen::Vector3d& point, const Eigen::Matrix3d& rotation) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = point;
  pose.linear() = rotation;
  return pose;
}

// A UR-family chain with d4 = d5 = d6 = 0: joints 4–6 meet in one point, so every orientation is
// reachable wherever the 3R arm reaches that point.
Chain SphericalWristArm() {
  const double d[6] = {0.2, 0.0, 0.0, 0.0, 0.0, 0.0}, a[6] = {0.0, -0.5, -0.4, 0.0, 0.0, 0.0};
  const double alpha[6] = {M_PI / 2, 0.0, 0.0, M_PI / 2, -M_PI / 2, 0.0};
  std::vector<Joint> joints;
  for (int i = 0; i < 6; ++i) joints.push_back(DhJoint(d[i], a[i], alpha[i]));
  return Chain("spherical-wrist", joints, Eigen::Vector3d::Zero());
}

TEST(SuperFibonacciTest, RotationsAreProperAndMatchHaarMoments) {
  const int n = 1000;
  const std::vector<Eigen::Matrix3d> rotations = SuperFibonacciRotations(n);
  ASSERT_EQ(static_cast<int>(rotations.size()), n);
  Eigen::Matrix3d mean = Eigen::Matrix3d::Zero(), mean_square = Eigen::Matrix3d::Zero();
  for (const Eigen::Matrix3d& r : rotations) {
    EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    mean += r / n;
    mean_square += r.cwiseAbs2() / n;
  }
  // Haar measure: E[R_ij] = 0 and E[R_ij²] = 1/3 (each column is uniform on S²).
  EXPECT_LT(mean.cwiseAbs().maxCoeff(), 0.02);
  EXPECT_LT((mean_square.array() - 1.0 / 3.0).abs().maxCoeff(), 0.02);
}

TEST(ReachabilityIndexTest, OneEverywhereInsideASphericalWristArmsReach) {
  const UrDexterity dexterity(SphericalWristArm(), FullTurn());
  const std::vector<Eigen::Matrix3d> rotations = SuperFibonacciRotations(500);
  // Distances from the shoulder (0, 0, 0.2) strictly between |a2 − a3| = 0.1 and a2 + a3 = 0.9 m.
  for (const Eigen::Vector3d& point :
       {Eigen::Vector3d(0.5, 0.2, 0.3), Eigen::Vector3d(-0.3, 0.4, -0.1), Eigen::Vector3d(0.1, -0.6, 0.5)}) {
    EXPECT_EQ(dexterity.ReachabilityIndex(point, rotations), 1.0) << point.transpose();
  }
  EXPECT_EQ(dexterity.ReachabilityIndex(Eigen::Vector3d(0.65, 0.6, 0.5), rotations), 0.0);  // 0.93 m away
}

TEST(ReachabilityIndexTest, ZeroOutsideTheUr10eReach) {
  const UrDexterity dexterity(ResolveRobot("ur10e"), FullTurn());
  const std::vector<Eigen::Matrix3d> rotations = SuperFibonacciRotations(200);
  EXPECT_EQ(dexterity.ReachabilityIndex(Eigen::Vector3d(1.6, 0.6, 0.4452), rotations), 0.0);
  EXPECT_EQ(dexterity.ReachabilityIndex(Eigen::Vector3d(0.0, 0.0, 2.2), rotations), 0.0);
}

// Brute force: a pose counts as reachable when DLS from one of 24 random starts converges to it.
TEST(ReachabilityIndexTest, MatchesABruteForceCountByDampedLeastSquares) {
  const Chain chain = ResolveRobot("ur10e");
  const UrDexterity dexterity(chain, FullTurn());
  const std::vector<Eigen::Matrix3d> rotations = SuperFibonacciRotations(48);
  DlsOptions options;
  options.damping = 1e-4;
  options.max_iterations = 300;
  Xoshiro256 rng(11);
  std::vector<Eigen::VectorXd> starts(24, Eigen::VectorXd(6));
  for (Eigen::VectorXd& start : starts) {
    for (int i = 0; i < 6; ++i) start[i] = (2.0 * rng.Uniform() - 1.0) * M_PI;
  }
  int partial = 0;  // points where some but not all orientations are reachable
  for (const Eigen::Vector3d& point :
       {Eigen::Vector3d(0.6, -0.4, 0.4452), Eigen::Vector3d(-1.2, 0.3, 0.4452), Eigen::Vector3d(0.05, 0.1, 0.4452)}) {
    int brute = 0;
    for (const Eigen::Matrix3d& rotation : rotations) {
      const Eigen::Isometry3d pose = PoseOf(point, rotation);
      bool reached = false;
      for (size_t s = 0; s < starts.size() && !reached; ++s)
        reached = SolveDls(chain, pose, starts[s], options).converged;
      brute += reached ? 1 : 0;
    }
    const double index = dexterity.ReachabilityIndex(point, rotations);
    partial += brute > 0 && brute < static_cast<int>(rotations.size()) ? 1 : 0;
    EXPECT_EQ(static_cast<int>(std::lround(index * rotations.size())), brute) << point.transpose();
  }
  EXPECT_GE(partial, 2);
}

TEST(ReachabilityIndexTest, JointLimitsRemoveSolutions) {
  const Chain chain = ResolveRobot("ur10e");
  const Vector6d q = (Vector6d() << 0.3, -1.0, 1.2, -0.5, 1.0, 0.4).finished();
  const Eigen::Isometry3d pose = chain.Pose(q);
  std::array<Vector6d, UrIk::kBranches> solutions;
  const unsigned all = UrDexterity(chain, FullTurn()).Solutions(pose, &solutions);
  JointLimits narrow = FullTurn();
  for (int i = 0; i < 6; ++i) narrow[i] = {q[i] - 0.01, q[i] + 0.01};
  const unsigned only = UrDexterity(chain, narrow).Solutions(pose, &solutions);
  EXPECT_EQ(__builtin_popcount(only), 1);
  EXPECT_EQ(__builtin_popcount(all), 8);
  for (int b = 0; b < UrIk::kBranches; ++b) {
    if (only & (1u << b)) {
      EXPECT_LT((solutions[b] - q).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

// The geometric Jacobian by central differences of Chain::Pose: linear rows from the tool point,
// angular rows from the rotation vector of R(q + h e_i) R(q − h e_i)ᵀ divided by 2h.
Eigen::Matrix<double, 6, 6> FiniteDifferenceJacobian(const Chain& chain, const Vector6d& q) {
  const double h = 1e-6;
  Eigen::Matrix<double, 6, 6> jacobian;
  for (int i = 0; i < 6; ++i) {
    Vector6d plus = q, minus = q;
    plus[i] += h;
    minus[i] -= h;
    const Eigen::Isometry3d a = chain.Pose(plus), b = chain.Pose(minus);
    jacobian.block<3, 1>(0, i) = (a.translation() - b.translation()) / (2.0 * h);
    const Eigen::AngleAxisd turn(a.linear() * b.linear().transpose());
    jacobian.block<3, 1>(3, i) = turn.angle() * turn.axis() / (2.0 * h);
  }
  return jacobian;
}

TEST(ManipulabilityMapTest, MatchesAFiniteDifferenceJacobianAtRandomPoints) {
  const Chain chain = ResolveRobot("ur10e");
  const UrDexterity dexterity(chain, JointLimits(6, {-2.0 * M_PI, 2.0 * M_PI}));
  const Vector6d start = (Vector6d() << 0.0, 0.0, -15.0, -75.0, 90.0, 225.0).finished() * M_PI / 180.0;
  const Eigen::Matrix3d task = chain.Pose(start).linear();
  const int planner_branch = UrIk(chain).BranchOf(start);
  ASSERT_GE(planner_branch, 0);
  Xoshiro256 rng(5);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double radius = 0.35 + 0.95 * rng.Uniform(), angle = 2.0 * M_PI * rng.Uniform();
    const Eigen::Vector3d point(radius * std::cos(angle), radius * std::sin(angle), 0.4452);
    std::array<Vector6d, UrIk::kBranches> solutions;
    const unsigned mask = dexterity.Solutions(PoseOf(point, task), &solutions);
    double best_w = 0.0, best_kappa = 0.0, branch_w = 0.0, branch_kappa = 0.0;
    for (int b = 0; b < UrIk::kBranches; ++b) {
      if (!(mask & (1u << b))) continue;
      const Eigen::Isometry3d reached = chain.Pose(solutions[b]);
      ASSERT_LT((reached.translation() - point).norm(), 1e-9);
      ASSERT_LT((reached.linear() - task).cwiseAbs().maxCoeff(), 1e-9);
      const Eigen::Matrix<double, 6, 6> jacobian = FiniteDifferenceJacobian(chain, solutions[b]);
      const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(jacobian).singularValues();
      const double w = std::sqrt(std::abs((jacobian * jacobian.transpose()).determinant()));
      const double kappa = sigma(5) / sigma(0);
      best_w = std::max(best_w, w);
      best_kappa = std::max(best_kappa, kappa);
      if (b == planner_branch) std::tie(branch_w, branch_kappa) = std::make_pair(w, kappa);
    }
    const PointDexterity at = dexterity.At(point, task, planner_branch);
    EXPECT_EQ(at.branches, __builtin_popcount(mask));
    EXPECT_NEAR(at.manipulability, best_w, 1e-6) << point.transpose();
    EXPECT_NEAR(at.inverse_condition, best_kappa, 1e-6) << point.transpose();
    EXPECT_NEAR(at.branch_manipulability, branch_w, 1e-6) << point.transpose();
    EXPECT_NEAR(at.branch_inverse_condition, branch_kappa, 1e-6) << point.transpose();
    checked += mask ? 1 : 0;
  }
  EXPECT_GT(checked, 30);
}

}  // namespace
}  // namespace wsd

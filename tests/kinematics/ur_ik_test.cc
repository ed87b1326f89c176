// The analytic UR IK against forward kinematics (round trips), and DLS against the analytic answer.
#include "wsd/kinematics/ur_ik.h"

#include <gtest/gtest.h>

#include "wsd/core/rng.h"
#include "wsd/kinematics/dls_ik.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

Chain Ur10e() { return ResolveRobot("ur10e"); }

double PoseDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::max((a.translation() - b.translation()).norm(), (a.linear() - b.linear()).cwiseAbs().maxCoeff());
}

TEST(UrIkTest, Ur10eIsUrFamilyAndPlanarIsNot) {
  EXPECT_TRUE(UrIk::IsUrFamily(Ur10e()));
  std::string why;
  EXPECT_FALSE(UrIk::IsUrFamily(ResolveRobot("planar-6"), &why));
  EXPECT_FALSE(why.empty());
}

TEST(UrIkTest, EveryBranchReproducesThePose) {
  const Chain chain = Ur10e();
  const UrIk ik(chain);
  Xoshiro256 rng(7);
  int solved = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Vector6d q;
    for (int i = 0; i < 6; ++i) q[i] = (2.0 * rng.Uniform() - 1.0) * M_PI;
    const Eigen::Isometry3d pose = chain.Pose(q);
    for (int branch = 0; branch < UrIk::kBranches; ++branch) {
      Vector6d solution;
      if (!ik.Solve(pose, branch, q, &solution)) continue;
      ++solved;
      EXPECT_LT(PoseDistance(chain.Pose(solution), pose), 1e-9) << "trial " << trial << " branch " << branch;
    }
    EXPECT_GE(ik.BranchOf(q), 0) << "trial " << trial;
  }
  EXPECT_GT(solved, 200 * 4);  // a generic reachable pose has 8 solutions; most of them are found
}

TEST(UrIkTest, StartConfigurationIsRecoveredOnItsBranch) {
  const Chain chain = Ur10e();
  const UrIk ik(chain);
  const Vector6d start = Ur10eStartJoints();
  const int branch = ik.BranchOf(start);
  ASSERT_GE(branch, 0);
  Vector6d solution;
  ASSERT_TRUE(ik.Solve(chain.Pose(start), branch, start, &solution));
  EXPECT_LT((solution - start).cwiseAbs().maxCoeff(), 1e-9);
  // The PASS start's flange (docs/mathematics.md, "The UR10e / PASS experiment") with the tool z axis up.
  const Eigen::Isometry3d pose = chain.Pose(start);
  EXPECT_NEAR(pose.translation().x(), -1.2846, 5e-4);
  EXPECT_NEAR(pose.translation().y(), -0.1742, 5e-4);
  EXPECT_NEAR(pose.translation().z(), 0.4452, 5e-4);
  EXPECT_NEAR(pose.linear()(2, 2), 1.0, 1e-9);
}

TEST(UrIkTest, OutOfReachHasNoSolution) {
  const UrIk ik(Ur10e());
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 0.5);
  Vector6d solution;
  for (int branch = 0; branch < UrIk::kBranches; ++branch)
    EXPECT_FALSE(ik.Solve(far, branch, Vector6d::Zero(), &solution));
}

TEST(DlsIkTest, ConvergesToTheAnalyticSolutionFromANearbyGuess) {
  const Chain chain = Ur10e();
  const Vector6d start = Ur10eStartJoints();
  Vector6d target = start;
  target[1] += 0.2;
  target[2] -= 0.1;
  const DlsResult result = SolveDls(chain, chain.Pose(target), start);
  ASSERT_TRUE(result.converged);
  EXPECT_LT(PoseDistance(chain.Pose(result.joints), chain.Pose(target)), 1e-9);
  EXPECT_LT((result.joints - target).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(DlsIkTest, PlanarPositionOnly) {
  const Chain chain = ResolveRobot("planar-3");
  Eigen::VectorXd target(3), guess(3);
  target << 0.4, -0.3, 0.5;
  guess << 0.3, -0.2, 0.4;
  const DlsResult result = SolveDls(chain, chain.Pose(target), guess);
  ASSERT_TRUE(result.converged);
  EXPECT_LT((chain.Position(result.joints) - chain.Position(target)).norm(), 1e-9);
}

}  // namespace
}  // namespace wsd

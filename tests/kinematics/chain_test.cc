#include "wsd/kinematics/chain.h"

#include <gtest/gtest.h>

#include "wsd/core/rng.h"
#include "wsd/kinematics/batch_fk.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

TEST(ChainTest, Ur10eStartConfigurationPutsFlangeAtPaperPoint) {
  const Eigen::Isometry3d pose = ResolveRobot("ur10e").Pose(Ur10eStartJoints());
  EXPECT_NEAR(pose.translation().x(), -1.2846, 1e-4);
  EXPECT_NEAR(pose.translation().y(), -0.1742, 1e-4);
  EXPECT_NEAR(pose.translation().z(), 0.4452, 1e-4);
  EXPECT_NEAR(pose.linear().col(2).z(), 1.0, 1e-9);  // tool z axis points up
}

TEST(ChainTest, PlanarForwardKinematicsMatchesHandComputation) {
  // Two links of 0.5 m: x = −ℓ1 sin θ1 − ℓ2 sin(θ1 + θ2), y = ℓ1 cos θ1 + ℓ2 cos(θ1 + θ2).
  const Chain chain = ResolveRobot("planar-2");
  const double t1 = 0.3, t2 = -1.1;
  Eigen::VectorXd q(2);
  q << t1, t2;
  const Eigen::Vector3d p = chain.Position(q);
  EXPECT_NEAR(p.x(), -0.5 * std::sin(t1) - 0.5 * std::sin(t1 + t2), 1e-15);
  EXPECT_NEAR(p.y(), 0.5 * std::cos(t1) + 0.5 * std::cos(t1 + t2), 1e-15);
  EXPECT_EQ(p.z(), 0.0);
  q << 0.0, 0.0;
  EXPECT_NEAR(chain.Position(q).y(), 1.0, 1e-15);  // stretched along +y at θ = 0
}

TEST(ChainTest, JacobianMatchesFiniteDifferences) {
  Xoshiro256 random(7);
  for (const char* name : {"ur10e", "planar-3"}) {
    const Chain chain = ResolveRobot(name);
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) q[i] = -M_PI + 2 * M_PI * random.Uniform();
    const auto jacobian = chain.Jacobian(q);
    const double h = 1e-6;
    for (int i = 0; i < chain.dof(); ++i) {
      Eigen::VectorXd plus = q, minus = q;
      plus[i] += h;
      minus[i] -= h;
      const Eigen::Isometry3d a = chain.Pose(plus), b = chain.Pose(minus);
      const Eigen::Vector3d linear = (a.translation() - b.translation()) / (2 * h);
      // Angular velocity from dR/dθ Rᵀ = [ω]×.
      const Eigen::Matrix3d skew = (a.linear() - b.linear()) / (2 * h) * chain.Pose(q).linear().transpose();
      const Eigen::Vector3d angular(skew(2, 1), skew(0, 2), skew(1, 0));
      EXPECT_LT((jacobian.block<3, 1>(0, i) - linear).norm(), 1e-8) << name << " joint " << i;
      EXPECT_LT((jacobian.block<3, 1>(3, i) - angular).norm(), 1e-8) << name << " joint " << i;
    }
  }
}

TEST(ChainTest, ManipulabilityOfTwoLinkArmIsClosedForm) {
  // Planar 2R with lengths ℓ1, ℓ2: √det(JJᵀ) = ℓ1 ℓ2 |sin θ2|.
  const Chain chain = ResolveRobot("planar-2");
  Eigen::VectorXd q(2);
  q << 0.4, 0.9;
  const Eigen::MatrixXd jacobian = chain.TaskJacobian(q);
  EXPECT_NEAR(Manipulability(jacobian), 0.25 * std::sin(0.9), 1e-12);
  q << 0.4, 0.0;
  EXPECT_NEAR(Manipulability(chain.TaskJacobian(q)), 0.0, 1e-12);
  EXPECT_NEAR(InverseConditionNumber(chain.TaskJacobian(q)), 0.0, 1e-12);
}

TEST(ChainTest, BatchForwardKinematicsMatchesScalar) {
  Xoshiro256 random(3);
  // The UR10e and the panda have the tool point on the last axis (a rotation the batch skips);
  // the same UR10e with its tool off that axis, and a planar arm, do not.
  const Chain ur10e = ResolveRobot("ur10e");
  const Chain off_axis("ur10e-off-axis", ur10e.joints(), Eigen::Vector3d(0.03, -0.02, 0.1));
  const std::vector<Chain> chains = {ur10e, off_axis, ResolveRobot("planar-5"),
                                     LoadRobotFile(std::string(WSD_SOURCE_DIR) + "/configs/robots/panda.yaml")};
  for (const Chain& chain : chains) {
    const int count = 37;
    std::vector<double> theta(chain.dof() * count), x(count), y(count), z(count);
    for (double& angle : theta) angle = -2 * M_PI + 4 * M_PI * random.Uniform();
    BatchPositions(chain, theta.data(), count, count, x.data(), y.data(), z.data());
    for (int s = 0; s < count; ++s) {
      Eigen::VectorXd q(chain.dof());
      for (int i = 0; i < chain.dof(); ++i) q[i] = theta[i * count + s];
      const Eigen::Vector3d p = chain.Position(q);
      EXPECT_NEAR(x[s], p.x(), 1e-13);
      EXPECT_NEAR(y[s], p.y(), 1e-13);
      EXPECT_NEAR(z[s], p.z(), 1e-13);
    }
  }
}

}  // namespace
}  // namespace wsd

namespace wsd {
namespace {

TEST(RobotFileTest, Ur10eFileMatchesPreset) {
  const Chain from_file = LoadRobotFile(std::string(WSD_SOURCE_DIR) + "/configs/robots/ur10e.yaml");
  const Chain preset = ResolveRobot("ur10e");
  Xoshiro256 random(1);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = -M_PI + 2 * M_PI * random.Uniform();
    EXPECT_LT((from_file.Pose(q).matrix() - preset.Pose(q).matrix()).norm(), 1e-15);
  }
}

TEST(RobotFileTest, PlanarFileReadsDegreesAndLengths) {
  const Chain chain = LoadRobotFile(std::string(WSD_SOURCE_DIR) + "/configs/robots/planar-3-half.yaml");
  ASSERT_EQ(chain.dof(), 3);
  EXPECT_EQ(chain.task_dim(), 2);
  EXPECT_NEAR(chain.joint(1).lower, -M_PI / 2, 1e-15);
  EXPECT_NEAR(chain.joint(2).upper, M_PI / 2, 1e-15);
  EXPECT_NEAR(chain.joint(0).link.translation.y(), 1.0 / 3.0, 1e-15);
}

}  // namespace
}  // namespace wsd

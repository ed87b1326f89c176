// The task-plane model: IK round trips on the plane, the sheet structure of the unwrapped azimuth.
#include "wsd/planning/task_plane.h"

#include <gtest/gtest.h>

#include "wsd/core/rng.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

TaskPlaneModel PassPlane(Vector6d start = Ur10eStartJoints()) {
  TaskPlaneOptions options;
  options.plane_z = ResolveRobot("ur10e").Position(start).z();
  options.start_joints = start;
  return TaskPlaneModel(ResolveRobot("ur10e"), options, Scene());
}

TEST(TaskPlaneTest, StartStateGivesTheStartJoints) {
  const TaskPlaneModel plane = PassPlane();
  Vector6d joints;
  ASSERT_TRUE(plane.Joints(plane.start(), &joints));
  EXPECT_LT((joints - Ur10eStartJoints()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(plane.start().rho, std::hypot(1.2846, 0.1742), 1e-3);
  EXPECT_LT(plane.rho_min(), plane.start().rho);
  EXPECT_GT(plane.rho_max(), plane.start().rho);
}

TEST(TaskPlaneTest, JointsReachThePointWithTheStartOrientation) {
  const TaskPlaneModel plane = PassPlane();
  const Chain& chain = plane.chain();
  const Eigen::Matrix3d orientation = chain.Pose(Ur10eStartJoints()).linear();
  Xoshiro256 rng(5);
  int reached = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const PolarState state{plane.psi_min() + (plane.psi_max() - plane.psi_min()) * rng.Uniform(),
                           plane.rho_min() + (plane.rho_max() - plane.rho_min()) * rng.Uniform()};
    Vector6d joints;
    if (!plane.Joints(state, &joints)) continue;
    ++reached;
    const Eigen::Isometry3d pose = chain.Pose(joints);
    EXPECT_LT((pose.translation() - plane.Point(state)).norm(), 1e-9);
    EXPECT_LT((pose.linear() - orientation).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE(joints.cwiseAbs().maxCoeff(), 2.0 * M_PI);
  }
  EXPECT_GT(reached, 100);
}

TEST(TaskPlaneTest, TurningAboutTheBaseChangesOnlyTheFirstAndLastJoint) {
  // Start with θ6 = 45° so that both directions around the base stay within ±360°.
  Vector6d start = Ur10eStartJoints();
  start[5] -= M_PI;
  const TaskPlaneModel plane = PassPlane(start);
  Vector6d base, turned;
  const PolarState state{plane.start().psi, 1.0};
  ASSERT_TRUE(plane.Joints(state, &base));
  for (double turn : {0.5, M_PI, -M_PI, 2.5}) {
    ASSERT_TRUE(plane.Joints({state.psi + turn, state.rho}, &turned)) << turn;
    Vector6d expected = base;
    expected[0] += turn;
    expected[5] -= turn;
    EXPECT_LT((turned - expected).cwiseAbs().maxCoeff(), 1e-9) << turn;
  }
  // The same point one sheet over is a different configuration (θ1 differs by 2π) — or out of limits.
  Vector6d other;
  if (plane.Joints({state.psi + 2.0 * M_PI, state.rho}, &other)) {
    EXPECT_NEAR(other[0] - base[0], 2.0 * M_PI, 1e-9);
  }
}

TEST(TaskPlaneTest, MotionsAreSampledAtTheResolutionAndStopAtObstacles) {
  const TaskPlaneModel free = PassPlane();
  const PolarState a{free.start().psi + 0.5, 1.0}, b{free.start().psi + 0.6, 0.9};
  std::vector<MotionSample> samples;
  ASSERT_TRUE(free.SampleMotion(a, b, &samples));
  for (size_t k = 1; k < samples.size(); ++k) EXPECT_LE((samples[k].point - samples[k - 1].point).norm(), 0.0101);
  TaskPlaneOptions options = free.options();
  Obstacle disc;
  disc.center = free.Point({0.5 * (a.psi + b.psi), 0.5 * (a.rho + b.rho)}).head<2>();
  disc.radius = 0.02;
  const TaskPlaneModel cluttered(free.chain(), options, Scene({disc}));
  EXPECT_FALSE(cluttered.SampleMotion(a, b, &samples));
  EXPECT_FALSE(cluttered.Valid({0.5 * (a.psi + b.psi), 0.5 * (a.rho + b.rho)}));
}

}  // namespace
}  // namespace wsd

namespace wsd {
namespace {

TEST(TaskPlaneTest, ExactUrChainNeedsNoRefinementAPerturbedOneIsRefinedByDls) {
  EXPECT_FALSE(PassPlane().refines());
  // A "calibrated" UR10e: twist and offsets off the ideal structure by 1e-5 (rad, m).
  const Chain ideal = ResolveRobot("ur10e");
  std::vector<Joint> joints = ideal.joints();
  joints[3].link.beta += 1e-5;
  joints[4].link.translation.x() = 1e-5;
  const Chain calibrated("ur10e-calibrated", joints, Eigen::Vector3d::Zero());
  ASSERT_TRUE(UrIk::IsUrFamily(calibrated));
  TaskPlaneOptions options;
  options.start_joints = Ur10eStartJoints();
  options.plane_z = calibrated.Position(options.start_joints).z();
  const TaskPlaneModel plane(calibrated, options, Scene());
  EXPECT_TRUE(plane.refines());
  const Eigen::Matrix3d orientation = calibrated.Pose(options.start_joints).linear();
  for (double turn : {0.3, 1.7, -2.2}) {
    const PolarState state{plane.start().psi + turn, 1.0};
    Vector6d q;
    ASSERT_TRUE(plane.Joints(state, &q));
    EXPECT_LT((calibrated.Position(q) - plane.Point(state)).norm(), 1e-9);
    EXPECT_LT((calibrated.Pose(q).linear() - orientation).cwiseAbs().maxCoeff(), 1e-9);
  }
}

}  // namespace
}  // namespace wsd

// The task-plane model: IK round trips on the plane, the sheet structure of the unwrapped azimuth,
// the IK's first stage against the whole IK, motion sampling with known end joints against IK at
// every sample, and the state box's area against the area element of the metric found from
// Distance by finite differences.
#include "wsd/planning/task_plane.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pass_plane.h"
#include "wsd/core/rng.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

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

// The informed sampler's test before the IK (task_plane_problem.cc) rests on WristJoints giving θ1, θ5 and θ6
// exactly as Joints does, failing only where Joints fails, and on JointsFromWrist then giving what
// Joints gives: checked on random states of and beyond the state box (out of reach, out of
// limits), for the PASS start and a start whose tool axis is tilted off the vertical.
TEST(TaskPlaneTest, WristJointsAreThoseOfJointsBitForBit) {
  Vector6d tilted = Ur10eStartJoints();
  tilted[3] += 0.4;
  tilted[4] -= 0.3;
  const Vector6d pass = Ur10eStartJoints();
  for (const Vector6d& start : {pass, tilted}) {
    const TaskPlaneModel plane = PassPlane(start);
    ASSERT_FALSE(plane.refines());
    Xoshiro256 rng(11);
    int solved = 0, unsolved = 0, wrist_only = 0;
    for (int trial = 0; trial < 4000; ++trial) {
      const PolarState state{plane.psi_min() - 1.0 + (plane.psi_max() - plane.psi_min() + 2.0) * rng.Uniform(),
                             1.3 * plane.rho_max() * rng.Uniform()};
      Vector6d joints, wrist = Vector6d::Constant(NAN);
      UrIk::Wrist stage;
      const bool full = plane.Joints(state, &joints), first = plane.WristJoints(state, &wrist, &stage);
      if (first) {
        Vector6d second;
        ASSERT_EQ(plane.JointsFromWrist(state, stage, &second), full) << state.psi << " " << state.rho;
        if (full) {
          for (int i = 0; i < 6; ++i) EXPECT_EQ(second[i], joints[i]) << i;
        }
      }
      if (full) {
        ++solved;
        ASSERT_TRUE(first) << state.psi << " " << state.rho;
        for (int i : {0, 4, 5}) EXPECT_EQ(wrist[i], joints[i]) << i;
        for (int i : {1, 2, 3}) EXPECT_TRUE(std::isnan(wrist[i])) << "WristJoints wrote joint " << i;
      } else {
        ++unsolved;
        wrist_only += first;
      }
    }
    EXPECT_GT(solved, 1000);
    EXPECT_GT(unsolved, 200);
    EXPECT_GT(wrist_only, 0);  // the elbow stage can fail after the wrist stage succeeded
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

TEST(TaskPlaneTest, MotionWithKnownEndJointsSolvesEverySampleByIk) {
  const TaskPlaneModel plane = PassPlane();
  Xoshiro256 rng(11);
  int sampled = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const PolarState a{plane.start().psi + 3.0 * rng.Uniform(), 0.5 + 0.7 * rng.Uniform()};
    const PolarState b{a.psi + 0.1 * (rng.Uniform() - 0.5), a.rho + 0.1 * (rng.Uniform() - 0.5)};
    Vector6d joints_a, joints_b;
    if (!plane.Valid(a, &joints_a) || !plane.Valid(b, &joints_b)) continue;
    std::vector<MotionSample> samples;
    if (!plane.SampleMotion(a, joints_a, b, joints_b, &samples)) continue;
    ++sampled;
    const int steps = static_cast<int>(samples.size()) - 1;
    for (int k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const PolarState state{a.psi + t * (b.psi - a.psi), a.rho + t * (b.rho - a.rho)};
      Vector6d expected;
      ASSERT_TRUE(plane.Joints(state, &expected));
      EXPECT_LT((samples[k].joints - expected).cwiseAbs().maxCoeff(), 1e-9) << k;
      EXPECT_LT((samples[k].point - plane.Point(state)).norm(), 1e-12) << k;
    }
  }
  EXPECT_GT(sampled, 20);
}

TEST(TaskPlaneTest, AreaIsTheIntegralOfTheMetricAreaElement) {
  const TaskPlaneModel plane = PassPlane();
  // g from squared distances of small steps along ψ, along ρ and along both (polarisation).
  const int cells = 200;
  const double h = 1e-5;
  const double dpsi = (plane.psi_max() - plane.psi_min()) / cells, drho = (plane.rho_max() - plane.rho_min()) / cells;
  double area = 0.0;
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      const PolarState x{plane.psi_min() + (i + 0.5) * dpsi, plane.rho_min() + (j + 0.5) * drho};
      const double g_pp = std::pow(plane.Distance(x, {x.psi + h, x.rho}) / h, 2);
      const double g_rr = std::pow(plane.Distance(x, {x.psi, x.rho + h}) / h, 2);
      const double g_pr = 0.5 * (std::pow(plane.Distance(x, {x.psi + h, x.rho + h}) / h, 2) - g_pp - g_rr);
      area += std::sqrt(g_pp * g_rr - g_pr * g_pr) * dpsi * drho;
    }
  }
  EXPECT_NEAR(plane.Area(), area, 1e-4 * area);
}

}  // namespace
}  // namespace wsd

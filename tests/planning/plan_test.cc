// RRT* on the task plane and in joint space: goals reached in free and cluttered scenes, both ways
// around the base, best cost never increasing. Small iteration counts keep the suite fast.
#include "wsd/planning/plan.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerStatus.h>

#include <memory>

#include "pass_plane.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

// The outcome is OMPL's status enum in its order (planner_run.cc casts one to the other), with OMPL's
// own text (OMPL 1.5 has none for ABORT: "Abort"); kUnsupported comes after it.
TEST(PlanOutcomeTest, NamesAreOmplsStatusTexts) {
  for (int type = 0; type < ompl::base::PlannerStatus::TYPE_COUNT; ++type) {
    if (type == ompl::base::PlannerStatus::ABORT) continue;
    const ompl::base::PlannerStatus status(static_cast<ompl::base::PlannerStatus::StatusType>(type));
    EXPECT_EQ(OutcomeName(static_cast<PlanOutcome>(type)), status.asString()) << type;
  }
  EXPECT_STREQ(OutcomeName(PlanOutcome::kAbort), "Abort");
  EXPECT_EQ(static_cast<int>(PlanOutcome::kUnsupported), ompl::base::PlannerStatus::TYPE_COUNT);
  EXPECT_STREQ(OutcomeName(PlanOutcome::kUnsupported), "unsupported");
  EXPECT_STREQ(StopName(PlanStop::kTime), "time_s");
}

TaskPlaneModel Plane(const std::vector<Obstacle>& obstacles, const Vector6d& start = Ur10eStartJoints()) {
  return PassPlane(start, Scene(obstacles));
}

GoalDisc PassGoal() { return GoalDisc{Eigen::Vector2d(1.28, 0.17), 0.1}; }

void ExpectValidReachingPath(const TaskPlaneModel& plane, const GoalDisc& goal, const PlanResult& result) {
  ASSERT_TRUE(result.reached()) << OutcomeName(result.outcome);
  EXPECT_TRUE(goal.Contains(result.nodes.back().point.head<2>()));
  EXPECT_LT((result.nodes.front().joints - plane.options().start_joints).norm(), 1e-9);
  for (size_t k = 1; k < result.dense.size(); ++k) {
    EXPECT_FALSE(plane.scene().PointInCollision(result.dense[k].point.head<2>()));
    EXPECT_LE((result.dense[k].joints - result.dense[k - 1].joints).cwiseAbs().maxCoeff(),
              plane.options().max_joint_step + 1e-12);
    EXPECT_LE((result.dense[k].point - result.dense[k - 1].point).norm(), plane.options().resolution + 1e-12);
  }
}

void ExpectNonIncreasingCost(const PlanResult& result) {
  double previous = INFINITY;
  for (const CostRecord& record : result.costs) {
    if (std::isnan(record.cost)) continue;
    EXPECT_LE(record.cost, previous + 1e-12) << "iteration " << record.iteration;
    previous = record.cost;
  }
  EXPECT_TRUE(std::isfinite(previous));
}

TEST(RrtStarTest, TaskPlaneReachesTheGoalWithoutObstaclesAndCostNeverIncreases) {
  const TaskPlaneModel plane = Plane({});
  PlanOptions options;
  options.iterations = 1500;
  const ObjectiveSpec j1;
  const PlanResult result = PlanOnTaskPlane(plane, PassGoal(), j1, ObjectiveSpec(), nullptr, options, 1);
  ExpectValidReachingPath(plane, PassGoal(), result);
  ExpectNonIncreasingCost(result);
  EXPECT_EQ(result.iterations, 1500);
  EXPECT_EQ(result.costs.size(), 15u);
  // The planner's J1 is the joint distance along its own dense path, and — independently, by the
  // triangle inequality — at least the straight joint-space distance from start to end.
  EXPECT_NEAR(result.cost, JointDistance(result.dense), 1e-9 * result.cost);
  EXPECT_GE(result.cost, (result.dense.back().joints - result.dense.front().joints).norm() - 1e-12);
}

// Recording reads the tree between batches of iterations; the planner must not depend on when.
TEST(RrtStarTest, RecordingDoesNotChangeThePlan) {
  const TaskPlaneModel plane = Plane({});
  PlanOptions options;
  options.iterations = 800;
  options.record_every = 800;
  const PlanResult once = PlanOnTaskPlane(plane, PassGoal(), ObjectiveSpec(), ObjectiveSpec(), nullptr, options, 3);
  options.record_every = 7;
  const PlanResult often = PlanOnTaskPlane(plane, PassGoal(), ObjectiveSpec(), ObjectiveSpec(), nullptr, options, 3);
  ASSERT_TRUE(once.reached());
  EXPECT_EQ(once.cost, often.cost);
  EXPECT_EQ(once.tree.size(), often.tree.size());
  EXPECT_EQ(often.costs.size(), 115u);
}

TEST(RrtStarTest, TaskPlaneReachesTheGoalInTheClutteredPassScene) {
  const TaskPlaneModel plane = Plane({Obstacle::Disc(0, 0, 0.3), Obstacle::Box(0, -0.95, 0.6, 0.5),
                                      Obstacle::Box(0, 1.05, 0.5, 0.4), Obstacle::Box(-0.75, 0.75, 0.35, 0.35)});
  auto field = std::make_shared<FunctionField>([](const Eigen::Vector3d& x) { return -x.head<2>().squaredNorm(); });
  const NormalisedField density(field, 0.0);
  const ObjectiveSpec j2 = DensityObjective(0.3, J2Form::kNode, 0.1);
  PlanOptions options;
  options.iterations = 2000;
  const PlanResult result = PlanOnTaskPlane(plane, PassGoal(), j2, j2, &density, options, 2);
  ExpectValidReachingPath(plane, PassGoal(), result);
  ExpectNonIncreasingCost(result);
  // The planner's cost of its path (motion costs kept from sampling, rewired motions charged in the
  // reverse direction) against the path's motions sampled afresh, each the way the path runs.
  EXPECT_NEAR(result.costs.back().cost, result.cost, 1e-9 * result.cost);
}

TEST(RrtStarTest, GoalIsReachableGoingAroundTheBaseBothWays) {
  // θ6 = 45° leaves room for ±180° about the base; a wall on one side forces the other.
  Vector6d start = Ur10eStartJoints();
  start[5] -= M_PI;
  PlanOptions options;
  options.iterations = 2000;
  const Obstacle column = Obstacle::Disc(0, 0, 0.3);
  for (double side : {1.0, -1.0}) {
    const TaskPlaneModel plane = Plane({column, Obstacle::Box(0.0, side * 0.8, 0.2, 1.2)}, start);
    const PlanResult result = PlanOnTaskPlane(plane, PassGoal(), ObjectiveSpec(), ObjectiveSpec(), nullptr, options, 3);
    ExpectValidReachingPath(plane, PassGoal(), result);
    // Blocking +y forces the way through −y: the azimuth increases (θ1 up), and vice versa.
    const double turn = result.nodes.back().joints[0] - start[0];
    if (side > 0) {
      EXPECT_GT(turn, 2.5) << "around through -y";
    } else {
      EXPECT_LT(turn, -2.5) << "around through +y";
    }
    for (const MotionSample& sample : result.dense) EXPECT_LT(side * sample.point.y(), 0.3);
  }
}

TEST(RrtStarTest, JointSpaceReachesTheGoalInFreeAndClutteredScenes) {
  const Chain chain = ResolveRobot("planar-3");
  Eigen::VectorXd start(3);
  start << M_PI / 2, 0.3, 0.3;  // tip on the −x side
  const GoalDisc goal{Eigen::Vector2d(0.7, 0.2), 0.1};
  PlanOptions options;
  options.iterations = 1500;
  options.range = 0.3;
  for (const bool cluttered : {false, true}) {
    Scene scene;
    if (cluttered) scene = Scene({Obstacle::Box(0.0, 0.6, 0.2, 0.5), Obstacle::Disc(0.5, -0.5, 0.15)});
    ASSERT_FALSE(scene.ChainInCollision(chain, start));
    const PlanResult result =
        PlanInJointSpace({chain, scene, start, goal, 0.01}, ObjectiveSpec(), ObjectiveSpec(), nullptr, options, 4);
    ASSERT_TRUE(result.reached()) << OutcomeName(result.outcome) << (cluttered ? " cluttered" : " free");
    EXPECT_TRUE(goal.Contains(chain.Position(result.nodes.back().joints).head<2>()));
    for (const MotionSample& sample : result.dense) EXPECT_FALSE(scene.ChainInCollision(chain, sample.joints));
    ExpectNonIncreasingCost(result);
    EXPECT_NEAR(result.cost, JointDistance(result.nodes), 1e-9);  // linear motions: J1 = Σ‖Δθ‖ exactly
  }
}

}  // namespace
}  // namespace wsd

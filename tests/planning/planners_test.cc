// Every planner of planners.h on the task plane (free and cluttered) and in joint space: it reaches
// the goal, its anytime curve never increases and ends at the cost of the path it returns, and the
// path is re-checked independently of the planner's validator — forward kinematics of its joints
// (on the plane, tool orientation kept, within the joint limits), the obstacles' own geometry, the
// J1 cost summed afresh. A planner that cannot serve the space or the cost says so. Budgets are
// small: iterations, or the planner's own stop (first solution, one batch), with a time cap only as
// a guard.
#include "wsd/planning/planners.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../address_sanitizer.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/planning/plan.h"

namespace wsd {
namespace {

// Inside an obstacle, from the shapes' definitions (not Scene::PointInCollision).
bool Inside(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& p) {
  for (const Obstacle& o : obstacles) {
    if (o.type == Obstacle::Type::kDisc && (p - o.center).squaredNorm() <= o.radius * o.radius) return true;
    if (o.type == Obstacle::Type::kBox && std::abs(p.x() - o.center.x()) <= o.size.x() / 2 &&
        std::abs(p.y() - o.center.y()) <= o.size.y() / 2)
      return true;
  }
  return false;
}

std::vector<Obstacle> PassObstacles() {
  return {Obstacle::Disc(0, 0, 0.3), Obstacle::Box(0, -0.95, 0.6, 0.5), Obstacle::Box(0, 1.05, 0.5, 0.4),
          Obstacle::Box(-0.75, 0.75, 0.35, 0.35)};
}

// A budget each planner ends quickly and deterministically where it can: iterations, or its own
// stop. The time cap is a guard, 30 s here and kSanitizerTimeScale times more in the instrumented
// sanitizer build, where one plan takes seconds to a minute of CPU. PRM*'s only budget is time:
// enough for its roadmap to reach the goal, scaled alike.
constexpr double kGuardSeconds = 30.0 * kSanitizerTimeScale;
constexpr double kPrmStarSeconds = 1.0 * kSanitizerTimeScale;

PlanOptions Budget(const std::string& planner, bool joint_space) {
  PlanOptions options;
  options.planner = CheckedPlanner(planner, {});
  options.iterations = 1500;
  options.record_every = 250;
  options.time_s = kGuardSeconds;  // the planners below stop by themselves first
  if (joint_space) options.range = 0.3;
  if (planner == "bit-star" || planner == "abit-star") {
    options.planner =
        CheckedPlanner(planner, {{"stop_on_each_solution_improvement", "1"}, {"samples_per_batch", "100"}});
  } else if (planner == "fmt-star") {
    options.planner = CheckedPlanner(planner, {{"num_samples", "50"}});
  } else if (planner == "prm-star") {
    options.time_s = kPrmStarSeconds;  // time is its only budget (the roadmap grows in a second thread)
  } else if (planner == "ait-star" || planner == "lazy-prm-star") {
    options.iterations = 300;
  }
  return options;
}

void ExpectAnytimeCurveConsistent(const PlanResult& result) {
  ASSERT_FALSE(result.anytime.empty());
  for (size_t k = 1; k < result.anytime.size(); ++k) {
    EXPECT_LE(result.anytime[k].cost, result.anytime[k - 1].cost) << "point " << k;
    EXPECT_GE(result.anytime[k].seconds, result.anytime[k - 1].seconds);
  }
  EXPECT_NEAR(result.anytime.back().cost, result.cost, 1e-9 * result.cost);
  EXPECT_DOUBLE_EQ(result.first_solution_s, result.anytime.front().seconds);
  double previous = INFINITY;
  for (const CostRecord& record : result.costs) {
    if (std::isnan(record.cost)) continue;
    EXPECT_LE(record.cost, previous);
    previous = record.cost;
  }
}

class PlannerTest : public ::testing::TestWithParam<std::string> {};

TEST_P(PlannerTest, TaskPlanePathsReachTheGoalAndPassAnIndependentCheck) {
  const Chain chain = ResolveRobot("ur10e");
  TaskPlaneOptions plane_options;
  plane_options.start_joints = Ur10eStartJoints();
  plane_options.plane_z = chain.Position(plane_options.start_joints).z();
  const Eigen::Matrix3d tool = chain.Pose(plane_options.start_joints).linear();
  const GoalDisc goal{Eigen::Vector2d(1.28, 0.17), 0.1};
  for (const bool cluttered : {false, true}) {
    const std::vector<Obstacle> obstacles = cluttered ? PassObstacles() : std::vector<Obstacle>{};
    const TaskPlaneModel plane(chain, plane_options, Scene(obstacles));
    const PlanResult result =
        PlanOnTaskPlane(plane, goal, ObjectiveSpec(), ObjectiveSpec(), nullptr, Budget(GetParam(), false), 5);
    SCOPED_TRACE(cluttered ? "cluttered" : "free");
    ASSERT_NE(result.outcome, PlanOutcome::kUnsupported) << result.message;
    ASSERT_TRUE(result.reached()) << OutcomeName(result.outcome);
    ExpectAnytimeCurveConsistent(result);
    EXPECT_LT((result.dense.front().joints - plane_options.start_joints).norm(), 1e-9);
    EXPECT_TRUE(goal.Contains(chain.Position(result.dense.back().joints).head<2>()));
    double j1 = 0.0;
    for (size_t k = 0; k < result.dense.size(); ++k) {
      const Eigen::VectorXd& q = result.dense[k].joints;
      const Eigen::Isometry3d pose = chain.Pose(q);
      ASSERT_LE(q.cwiseAbs().maxCoeff(), 2 * M_PI + 1e-12) << "sample " << k;  // UR joint limits ±360°
      EXPECT_NEAR(pose.translation().z(), plane_options.plane_z, 1e-6);
      EXPECT_LT((pose.linear() - tool).norm(), 1e-6);
      EXPECT_FALSE(Inside(obstacles, pose.translation().head<2>())) << "sample " << k;
      if (k == 0) continue;
      // Samples close enough that the checks between them mean the motion is free.
      EXPECT_LE((pose.translation() - chain.Position(result.dense[k - 1].joints)).norm(), 0.0101);
      EXPECT_LE((q - result.dense[k - 1].joints).cwiseAbs().maxCoeff(), plane_options.max_joint_step + 1e-9);
      j1 += (q - result.dense[k - 1].joints).norm();
    }
    EXPECT_NEAR(result.cost, j1, 1e-9 * j1);
  }
}

TEST_P(PlannerTest, JointSpacePathsReachTheGoalOrTheRunIsUnsupported) {
  const Chain chain = ResolveRobot("planar-3");
  Eigen::VectorXd start(3);
  start << M_PI / 2, 0.3, 0.3;
  const GoalDisc goal{Eigen::Vector2d(0.7, 0.2), 0.1};
  const std::vector<Obstacle> obstacles = {Obstacle::Box(0.0, 0.6, 0.2, 0.5), Obstacle::Disc(0.5, -0.5, 0.15)};
  const PlanResult result = PlanInJointSpace({chain, Scene(obstacles), start, goal, 0.01}, ObjectiveSpec(),
                                             ObjectiveSpec(), nullptr, Budget(GetParam(), true), 6);
  std::string why;
  if (!PlannerServes(CheckedPlanner(GetParam(), {}), true, false, &why)) {
    EXPECT_EQ(result.outcome, PlanOutcome::kUnsupported);
    EXPECT_EQ(result.message, why);
    EXPECT_NE(why.find("sample"), std::string::npos) << why;
    return;
  }
  ASSERT_TRUE(result.reached()) << OutcomeName(result.outcome) << ", stopped by " << StopName(result.stopped_by)
                                << " after " << result.iterations;
  ExpectAnytimeCurveConsistent(result);
  EXPECT_TRUE(goal.Contains(chain.Position(result.dense.back().joints).head<2>()))
      << (chain.Position(result.dense.back().joints).head<2>() - goal.center).norm() << " from the centre; "
      << (chain.Position(result.nodes.back().joints).head<2>() - goal.center).norm() << " (last node), "
      << (chain.Position(result.nodes.front().joints).head<2>() - goal.center).norm() << " (first node) "
      << result.nodes.size() << " nodes " << result.dense.size() << " samples";
  for (size_t k = 0; k < result.dense.size(); ++k) {
    const Eigen::VectorXd& q = result.dense[k].joints;
    for (int i = 0; i < chain.dof(); ++i) {
      EXPECT_GE(q[i], chain.joint(i).lower - 1e-12);
      EXPECT_LE(q[i], chain.joint(i).upper + 1e-12);
    }
    // Every link of the planar chain (three links of 1/3 m along each frame's y axis) clear of the
    // shapes, sampled along each link; the tip agrees with the chain's forward kinematics.
    Eigen::Vector2d joint = Eigen::Vector2d::Zero();
    double angle = 0.0;
    for (int i = 0; i < 3; ++i) {
      angle += q[i];
      const Eigen::Vector2d next = joint + Eigen::Vector2d(-std::sin(angle), std::cos(angle)) / 3.0;
      for (int s = 0; s <= 20; ++s) EXPECT_FALSE(Inside(obstacles, joint + (next - joint) * (s / 20.0)));
      joint = next;
    }
    EXPECT_LT((joint - chain.Position(q).head<2>()).norm(), 1e-12);
    if (k > 0) {
      EXPECT_LE((q - result.dense[k - 1].joints).cwiseAbs().maxCoeff(), 0.01 + 1e-12);
    }
  }
}

// Two runs whose budget was iterations or the planner's own stop, never the time guard (which would
// make the comparison depend on the machine's speed), give the same path.
void ExpectSamePath(const PlanResult& first, const PlanResult& second) {
  for (const PlanResult* run : {&first, &second})
    ASSERT_NE(run->stopped_by, PlanStop::kTime)
        << "the time guard stopped a run after " << run->iterations << " iterations: raise kGuardSeconds";
  EXPECT_EQ(first.outcome, second.outcome);
  EXPECT_EQ(first.iterations, second.iterations);
  ASSERT_EQ(first.nodes.size(), second.nodes.size());
  for (size_t k = 0; k < first.nodes.size(); ++k) EXPECT_EQ(first.nodes[k].joints, second.nodes[k].joints) << k;
  EXPECT_EQ(first.tree.size(), second.tree.size());
  if (std::isfinite(first.cost)) {
    EXPECT_EQ(first.cost, second.cost);
  }
}

// Same problem, same seed: the same path, node for node, on the task plane and in joint space, for
// every planner whose budget is not wall-clock time. An OMPL generator that wsd does not seed would
// make two runs differ.
TEST_P(PlannerTest, TheSameSeedGivesTheSamePath) {
  if (GetParam() == "prm-star") GTEST_SKIP() << "its budget is time: the roadmap grows in a second thread";
  const Chain ur10e = ResolveRobot("ur10e");
  TaskPlaneOptions plane_options;
  plane_options.start_joints = Ur10eStartJoints();
  plane_options.plane_z = ur10e.Position(plane_options.start_joints).z();
  const TaskPlaneModel plane(ur10e, plane_options, Scene(PassObstacles()));
  const auto plan_on_plane = [&] {
    return PlanOnTaskPlane(plane, GoalDisc{Eigen::Vector2d(1.28, 0.17), 0.1}, ObjectiveSpec(), ObjectiveSpec(), nullptr,
                           Budget(GetParam(), false), 5);
  };
  {
    SCOPED_TRACE("task plane");
    ExpectSamePath(plan_on_plane(), plan_on_plane());
  }
  Eigen::VectorXd start(3);
  start << M_PI / 2, 0.3, 0.3;
  const JointSpaceProblem problem{ResolveRobot("planar-3"),
                                  Scene({Obstacle::Box(0.0, 0.6, 0.2, 0.5), Obstacle::Disc(0.5, -0.5, 0.15)}),
                                  start,
                                  {Eigen::Vector2d(0.7, 0.2), 0.1},
                                  0.01};
  const auto plan_in_joints = [&] {
    return PlanInJointSpace(problem, ObjectiveSpec(), ObjectiveSpec(), nullptr, Budget(GetParam(), true), 6);
  };
  SCOPED_TRACE("joint space");
  ExpectSamePath(plan_in_joints(), plan_in_joints());
}

INSTANTIATE_TEST_SUITE_P(EveryPlanner, PlannerTest, ::testing::ValuesIn(Planners().Names()), [](const auto& info) {
  std::string name = info.param;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
});

TEST(PlannerServesTest, RoadmapsRefuseTheDirectedNodeForm) {
  std::string why;
  for (const std::string planner : {"prm-star", "lazy-prm-star", "fmt-star"}) {
    EXPECT_FALSE(PlannerServes(CheckedPlanner(planner, {}), false, true, &why)) << planner;
    EXPECT_TRUE(PlannerServes(CheckedPlanner(planner, {}), true, true, &why)) << planner;
  }
  for (const std::string planner : {"rrt-star", "informed-rrt-star", "rrt-sharp", "lbt-rrt"})
    EXPECT_TRUE(PlannerServes(CheckedPlanner(planner, {}), false, false, &why)) << planner;
}

TEST(PlannerServesTest, TheJ2NodeFormRunIsUnsupportedForPrmStar) {
  const Chain chain = ResolveRobot("ur10e");
  TaskPlaneOptions plane_options;
  plane_options.start_joints = Ur10eStartJoints();
  plane_options.plane_z = chain.Position(plane_options.start_joints).z();
  const TaskPlaneModel plane(chain, plane_options, Scene());
  auto field = std::make_shared<FunctionField>([](const Eigen::Vector3d&) { return 0.0; });
  const NormalisedField density(field, 0.0);
  const ObjectiveSpec j2 = DensityObjective(0.3, J2Form::kNode, 0.1);
  const PlanResult result = PlanOnTaskPlane(plane, GoalDisc{Eigen::Vector2d(1.28, 0.17), 0.1}, j2, j2, &density,
                                            Budget("prm-star", false), 1);
  EXPECT_EQ(result.outcome, PlanOutcome::kUnsupported);
  EXPECT_EQ(std::string(OutcomeName(result.outcome)), "unsupported");
  EXPECT_TRUE(result.anytime.empty());
}

TEST(PlannerFromConfigTest, UnknownPlannerOrParameterNamesTheValidOnes) {
  try {
    CheckedPlanner("rrt-starr", {}, OptionOrigin{"plan.yaml", "planner.name", "planner.params."});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("bit-star"), std::string::npos) << error.what();
  }
  try {
    CheckedPlanner("bit-star", {{"samples_per_batchh", "10"}},
                   OptionOrigin{"plan.yaml", "planner.name", "planner.params."});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("samples_per_batch,"), std::string::npos) << error.what();
  }
  EXPECT_THROW(CheckedPlanner("rrt-star", {{"range", "fast"}}, OptionOrigin{"plan.yaml", "planner.name", "p."}),
               InputError);
  EXPECT_EQ(CheckedPlanner("bit-star", {{"samples_per_batch", "10"}}, OptionOrigin{}).params.size(), 1u);
}

}  // namespace
}  // namespace wsd

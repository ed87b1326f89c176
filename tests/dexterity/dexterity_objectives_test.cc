// The jm and jr objectives on the PASS task plane (dexterity/measure_fields.h PlaneMeasure,
// planning/objectives.h): the normalised measures against independent evaluations (Yoshikawa's w of
// the path's own joints, R counted by UrDexterity at grid points), and the planner invariants of the
// j2 tests — the path is valid and reaches the goal, the recorded cost never increases, the planner's
// cost is the objective summed afresh over its path, and J2 is still recorded from the density.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../address_sanitizer.h"
#include "wsd/core/rng.h"
#include "wsd/dexterity/measure_fields.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/planning/plan.h"
#include "wsd/planning/planners.h"

namespace wsd {
namespace {

// A field objective weighing its own field (jm, jr): what their registry entries make, with the
// measure attached as a plan attaches it.
ObjectiveSpec OwnFieldObjective(const std::string& name, double gamma, J2Form form,
                                std::shared_ptr<const NormalisedField> measure) {
  ObjectiveSpec spec = DensityObjective(gamma, form, 0.1);
  spec.name = spec.objective = name;
  spec.weighs_density = false;
  spec.measure = std::move(measure);
  return spec;
}

TaskPlaneModel PassPlane() {
  const Chain chain = ResolveRobot("ur10e");
  TaskPlaneOptions options;
  options.start_joints = Ur10eStartJoints();
  options.plane_z = chain.Position(options.start_joints).z();
  return TaskPlaneModel(chain, options,
                        Scene({Obstacle::Disc(0, 0, 0.3), Obstacle::Box(0, -0.95, 0.6, 0.5),
                               Obstacle::Box(0, 1.05, 0.5, 0.4), Obstacle::Box(-0.75, 0.75, 0.35, 0.35)}));
}

GoalDisc PassGoal() { return GoalDisc{Eigen::Vector2d(1.28, 0.17), 0.1}; }

// m̃ of jm at a valid state is w(θ) / max w of the state's own joints, and never above 1.
TEST(DexterityObjectivesTest, ManipulabilityMeasureIsTheNormalisedManipulabilityOfThePlanesJoints) {
  const TaskPlaneModel plane = PassPlane();
  const PlaneMeasure measure = ManipulabilityMeasure(plane);
  Xoshiro256 rng(4);
  int checked = 0;
  double largest = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    const PolarState state{plane.psi_min() + (plane.psi_max() - plane.psi_min()) * rng.Uniform(),
                           plane.rho_min() + (plane.rho_max() - plane.rho_min()) * rng.Uniform()};
    Vector6d joints;
    if (!plane.Joints(state, &joints)) continue;
    ++checked;
    const double w = Manipulability(plane.chain().Jacobian(joints));
    largest = std::max(largest, w);
    const double expected = std::max(w, kMeasureFloor * measure.max) / measure.max;
    EXPECT_NEAR(std::exp(measure.field->LogNormalised(plane.Point(state))), std::min(1.0, expected), 1e-9);
  }
  EXPECT_GT(checked, 200);
  // The maximum search finds at least the best of the random states, and not much more.
  EXPECT_GE(measure.max, largest - 1e-12);
  EXPECT_LT(measure.max, 1.2 * largest);
}

// m̃ of jr at a grid point is the count of reached orientations there, over the grid's largest.
TEST(DexterityObjectivesTest, ReachabilityMeasureCountsReachedOrientationsAtGridPoints) {
  const TaskPlaneModel plane = PassPlane();
  PlaneFieldOptions options;
  options.orientations = 24;
  options.step = 0.1;
  const PlaneMeasure measure = ReachabilityMeasure(plane, options);
  EXPECT_GT(measure.check_points, 20);
  EXPECT_LE(measure.mean_error, measure.max_error);
  const UrDexterity dexterity(plane.chain(), JointLimits(6, {-2.0 * M_PI, 2.0 * M_PI}));
  const std::vector<Eigen::Matrix3d> rotations = SuperFibonacciRotations(24);
  Xoshiro256 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    // A grid node: multiples of the step from the grid's corner, which lies at −step·⌈ρ_max/step⌉.
    const double half = 0.1 * std::ceil(plane.rho_max() / 0.1);
    const Eigen::Vector3d point(-half + 0.1 * std::floor(rng.Uniform() * 2.0 * half / 0.1),
                                -half + 0.1 * std::floor(rng.Uniform() * 2.0 * half / 0.1), plane.options().plane_z);
    int reached = 0;
    for (const Eigen::Matrix3d& rotation : rotations) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = rotation;
      pose.translation() = point;
      reached += dexterity.Reachable(pose) ? 1 : 0;
    }
    const double expected = std::max(reached / 24.0, 0.5 / 24.0) / measure.max;
    EXPECT_NEAR(std::exp(measure.field->LogNormalised(point)), expected, 1e-9) << point.transpose();
  }
}

// The node form charged afresh along a path: γ‖Δθ‖ over the dense samples plus (1 − γ)(−log m̃) at
// every node after the start.
double NodeFormCost(const PlanResult& result, double gamma, const std::function<double(const MotionSample&)>& log_m) {
  double cost = gamma * JointDistance(result.dense);
  for (size_t k = 1; k < result.nodes.size(); ++k) cost -= (1.0 - gamma) * log_m(result.nodes[k]);
  return cost;
}

TEST(DexterityObjectivesTest, PlannersOnJmAndJrKeepTheJ2Invariants) {
  const TaskPlaneModel plane = PassPlane();
  auto density_field =
      std::make_shared<FunctionField>([](const Eigen::Vector3d& x) { return -x.head<2>().squaredNorm(); });
  const NormalisedField density(density_field, 0.0);
  const ObjectiveSpec j2 = DensityObjective(0.3, J2Form::kNode, 0.1);
  PlaneFieldOptions options;
  options.orientations = 24;
  options.step = 0.1;
  const PlaneMeasure jm = ManipulabilityMeasure(plane);
  const PlaneMeasure jr = ReachabilityMeasure(plane, options);
  PlanOptions budget;
  budget.iterations = 1500;
  for (const std::string kind : {"jm", "jr"}) {
    for (const J2Form form : {J2Form::kNode, J2Form::kIntegral}) {
      ObjectiveSpec spec = OwnFieldObjective(kind, 0.3, form, (kind == "jm" ? jm : jr).field);
      SCOPED_TRACE(kind + (form == J2Form::kNode ? " node" : " integral"));
      const PlanResult result = PlanOnTaskPlane(plane, PassGoal(), spec, j2, &density, budget, 2);
      ASSERT_TRUE(result.reached()) << OutcomeName(result.outcome);
      EXPECT_TRUE(PassGoal().Contains(result.nodes.back().point.head<2>()));
      EXPECT_LT((result.nodes.front().joints - plane.options().start_joints).norm(), 1e-9);
      for (const MotionSample& sample : result.dense)
        EXPECT_FALSE(plane.scene().PointInCollision(sample.point.head<2>()));
      double previous = INFINITY;
      for (const CostRecord& record : result.costs) {
        if (std::isnan(record.cost)) continue;
        EXPECT_LE(record.cost, previous + 1e-12);
        previous = record.cost;
      }
      EXPECT_NEAR(result.costs.back().cost, result.cost, 1e-9 * result.cost);
      EXPECT_GE(result.cost, 0.3 * JointDistance(result.dense) - 1e-12);
      // J2 comes from the density, not from the planner's measure: −log p̃ = ‖(x, y)‖².
      const double j2_expected =
          NodeFormCost(result, 0.3, [](const MotionSample& s) { return -s.point.head<2>().squaredNorm(); });
      EXPECT_NEAR(result.costs.back().j2, j2_expected, 1e-9 * j2_expected);
      if (kind == "jm" && form == J2Form::kNode) {
        // The objective from the nodes' own joints: w = √det(JJᵀ), normalised and floored.
        const double expected = NodeFormCost(result, 0.3, [&](const MotionSample& s) {
          const double w = Manipulability(plane.chain().Jacobian(s.joints));
          return std::min(0.0, std::log(std::max(w, kMeasureFloor * jm.max) / jm.max));
        });
        EXPECT_NEAR(result.cost, expected, 1e-8 * expected);
      }
    }
  }
}

// Every planner of the registry on jr's integral form (the form every planner serves; jr's grid field
// keeps FMT*, whose neighbour distances are motion costs, fast): it reaches the goal, and its cost is
// γ·J1 plus (1 − γ)/ℓ times the trapezoid rule of −log m̃ over its dense path — summed here from the
// field's values (GridField's interpolation is checked above and in measure_fields_test.cc). No
// density is passed: the cost can only come from the spec's measure.
class DexterityPlannerTest : public ::testing::TestWithParam<std::string> {};

TEST_P(DexterityPlannerTest, EveryPlannerServesJrAndItsCostIsTheObjectiveOfItsPath) {
  const TaskPlaneModel plane = PassPlane();
  PlaneFieldOptions options;
  options.orientations = 24;
  options.step = 0.1;
  const PlaneMeasure jr = ReachabilityMeasure(plane, options);
  const ObjectiveSpec spec = OwnFieldObjective("jr", 0.5, J2Form::kIntegral, jr.field);
  PlanOptions budget;
  budget.planner = CheckedPlanner(GetParam(), {});
  budget.iterations = 1500;
  // A guard, scaled for the sanitizer build: the planners stop by their own budgets first.
  budget.time_s = 30.0 * kSanitizerTimeScale;
  if (GetParam() == "bit-star" || GetParam() == "abit-star") {
    budget.planner =
        CheckedPlanner(GetParam(), {{"stop_on_each_solution_improvement", "1"}, {"samples_per_batch", "100"}});
  } else if (GetParam() == "fmt-star") {
    budget.planner = CheckedPlanner(GetParam(), {{"num_samples", "50"}});
  } else if (GetParam() == "prm-star") {
    budget.time_s = 1.0 * kSanitizerTimeScale;  // time is its only budget
  } else if (GetParam() == "ait-star" || GetParam() == "lazy-prm-star") {
    budget.iterations = 300;
  }
  ObjectiveSpec j1;
  const PlanResult result = PlanOnTaskPlane(plane, PassGoal(), spec, j1, nullptr, budget, 5);
  ASSERT_NE(result.outcome, PlanOutcome::kUnsupported) << result.message;
  ASSERT_TRUE(result.reached()) << OutcomeName(result.outcome);
  auto minus_log_m = [&](const MotionSample& s) { return -jr.field->LogNormalised(s.point); };
  double integral = 0.0;
  for (size_t k = 1; k < result.dense.size(); ++k) {
    integral += 0.5 * (minus_log_m(result.dense[k - 1]) + minus_log_m(result.dense[k])) *
                (result.dense[k].point - result.dense[k - 1].point).norm();
  }
  const double expected = 0.5 * JointDistance(result.dense) + 0.5 * integral / 0.1;
  EXPECT_NEAR(result.cost, expected, 1e-8 * expected);
  EXPECT_GT(integral, 0.0);
}

INSTANTIATE_TEST_SUITE_P(EveryPlanner, DexterityPlannerTest, ::testing::ValuesIn(Planners().Names()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace wsd

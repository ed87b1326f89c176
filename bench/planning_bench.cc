// Planning costs: per-state task-plane IK, one 0.1 m motion check, one density point,
// and the whole PASS RRT* (5000, 10000 and 40000 iterations) under J1 and J2 — the J2 overhead
// over J1 and the growth of the time per iteration with the tree.
#include <benchmark/benchmark.h>

#include <memory>

#include "wsd/density/density_method.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/planning/plan.h"

namespace wsd {
namespace {

// The PASS task with the assumed scene of experiments/pass_ur10e.
const TaskPlaneModel& PassPlane() {
  static const TaskPlaneModel plane = [] {
    TaskPlaneOptions options;
    options.plane_z = 0.4452;
    options.start_joints = Ur10eStartJoints();
    return TaskPlaneModel(ResolveRobot("ur10e"), options,
                          Scene({Obstacle::Disc(0, 0, 0.3), Obstacle::Box(0, -0.95, 0.6, 0.5),
                                 Obstacle::Box(0, 1.05, 0.5, 0.4), Obstacle::Box(-0.75, 0.75, 0.35, 0.35)}));
  }();
  return plane;
}

const NormalisedField& PassDensity() {
  static const Chain ur10e = ResolveRobot("ur10e");
  static const auto field =
      std::make_shared<WorkspaceDensityField>(CreateDensityMethod(ur10e)->Estimate(ur10e, nullptr).density);
  static const NormalisedField density(field, field->LogValue(Eigen::Vector3d(0.0, 0.0, 0.4452)));
  return density;
}

void BM_TaskPlaneIk(benchmark::State& state) {
  const TaskPlaneModel& plane = PassPlane();
  Vector6d joints;
  double psi = plane.start().psi;
  for (auto _ : state) {
    psi += 1e-4;
    benchmark::DoNotOptimize(plane.Joints({psi, 1.0}, &joints));
  }
}
BENCHMARK(BM_TaskPlaneIk);

void BM_MotionCheck10cm(benchmark::State& state) {
  const TaskPlaneModel& plane = PassPlane();
  std::vector<MotionSample> samples;
  const PolarState a{plane.start().psi + 1.0, 1.0}, b{plane.start().psi + 1.1, 1.0};
  for (auto _ : state) benchmark::DoNotOptimize(plane.SampleMotion(a, b, &samples));
}
BENCHMARK(BM_MotionCheck10cm);

void BM_DensityPoint(benchmark::State& state) {
  const NormalisedField& density = PassDensity();
  Eigen::Vector3d point(0.6, -0.2, 0.4452);
  for (auto _ : state) {
    point.x() += 1e-7;
    benchmark::DoNotOptimize(density.LogNormalised(point));
  }
}
BENCHMARK(BM_DensityPoint);

// Arg 0: J1, arg 1: J2 (γ = 0.3, node form); arg 2: RRT* iterations. One full plan (seed 1) per
// repetition; counters: the planner's best cost and whether the goal was reached. The ratio of the
// 40000- and 10000-iteration times shows how the cost per iteration grows with the tree.
void BM_PassRrtStar(benchmark::State& state) {
  const ObjectiveSpec record = DensityObjective(0.3, J2Form::kNode, 0.1);
  const ObjectiveSpec objective = state.range(0) == 1 ? record : ObjectiveSpec();
  PlanOptions options;
  options.iterations = state.range(1);
  options.record_every = options.iterations;
  options.time_s = 1e9;
  const GoalDisc goal{Eigen::Vector2d(1.28, 0.17), 0.1};
  // Built before the timed loop, so that the first case measured does not include the density fit.
  const TaskPlaneModel& plane = PassPlane();
  const NormalisedField& density = PassDensity();
  for (auto _ : state) {
    const PlanResult result = PlanOnTaskPlane(plane, goal, objective, record, &density, options, 1);
    state.counters["reached"] = result.reached();
    state.counters["cost"] = result.cost;
  }
}
BENCHMARK(BM_PassRrtStar)->ArgsProduct({{0, 1}, {5000, 10000, 40000}})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace wsd

BENCHMARK_MAIN();

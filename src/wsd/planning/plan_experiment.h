// The `plan` experiment (docs/mathematics.md, "Planning" and "The UR10e / PASS experiment"): every planner of the config on every seed,
// on the task plane (UR family) or in joint space (any chain), with the path measures of
// path_metrics.h, the joint spline and the virtual-leader simulation of each path.
//
//   kind: plan
//   robot: ur10e                                   # preset or robot file
//   density: {method: agm-hom, order: 4, depth: 2, fitter: ceres, beta: 0.5}
//            # any method of gmm/workspace_density.h (agm-hom, gaussian, batch, em, with its options),
//            # or {method: mixture-file, file: m.json} (a 3-D mixture JSON), or {method: uniform}
//   task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [...], goal: {center: [x, y], radius: r},
//          joint_limits_deg: 360, resolution: 0.01, max_joint_step_deg: 11.5}
//         # or {space: joint, start_joints_deg: [...], goal: {...}, resolution_deg: 0.5, resample_spacing: 0.05}
//   scene: {obstacles: [...]}                      # scene.h
//   planners: [{name: j1, cost: j1}, {name: j2, cost: j2, gamma: 0.3, form: node}]
//   rrtstar: {iterations: 5000, range: 0.1, goal_bias: 0.05, record_every: 100}
//   seeds: [1, 2, 3]
//   trajectory: {simulate: true, rate_hz: 500, lag_s: 0.02, max_time_s: 300, log_every: 10}
//
// The whole config is validated before the first run (PlanExperiment::FromConfig): a start in
// collision or out of limits, a start off the plane, a goal disc with no reachable point, γ outside
// [0, 1], an unknown cost, form, obstacle type, density method or key is an InputError naming the
// file, key and value. A goal not reached within the iteration budget is a status in summary.json.
//
// Outputs in out_dir: summary.json (per planner and seed; medians per planner — path measures over
// the runs that reached the goal, time and iterations over all; seed-wise ratios j1 vs j2),
// path_<planner>_<seed>.csv (the planner's nodes: x, y, z, q1…qn, density, manipulability,
// inverse_condition), tree_<planner>_<seed>.csv (x1, y1, z1, x2, y2, z2), costs_<planner>_<seed>.csv
// (iteration, J1, J2, cost), trajectory_<planner>_<seed>.csv (t, s, leader joints, robot joints),
// density_plane.csv (x, y, density p̃ on the task plane, task-plane runs only).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "wsd/kinematics/chain.h"
#include "wsd/planning/density_field.h"
#include "wsd/planning/objectives.h"
#include "wsd/planning/rrt_star.h"
#include "wsd/planning/scene.h"
#include "wsd/planning/task_plane.h"
#include "wsd/planning/virtual_leader.h"

namespace wsd {

class ConfigNode;

struct PlanExperiment {
  std::string source;  // the config file
  Chain chain = Chain::Planar("none", {Joint{}});
  std::string density_method;
  std::shared_ptr<const DensityField> density;
  std::unique_ptr<NormalisedDensity> normalised;  // p̃, normalised over the planning region
  std::string density_description;               // JSON object text for summary.json
  bool task_plane = true;
  std::unique_ptr<TaskPlaneModel> plane;         // task-plane runs
  std::unique_ptr<JointSpaceProblem> joint_problem;  // joint-space runs
  GoalDisc goal;
  Scene scene;
  std::vector<ObjectiveSpec> planners;
  ObjectiveSpec evaluation_j2;  // the first j2 planner's spec (γ = 0.3 node form if there is none)
  RrtStarOptions rrtstar;
  // Task-space spacing [m] of the resampled path (J1, J2, waypoints, spline) and the default j2
  // integral length scale: the range on the task plane, task.resample_spacing (0.05) in joint space.
  double spacing = 0.1;
  std::vector<std::uint64_t> seeds;
  bool simulate = true;
  LeaderOptions leader;

  // Parses and validates everything, fits the density; throws InputError on bad input.
  static PlanExperiment FromConfig(const ConfigNode& config);
};

// Runs every planner on every seed and writes the outputs into out_dir (which must exist); returns
// 0 (unreached goals are statuses).
int RunPlanExperiment(const PlanExperiment& experiment, const std::string& out_dir);

}  // namespace wsd

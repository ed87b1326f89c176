// Experiment kind `plan` (docs/mathematics.md, "Planning" and "The UR10e / PASS experiment"):
// every objective × planner × seed of the config, on the task plane (UR family) or in joint space (any
// chain), with the path measures of planning/path_metrics.h, the joint spline and the
// virtual-leader simulation of each path.
//
//   kind: plan
//   robot: ur10e                                   # preset or robot file
//   density: {method: agm-hom, order: 4, depth: 2, fitter: ceres, beta: 0.5}
//            # any method of density/density_method.h (agm-hom, gaussian, batch, em, histogram, with its options),
//            # or {method: mixture-file, file: m.json} (a 3-D mixture JSON), or {method: uniform}
//   task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [...], goal: {center: [x, y], radius: r},
//          joint_limits_deg: 360, resolution: 0.01, max_joint_step_deg: 11.5}
//         # or {space: joint, start_joints_deg: [...], goal: {...}, resolution_deg: 0.5, resample_spacing: 0.05}
//   scene: {name: pass, obstacles: [...]}          # planning/scene.h, or {name, generate: {...}}:
//                                                  # planning/scene_generator.h (task plane only)
//   objectives: [{name: j1}, {name: j2, gamma: 0.3, form: [node, integral]}, {name: jm}, {name: jr}]
//   planners: [rrt-star, {name: bit-star, samples_per_batch: 100}]  # planning/planners.h; default [rrt-star]
//   budget: {iterations: 5000, time_s: 300, record_every: 100, anytime_s: [0.1, 1, 5], anytime_step_s: 0.05}
//   steering: {range: 0.1, goal_bias: 0.05}        # every planner's (harness/plan_choices.h)
//   reachability: {orientations: 512, step: 0.02}  # the jr field (dexterity/measure_fields.h)
//   artifacts: true                                # false: rows.csv and meta.json only (benchmarks)
//   seeds: [1, 2, 3]
//   trajectory: {simulate: true, rate_hz: 500, lag_s: 0.02, max_time_s: 300, log_every: 10}
//   limits: {memory: 8G, work: 1e14}               # the resource limits of every kind (docs/limits.md)
//
// The whole config is validated before the first run (PlanExperiment::Parse, no fit): a start in
// collision or out of limits, a start off the plane, a goal disc with no reachable point, γ outside
// [0, 1], an unknown objective, option, planner, OMPL parameter, obstacle type, density method or key, jm or
// jr in joint space (their measures are fields of the task plane), reachability.orientations < 1 or step ≤ 0,
// an objective label that is not a safe file name (core/files.h SafeFileName), an old key (rrtstar:,
// planner:, an objective with cost:) is an InputError naming the file, key and value.
// Resource bounds, estimated up front from the inputs and refused with the key, the value, the
// estimate and the limit: tree memory (iterations × kBytesPerIteration ≤ --max-memory / limits.memory), motion
// check samples per motion (range / resolution ≤ kMaxSamplesPerMotion), resampled waypoints (the
// longest path the planning region allows / spacing ≤ kMaxWaypoints), simulation steps
// (rate_hz × max_time_s ≤ kMaxSimulationSteps) and the trajectory log (steps / log_every rows ≤
// --max-memory). A goal not reached within the budget is the status `unreached`, not an error;
// a planner that cannot serve the space or the cost is the status `unsupported` (its reason in
// `error`). Parameter columns: objective (its label), gamma, form, planner (the OMPL planner and its
// given parameters), seed. Result columns after the path measures: scene (scene.name),
// first_solution_time_s, memory_mb, anytime ("t:cost;…", docs/planning.md) and one cost_at_<t>s per
// budget.anytime_s (the best cost after t seconds of planning, empty before); `cost` is the
// objective's value of the returned path.
//
// Runs (docs/formats.md, "Runs and sweeps"): one per objective × planner × seed, objectives
// outermost, in config order; rows.csv holds the parameters (PlanParameterColumns) and results
// (PlanResultColumns) of each. The density is fitted and normalised once per process, by the first run that needs it
// (its time is that run's setup_time_s), and so are the jm and jr measures the objectives weigh
// (every planner records J2 of the density whatever its own cost). Files in the results folder, the same in every
// shard: summary.json (density, evaluation, task plane, scene, goal, objectives, planners and seeds — the static
// description the figures draw; the per-run numbers are in rows.csv) and density_plane.csv (x, y, density p̃ on the task
// plane, task-plane runs only); per run, with <run> = <objective>_<seed> (<objective>_<planner>_<seed> when there are
// several planners: PlannerStems), path_<run>.csv (the planner's nodes: x, y, z, q1…qn, density,
// manipulability, inverse_condition), tree_<run>.csv (x1, y1, z1, x2, y2, z2), costs_<run>.csv
// (iteration, J1, J2, cost), trajectory_<run>.csv (t, s, leader joints, robot joints).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "wsd/density/density_method.h"
#include "wsd/dexterity/measure_fields.h"
#include "wsd/harness/experiment.h"
#include "wsd/harness/plan_choices.h"
#include "wsd/kinematics/chain.h"
#include "wsd/planning/objectives.h"
#include "wsd/planning/plan.h"
#include "wsd/planning/scalar_field.h"
#include "wsd/planning/scene.h"
#include "wsd/planning/scene_generator.h"
#include "wsd/planning/task_plane.h"
#include "wsd/planning/virtual_leader.h"

namespace wsd {

class ConfigNode;

struct PlanExperiment {
  std::string source;  // the config file
  Chain chain = Chain::Planar("none", {Joint{}});
  std::unique_ptr<DensityMethod> pending_density;  // density-family methods, until PrepareDensity
  std::shared_ptr<const ScalarField> density;      // mixture-file and uniform at once, fitted ones later
  std::unique_ptr<NormalisedField> normalised;     // p̃, normalised over the planning region
  std::string density_description;                 // JSON object text for summary.json
  bool task_plane = true;
  std::unique_ptr<TaskPlaneModel> plane;             // task-plane runs
  std::unique_ptr<JointSpaceProblem> joint_problem;  // joint-space runs
  GoalDisc goal;
  Scene scene;
  std::vector<ObjectiveSpec> objectives;
  std::vector<PlannerChoice> planners;     // the OMPL planners (planning/planners.h)
  std::vector<std::string> planner_stems;  // PlannerStems(planners)
  ObjectiveSpec evaluation_j2;             // the first j2 objective (γ = 0.3 node form if there is none)
  PlaneFieldOptions measure_options;       // reachability: {orientations, step}
  // The own fields of the objectives that weigh one (jm, jr), by objective name: made by
  // PrepareDensity, shared by the objective's cases; their descriptions make summary.json's measures.
  std::map<std::string, PlaneField> fields;
  std::string measures_description = "{}";
  PlanOptions options;                              // budget and steering (each run sets its planner)
  std::vector<double> anytime_s;                    // budget.anytime_s: the times of the cost_at_<t>s columns
  bool artifacts = true;                            // summary.json, density_plane.csv and the per-run files
  std::string scene_name;                           // scene.name
  std::unique_ptr<SceneGeneratorOptions> generate;  // scene.generate: drawn once the plane is known
  // Task-space spacing [m] of the resampled path (J1, J2, waypoints, spline) and the default j2
  // integral length scale: the range on the task plane, task.resample_spacing (0.05) in joint space.
  double spacing = 0.1;
  std::vector<std::uint64_t> seeds;
  bool simulate = true;
  LeaderOptions leader;
  double memory_gb = 2.0;  // the memory limit in force (core/resource_limits.h), in GB

  // Parses and validates everything without fitting; throws InputError on bad input.
  static PlanExperiment Parse(const ConfigNode& config);
  // Fits the density (fitted methods), finds p_max over the planning region and builds the jm and jr
  // measures the objectives need (attached to their specs); idempotent.
  void PrepareDensity();
  // Parse, then PrepareDensity.
  static PlanExperiment FromConfig(const ConfigNode& config);
  // The part of a run's file names: <objective>_<seed>, or <objective>_<planner stem>_<seed>.
  std::string RunStem(const ObjectiveSpec& objective, size_t planner, std::uint64_t seed) const;
  // Run `index` of the run list (objectives outermost, then planners, then seeds): its objective,
  // its planner's place in `planners`, its seed and its file stem.
  const ObjectiveSpec& RunObjective(long long index) const;
  size_t RunPlanner(long long index) const;
  std::uint64_t RunSeed(long long index) const;
  std::string RunStem(long long index) const;
};

// Resource bounds of Parse (see above).
constexpr double kBytesPerIteration = 2048.0;  // OMPL motion, planner data, tree edge and its CSV line
constexpr double kMaxSamplesPerMotion = 1e5;
constexpr double kMaxWaypoints = 1e6;
constexpr double kMaxSimulationSteps = 1e7;
constexpr double kBytesPerLogRow = 256.0;

// The columns of rows.csv, after the engine's run and run_key.
std::vector<std::string> PlanParameterColumns();
std::vector<std::string> PlanResultColumns();

// The objectives of summary.json, {label: {name, gamma, form}}, as JSON text.
std::string ObjectivesJson(const std::vector<ObjectiveSpec>& objectives);

// The `plan` kind of `wsd run` and `wsd plan`.
std::unique_ptr<RunPlan> MakePlanKindPlan(const ConfigNode& config, const ExperimentContext& context);

}  // namespace wsd

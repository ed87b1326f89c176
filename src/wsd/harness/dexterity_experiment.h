// Experiment kinds `dexterity-maps` (dexterity/maps_experiment.h) and `dexterity-paths`: validated in
// full, then the output folder and meta.json, then the experiment.
//
// `dexterity-paths` (experiments/dexterity_paths) plans a task-plane `plan` config and scores every
// path by every dexterity measure:
//
//   kind: dexterity-paths
//   plan: plan.yaml                        # a `plan` config (task plane), relative to this file
//   scoring: {spacing: 0.1, orientations: 512}
//
// Each planner × seed path that reaches the goal is resampled every `spacing` metres
// (planning/path_metrics.h) and scored at every waypoint by: density p̃ (the plan's normalised
// density), reachability R (over `orientations` super-Fibonacci rotations, the plan's joint limits),
// branches, manipulability and inverse_condition of the path's own configuration, and
// manipulability_best, inverse_condition_best over every branch (kinematics/dexterity.h).
// Outputs: rows.csv (one row per planner × seed: status, J1, J2, length, mean_<m> and min_<m> of
// every measure m, planning time), table.csv (per planner, medians over the seeds that reached the
// goal), waypoints_<planner>_<seed>.csv (x, y, z, q1…q6 and every measure), path_<planner>_<seed>.csv
// (the planner's nodes: x, y, z, q1…q6), summary.json (planners, goal, scene, table).
#pragma once

#include "wsd/harness/experiment.h"

namespace wsd {

int RunDexterityMapsKind(const ConfigNode& config, const ExperimentContext& context);
int RunDexterityPathsKind(const ConfigNode& config, const ExperimentContext& context);

}  // namespace wsd

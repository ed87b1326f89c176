// Experiment kind `dexterity-paths`, validated in full, then the output folder and meta.json, then the
// experiment (`dexterity-maps` is harness/dexterity_maps.h).
//
// `dexterity-paths` (experiments/dexterity_paths) plans a task-plane `plan` config on its own scene and
// on every scene of `scenes` (each replaces the plan's `scene`: obstacles or a planning/scene_generator.h
// `generate` block) and scores every path by every dexterity measure:
//
//   kind: dexterity-paths
//   plan: plan.yaml                        # a `plan` config (task plane), relative to this file
//   scenes: [{name: random-1, generate: {seed: 1, boxes: 3, discs: 3}}, ...]   # optional
//   scoring: {spacing: 0.1, orientations: 512}
//
// Every scene's plan is validated before anything runs (a bad scene names `scenes[i]`). The density
// and the jm, jr measures depend on the robot and the plane only, so they are built once, for the
// first scene, and shared. Each scene × objective × planner × seed path that reaches the goal is resampled every
// `spacing` metres (planning/path_metrics.h) and scored at every waypoint by: density p̃ (the plan's
// normalised density), reachability R (over `orientations` super-Fibonacci rotations, the plan's
// joint limits), branches, manipulability and inverse_condition of the path's own configuration, and
// manipulability_best, inverse_condition_best over every branch (kinematics/dexterity.h).
// Outputs: rows.csv (one row per scene × objective × planner × seed: scene, objective, planner,
// seed, status, J1, J2, length, mean_<m> and min_<m> of every measure m, planning time), table.csv
// (per scene and objective, and per objective over every scene as scene `all`: medians over the
// paths that reached the goal; with several planners each objective × planner is a case
// <objective>_<planner stem>), table.md (the same as markdown: the `all` rows and mean p̃ / R / w per
// scene), waypoints_<scene>_<run>.csv (x, y, z, q1…q6 and every measure), path_<scene>_<run>.csv (the
// planner's nodes: x, y, z, q1…q6), with <run> as in plan_experiment.h (<objective>_<seed> with one
// planner), summary.json (objectives, planners, scenes with their obstacles, goal, table, the jm and
// jr measures).
#pragma once

#include "wsd/harness/experiment.h"

namespace wsd {

int RunDexterityPathsKind(const ConfigNode& config, const ExperimentContext& context);

}  // namespace wsd

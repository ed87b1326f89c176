// Experiment kind `dexterity-paths` (experiments/dexterity_paths; `dexterity-maps` is
// harness/dexterity_maps.h): plans a task-plane `plan` config on its own scene and on every scene of
// `scenes` (each replaces the plan's `scene`: obstacles or a planning/scene_generator.h `generate`
// block) and scores every path by every dexterity measure:
//
//   kind: dexterity-paths
//   plan: plan.yaml                        # a `plan` config (task plane), relative to this file
//   scenes: [{name: random-1, generate: {seed: 1, boxes: 3, discs: 3}}, ...]   # optional
//   scoring: {spacing: 0.1, orientations: 512}
//
// Every scene's plan is validated before anything runs (a bad scene names `scenes[i]`), and the
// scoring's work and memory are stated up front (kinematics/dexterity_cost.h).
//
// The run list (so --list, --shard K/N, --resume and wsd merge work as for every kind): one run per
// scene × objective × planner × seed, scenes outermost, then the plan's objectives, planners and
// seeds in config order. Parameter columns: scene, objective, planner, seed. A path that reaches the
// goal is resampled every `spacing` metres (planning/path_metrics.h) and scored at every waypoint by:
// density p̃ (the plan's normalised density), reachability R (over `orientations` super-Fibonacci
// rotations, the plan's joint limits), branches, manipulability and inverse_condition of the path's
// own configuration, and manipulability_best, inverse_condition_best over every branch
// (kinematics/dexterity.h). Result columns: reached, J1, J2, length_m, waypoints, mean_<m> and
// min_<m> of every measure m, planning_time_s, ompl_status; status is ok, unreached or unsupported.
// The density and the jm, jr measures depend on the robot and the plane only: the first run of a
// process fits them, for every scene.
// Per run, with <run> = <scene>_<objective>_<seed> (<scene>_<objective>_<planner stem>_<seed> with
// several planners, as in plan_experiment.h): path_<run>.csv (the planner's nodes: x, y, z, q1…q6)
// and, when reached, waypoints_<run>.csv (x, y, z, q1…q6 and every measure). paths_plan.json holds
// what the summary needs besides the rows (the same in every shard).
//
// Once every run is recorded without failure — at the end of `wsd run` without --shard, of the
// --resume that completes it, or of `wsd merge` — FinishDexterityPaths writes from rows.csv and
// paths_plan.json: table.csv (per scene and case, and per case over every scene as scene `all`:
// medians over the paths that reached the goal, a case being an objective, or
// <objective>_<planner stem> with several planners), table.md (the same as markdown: the `all` rows,
// and mean p̃ / R / w per scene) and summary.json (objectives, planners, seeds, scenes with their
// obstacles, goal, start flange, scoring, the jm and jr measures, the table), and prints table.md.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "wsd/harness/experiment.h"

namespace wsd {

// The measures scored at every waypoint, in column order (mean_<m>, min_<m>).
const std::vector<std::string>& PathMeasureNames();

std::unique_ptr<RunPlan> MakeDexterityPathsPlan(const ConfigNode& config, const ExperimentContext& context);

// The experiment's tables and summary from a folder holding every run (see above); an InputError
// when paths_plan.json or rows.csv is missing or malformed.
void FinishDexterityPaths(const std::string& out_dir);

}  // namespace wsd

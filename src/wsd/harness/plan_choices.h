// The objective, planner, budget and steering parts of a `plan` config (docs/planning.md, "Config"),
// in the one dialect of every family: objectives × planners × seeds is the run list.
//
//   objectives: [{name: j1}, {name: j2, gamma: 0.3, form: [node, integral]}]   # planning/objectives.h
//   planners: [rrt-star, {name: bit-star, samples_per_batch: 100}]              # planning/planners.h
//   budget: {iterations: 5000, time_s: 300, record_every: 100, anytime_s: [0.1, 1, 5], anytime_step_s: 0.05}
//   steering: {range: 0.1, goal_bias: 0.05}                                    # every planner's
//
// `planners` defaults to [rrt-star]; a single entry may stand without the list. The old keys fail
// with one line naming the new one: `rrtstar:` (budget: and steering:), `planner:` (planners:), a
// `planners:` entry with `cost:` (an objective: objectives:), `params:` (the entry's own keys).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "wsd/planning/objectives.h"
#include "wsd/planning/plan.h"

namespace wsd {

class ConfigNode;

// What `wsd plan` and wsd.plan run: a map with `kind: plan`; an InputError naming the kind otherwise.
void RequirePlanKind(const ConfigNode& config);
// The old keys of the top level, before anything else is read.
void RejectOldPlanKeys(const ConfigNode& config);
// budget: and steering: into *options (not its planner); the anytime_s times into *anytime_s.
void ReadBudget(const ConfigNode& config, PlanOptions* options, std::vector<double>* anytime_s);
// objectives: (labels unique and safe file name parts; jm and jr on the task plane only) and planners:.
std::vector<ObjectiveSpec> ReadObjectives(const ConfigNode& config, double default_length_scale, bool joint_space);
std::vector<PlannerChoice> ReadPlanners(const ConfigNode& config);

// "bit-star samples_per_batch=200": the planner and its given OMPL parameters (the `planner` column).
std::string PlannerText(const PlannerChoice& planner);
// The part of a run's file names that names its planner: empty with one planner, else the
// planner's name, with "-k" (its place in the list, from 1) when two planners share the name.
std::vector<std::string> PlannerStems(const std::vector<PlannerChoice>& planners);

}  // namespace wsd

// The run loop of every planner (plan.h: the budget, the records, the anytime curve and the
// result), for this family's .cc files only (it names OMPL types). PlanOnTaskPlane and
// PlanInJointSpace build the space, the goal, the motion checks and the heuristics, then call it.
#pragma once

#include <ompl/base/Goal.h>
#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "wsd/planning/motion_cache.h"
#include "wsd/planning/objectives.h"
#include "wsd/planning/ompl_objective.h"
#include "wsd/planning/plan.h"

namespace wsd {

// Plans from `start` (the state's coordinates) to `goal` with the planner of `options`, minimising
// `objective` (motion costs from `motions`; `heuristic` null: none; `bound` empty: no cost bound),
// within the budget of `options`. `sampler` samples a motion, `state_sample` gives a state's joints
// and point, for the path, the tree and the recorded costs (J1, `record_j2`, the objective's).
PlanResult RunPlanner(const ompl::base::SpaceInformationPtr& si, const std::shared_ptr<ompl::base::Goal>& goal,
                      const std::vector<double>& start, MotionCache* motions, const MotionSampler& sampler,
                      const StateSampler& state_sample, const ObjectiveSpec& objective, const ObjectiveSpec& record_j2,
                      const NormalisedField* density, const PlanOptions& options, std::uint64_t seed,
                      const JointHeuristic* heuristic, const MotionBound& bound);

}  // namespace wsd

// Experiment kind `plan`: the planning experiment of wsd/planning/plan_experiment.h as one run —
// validated in full by MakePlan, then every planner on every seed in that run, with its outputs
// (summary.json and the per-planner, per-seed CSVs) in the results folder.
#pragma once

#include <memory>

#include "wsd/harness/experiment.h"

namespace wsd {

std::unique_ptr<RunPlan> MakePlanKindPlan(const ConfigNode& config, const ExperimentContext& context);

}  // namespace wsd

// Experiment kind `plan`: the planning experiment of wsd/planning/plan_experiment.h —
// validated in full, then the output folder and meta.json, then every planner on every seed.
#pragma once

#include "wsd/harness/experiment.h"

namespace wsd {

int RunPlanKind(const ConfigNode& config, const ExperimentContext& context);

}  // namespace wsd

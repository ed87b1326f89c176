#include "wsd/harness/plan_experiment.h"

#include <string>

#include "wsd/core/config_node.h"
#include "wsd/planning/plan_experiment.h"

namespace wsd {

int RunPlanKind(const ConfigNode& config, const ExperimentContext& context) {
  const PlanExperiment experiment = PlanExperiment::FromConfig(config);
  std::string seeds;
  for (const auto seed : experiment.seeds) seeds += (seeds.empty() ? "" : ", ") + std::to_string(seed);
  if (!PrepareOutput(context, config, "{\"seeds\": [" + seeds + "]}")) return 0;
  return RunPlanExperiment(experiment, context.out_dir);
}

}  // namespace wsd

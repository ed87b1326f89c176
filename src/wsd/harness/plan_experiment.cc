#include "wsd/harness/plan_experiment.h"

#include <string>

#include "wsd/core/config_node.h"
#include "wsd/planning/plan_experiment.h"

namespace wsd {
namespace {

class PlanKindPlan : public RunPlan {
 public:
  PlanKindPlan(const ConfigNode& config, const ExperimentContext& context)
      : experiment_(PlanExperiment::FromConfig(config)), name_(context.name) {}
  long long size() const override { return 1; }
  std::vector<std::string> ParameterColumns() const override { return {"experiment"}; }
  std::vector<std::string> ResultColumns() const override { return {}; }
  std::vector<std::string> Describe(long long) const override { return {name_}; }
  RunResult Run(long long, const ExperimentContext& context) override {
    RunPlanExperiment(experiment_, context.out_dir);
    return {};
  }

 private:
  PlanExperiment experiment_;
  std::string name_;
};

}  // namespace

std::unique_ptr<RunPlan> MakePlanKindPlan(const ConfigNode& config, const ExperimentContext& context) {
  return std::make_unique<PlanKindPlan>(config, context);
}

}  // namespace wsd

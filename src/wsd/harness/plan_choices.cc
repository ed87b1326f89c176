#include "wsd/harness/plan_choices.h"

#include <algorithm>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/dexterity/objective_registry.h"

namespace wsd {

void RequirePlanKind(const ConfigNode& config) {
  if (!config.IsMap()) config.Fail("a plan file must be a map with `kind: plan`");
  if (config["kind"].AsString() != "plan")
    config["kind"].Fail("wsd plan runs `kind: plan` files (use wsd run for others)");
}

void RejectOldPlanKeys(const ConfigNode& config) {
  if (config.Has("rrtstar")) {
    config["rrtstar"].Fail(
        "renamed: use budget: {iterations, time_s, record_every, anytime_s, anytime_step_s} and steering: "
        "{range, goal_bias}");
  }
  if (config.Has("planner")) config["planner"].Fail("use planners: [NAME, {name: NAME, parameter: value}, ...]");
}

void ReadBudget(const ConfigNode& config, PlanOptions* options, std::vector<double>* anytime_s) {
  const ConfigNode budget = config["budget"];
  if (!budget.IsNull()) budget.RequireOnlyKeys({"iterations", "time_s", "record_every", "anytime_s", "anytime_step_s"});
  options->iterations = budget.Get("iterations", options->iterations);
  options->time_s = budget.Get("time_s", options->time_s);
  options->record_every = budget.Get("record_every", options->record_every);
  options->anytime_step_s = budget.Get("anytime_step_s", options->anytime_step_s);
  if (options->iterations < 1) budget["iterations"].Fail("must be at least 1");
  if (!(options->time_s > 0.0)) budget["time_s"].Fail("must be positive (seconds)");
  if (options->record_every < 1) budget["record_every"].Fail("must be at least 1");
  if (!(options->anytime_step_s >= 1e-3)) budget["anytime_step_s"].Fail("must be at least 0.001 (seconds)");
  anytime_s->clear();
  if (budget.Has("anytime_s")) {
    const ConfigNode times = budget["anytime_s"];
    *anytime_s = times.AsDoubles();
    for (size_t i = 0; i < anytime_s->size(); ++i) {
      if (!((*anytime_s)[i] > 0.0) || (i > 0 && !((*anytime_s)[i] > (*anytime_s)[i - 1])))
        times[i].Fail("anytime times must be positive and increasing (seconds)");
    }
  }
  const ConfigNode steering = config["steering"];
  if (!steering.IsNull()) steering.RequireOnlyKeys({"range", "goal_bias"});
  options->range = steering.Get("range", options->range);
  options->goal_bias = steering.Get("goal_bias", options->goal_bias);
  if (!(options->range > 0.0)) steering["range"].Fail("must be positive");
  if (!(options->goal_bias >= 0.0 && options->goal_bias <= 1.0)) steering["goal_bias"].Fail("must lie in [0, 1]");
}

std::vector<ObjectiveSpec> ReadObjectives(const ConfigNode& config, double default_length_scale, bool joint_space) {
  const ConfigNode list = config["objectives"];
  if (!list.IsSequence() || list.size() == 0)
    list.Fail("expected a non-empty list of objectives (planning/objectives.h)");
  std::vector<ObjectiveSpec> objectives;
  for (size_t i = 0; i < list.size(); ++i) {
    const ConfigNode name = list[i].IsMap() ? list[i]["name"] : list[i];
    for (const ObjectiveSpec& spec : ObjectivesFromConfig(Objectives(), list[i], default_length_scale)) {
      if (joint_space && spec.field_maker)
        name.Fail(spec.objective + " weighs a field of the task plane (task.space: task-plane)");
      SafeFileName(spec.name, config.source(), name.path());
      for (const ObjectiveSpec& other : objectives)
        if (other.name == spec.name) name.Fail("the objective " + spec.name + " is already in the list");
      objectives.push_back(spec);
    }
  }
  return objectives;
}

std::vector<PlannerChoice> ReadPlanners(const ConfigNode& config) {
  const ConfigNode list = config["planners"];
  if (list.IsNull()) return {PlannerChoice()};
  if (list.IsSequence() && list.size() == 0) list.Fail("expected a non-empty list of planners (planning/planners.h)");
  std::vector<PlannerChoice> planners;
  for (size_t i = 0; i < (list.IsSequence() ? list.size() : 1); ++i) {
    for (PlannerChoice& planner : PlannersFromConfig(list.IsSequence() ? list[i] : list))
      planners.push_back(std::move(planner));
  }
  return planners;
}

std::string PlannerText(const PlannerChoice& planner) {
  std::string text = planner.name;
  for (const auto& [key, value] : planner.params) text += " " + key + "=" + value;
  return text;
}

std::vector<std::string> PlannerStems(const std::vector<PlannerChoice>& planners) {
  std::vector<std::string> stems(planners.size());
  if (planners.size() < 2) return stems;
  for (size_t i = 0; i < planners.size(); ++i) {
    const auto same = [&](const PlannerChoice& other) { return other.name == planners[i].name; };
    stems[i] = planners[i].name;
    if (std::count_if(planners.begin(), planners.end(), same) > 1) stems[i] += "-" + std::to_string(i + 1);
  }
  return stems;
}

}  // namespace wsd

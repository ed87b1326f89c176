// The OMPL optimising planners wsd runs by name (docs/planning.md, "Planners"), one registry of
// core/registry.h. Each entry is one OMPL 1.5 planner class; its options are the class's own
// OMPL parameters (`ompl::base::ParamSet`, read from the class, with OMPL's defaults), set from a
// planner entry of a config and validated before anything runs (list values expand):
//
//   planners: [rrt-star, {name: bit-star, samples_per_batch: [100, 200]}]
//
// Each entry also holds the planner's traits (ompl_planners.h, PlannerTraits): wsd's defaults for
// the parameters the class declares (range and goal bias for all; r-disc rewiring and delayed
// collision checking for the RRT* family; informed sampling for rrt-star), whether it rewires with
// the objective's cost bound and samples the task plane's informed set from its proposal region,
// how its anytime curve is read and what it can serve:
//
// | name              | OMPL class                 | can serve                                    |
// |-------------------|----------------------------|----------------------------------------------|
// | rrt-star          | geometric::RRTstar         | every space and cost                         |
// | informed-rrt-star | geometric::InformedRRTstar | every space and cost                         |
// | rrt-sharp         | geometric::RRTsharp        | every space and cost                         |
// | lbt-rrt           | geometric::LBTRRT          | every space and cost                         |
// | fmt-star          | geometric::FMT             | a sampleable goal, symmetric motion costs    |
// | prm-star          | geometric::PRMstar         | a sampleable goal, symmetric motion costs    |
// | lazy-prm-star     | geometric::LazyPRMstar     | a sampleable goal, symmetric motion costs    |
// | bit-star          | geometric::BITstar         | a sampleable goal (the task plane)           |
// | abit-star         | geometric::ABITstar        | a sampleable goal (the task plane)           |
// | ait-star          | geometric::AITstar         | a sampleable goal (the task plane)           |
//
// The roadmap planners keep an undirected graph, and FMT* takes the objective's motion cost as its
// nearest-neighbour distance (so every distance is a motion check: keep num_samples small), so
// they need motion costs that do not depend on the direction (j1 and the j2 integral form, not the
// j2 node form, which charges the motion's end); the joint-space goal (an end-effector disc)
// cannot be sampled. In OMPL 1.5 lbt-rrt stops at its first solution. A planner that cannot serve
// a problem is reported by PlannerServes, and its run is a row with status `unsupported`.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "wsd/core/registry.h"

namespace wsd {

class ConfigNode;
class OmplPlannerFactory;  // planning/ompl_planners.h (OMPL types, this family's .cc files only)

// A planner chosen from the registry with the OMPL parameters the config gave (text, as ParamSet
// takes them); `factory` is the registry entry's product, carried to the run (no second look-up).
// Default: rrt-star with no parameters.
struct PlannerChoice {
  PlannerChoice();
  std::string name;
  std::vector<std::pair<std::string, std::string>> params;  // in the config's order
  std::shared_ptr<const OmplPlannerFactory> factory;
};

// Every planner, its options (OMPL parameters) and help. Built on first use (it reads each class's
// ParamSet), so never before main.
const Registry<OmplPlannerFactory>& Planners();

// Reads a planner entry: a name ("bit-star") or {name: NAME, parameter: value | [values], …}; one
// choice per combination of list values. An unknown planner, an unknown parameter (the message lists
// the valid ones) or a value the planner's ParamSet refuses is an InputError naming the key and the
// value; so is the old form {name, params: {…}} (one line naming the new form).
std::vector<PlannerChoice> PlannersFromConfig(const ConfigNode& node);
// One planner from code or the command line; `origin` names where the values came from.
PlannerChoice CheckedPlanner(const std::string& name, const std::vector<std::pair<std::string, std::string>>& params,
                             const OptionOrigin& origin = {});

// Whether the planner can serve a problem with these properties; else *why says what it lacks.
bool PlannerServes(const PlannerChoice& planner, bool symmetric_costs, bool sampleable_goal, std::string* why);

}  // namespace wsd

#include "wsd/planning/objectives.h"

#include <cmath>
#include <memory>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"

namespace wsd {

double JointDistance(const std::vector<MotionSample>& samples) {
  double distance = 0.0;
  for (size_t k = 1; k < samples.size(); ++k) distance += (samples[k].joints - samples[k - 1].joints).norm();
  return distance;
}

const char* CostKindName(CostKind kind) {
  switch (kind) {
    case CostKind::kJ1:
      return "j1";
    case CostKind::kJ2:
      return "j2";
    case CostKind::kJm:
      return "jm";
    case CostKind::kJr:
      return "jr";
  }
  return "j1";
}

double MotionCost(const ObjectiveSpec& spec, const NormalisedField* density, const std::vector<MotionSample>& samples) {
  const double joint_distance = JointDistance(samples);
  if (spec.kind == CostKind::kJ1) return joint_distance;
  if (spec.kind != CostKind::kJ2) density = spec.measure.get();
  WSD_CHECK(density != nullptr, std::string(CostKindName(spec.kind)) + " needs its measure field");
  WSD_CHECK(!samples.empty(), "a motion has at least one sample");
  double density_term = 0.0;
  if (spec.form == J2Form::kNode) {
    density_term = -density->LogNormalised(samples.back().point);
  } else {
    double previous = -density->LogNormalised(samples.front().point);
    for (size_t k = 1; k < samples.size(); ++k) {
      const double current = -density->LogNormalised(samples[k].point);
      density_term += 0.5 * (previous + current) * (samples[k].point - samples[k - 1].point).norm();
      previous = current;
    }
    density_term /= spec.length_scale;
  }
  return spec.gamma * joint_distance + (1.0 - spec.gamma) * density_term;
}

const char* FormName(J2Form form) { return form == J2Form::kNode ? "node" : "integral"; }

namespace {

// The options of j2, jm and jr.
std::vector<OptionSpec> FieldOptions(const std::string& field) {
  OptionSpec gamma{"gamma", OptionType::kNumber, "0.3", 0.0, 1.0, {}, "weight of the joint distance"};
  OptionSpec form{"form",
                  OptionType::kText,
                  "node",
                  -INFINITY,
                  INFINITY,
                  {"node", "integral"},
                  "node: -log of " + field + " at each motion's end (eq. 21); integral: its integral along the motion"};
  OptionSpec length_scale{"length_scale",
                          OptionType::kNumber,
                          "0",
                          0.0,
                          INFINITY,
                          {},
                          "l [m] of the integral form; 0: the planner's range"};
  return {gamma, form, length_scale};
}

struct ObjectiveKind {
  CostKind kind;
  const char* help;
  const char* field;  // what the options weigh; empty: no options
};

const std::vector<ObjectiveKind>& Kinds() {
  static const std::vector<ObjectiveKind> kinds = {
      {CostKind::kJ1, "J1: joint distance travelled", ""},
      {CostKind::kJ2, "J2: joint distance and the workspace density p~ (the paper's eq. 21)", "p~"},
      {CostKind::kJm, "Jm: joint distance and Yoshikawa's manipulability m~", "m~"},
      {CostKind::kJr, "Jr: joint distance and the reachability index m~", "m~"},
  };
  return kinds;
}

// The label of a case: the name, then each option that differs from its default (objectives.h).
std::string Label(const Selection& selection) {
  std::string label = selection.entry->name;
  for (const OptionSpec& option : selection.entry->options) {
    const std::string value = selection.options.Format(option.name);
    if (value == FormatOptionValue(option.type == OptionType::kText ? OptionValue(option.fallback)
                                                                    : OptionValue(std::stod(option.fallback))))
      continue;
    label += "-" + (option.type == OptionType::kText ? value : option.name + value);
  }
  return label;
}

}  // namespace

const Registry<ObjectiveSpec>& Objectives() {
  static const Registry<ObjectiveSpec> registry = [] {
    std::vector<Registry<ObjectiveSpec>::Entry> entries;
    for (const ObjectiveKind& kind : Kinds()) {
      EntrySpec spec;
      spec.name = CostKindName(kind.kind);
      spec.help = kind.help;
      if (*kind.field != '\0') spec.options = FieldOptions(kind.field);
      const CostKind cost = kind.kind;
      entries.push_back({spec, [cost](const Selection& selection) {
                           auto objective = std::make_unique<ObjectiveSpec>();
                           objective->kind = cost;
                           objective->name = Label(selection);
                           if (cost == CostKind::kJ1) return objective;
                           objective->gamma = selection.options.Number("gamma");
                           objective->form =
                               selection.options.Text("form") == "node" ? J2Form::kNode : J2Form::kIntegral;
                           objective->length_scale = selection.options.Number("length_scale");
                           return objective;
                         }});
    }
    return Registry<ObjectiveSpec>("objective", std::move(entries));
  }();
  return registry;
}

ObjectiveSpec MakeObjective(const Selection& selection, double default_length_scale) {
  ObjectiveSpec objective = *Objectives().Create(selection);
  if (objective.kind == CostKind::kJ1 || objective.length_scale == 0.0) objective.length_scale = default_length_scale;
  return objective;
}

std::vector<ObjectiveSpec> ObjectivesFromConfig(const ConfigNode& node, double default_length_scale) {
  if (node.IsMap() && node.Has("cost")) {
    node["cost"].Fail("the objective is the entry's name: {name: " + node["cost"].AsString() +
                      ", gamma: ..., form: ...} (objectives:)");
  }
  std::vector<ObjectiveSpec> objectives;
  for (const Selection& selection : Objectives().Expand(node))
    objectives.push_back(MakeObjective(selection, default_length_scale));
  return objectives;
}

}  // namespace wsd

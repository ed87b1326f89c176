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

double MotionCost(const ObjectiveSpec& spec, const NormalisedField* density, const std::vector<MotionSample>& samples) {
  const double joint_distance = JointDistance(samples);
  if (!spec.weighted) return joint_distance;
  if (!spec.weighs_density) density = spec.measure.get();
  WSD_CHECK(density != nullptr, spec.objective + " needs its field");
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

ObjectiveEntry FieldObjective(const std::string& name, const std::string& help, const std::string& symbol,
                              std::shared_ptr<const PlaneFieldMaker> maker) {
  EntrySpec spec;
  spec.name = name;
  spec.help = help;
  spec.options = FieldOptions(symbol);
  const bool density = maker == nullptr;
  return {spec, [name, density, maker](const Selection& selection) {
            auto objective = std::make_unique<ObjectiveSpec>();
            objective->name = Label(selection);
            objective->objective = name;
            objective->weighted = true;
            objective->weighs_density = density;
            objective->field_maker = maker;
            objective->gamma = selection.options.Number("gamma");
            objective->form = selection.options.Text("form") == "node" ? J2Form::kNode : J2Form::kIntegral;
            objective->length_scale = selection.options.Number("length_scale");
            return objective;
          }};
}

ObjectiveEntry J1Objective() {
  EntrySpec spec;
  spec.name = "j1";
  spec.help = "J1: joint distance travelled";
  return {spec, [](const Selection&) { return std::make_unique<ObjectiveSpec>(); }};
}

ObjectiveEntry J2Objective() {
  return FieldObjective("j2", "J2: joint distance and the workspace density p~ (the paper's eq. 21)", "p~", nullptr);
}

ObjectiveSpec DensityObjective(double gamma, J2Form form, double length_scale) {
  ObjectiveSpec spec;
  spec.name = spec.objective = "j2";
  spec.weighted = spec.weighs_density = true;
  spec.gamma = gamma;
  spec.form = form;
  spec.length_scale = length_scale;
  return spec;
}

ObjectiveSpec MakeObjective(const Registry<ObjectiveSpec>& objectives, const Selection& selection,
                            double default_length_scale) {
  ObjectiveSpec objective = *objectives.Create(selection);
  if (!objective.weighted || objective.length_scale == 0.0) objective.length_scale = default_length_scale;
  return objective;
}

std::vector<ObjectiveSpec> ObjectivesFromConfig(const Registry<ObjectiveSpec>& objectives, const ConfigNode& node,
                                                double default_length_scale) {
  if (node.IsMap() && node.Has("cost")) {
    node["cost"].Fail("the objective is the entry's name: {name: " + node["cost"].AsString() +
                      ", gamma: ..., form: ...} (objectives:)");
  }
  std::vector<ObjectiveSpec> specs;
  for (const Selection& selection : objectives.Expand(node))
    specs.push_back(MakeObjective(objectives, selection, default_length_scale));
  return specs;
}

}  // namespace wsd

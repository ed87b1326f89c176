#include "wsd/planning/objectives.h"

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

double MotionCost(const ObjectiveSpec& spec, const NormalisedDensity* density,
                  const std::vector<MotionSample>& samples) {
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

ObjectiveSpec ObjectiveFromConfig(const ConfigNode& node, double default_length_scale) {
  if (!node.IsMap()) node.Fail("a planner is a map {name, cost, gamma, form}");
  node.RequireOnlyKeys({"name", "cost", "gamma", "form", "length_scale", "planner"});  // planner: planners.h
  ObjectiveSpec spec;
  const std::string cost = node["cost"].AsString();
  spec.name = node.Get("name", cost);
  spec.length_scale = default_length_scale;
  if (cost == "j1") {
    spec.kind = CostKind::kJ1;
    if (node.Has("gamma") || node.Has("form") || node.Has("length_scale")) {
      node["cost"].Fail("j1 takes no gamma, form or length_scale (those are j2, jm and jr options)");
    }
    return spec;
  }
  if (cost == "j2") {
    spec.kind = CostKind::kJ2;
  } else if (cost == "jm") {
    spec.kind = CostKind::kJm;
  } else if (cost == "jr") {
    spec.kind = CostKind::kJr;
  } else {
    node["cost"].Fail("unknown cost (valid: j1, j2, jm, jr)");
  }
  spec.gamma = node["gamma"].AsDouble();
  if (!(spec.gamma >= 0.0 && spec.gamma <= 1.0)) node["gamma"].Fail("gamma must lie in [0, 1]");
  const std::string form = node.Get("form", "node");
  if (form == "node") {
    spec.form = J2Form::kNode;
  } else if (form == "integral") {
    spec.form = J2Form::kIntegral;
  } else {
    node["form"].Fail("unknown form (valid: node, integral)");
  }
  spec.length_scale = node.Get("length_scale", default_length_scale);
  if (!(spec.length_scale > 0.0)) node["length_scale"].Fail("length_scale must be positive (metres)");
  return spec;
}

}  // namespace wsd

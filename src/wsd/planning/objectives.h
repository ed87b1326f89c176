// The path costs of docs/mathematics.md, "Planning", on one motion sampled at a fixed resolution (samples x_0 … x_m
// with joints θ_0 … θ_m; x_0 the motion's start, x_m its end):
//   joint distance  L = Σ_k ‖θ_{k+1} − θ_k‖                      (joint distance travelled)
//   j1              J1 = L
//   j2, node        J2 = γ L − (1−γ) log p̃(x_m)                   (the paper's eq. 21)
//   j2, integral    J2 = γ L + (1−γ)/ℓ Σ_k ½(−log p̃(x_k) − log p̃(x_{k+1})) ‖x_{k+1} − x_k‖
//                   (trapezoid rule for ∫ −log p̃ ds, divided by the length scale ℓ — by default
//                   the planner's range — so that with nodes ℓ apart both forms weigh density alike)
//   jm, jr          the same two forms with p̃ replaced by a normalised dexterity measure m̃ =
//                   m / max m ≤ 1 over the planning region: Yoshikawa's manipulability (jm) or the
//                   reachability index (jr) — docs/mathematics.md, "Dexterity objectives"; the field
//                   is the spec's `measure` (dexterity/measure_fields.h builds them), floored there
//                   so that −log m̃ stays finite.
// All are ≥ 0 because p̃, m̃ ≤ 1 (NormalisedField clamps log ≤ 0). A path's cost is the sum over its
// motions. The OMPL OptimizationObjective wrapping these lives in ompl_objective.h, private to this
// family.
//
// The objectives are one registry of core/registry.h, chosen in a config's list `objectives:` with
// the entries' options, list values expanding. Each objective is one entry function: j1 and j2 here,
// jm and jr in dexterity/dexterity_objectives.h (their fields are dexterity measures); the
// registration list, Objectives(), is dexterity/objective_registry.cc:
//
//   objectives: [{name: j1}, {name: j2, gamma: 0.3, form: [node, integral]}, {name: jm}, {name: jr}]
//
// | name | cost                         | options                                          |
// |------|------------------------------|--------------------------------------------------|
// | j1   | L                            | none                                             |
// | j2   | density p̃ (the paper's J2)   | gamma 0.3 in [0, 1], form node | integral, length_scale |
// | jm   | manipulability m̃             | the same                                         |
// | jr   | reachability index m̃         | the same                                         |
//
// length_scale 0 (the default) is the planner's range. Each case is named by its label: the entry's
// name, then "-" and each option's value that differs from its default, text as is ("j2-integral"),
// numbers after the option's name ("j2-gamma0.5").
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "wsd/core/registry.h"
#include "wsd/core/resource_limits.h"
#include "wsd/planning/scalar_field.h"

namespace wsd {

class ConfigNode;
class TaskPlaneModel;

enum class J2Form { kNode, kIntegral };  // the form of j2, jm and jr

// The grid and orientation set of the task-plane fields that are sampled, not evaluated per point
// (jr's reachability index): a plan's `reachability:` block.
struct PlaneFieldOptions {
  int orientations = 512;  // the super-Fibonacci orientation set's size
  double step = 0.02;      // grid side [m]
};

// A field objective's own field on a task plane, normalised to (0, 1] over it, and its description
// for summary.json's `measures` (a JSON object's text).
struct PlaneField {
  std::shared_ptr<const NormalisedField> field;
  std::string description = "{}";
};

// How an objective's own field is made (jm's and jr's: dexterity/dexterity_objectives.h). A plan makes
// it once, for every case of the objective; Cost is checked against the limits before anything runs.
class PlaneFieldMaker {
 public:
  virtual ~PlaneFieldMaker() = default;
  virtual ResourceEstimate Cost(const TaskPlaneModel& plane, const PlaneFieldOptions& options) const = 0;
  virtual PlaneField Make(const TaskPlaneModel& plane, const PlaneFieldOptions& options) const = 0;
};

struct ObjectiveSpec {
  std::string name = "j1";       // the label: the objective's name in the results and its files' names
  std::string objective = "j1";  // its registry entry's name
  bool weighted = false;         // false: J1 = L; true: γ L + (1−γ) · the field term of `form`
  bool weighs_density = false;   // the field is the plan's density p̃ (j2), else `measure`
  double gamma = 1.0;            // weighted: weight of the joint distance, in [0, 1]
  J2Form form = J2Form::kNode;
  double length_scale = 0.1;  // integral form: ℓ [m]
  // The own field's maker (jm, jr; null for j1 and j2), and the field, attached by the plan once the
  // plane is known.
  std::shared_ptr<const PlaneFieldMaker> field_maker;
  std::shared_ptr<const NormalisedField> measure;

  // The motion cost does not depend on the direction (j1 and the integral forms; the node form
  // charges the motion's end).
  bool Symmetric() const { return !weighted || form == J2Form::kIntegral; }
  // w of the admissible heuristics: every cost is at least w·J1 (1 for j1, γ for the others, whose
  // field terms are ≥ 0).
  double HeuristicWeight() const { return weighted ? gamma : 1.0; }
  // The cost depends on the joints and the plan's density only (j1, j2): the planners get its
  // motion-cost bounds and, in the node form, the density cached on each state.
  bool WeighsOnlyDensity() const { return !weighted || weighs_density; }
};

// "node" or "integral".
const char* FormName(J2Form form);

using ObjectiveEntry = Registry<ObjectiveSpec>::Entry;
// The entries of j1 and j2 (the table above).
ObjectiveEntry J1Objective();
ObjectiveEntry J2Objective();
// The entry of a field objective: `name`, `help`, the options gamma, form and length_scale (their
// help names the field as `symbol`), and the field's maker (null: the plan's density, as j2).
ObjectiveEntry FieldObjective(const std::string& name, const std::string& help, const std::string& symbol,
                              std::shared_ptr<const PlaneFieldMaker> maker);
// A j2 spec (code and tests; configs go through the registry).
ObjectiveSpec DensityObjective(double gamma, J2Form form, double length_scale);
// The objective of a selection from `objectives` (dexterity/objective_registry.h Objectives()), its
// label set; length_scale 0 becomes `default_length_scale`.
ObjectiveSpec MakeObjective(const Registry<ObjectiveSpec>& objectives, const Selection& selection,
                            double default_length_scale);

// One sample of a motion or path: the joints and the end-effector point (base frame, metres).
struct MotionSample {
  Eigen::VectorXd joints;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

double JointDistance(const std::vector<MotionSample>& samples);
// The cost of one motion; `density` (p̃) is required when the spec weighs it, `spec.measure` for the
// other field objectives.
double MotionCost(const ObjectiveSpec& spec, const NormalisedField* density, const std::vector<MotionSample>& samples);

// One entry of `objectives:`: a name ("j1") or {name, option: value | [values], …}; one objective per
// combination. An unknown name, option or value (γ outside [0, 1], a form that is not node or
// integral) is an InputError naming the key and the value; so is the old form {name, cost: …} (one
// line naming the new one). `default_length_scale` is the range. The measure of jm and jr is left null.
std::vector<ObjectiveSpec> ObjectivesFromConfig(const Registry<ObjectiveSpec>& objectives, const ConfigNode& node,
                                                double default_length_scale);

}  // namespace wsd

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
// The objectives are one registry of core/registry.h (Objectives()), chosen in a config's list
// `objectives:` with the entries' options, list values expanding:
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
#include "wsd/planning/scalar_field.h"

namespace wsd {

class ConfigNode;

enum class CostKind { kJ1, kJ2, kJm, kJr };
enum class J2Form { kNode, kIntegral };  // the form of j2, jm and jr

struct ObjectiveSpec {
  std::string name = "j1";  // the label: the objective's name in the results and its files' names
  CostKind kind = CostKind::kJ1;
  double gamma = 1.0;  // j2, jm, jr: weight of the joint distance, in [0, 1]
  J2Form form = J2Form::kNode;
  double length_scale = 0.1;  // integral form: ℓ [m]
  // jm, jr: m̃, attached by the caller once the plane is known (the config names only the kind).
  std::shared_ptr<const NormalisedField> measure;

  // The motion cost does not depend on the direction (j1 and the integral forms; the node form
  // charges the motion's end).
  bool Symmetric() const { return kind == CostKind::kJ1 || form == J2Form::kIntegral; }
  // w of the admissible heuristics: every cost is at least w·J1 (1 for j1, γ for the others, whose
  // field terms are ≥ 0).
  double HeuristicWeight() const { return kind == CostKind::kJ1 ? 1.0 : gamma; }
};

// The registry name of each kind ("j1", "j2", "jm", "jr").
const char* CostKindName(CostKind kind);
// "node" or "integral".
const char* FormName(J2Form form);

// Every objective, its options and help (the table above).
const Registry<ObjectiveSpec>& Objectives();
// The objective of a selection from Objectives(), its label set; length_scale 0 becomes
// `default_length_scale`.
ObjectiveSpec MakeObjective(const Selection& selection, double default_length_scale);

// One sample of a motion or path: the joints and the end-effector point (base frame, metres).
struct MotionSample {
  Eigen::VectorXd joints;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

double JointDistance(const std::vector<MotionSample>& samples);
// The cost of one motion; `density` (p̃) is required for j2 only, `spec.measure` for jm and jr.
double MotionCost(const ObjectiveSpec& spec, const NormalisedField* density, const std::vector<MotionSample>& samples);

// One entry of `objectives:`: a name ("j1") or {name, option: value | [values], …}; one objective per
// combination. An unknown name, option or value (γ outside [0, 1], a form that is not node or
// integral) is an InputError naming the key and the value; so is the old form {name, cost: …} (one
// line naming the new one). `default_length_scale` is the range. The measure of jm and jr is left null.
std::vector<ObjectiveSpec> ObjectivesFromConfig(const ConfigNode& node, double default_length_scale);

}  // namespace wsd

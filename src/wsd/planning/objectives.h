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
// All are ≥ 0 because p̃, m̃ ≤ 1 (NormalisedDensity clamps log ≤ 0). A path's cost is the sum over its
// motions. The OMPL OptimizationObjective wrapping these lives in rrt_star.cc, private to this family.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "wsd/planning/density_field.h"

namespace wsd {

class ConfigNode;

enum class CostKind { kJ1, kJ2, kJm, kJr };
enum class J2Form { kNode, kIntegral };  // the form of j2, jm and jr

struct ObjectiveSpec {
  std::string name = "j1";  // the planner's name in the results
  CostKind kind = CostKind::kJ1;
  double gamma = 1.0;  // j2, jm, jr: weight of the joint distance, in [0, 1]
  J2Form form = J2Form::kNode;
  double length_scale = 0.1;  // integral form: ℓ [m]
  // jm, jr: m̃, attached by the caller once the plane is known (the config names only the kind).
  std::shared_ptr<const NormalisedDensity> measure;
};

// The config name of each kind ("j1", "j2", "jm", "jr").
const char* CostKindName(CostKind kind);

// One sample of a motion or path: the joints and the end-effector point (base frame, metres).
struct MotionSample {
  Eigen::VectorXd joints;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

double JointDistance(const std::vector<MotionSample>& samples);
// The cost of one motion; `density` (p̃) is required for j2 only, `spec.measure` for jm and jr.
double MotionCost(const ObjectiveSpec& spec, const NormalisedDensity* density,
                  const std::vector<MotionSample>& samples);

// A planner entry {name, cost: j1 | j2 | jm | jr, gamma, form: node | integral, length_scale}; γ
// outside [0, 1], an unknown cost or form is an InputError naming the key. `default_length_scale` is
// the range. The measure of jm and jr is left null.
ObjectiveSpec ObjectiveFromConfig(const ConfigNode& node, double default_length_scale);

}  // namespace wsd

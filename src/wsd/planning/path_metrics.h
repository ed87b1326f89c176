// Measures of a planned path that favour neither planner: costs over the path resampled
// at a uniform task-space spacing, density and dexterity along it.
//
// ResampleByArcLength walks the dense path (samples at the check resolution) by the task-space arc
// length of the end-effector points and takes a waypoint every `spacing` metres plus the last point;
// joints and points are interpolated linearly between the dense samples around each arc length.
//
// For resampled waypoints w_0 … w_m (joints θ_k, points x_k):
//   J1          = Σ_k ‖θ_{k+1} − θ_k‖
//   J2          = Σ_k [γ ‖θ_{k+1} − θ_k‖ − (1−γ) log p̃(x_{k+1})]   (eq. 3 with the j2 planner's γ)
//   J2_nodes    = the same sum over the planner's own nodes
//   J2_integral = the integral form of objectives.h over the dense path
// and at every waypoint: radius from the base axis √(x² + y²), p̃(x), Yoshikawa manipulability
// √det(JJᵀ) and inverse condition number σ_min/σ_max of the chain's task Jacobian.
#pragma once

#include <vector>

#include "wsd/kinematics/chain.h"
#include "wsd/planning/objectives.h"
#include "wsd/planning/scalar_field.h"

namespace wsd {

struct WaypointDexterity {
  double radius = 0.0, density = 0.0, manipulability = 0.0, inverse_condition = 0.0;
};

struct PathMetrics {
  double j1 = NAN, j2 = NAN, j2_nodes = NAN, j2_integral = NAN;
  int waypoints = 0;
  double length = 0.0;  // task-space arc length [m]
  double min_radius = NAN, mean_radius = NAN, mean_density = NAN;
  double mean_manipulability = NAN, min_manipulability = NAN, mean_inverse_condition = NAN;
};

std::vector<MotionSample> ResampleByArcLength(const std::vector<MotionSample>& dense, double spacing);

WaypointDexterity DexterityAt(const Chain& chain, const NormalisedField* density, const MotionSample& sample);

// `j2` is the j2 planner's spec (γ, ℓ); `density` may be null (J2 terms stay NaN).
PathMetrics EvaluatePath(const Chain& chain, const std::vector<MotionSample>& dense,
                         const std::vector<MotionSample>& nodes, const ObjectiveSpec& j2,
                         const NormalisedField* density, double spacing);

}  // namespace wsd

// Dexterity measures as fields of the end-effector point, for the planners' jm and jr costs
// (planning/objectives.h) and for scoring paths: each is a ScalarField (planning/scalar_field.h)
// whose "log density" is the log of the measure, floored so that −log stays finite:
//
//   ManipulabilityField   log max(w(x), floor), w = √det(JJᵀ) on `branch` at the task pose (x, R_task)
//                         (the planner's branch: on the task plane it is the path's own configuration);
//                         floor where the branch does not reach x;
//   GridField             log max(v(x), floor), v bilinear in a plane map (plane_maps.h) — the
//                         reachability index, too costly to evaluate per motion sample, is planned on
//                         ReachabilityMap at `step` with `orientations` rotations; outside the grid: floor.
//
// ManipulabilityMeasure and ReachabilityMeasure build the normalised field m̃ = m / max m of the jm and
// jr objectives (dexterity_objectives.h) on a task plane
// (docs/mathematics.md, "Dexterity objectives"):
//   jm  ManipulabilityField on the plane's start branch at the start's tool orientation — exact at
//       every point (one analytic IK and one Jacobian per sample); max m by MaximiseLogField over
//       the plane's annulus (the search of scalar_field.h, as for p̃); floored at
//       kMeasureFloor · max m, so −log m̃ ≤ −log kMeasureFloor ≈ 6.9 (w vanishes at singularities).
//   jr  GridField of R on the grid of side `step` covering the annulus (half-width step·⌈ρ_max/step⌉;
//       R costs milliseconds a point at 512 orientations, too much per motion sample), floored at
//       half of one orientation; max m = the largest grid value. Bilinear interpolation of R is off
//       by at most the oscillation of R over one cell; a regular subset of the cell centres inside
//       the annulus (~400) is evaluated exactly and the largest and mean error are reported.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "wsd/dexterity/plane_maps.h"
#include "wsd/kinematics/dexterity.h"
#include "wsd/planning/objectives.h"
#include "wsd/planning/scalar_field.h"
#include "wsd/planning/task_plane.h"

namespace wsd {

class ManipulabilityField : public ScalarField {
 public:
  ManipulabilityField(const Chain& chain, const Eigen::Matrix3d& task_rotation, int branch, double floor);
  double LogValue(const Eigen::Vector3d& point) const override;

 private:
  Chain chain_;
  UrIk ik_;
  Eigen::Isometry3d pose_;
  int branch_;
  double log_floor_;
};

class GridField : public ScalarField {
 public:
  // values: one per grid point (PlaneGrid order); the plane's z is not checked.
  GridField(PlaneGrid grid, std::vector<double> values, double floor);
  double LogValue(const Eigen::Vector3d& point) const override;

 private:
  PlaneGrid grid_;
  std::vector<double> values_;
  double floor_;
};

// The reachability-index field of a task plane: R on a grid of half-width `half_width` (joint limits
// ±joint_limit), floored at half of one orientation (1 / (2 · orientations)).
std::shared_ptr<const ScalarField> ReachabilityField(const Chain& chain, double joint_limit, double plane_z,
                                                     double half_width, double step, int orientations);

constexpr double kMeasureFloor = 1e-3;

struct PlaneMeasure {
  std::shared_ptr<const NormalisedField> field;
  double max = 0.0;  // max m over the plane
  // jr only: the interpolation check described above.
  int check_points = 0;
  double max_error = 0.0, mean_error = 0.0;
};

// jm's field: manipulability on the plane's start branch (see above).
PlaneMeasure ManipulabilityMeasure(const TaskPlaneModel& plane);
// jr's field: R within the plane's joint limits on the grid of `options` (see above).
PlaneMeasure ReachabilityMeasure(const TaskPlaneModel& plane, const PlaneFieldOptions& options);

}  // namespace wsd

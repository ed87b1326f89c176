// Dexterity measures as fields of the end-effector point, for the planners' jm and jr costs
// (planning/objectives.h) and for scoring paths: each is a DensityField (planning/density_field.h)
// whose "log density" is the log of the measure, floored so that −log stays finite:
//
//   ManipulabilityField   log max(w(x), floor), w = √det(JJᵀ) on `branch` at the task pose (x, R_task)
//                         (the planner's branch: on the task plane it is the path's own configuration);
//                         floor where the branch does not reach x;
//   GridField             log max(v(x), floor), v bilinear in a plane map (plane_maps.h) — the
//                         reachability index, too costly to evaluate per motion sample, is planned on
//                         ReachabilityMap at `step` with `orientations` rotations; outside the grid: floor.
#pragma once

#include <memory>
#include <vector>

#include "wsd/dexterity/plane_maps.h"
#include "wsd/kinematics/dexterity.h"
#include "wsd/planning/density_field.h"

namespace wsd {

class ManipulabilityField : public DensityField {
 public:
  ManipulabilityField(const Chain& chain, const Eigen::Matrix3d& task_rotation, int branch, double floor);
  double LogDensity(const Eigen::Vector3d& point) const override;

 private:
  Chain chain_;
  UrIk ik_;
  Eigen::Isometry3d pose_;
  int branch_;
  double log_floor_;
};

class GridField : public DensityField {
 public:
  // values: one per grid point (PlaneGrid order); the plane's z is not checked.
  GridField(PlaneGrid grid, std::vector<double> values, double floor);
  double LogDensity(const Eigen::Vector3d& point) const override;

 private:
  PlaneGrid grid_;
  std::vector<double> values_;
  double floor_;
};

// The reachability-index field of a task plane: R on a grid of half-width `half_width` (joint limits
// ±joint_limit), floored at half of one orientation (1 / (2 · orientations)).
std::shared_ptr<const DensityField> ReachabilityField(const Chain& chain, double joint_limit, double plane_z,
                                                      double half_width, double step, int orientations);

}  // namespace wsd

// The ways of building a reachability map that `kind: reach-accuracy` measures on the same arm
// against an IK reference (docs/mathematics.md, "Reachability without inverse kinematics"), one
// registry entry each (core/registry.h):
//
//   ik-map       cell, orientations      the IK map of reachability-map tools (reuleaux, OpenRAVE): at
//                                        every cell centre, N by analytic IK (ik_count.h) for a
//                                        near-uniform set of rotations (SuperFibonacciRotations);
//                                        S = their mean N, R = the fraction reached; a pose is
//                                        reachable when its cell's nearest rotation of the set is
//   fk-hits      cell, samples,          forward-kinematics hit counts (RM4D, scikit-robot): the
//                orientation_cells       unweighted reach map; R = R_bins; a pose is reachable when
//                                        its pose cell holds a hit (no S: hits count Σ 1/w)
//   weighted-fk  cell, samples,          the manipulability-weighted map (reach_map.h): S, R = R_bins,
//                orientation_cells,      and a pose reachable when its pose cell holds weight (threshold
//                threshold               0) or when the cell's N is at least `threshold`
//   maxent       order, samples          the maximum-entropy density of the weighted moments
//                                        (monte-carlo, `samples`): S(x) = solution_count_scale · p(x);
//                                        no R, no pose classification
#pragma once

#include <Eigen/Core>
#include <optional>

#include "wsd/core/registry.h"
#include "wsd/kinematics/chain.h"

namespace wsd {

class ReachMethod {
 public:
  virtual ~ReachMethod() = default;
  // Builds the map of `chain` (the timed part).
  virtual void Build(const Chain& chain) = 0;
  // The memory the built map holds [bytes].
  virtual double bytes() const = 0;
  // S and R at a tool point, and whether a pose is reachable; empty where the method has none.
  virtual std::optional<double> SolutionCount(const Eigen::Vector3d& point) const = 0;
  virtual std::optional<double> Coverage(const Eigen::Vector3d&) const { return std::nullopt; }
  virtual std::optional<bool> Reachable(const Eigen::Vector3d&, const Eigen::Matrix3d&) const { return std::nullopt; }
};

const Registry<ReachMethod>& ReachMethods();

}  // namespace wsd

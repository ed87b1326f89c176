// Dexterity measures on a regular grid of a horizontal task plane z = z0 (kinematics/dexterity.h for
// the kinematic measures; experiments/dexterity_maps):
//
//   grid             points (x_i, y_j, z0), x_i = −h + i·step, y_j = −h + j·step, i, j = 0 … ⌊2h/step⌋,
//                    index j·nx + i (x fastest);
//   density          p̃(x) = p(x) / max_grid p, p the Gaussian-mixture density (AGM-HOM fit);
//   density_mc       its Monte Carlo reference: N configurations θ ~ U(limits) of the chain, c_ij of
//                    whose points fall in the box step × step × slab around grid point ij, so that
//                    p̂_ij = c_ij / (N · step² · slab), normalised by its grid maximum;
//   solution_count_mc the same slabs summing the manipulability w of their samples: the mean IK
//                    solution count S, normalised by its grid maximum;
//   reach_density    the reachability density (a density method with weight: manipulability, e.g.
//                    maxent), normalised as `density`;
//   reachability     R(x) over an orientation set;  branches, manipulability, inverse_condition (best
//                    over the branches) and manipulability_branch, inverse_condition_branch (on the
//                    planner's branch) at the task orientation.
// Every map is computed row by row in parallel (core/parallel.h); each value depends on its point only,
// and the Monte Carlo counts on (seed, chunk) only, so the maps are the same for any thread count.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "wsd/density/density.h"
#include "wsd/kinematics/dexterity.h"
#include "wsd/kinematics/pose_weight.h"

namespace wsd {

struct PlaneGrid {
  double z = 0.0, step = 0.02, half_width = 1.5;
  int nx() const { return static_cast<int>(std::floor(2.0 * half_width / step + 1e-9)) + 1; }
  long long size() const { return static_cast<long long>(nx()) * nx(); }
  Eigen::Vector3d Point(long long index) const {
    return Eigen::Vector3d(-half_width + (index % nx()) * step, -half_width + (index / nx()) * step, z);
  }
};

// The measure names, in the order of the maps' CSV columns.
const std::vector<std::string>& DexterityMeasureNames();

// p / max p on the grid.
std::vector<double> DensityMap(const Density& density, const PlaneGrid& grid);
// The Monte Carlo slab reference above; samples ≥ 1, slab > 0. With the manipulability weight the
// slab sums w instead of counting (fixed point, kinematics/pose_weight.h), which gives the mean IK
// solution count S normalised by its grid maximum (docs/mathematics.md, "Reachability without
// inverse kinematics"): the measure solution_count_mc.
std::vector<double> MonteCarloDensityMap(const Chain& chain, const PlaneGrid& grid, double slab, long long samples,
                                         std::uint64_t seed, SampleWeight weight = SampleWeight::kNone);
// These two on the grid rows first_row … first_row + rows − 1 (rows < 0: to the last row), their
// points in grid order: the values do not depend on how the grid is cut into row blocks.
std::vector<double> ReachabilityMap(const UrDexterity& dexterity, const PlaneGrid& grid,
                                    const std::vector<Eigen::Matrix3d>& rotations, int first_row = 0, int rows = -1);
std::vector<PointDexterity> TaskOrientationMap(const UrDexterity& dexterity, const PlaneGrid& grid,
                                               const Eigen::Matrix3d& task_rotation, int branch, int first_row = 0,
                                               int rows = -1);

}  // namespace wsd

// Solution-count and capability maps without inverse kinematics (docs/mathematics.md,
// "Reachability without inverse kinematics"; files: docs/formats.md, "Reach maps").
//
// N joint samples q ~ U(Q) (pseudo or Sobol), each weighted by w(q) = √det(J Jᵀ)
// (kinematics/pose_weight.h), binned by the tool point into cubic position cells of edge h and by
// the tool rotation into the equal-volume cells of an OrientationGrid. By the co-area identity
//     S(cell)    = |Q| · (W_cell / N) / (h^r · Vol SO(d))          the mean IK solution count,
//     N(cell, k) = |Q| · (W_cell,k / N) / (h^r · Vol SO(d) / K)    the solution count per pose cell,
// W the sum of w over the samples in the cell: averages over the cell of S(x) and N(x, R), exact in
// expectation. S's standard error is the i.i.d. one of the sample mean of w 1(cell). R_bins is the
// fraction of the K orientation cells that hold a weighted hit. Without the weight (`none`) the
// counts are FK hits and S is E_R[Σ_solutions 1/w] instead (the plain workspace density times
// |Q| / Vol SO(d)).
//
// Sums are integers — hits, and w in fixed point w · 2^scale_bits — so that chunks add exactly in
// any order: a map depends on its options alone, not on the thread count, and two maps of the same
// grid and scale add exactly.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "wsd/core/resource_limits.h"
#include "wsd/kinematics/chain.h"
#include "wsd/kinematics/pose_weight.h"
#include "wsd/moments/joint_samples.h"
#include "wsd/reach/orientation_grid.h"

namespace wsd {

struct ReachMapOptions {
  double cell = 0.05;            // position cell edge h [m]
  long long samples = 10000000;  // N
  std::uint64_t seed = 1;
  Sampler sampler = Sampler::kPseudo;
  long long orientation_cells = 72;  // K (0: no capability map, no R_bins)
  SampleWeight weight = SampleWeight::kManipulability;
};

// Cubic cells of edge `cell` over the chain's reach box (kinematics/reach_box.h), their faces at
// multiples of the edge; planar chains have one layer (shape[2] = 1).
struct PositionGrid {
  int dim = 3;
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();
  double cell = 0.0;
  std::array<long long, 3> shape = {1, 1, 1};

  static PositionGrid ForChain(const Chain& chain, double cell);
  long long size() const { return shape[0] * shape[1] * shape[2]; }
  // The index (ix · shape[1] + iy) · shape[2] + iz of a point's cell (C order, z fastest), −1 outside.
  long long IndexOf(double x, double y, double z) const;
  Eigen::Vector3d Centre(long long index) const;
  double CellVolume() const;  // h^r
};

struct ReachMap {
  PositionGrid grid;
  int orientation_cells = 0;  // K (0: none)
  ReachMapOptions options;
  double joint_box_volume = 0.0, rotation_group_volume = 0.0;
  int scale_bits = 0;                           // W = weight_sum · 2^−scale_bits
  std::vector<std::int64_t> hits;               // per position cell
  std::vector<std::int64_t> weight_sum;         // per position cell, fixed point
  std::vector<std::int64_t> weight_square_sum;  // per position cell, fixed point 2^−2 scale_bits
  std::vector<std::int64_t> pose_weight_sum;    // per position cell × K (cell-major), fixed point

  double Weight(std::int64_t fixed) const;  // fixed · 2^−scale_bits
  double SolutionCount(long long cell) const;
  double SolutionCountStderr(long long cell) const;
  double OrientationCoverage(long long cell) const;  // R_bins
  double PoseSolutionCount(long long cell, int orientation) const;
};

// What a map holds (bytes) and does (operations), for the resource guard (docs/limits.md).
ResourceEstimate ReachMapCost(const Chain& chain, const ReachMapOptions& options);
// Checks the options for `chain` (InputErrors keyed by the option name, empty source): a cell > 0,
// samples >= 1, a valid K, the weight's chain.
void ValidateReachMapOptions(const Chain& chain, const ReachMapOptions& options);
// The map (options valid). Interrupts (core/interrupt.h) are honoured between chunks.
ReachMap BuildReachMap(const Chain& chain, const ReachMapOptions& options);

}  // namespace wsd

#include "wsd/dexterity/plane_maps.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "wsd/core/errors.h"
#include "wsd/core/parallel.h"
#include "wsd/core/rng.h"
#include "wsd/kinematics/batch_fk.h"

namespace wsd {
namespace {

constexpr long long kChunk = 1 << 16;  // Monte Carlo samples per independently seeded chunk
constexpr int kBatch = 256;            // samples per structure-of-arrays batch

void NormaliseByMaximum(std::vector<double>* values) {
  const double largest = *std::max_element(values->begin(), values->end());
  if (largest > 0.0) {
    for (double& value : *values) value /= largest;
  }
}

}  // namespace

const std::vector<std::string>& DexterityMeasureNames() {
  static const std::vector<std::string> names = {
      "density",           "density_mc",        "reachability",          "branches",
      "manipulability",    "inverse_condition", "manipulability_branch", "inverse_condition_branch",
      "solution_count_mc", "reach_density"};
  return names;
}

std::vector<double> DensityMap(const Density& density, const PlaneGrid& grid) {
  Eigen::MatrixXd points(grid.size(), 3);
  for (long long k = 0; k < grid.size(); ++k) points.row(k) = grid.Point(k).transpose();
  const Eigen::VectorXd logs = density.LogDensities(points);
  std::vector<double> values(grid.size());
  for (long long k = 0; k < grid.size(); ++k) values[k] = std::exp(logs[k]);
  NormaliseByMaximum(&values);
  return values;
}

std::vector<double> MonteCarloDensityMap(const Chain& chain, const PlaneGrid& grid, double slab, long long samples,
                                         std::uint64_t seed, SampleWeight weight) {
  WSD_CHECK(slab > 0.0 && samples >= 1, "a positive slab and sample count");
  const int nx = grid.nx(), dof = chain.dof();
  const long long chunks = (samples + kChunk - 1) / kChunk;
  const bool weighted = weight == SampleWeight::kManipulability;
  if (weighted) RequireWeightableChain(chain, "", "weight");
  const double scale = weighted ? std::ldexp(1.0, WeightScaleBits(chain, samples)) : 1.0;
  std::vector<std::vector<long long>> counts(WorkerCount(), std::vector<long long>(grid.size(), 0));
  ParallelFor(chunks, [&](long long chunk, int worker) {
    Xoshiro256 random(seed, static_cast<std::uint64_t>(chunk));
    std::vector<double> theta(dof * kBatch), x(kBatch), y(kBatch), z(kBatch), w(weighted ? kBatch : 0);
    std::optional<BatchPoseWeights> pose_weights;
    if (weighted) pose_weights.emplace(chain, kBatch);
    const long long end = std::min(samples, (chunk + 1) * kChunk);
    for (long long first = chunk * kChunk; first < end; first += kBatch) {
      const int count = static_cast<int>(std::min<long long>(kBatch, end - first));
      for (int i = 0; i < dof; ++i) {
        const double lower = chain.joint(i).lower, width = chain.joint(i).upper - lower;
        for (int s = 0; s < count; ++s) theta[i * kBatch + s] = lower + width * random.Uniform();
      }
      if (weighted) {
        pose_weights->Compute(theta.data(), kBatch, count, x.data(), y.data(), z.data(), w.data());
      } else {
        BatchPositions(chain, theta.data(), kBatch, count, x.data(), y.data(), z.data());
      }
      for (int s = 0; s < count; ++s) {
        if (std::abs(z[s] - grid.z) > 0.5 * slab) continue;
        const long long i = std::lround((x[s] + grid.half_width) / grid.step);
        const long long j = std::lround((y[s] + grid.half_width) / grid.step);
        if (i >= 0 && i < nx && j >= 0 && j < nx)
          counts[worker][j * nx + i] += weighted ? static_cast<long long>(w[s] * scale + 0.5) : 1;
      }
    }
  });
  std::vector<double> density(grid.size(), 0.0);
  const double volume = grid.step * grid.step * slab;
  for (long long k = 0; k < grid.size(); ++k) {
    long long total = 0;
    for (const std::vector<long long>& worker_counts : counts) total += worker_counts[k];
    density[k] = total / (static_cast<double>(samples) * volume);
  }
  NormaliseByMaximum(&density);
  return density;
}

std::vector<double> ReachabilityMap(const UrDexterity& dexterity, const PlaneGrid& grid,
                                    const std::vector<Eigen::Matrix3d>& rotations, int first_row, int rows) {
  const int nx = grid.nx();
  if (rows < 0) rows = nx - first_row;
  WSD_CHECK(first_row >= 0 && first_row + rows <= nx, "grid rows within the grid");
  std::vector<double> index(static_cast<size_t>(rows) * nx);
  ParallelFor(rows, [&](long long row, int) {
    for (int i = 0; i < nx; ++i)
      index[row * nx + i] = dexterity.ReachabilityIndex(grid.Point((first_row + row) * nx + i), rotations);
  });
  return index;
}

std::vector<PointDexterity> TaskOrientationMap(const UrDexterity& dexterity, const PlaneGrid& grid,
                                               const Eigen::Matrix3d& task_rotation, int branch, int first_row,
                                               int rows) {
  const int nx = grid.nx();
  if (rows < 0) rows = nx - first_row;
  WSD_CHECK(first_row >= 0 && first_row + rows <= nx, "grid rows within the grid");
  std::vector<PointDexterity> map(static_cast<size_t>(rows) * nx);
  ParallelFor(rows, [&](long long row, int) {
    for (int i = 0; i < nx; ++i)
      map[row * nx + i] = dexterity.At(grid.Point((first_row + row) * nx + i), task_rotation, branch);
  });
  return map;
}

}  // namespace wsd

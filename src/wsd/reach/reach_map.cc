#include "wsd/reach/reach_map.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>

#include "wsd/core/errors.h"
#include "wsd/core/parallel.h"
#include "wsd/kinematics/reach_box.h"

namespace wsd {
namespace {

constexpr double kMaxCells = 2e9;  // position cells (and position × orientation cells) of one map

// The fixed-point exponent: hits for unweighted maps (0), else WeightScaleBits.
int ScaleBits(const Chain& chain, const ReachMapOptions& options) {
  return options.weight == SampleWeight::kNone ? 0 : WeightScaleBits(chain, options.samples);
}

constexpr int kPartialMaps = 4;  // the most partial position grids of one build

// One chunk's pose cells and weights: what the capability array adds under its lock.
struct ChunkBins {
  explicit ChunkBins(long long capacity) : cell(capacity), orientation(capacity), weight(capacity) {}
  std::vector<long long> cell;
  std::vector<int> orientation;
  std::vector<std::int64_t> weight;
  long long size = 0;
};

// The cells of `count` points (−1 outside the grid) and their weights in fixed point, in loops the
// compiler vectorises.
void BinPositions(const PositionGrid& grid, const double* x, const double* y, const double* z, const double* w,
                  int count, double scale, long long* cell, std::int64_t* fixed, std::int64_t* square) {
  const double inverse = 1.0 / grid.cell;
  const double lx = grid.lower[0], ly = grid.lower[1], lz = grid.lower[2];
  const long long nx = grid.shape[0], ny = grid.shape[1], nz = grid.shape[2];
  const bool planar = grid.dim == 2;
#pragma omp simd
  for (int s = 0; s < count; ++s) {
    const double u = (x[s] - lx) * inverse, v = (y[s] - ly) * inverse, t = planar ? 0.0 : (z[s] - lz) * inverse;
    const long long ix = static_cast<long long>(u), iy = static_cast<long long>(v), iz = static_cast<long long>(t);
    const bool inside = u >= 0.0 && v >= 0.0 && t >= 0.0 && ix < nx && iy < ny && iz < nz;
    cell[s] = inside ? (ix * ny + iy) * nz + iz : -1;
    const double weight = w == nullptr ? 1.0 : w[s];
    fixed[s] = static_cast<std::int64_t>(weight * scale + 0.5);
    square[s] = static_cast<std::int64_t>(weight * weight * scale * scale + 0.5);
  }
}

// The position cell's three sums side by side, so one sample touches one cache line.
struct CellSums {
  std::int64_t hits = 0, weight = 0, square = 0;
};

}  // namespace

PositionGrid PositionGrid::ForChain(const Chain& chain, double cell) {
  const ReachBox box = ChainReachBox(chain);
  PositionGrid grid;
  grid.dim = chain.task_dim();
  grid.cell = cell;
  for (int a = 0; a < grid.dim; ++a) {  // cells at multiples of h, so maps of one h align
    const double first = std::floor(box.lower[a] / cell), last = std::ceil(box.upper[a] / cell);
    grid.lower[a] = first * cell;
    grid.shape[a] = std::max(1LL, static_cast<long long>(last - first));
  }
  return grid;
}

long long PositionGrid::IndexOf(double x, double y, double z) const {
  const double point[3] = {x, y, z};
  long long index = 0;
  for (int a = 0; a < 3; ++a) {
    long long i = 0;
    if (a < dim) {
      const double u = (point[a] - lower[a]) / cell;
      if (!(u >= 0.0 && u < static_cast<double>(shape[a]))) return -1;  // also NaN, before any cast
      i = std::min(static_cast<long long>(u), shape[a] - 1);
    }
    index = index * shape[a] + i;
  }
  return index;
}

Eigen::Vector3d PositionGrid::Centre(long long index) const {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int a = 2; a >= 0; --a) {
    const long long i = index % shape[a];
    index /= shape[a];
    if (a < dim) centre[a] = lower[a] + (i + 0.5) * cell;
  }
  return centre;
}

double PositionGrid::CellVolume() const { return std::pow(cell, dim); }

double ReachMap::Weight(std::int64_t fixed) const { return std::ldexp(static_cast<double>(fixed), -scale_bits); }

double ReachMap::SolutionCount(long long cell) const {
  const double n = static_cast<double>(options.samples);
  return joint_box_volume * (Weight(weight_sum[cell]) / n) / (grid.CellVolume() * rotation_group_volume);
}

double ReachMap::SolutionCountStderr(long long cell) const {
  const double n = static_cast<double>(options.samples);
  if (n < 2) return 0.0;
  const double mean = Weight(weight_sum[cell]) / n;
  const double square = std::ldexp(static_cast<double>(weight_square_sum[cell]), -2 * scale_bits) / n;
  const double spread = std::sqrt(std::max(0.0, square - mean * mean) / (n - 1.0));
  return joint_box_volume * spread / (grid.CellVolume() * rotation_group_volume);
}

double ReachMap::OrientationCoverage(long long cell) const {
  if (orientation_cells == 0) return 0.0;
  const std::int64_t* row = pose_weight_sum.data() + cell * orientation_cells;
  const long covered = std::count_if(row, row + orientation_cells, [](std::int64_t value) { return value > 0; });
  return static_cast<double>(covered) / orientation_cells;
}

double ReachMap::PoseSolutionCount(long long cell, int orientation) const {
  const double n = static_cast<double>(options.samples);
  const double weight = Weight(pose_weight_sum[cell * orientation_cells + orientation]);
  return joint_box_volume * (weight / n) / (grid.CellVolume() * rotation_group_volume / orientation_cells);
}

ResourceEstimate ReachMapCost(const Chain& chain, const ReachMapOptions& options) {
  const PositionGrid grid = PositionGrid::ForChain(chain, options.cell);
  const double cells = static_cast<double>(grid.size());
  // The map, up to kPartialMaps partial position grids, and the capability array.
  const double bytes = cells * (24.0 * (1 + kPartialMaps) + 8.0 * static_cast<double>(options.orientation_cells));
  const double per_sample = 60.0 * chain.dof() + (options.orientation_cells > 0 ? 200.0 : 20.0);
  return {bytes, static_cast<double>(options.samples) * per_sample};
}

void ValidateReachMapOptions(const Chain& chain, const ReachMapOptions& options) {
  if (!(options.cell > 0.0) || !std::isfinite(options.cell))
    throw InputError("", "cell", ToText(options.cell), "the position cell edge must be a positive length in metres");
  if (options.samples < 1) throw InputError("", "samples", ToText(options.samples), "must be at least 1");
  if (options.orientation_cells != 0)
    OrientationGrid::Make(chain.planar(), options.orientation_cells, "", "orientation_cells");
  if (options.weight == SampleWeight::kManipulability) RequireWeightableChain(chain, "", "weight");
  const PositionGrid grid = PositionGrid::ForChain(chain, options.cell);
  const double cells = static_cast<double>(grid.shape[0]) * grid.shape[1] * grid.shape[2];
  if (cells * std::max(1LL, options.orientation_cells) > kMaxCells) {
    throw InputError("", "cell", ToText(options.cell),
                     "gives " + ToText(cells) + " position cells (x " + ToText(options.orientation_cells) +
                         " orientation cells), over the 2e9 a map may hold: take a coarser cell");
  }
}

ReachMap BuildReachMap(const Chain& chain, const ReachMapOptions& options) {
  ReachMap map;
  map.grid = PositionGrid::ForChain(chain, options.cell);
  map.options = options;
  map.orientation_cells = static_cast<int>(options.orientation_cells);
  map.joint_box_volume = JointBoxVolume(chain);
  map.rotation_group_volume = RotationGroupVolume(chain);
  map.scale_bits = ScaleBits(chain, options);
  const long long cells = map.grid.size();
  map.hits.assign(cells, 0);
  map.weight_sum.assign(cells, 0);
  map.weight_square_sum.assign(cells, 0);
  map.pose_weight_sum.assign(cells * map.orientation_cells, 0);
  const bool weighted = options.weight == SampleWeight::kManipulability;
  const bool capability = map.orientation_cells > 0;
  const OrientationGrid orientations =
      capability ? OrientationGrid::Make(chain.planar(), map.orientation_cells, "", "orientation_cells")
                 : OrientationGrid::Make(chain.planar(), chain.planar() ? 1 : 72, "", "orientation_cells");
  const double scale = std::ldexp(1.0, map.scale_bits);
  // Position sums go straight into one of at most kPartialMaps partial grids (a worker keeps to
  // its own while there are no more workers than grids); pose sums, cells × K, are buffered per
  // worker (up to one chunk's worth) and added to the one capability array under its lock. Integer sums: any order,
  // same map.
  const int partial_count = std::min(WorkerCount(), kPartialMaps);
  std::vector<std::vector<CellSums>> partials(partial_count);
  std::vector<std::mutex> partial_locks(partial_count);
  std::mutex capability_lock;
  std::vector<std::optional<ChunkBins>> worker_bins(WorkerCount());  // reused group after group
  // Chunks are drawn a group at a time (joint_samples.h); integer sums make the grouping invisible.
  const std::vector<ChunkGroup> groups = SampleChunkGroups(options.samples, SampleGroupLanes(options.samples));
  ParallelFor(static_cast<long long>(groups.size()), [&](long long g, int worker) {
    const ChunkGroup group = groups[g];
    const long long count = SamplesInChunk(options.samples, group.first);
    JointSampleSource source(chain, options.sampler, options.seed, group);
    BatchPoseWeights pose_weights(chain, kSampleBatch);
    std::vector<std::vector<double>> theta(group.lanes, std::vector<double>(chain.dof() * kSampleBatch));
    double* theta_rows[kUniformLanes];
    for (int l = 0; l < group.lanes; ++l) theta_rows[l] = theta[l].data();
    std::vector<double> x(kSampleBatch), y(kSampleBatch), z(kSampleBatch), w(kSampleBatch);
    std::vector<std::vector<double>> rotation(9, std::vector<double>(kSampleBatch));
    double* rotation_rows[9];
    for (int e = 0; e < 9; ++e) rotation_rows[e] = rotation[e].data();
    std::vector<long long> cell(kSampleBatch);
    std::vector<int> orientation(kSampleBatch);
    std::vector<std::int64_t> fixed(kSampleBatch), square(kSampleBatch);
    if (capability && !worker_bins[worker]) worker_bins[worker].emplace(kSampleChunk);
    ChunkBins* bins = capability ? &*worker_bins[worker] : nullptr;
    // The buffered pose sums into the capability array, under its lock.
    auto flush = [&] {
      const std::lock_guard<std::mutex> guard(capability_lock);
      for (long long i = 0; i < bins->size; ++i)
        map.pose_weight_sum[bins->cell[i] * map.orientation_cells + bins->orientation[i]] += bins->weight[i];
      bins->size = 0;
    };
    if (bins != nullptr) bins->size = 0;
    const int partial = worker % partial_count;
    const std::lock_guard<std::mutex> partial_guard(partial_locks[partial]);
    if (partials[partial].empty()) partials[partial].resize(cells);
    CellSums* sums = partials[partial].data();
    for (long long done = 0; done < count; done += kSampleBatch) {
      const int n = static_cast<int>(std::min<long long>(kSampleBatch, count - done));
      source.Next(n, theta_rows);
      for (int l = 0; l < group.lanes; ++l) {
        pose_weights.Compute(theta_rows[l], kSampleBatch, n, x.data(), y.data(), z.data(), w.data(),
                             capability ? rotation_rows : nullptr);
        BinPositions(map.grid, x.data(), y.data(), z.data(), weighted ? w.data() : nullptr, n, scale, cell.data(),
                     fixed.data(), square.data());
        if (bins != nullptr) {
          orientations.CellsOf(rotation_rows, n, orientation.data());
          if (bins->size + n > kSampleChunk) flush();
        }
        for (int s = 0; s < n; ++s) {
          if (cell[s] < 0) continue;  // only rounding at the reach box's faces
          CellSums& target = sums[cell[s]];
          ++target.hits;
          target.weight += fixed[s];
          target.square += square[s];
          if (bins != nullptr) {
            const long long at = bins->size++;
            bins->cell[at] = cell[s];
            bins->orientation[at] = orientation[s];
            bins->weight[at] = fixed[s];
          }
        }
      }
    }
    if (bins != nullptr) flush();
  });
  for (const std::vector<CellSums>& sums : partials) {
    if (sums.empty()) continue;
    for (long long c = 0; c < cells; ++c) {
      map.hits[c] += sums[c].hits;
      map.weight_sum[c] += sums[c].weight;
      map.weight_square_sum[c] += sums[c].square;
    }
  }
  return map;
}

}  // namespace wsd

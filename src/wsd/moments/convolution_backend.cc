#include "wsd/moments/convolution_backend.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "wsd/core/errors.h"
#include "wsd/core/parallel.h"
#include "wsd/moments/affine_moments.h"
#include "wsd/moments/quadrature_rules.h"

namespace wsd {
namespace {

// Point masses in structure-of-arrays form: the occupied cells of one grid.
struct PointMasses {
  std::vector<double> x, y, z, mass;
  size_t size() const { return mass.size(); }
};

PointMasses OccupiedCells(const MassLattice& grid) {
  PointMasses points;
  for (int ix = 0; ix < grid.counts[0]; ++ix)
    for (int iy = 0; iy < grid.counts[1]; ++iy)
      for (int iz = 0; iz < grid.counts[2]; ++iz) {
        const double mass = grid.mass[grid.Index(ix, iy, iz)];
        if (mass <= 0.0) continue;
        points.x.push_back(grid.Centre(0, ix));
        points.y.push_back(grid.Centre(1, iy));
        points.z.push_back(grid.Centre(2, iz));
        points.mass.push_back(mass);
      }
  return points;
}

// The fixed link step q = R p + t of a joint, in place (R = Rx(β) for DH and planar links).
void AffineStep(const RigidLink& link, PointMasses* points) {
  const Eigen::Vector3d& t = link.translation;
  if (link.gamma == 0.0 && link.delta == 0.0) {
    const double cos_a = std::cos(link.beta), sin_a = std::sin(link.beta);
    for (size_t s = 0; s < points->size(); ++s) {
      const double y = points->y[s], z = points->z[s];
      points->x[s] += t.x();
      points->y[s] = cos_a * y - sin_a * z + t.y();
      points->z[s] = sin_a * y + cos_a * z + t.z();
    }
    return;
  }
  const Eigen::Matrix3d r = link.Isometry().linear();
  for (size_t s = 0; s < points->size(); ++s) {
    const Eigen::Vector3d p = r * Eigen::Vector3d(points->x[s], points->y[s], points->z[s]) + t;
    points->x[s] = p.x();
    points->y[s] = p.y();
    points->z[s] = p.z();
  }
}

// A grid whose cell centres span [lower, upper] on each task axis with `cells` cells (one cell on
// an axis of zero extent).
MassLattice FitGrid(int dim, const std::array<double, 3>& lower, const std::array<double, 3>& upper, int cells) {
  MassLattice grid;
  grid.dim = dim;
  double scale = 0.0;
  for (int axis = 0; axis < dim; ++axis) scale = std::max({scale, std::fabs(lower[axis]), std::fabs(upper[axis])});
  for (int axis = 0; axis < dim; ++axis) {
    const double extent = upper[axis] - lower[axis];
    grid.origin[axis] = lower[axis];
    if (extent <= 1e-12 * (1.0 + scale)) continue;  // counts 1, cell size 1
    grid.counts[axis] = cells;
    grid.cell_size[axis] = extent / (cells - 1);
  }
  grid.mass.assign(grid.size(), 0.0);
  return grid;
}

// Cell-centre coordinate of position `value` on one axis: the lower cell and the weight of the
// upper one. An axis with one cell has inverse_size 0, so everything lands on cell 0.
struct AxisMap {
  double origin, inverse_size;
  int last;  // counts − 2 (the largest lower cell), 0 for one cell
  void Locate(double value, int* cell, double* upper_weight) const {
    const double f = (value - origin) * inverse_size;
    const int i = std::min(std::max(static_cast<int>(f), 0), last);
    *cell = i;
    *upper_weight = std::min(std::max(f - i, 0.0), 1.0);
  }
};

AxisMap MapOf(const MassLattice& grid, int axis) {
  const bool single = grid.counts[axis] == 1;
  return {grid.origin[axis], single ? 0.0 : 1.0 / grid.cell_size[axis], single ? 0 : grid.counts[axis] - 2};
}

// Fixed-point accumulation: a deposit of mass m adds round(m · 2^62) to a cell's integer. Every
// deposit is non-negative and all of them sum to about 1, so no cell exceeds 2^62 + (deposits)/2 <
// 2^63 and the integer sums are exact — independent of the order of the additions, hence of the
// chunking and of the thread count.
constexpr double kFixedScale = 4611686018427387904.0;  // 2^62
constexpr double kFixedUnit = 1.0 / kFixedScale;

// A non-negative mass already in units of 2^-62, rounded to the nearest integer.
inline std::int64_t Fixed(double units) { return static_cast<std::int64_t>(units + 0.5); }

// Deposits points [begin, end), each rotated to every angular node, onto `mass` (the grid's layout)
// in fixed point; `fixed_weights` are the angular weights times 2^62.
void Deposit(const MassLattice& grid, const PointMasses& points, size_t begin, size_t end,
             const std::vector<double>& cosines, const std::vector<double>& sines,
             const std::vector<double>& fixed_weights, std::int64_t* mass) {
  const AxisMap map_x = MapOf(grid, 0), map_y = MapOf(grid, 1), map_z = MapOf(grid, 2);
  const long long stride_x = grid.counts[0] > 1 ? static_cast<long long>(grid.counts[1]) * grid.counts[2] : 0;
  const long long stride_y = grid.counts[1] > 1 ? grid.counts[2] : 0;
  const long long stride_z = grid.counts[2] > 1 ? 1 : 0;
  for (size_t s = begin; s < end; ++s) {
    int iz;
    double tz;
    map_z.Locate(points.z[s], &iz, &tz);
    for (size_t j = 0; j < fixed_weights.size(); ++j) {
      const double x = cosines[j] * points.x[s] - sines[j] * points.y[s];
      const double y = sines[j] * points.x[s] + cosines[j] * points.y[s];
      int ix, iy;
      double tx, ty;
      map_x.Locate(x, &ix, &tx);
      map_y.Locate(y, &iy, &ty);
      const double m = points.mass[s] * fixed_weights[j];
      std::int64_t* cell = mass + grid.Index(ix, iy, iz);
      const double m00 = m * (1.0 - tx) * (1.0 - ty), m10 = m * tx * (1.0 - ty);
      const double m01 = m * (1.0 - tx) * ty, m11 = m * tx * ty;
      if (stride_z == 0) {
        cell[0] += Fixed(m00);
        cell[stride_x] += Fixed(m10);
        cell[stride_y] += Fixed(m01);
        cell[stride_x + stride_y] += Fixed(m11);
        continue;
      }
      const double below = 1.0 - tz;
      cell[0] += Fixed(m00 * below);
      cell[stride_x] += Fixed(m10 * below);
      cell[stride_y] += Fixed(m01 * below);
      cell[stride_x + stride_y] += Fixed(m11 * below);
      cell[stride_z] += Fixed(m00 * tz);
      cell[stride_x + stride_z] += Fixed(m10 * tz);
      cell[stride_y + stride_z] += Fixed(m01 * tz);
      cell[stride_x + stride_y + stride_z] += Fixed(m11 * tz);
    }
  }
}

}  // namespace

double MassLattice::CellVolume() const {
  double volume = 1.0;
  for (int axis = 0; axis < dim; ++axis) volume *= counts[axis] > 1 ? cell_size[axis] : 1.0;
  return volume;
}

namespace {

int GaussLegendreNodesFor(int order, double width) {
  // Average of f over [−1, 1] by the n-node rule: |error| <= 2^{2n} (n!)^4 / ((2n+1) ((2n)!)^3)
  // · max |f^{(2n)}|, and f = cos or sin(ω ξ) with ω = order · width / 2 has |f^{(2n)}| <= ω^{2n}.
  const double omega = 0.5 * order * width;
  if (omega <= 0.0) return 1;
  const double log_tolerance = std::log(1e-15), log_omega = std::log(omega);
  int n = 1;
  while (2 * n * std::log(2.0) + 4 * std::lgamma(n + 1.0) - std::log(2.0 * n + 1.0) - 3 * std::lgamma(2.0 * n + 1.0) +
             2 * n * log_omega >
         log_tolerance)
    ++n;
  return n;
}

}  // namespace

void AngularRule(const Joint& joint, double offset, int nodes, int order, std::vector<double>* angles,
                 std::vector<double>* weights) {
  const double width = joint.upper - joint.lower;
  const double turns = width / (2.0 * M_PI), whole = std::round(turns);
  if (whole >= 1.0 && std::fabs(turns - whole) <= 1e-9) {
    // θ mod 2π is uniform on one turn: M equally spaced nodes there, exact for |k| < M.
    angles->assign(nodes, 0.0);
    weights->assign(nodes, 1.0 / nodes);
    for (int j = 0; j < nodes; ++j) (*angles)[j] = joint.lower + offset + (j + 0.5) * 2.0 * M_PI / nodes;
    return;
  }
  const int count = std::max(nodes, GaussLegendreNodesFor(order, width));
  const QuadratureRule rule = GaussLegendreRule(count);
  angles->assign(count, 0.0);
  weights->assign(count, 0.0);
  for (int j = 0; j < count; ++j) {
    (*angles)[j] = 0.5 * (joint.lower + joint.upper) + offset + 0.5 * width * rule.points(0, j);
    (*weights)[j] = rule.weights[j];
  }
}

MassLattice ConvolveWorkspace(const Chain& chain, int cells, int angular_nodes, int order) {
  WSD_CHECK(cells >= 2 && order >= 0 && angular_nodes >= order + 1,
            "a grid needs two cells per axis and more angular nodes than the moment order");
  WSD_CHECK(!chain.HasPrismatic(), "the grid recursion serves revolute joints");
  const int dim = chain.task_dim();
  PointMasses points;
  points.x = {chain.tool().x()};
  points.y = {chain.tool().y()};
  points.z = {dim == 3 ? chain.tool().z() : 0.0};
  points.mass = {1.0};
  MassLattice grid;
  std::vector<double> angles, weights, cosines, sines;
  for (int i = chain.dof() - 1; i >= 0; --i) {
    const Joint& joint = chain.joint(i);
    AffineStep(joint.link, &points);
    AngularRule(joint, joint.offset, angular_nodes, order, &angles, &weights);
    const int nodes = static_cast<int>(angles.size());
    cosines.resize(nodes);
    sines.resize(nodes);
    for (int j = 0; j < nodes; ++j) {
      cosines[j] = std::cos(angles[j]);
      sines[j] = std::sin(angles[j]);
    }
    std::array<double, 3> lower{{INFINITY, INFINITY, 0.0}}, upper{{-INFINITY, -INFINITY, 0.0}};
    if (dim == 3) {
      lower[2] = *std::min_element(points.z.begin(), points.z.end());
      upper[2] = *std::max_element(points.z.begin(), points.z.end());
    }
    for (size_t s = 0; s < points.size(); ++s) {
      for (int j = 0; j < nodes; ++j) {
        const double x = cosines[j] * points.x[s] - sines[j] * points.y[s];
        const double y = sines[j] * points.x[s] + cosines[j] * points.y[s];
        lower[0] = std::min(lower[0], x);
        upper[0] = std::max(upper[0], x);
        lower[1] = std::min(lower[1], y);
        upper[1] = std::max(upper[1], y);
      }
    }
    grid = FitGrid(dim, lower, upper, cells);
    // Chunks of points handed out to the workers, each adding into its own fixed-point grid (at
    // most kMaxConvolutionPartialGrids workers): the integer sums do not depend on which worker ran
    // which chunk.
    const int workers = WorkerCount();
    const long long chunks =
        std::min<long long>(workers <= kMaxConvolutionPartialGrids ? 4LL * workers : kMaxConvolutionPartialGrids,
                            static_cast<long long>(points.size()));
    std::vector<double> fixed_weights(weights);
    for (double& weight : fixed_weights) weight *= kFixedScale;
    std::vector<std::vector<std::int64_t>> partial(std::min(workers, kMaxConvolutionPartialGrids));
    ParallelFor(chunks, [&](long long chunk, int worker) {
      if (partial[worker].empty()) partial[worker].assign(grid.size(), 0);
      const size_t begin = points.size() * chunk / chunks, end = points.size() * (chunk + 1) / chunks;
      Deposit(grid, points, begin, end, cosines, sines, fixed_weights, partial[worker].data());
    });
    for (long long c = 0; c < grid.size(); ++c) {
      std::int64_t total = 0;
      for (const std::vector<std::int64_t>& part : partial)
        if (!part.empty()) total += part[c];
      grid.mass[c] = static_cast<double>(total) * kFixedUnit;
    }
    if (i > 0) points = OccupiedCells(grid);
  }
  return grid;
}

MomentSet GridMoments(const MassLattice& grid, int order) {
  MomentSet moments(grid.dim, order);
  const MonomialBasis& basis = moments.basis();
  const int powers = order + 1;
  // power[axis][i * powers + e] = (centre of cell i on axis)^e
  std::vector<double> power[3];
  for (int axis = 0; axis < 3; ++axis) {
    power[axis].assign(static_cast<size_t>(grid.counts[axis]) * powers, 1.0);
    for (int i = 0; i < grid.counts[axis]; ++i)
      for (int e = 1; e < powers; ++e)
        power[axis][i * powers + e] = power[axis][i * powers + e - 1] * grid.Centre(axis, i);
  }
  // Separable sums: over z, then y, then x.
  const int nx = grid.counts[0], ny = grid.counts[1], nz = grid.counts[2];
  std::vector<double> over_z(static_cast<size_t>(nx) * ny * powers, 0.0);
  for (long long xy = 0; xy < static_cast<long long>(nx) * ny; ++xy)
    for (int iz = 0; iz < nz; ++iz) {
      const double mass = grid.mass[xy * nz + iz];
      if (mass == 0.0) continue;
      for (int e = 0; e < powers; ++e) over_z[xy * powers + e] += mass * power[2][iz * powers + e];
    }
  std::vector<double> over_yz(static_cast<size_t>(nx) * powers * powers, 0.0);
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy)
      for (int ey = 0; ey < powers; ++ey)
        for (int ez = 0; ez < powers; ++ez)
          over_yz[(ix * powers + ey) * powers + ez] +=
              power[1][iy * powers + ey] * over_z[(static_cast<long long>(ix) * ny + iy) * powers + ez];
  for (int index = 1; index < basis.size(); ++index) {
    const Exponent& k = basis.exponent(index);
    double sum = 0.0;
    for (int ix = 0; ix < nx; ++ix) sum += power[0][ix * powers + k[0]] * over_yz[(ix * powers + k[1]) * powers + k[2]];
    moments.values()[index] = sum;
  }
  return moments;
}

int ConvolutionBackend::AngularNodes(const Chain& chain, int order) const {
  if (angular_nodes_ != 0 && angular_nodes_ < order + 1) {
    throw InputError(
        "", "angular_nodes", std::to_string(angular_nodes_),
        "angular nodes must be at least the moment order + 1 = " + std::to_string(order + 1) + " (or 0 for automatic)");
  }
  if (chain.task_dim() == 3 && cells_ > 256) {
    throw InputError("", "cells", std::to_string(cells_),
                     "a spatial grid has at most 256 cells per axis (256³ cells take 128 MiB per thread)");
  }
  if (chain.HasPrismatic()) {
    throw UnsupportedError("", "name", name(),
                           "serves revolute joints only (" + chain.name() + " has a prismatic joint)");
  }
  return angular_nodes_ != 0 ? angular_nodes_ : std::max(order + 1, 2 * cells_);
}

MassLattice ConvolutionBackend::Lattice(const Chain& chain, int order) const {
  const int nodes = AngularNodes(chain, order);
  if (chain.base().HasRotation()) {
    throw UnsupportedError(
        "", "name", name(),
        "no grid density for a chain with a rotated base frame (" + chain.name() + "; its moments are available)");
  }
  MassLattice grid = ConvolveWorkspace(chain, cells_, nodes, order);
  for (int axis = 0; axis < grid.dim; ++axis) grid.origin[axis] += chain.base().translation[axis];
  return grid;
}

MomentResult ConvolutionBackend::Compute(const Chain& chain, int order) const {
  const MassLattice grid = ConvolveWorkspace(chain, cells_, AngularNodes(chain, order), order);
  MomentSet moments = GridMoments(grid, order);
  if (!chain.base().IsIdentity()) {
    const Eigen::Isometry3d base = chain.base().Isometry();
    moments = AffineMoments(moments, base.linear(), base.translation());
  }
  return {moments, grid.size()};
}

}  // namespace wsd

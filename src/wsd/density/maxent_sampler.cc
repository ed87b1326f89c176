#include "wsd/density/maxent_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wsd/core/errors.h"
#include "wsd/core/interrupt.h"
#include "wsd/core/rng.h"
#include "wsd/kernels/polynomial_log_density.h"

namespace wsd {
namespace {

constexpr int kInitialCellsPerAxis = 8;
constexpr double kTargetAcceptance = 0.5;
constexpr double kWindow = 30.0;  // nats below the best centre's value: cells there are not refined
constexpr double kGap = 0.5;      // nats of bound above a cell's centre value worth a bisection
constexpr int kMaxPasses = 60;
constexpr long long kChunk = 1 << 16;  // proposals between interrupt checks

}  // namespace

MaxEntEnvelope::MaxEntEnvelope(int dim, int order, std::vector<double> horner,
                               std::vector<std::vector<double>> derivatives, const Eigen::VectorXd& z_min,
                               const Eigen::VectorXd& z_max, long long max_cells)
    : dim_(dim), order_(order), horner_(std::move(horner)), derivatives_(std::move(derivatives)) {
  for (std::vector<double> negated : derivatives_) {
    for (double& c : negated) c = -c;
    negated_derivatives_.push_back(std::move(negated));
  }
  std::vector<Cell> cells;
  const int per_axis = kInitialCellsPerAxis;
  const long long initial = dim_ == 2 ? per_axis * per_axis : per_axis * per_axis * per_axis;
  for (long long index = 0; index < initial; ++index) {
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    long long rest = index;
    for (int a = dim_ - 1; a >= 0; --a) {
      const int i = static_cast<int>(rest % per_axis);
      rest /= per_axis;
      const double width = (z_max[a] - z_min[a]) / per_axis;
      lo[a] = z_min[a] + i * width;
      hi[a] = i + 1 == per_axis ? z_max[a] : z_min[a] + (i + 1) * width;
    }
    cells.push_back(MakeCell(lo, hi));
  }
  const long long children = 1LL << dim_;
  for (int pass = 0;; ++pass) {
    double top = -std::numeric_limits<double>::infinity();
    for (const Cell& cell : cells) top = std::max(top, cell.bound);
    double proposal = 0.0, useful = 0.0;
    for (size_t c = 0; c < cells.size(); ++c) {
      double volume = 1.0;
      for (int a = 0; a < dim_; ++a) volume *= cells[c].hi[a] - cells[c].lo[a];
      const double mass = volume * std::exp(cells[c].bound - top);
      const double accepted = mass * std::exp(std::min(0.0, cells[c].centre_value - cells[c].bound));
      proposal += mass;
      useful += accepted;
    }
    const double estimated_acceptance = proposal > 0.0 ? useful / proposal : 0.0;
    if (estimated_acceptance >= kTargetAcceptance || pass == kMaxPasses) break;
    // A lower bound of max f: the best centre. Cells whose bound is kWindow below it carry no
    // proposals worth having; the others are bisected while their bound exceeds their centre's
    // value by more than kGap.
    double best = -std::numeric_limits<double>::infinity();
    for (const Cell& cell : cells) best = std::max(best, cell.centre_value);
    std::vector<Cell> refined;
    bool split = false;
    for (size_t c = 0; c < cells.size(); ++c) {
      const long long room = max_cells - static_cast<long long>(refined.size() + cells.size() - c);
      const bool wasteful = cells[c].bound >= best - kWindow && cells[c].bound - cells[c].centre_value > kGap;
      if (!wasteful || room < children - 1) {
        refined.push_back(cells[c]);
        continue;
      }
      split = true;
      for (long long child = 0; child < children; ++child) {
        double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
        for (int a = 0; a < dim_; ++a) {
          const double middle = 0.5 * (cells[c].lo[a] + cells[c].hi[a]);
          const bool upper_half = (child >> a) & 1;
          lo[a] = upper_half ? middle : cells[c].lo[a];
          hi[a] = upper_half ? cells[c].hi[a] : middle;
        }
        refined.push_back(MakeCell(lo, hi));
      }
    }
    cells = std::move(refined);
    CheckInterrupt();
    if (!split) break;
  }
  double top = -std::numeric_limits<double>::infinity();
  for (const Cell& cell : cells) top = std::max(top, cell.bound);
  double total = 0.0;
  for (const Cell& cell : cells) {
    double volume = 1.0;
    for (int a = 0; a < dim_; ++a) {
      lo_.push_back(cell.lo[a]);
      width_.push_back(cell.hi[a] - cell.lo[a]);
      volume *= cell.hi[a] - cell.lo[a];
    }
    bound_.push_back(cell.bound);
    cumulative_.push_back(total += volume * std::exp(cell.bound - top));
  }
}

MaxEntEnvelope::Cell MaxEntEnvelope::MakeCell(const double* lo, const double* hi) const {
  Cell cell{};
  double centre[3] = {0, 0, 0};
  for (int a = 0; a < dim_; ++a) {
    cell.lo[a] = lo[a];
    cell.hi[a] = hi[a];
    centre[a] = 0.5 * (lo[a] + hi[a]);
  }
  cell.centre_value = PolynomialAt(dim_, order_, horner_.data(), centre);
  double bound = PolynomialUpperBound(dim_, order_, horner_.data(), lo, hi);
  if (order_ >= 1) {
    double mean_value = cell.centre_value;
    for (int a = 0; a < dim_; ++a) {
      const double slope = std::max(PolynomialUpperBound(dim_, order_ - 1, derivatives_[a].data(), lo, hi),
                                    PolynomialUpperBound(dim_, order_ - 1, negated_derivatives_[a].data(), lo, hi));
      mean_value += slope * 0.5 * (hi[a] - lo[a]);
    }
    bound = std::min(bound, mean_value);
  }
  // The bounds are exact arithmetic's; a relative margin covers the rounding of the Horner sums.
  cell.bound = bound + 1e-12 * (1.0 + std::abs(bound));
  return cell;
}

Eigen::MatrixXd MaxEntEnvelope::Sample(long long count, std::uint64_t seed, const std::string& name,
                                       const std::function<bool(const double* z)>& inside) const {
  Xoshiro256 rng(seed);
  Eigen::MatrixXd samples(count, dim_);
  const double total = cumulative_.back();
  const long long cell_count = static_cast<long long>(bound_.size());
  long long attempts = 0;
  for (long long n = 0; n < count;) {
    if (++attempts % kChunk == 0) {
      CheckInterrupt();
      if (attempts > kMinAttempts && n * kMaxAttemptsPerDraw < attempts) {
        throw InputError(name, "", "",
                         "sampling gave up: " + ToText(n) + " of " + ToText(attempts) +
                             " proposals accepted (at most " + ToText(kMaxAttemptsPerDraw) +
                             " per draw); the density is too concentrated for its envelope of " + ToText(cell_count) +
                             " cells");
      }
    }
    const double pick = rng.Uniform() * total;
    const long long cell = std::min<long long>(
        cell_count - 1, std::upper_bound(cumulative_.begin(), cumulative_.end(), pick) - cumulative_.begin());
    double z[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < dim_; ++a) z[a] = lo_[cell * dim_ + a] + rng.Uniform() * width_[cell * dim_ + a];
    if (rng.Uniform() >= std::exp(PolynomialAt(dim_, order_, horner_.data(), z) - bound_[cell]) || !inside(z)) continue;
    for (int a = 0; a < dim_; ++a) samples(n, a) = z[a];
    ++n;
  }
  return samples;
}

}  // namespace wsd

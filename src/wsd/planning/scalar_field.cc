#include "wsd/planning/scalar_field.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "wsd/core/errors.h"
#include "wsd/core/rng.h"

namespace wsd {

WorkspaceDensityField::WorkspaceDensityField(std::shared_ptr<const Density> density) : density_(std::move(density)) {
  WSD_CHECK(density_->dim() == 3, "a workspace density on the task plane needs a 3-D density");
}

double MaximiseLogField(const std::function<double(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& lo,
                        const Eigen::VectorXd& hi, int samples, std::uint64_t seed, Eigen::VectorXd* argmax) {
  const int dim = static_cast<int>(lo.size());
  std::vector<std::pair<double, Eigen::VectorXd>> candidates;
  if (dim <= 2) {
    const int per_axis = std::max(2, static_cast<int>(std::lround(std::pow(samples, 1.0 / dim))));
    const int total = dim == 1 ? per_axis : per_axis * per_axis;
    for (int n = 0; n < total; ++n) {
      Eigen::VectorXd u(dim);
      int rest = n;
      for (int axis = 0; axis < dim; ++axis, rest /= per_axis) {
        u[axis] = lo[axis] + (hi[axis] - lo[axis]) * (rest % per_axis) / (per_axis - 1.0);
      }
      candidates.emplace_back(f(u), u);
    }
  } else {
    Xoshiro256 rng(seed);
    for (int n = 0; n < samples; ++n) {
      Eigen::VectorXd u(dim);
      for (int axis = 0; axis < dim; ++axis) u[axis] = lo[axis] + (hi[axis] - lo[axis]) * rng.Uniform();
      candidates.emplace_back(f(u), u);
    }
  }
  const size_t refined = std::min<size_t>(4, candidates.size());
  std::partial_sort(candidates.begin(), candidates.begin() + refined, candidates.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  double best = -INFINITY;
  Eigen::VectorXd best_u;
  for (size_t c = 0; c < refined; ++c) {
    auto [value, u] = candidates[c];
    Eigen::VectorXd step = 0.05 * (hi - lo);
    while (step.maxCoeff() > 1e-6 * (hi - lo).maxCoeff()) {
      bool improved = false;
      for (int axis = 0; axis < dim && !improved; ++axis) {
        for (double sign : {1.0, -1.0}) {
          Eigen::VectorXd trial = u;
          trial[axis] = std::clamp(trial[axis] + sign * step[axis], lo[axis], hi[axis]);
          const double trial_value = f(trial);
          if (trial_value > value) {
            value = trial_value;
            u = trial;
            improved = true;
            break;
          }
        }
      }
      if (!improved) step *= 0.5;
    }
    if (value > best) {
      best = value;
      best_u = u;
    }
  }
  if (argmax) *argmax = best_u;
  return best;
}

}  // namespace wsd

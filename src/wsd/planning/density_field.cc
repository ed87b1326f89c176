#include "wsd/planning/density_field.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "wsd/core/errors.h"
#include "wsd/core/rng.h"

namespace wsd {

MixtureDensity::MixtureDensity(GaussianMixture mixture) : mixture_(std::move(mixture)) {
  WSD_CHECK(mixture_.dim() == 3, "a workspace density on the task plane needs a 3-D mixture");
  for (const GaussianComponent& component : mixture_.components()) {
    if (component.weight <= 0.0) continue;
    const Eigen::Matrix3d factor = Eigen::Matrix3d(component.covariance).llt().matrixL();
    means_.push_back(component.mean);
    inverse_factors_.push_back(factor.inverse());
    log_normalisers_.push_back(std::log(component.weight) - 1.5 * std::log(2.0 * M_PI) -
                               factor.diagonal().array().log().sum());
  }
}

double MixtureDensity::LogDensity(const Eigen::Vector3d& point) const {
  double terms[256];
  const size_t count = means_.size();
  std::vector<double> heap;
  double* values = terms;
  if (count > 256) {
    heap.resize(count);
    values = heap.data();
  }
  double largest = -INFINITY;
  for (size_t i = 0; i < count; ++i) {
    values[i] = log_normalisers_[i] - 0.5 * (inverse_factors_[i] * (point - means_[i])).squaredNorm();
    largest = std::max(largest, values[i]);
  }
  double sum = 0.0;
  for (size_t i = 0; i < count; ++i) sum += std::exp(values[i] - largest);
  return largest + std::log(sum);
}

double MaximiseLogDensity(const std::function<double(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& lo,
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

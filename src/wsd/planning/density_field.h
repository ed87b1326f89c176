// The density J2 is weighted by (docs/mathematics.md, "Planning"): any workspace density model behind one small
// interface, and its normalisation p̃ = p / p_max to (0, 1] over the planning region.
//
// p_max is found numerically (MaximiseLogDensity): log p is evaluated on a full grid of the
// region's parameter box when it has at most 2 dimensions (the task plane: azimuth ψ × radius ρ,
// `samples` points in all), otherwise at `samples` uniform random points of the box; the best 4
// points are then refined by compass search (step halved down to 1e-6 of the box size) inside the
// box. If the true maximum is missed by this search, LogNormalised clamps log p̃ to ≤ 0, so costs
// stay ≥ 0; the found value is recorded in the results.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "wsd/density/density.h"

namespace wsd {

// log p(x) of the end-effector point x (base frame, metres); p > 0 everywhere.
class DensityField {
 public:
  virtual ~DensityField() = default;
  virtual double LogDensity(const Eigen::Vector3d& point) const = 0;
};

// A density given as a log-density function (closed forms in tests, constant densities).
class FunctionDensity : public DensityField {
 public:
  explicit FunctionDensity(std::function<double(const Eigen::Vector3d&)> log_density)
      : log_density_(std::move(log_density)) {}
  double LogDensity(const Eigen::Vector3d& point) const override { return log_density_(point); }

 private:
  std::function<double(const Eigen::Vector3d&)> log_density_;
};

// A 3-D workspace density of any density method (density/density.h), evaluated one point at a time.
class WorkspaceDensityField : public DensityField {
 public:
  explicit WorkspaceDensityField(std::shared_ptr<const Density> density);
  double LogDensity(const Eigen::Vector3d& point) const override { return density_->LogDensity(point); }
  const Density& density() const { return *density_; }

 private:
  std::shared_ptr<const Density> density_;
};

// log p̃(x) = min(0, log p(x) − log p_max).
class NormalisedDensity {
 public:
  NormalisedDensity(std::shared_ptr<const DensityField> density, double log_max)
      : density_(std::move(density)), log_max_(log_max) {}
  double LogNormalised(const Eigen::Vector3d& point) const {
    const double value = density_->LogDensity(point) - log_max_;
    return value < 0.0 ? value : 0.0;
  }
  double log_max() const { return log_max_; }

 private:
  std::shared_ptr<const DensityField> density_;
  double log_max_;
};

// max of log_density(map(u)) over the box lo ≤ u ≤ hi, by the search described above; the
// maximiser is returned in *argmax when given.
double MaximiseLogDensity(const std::function<double(const Eigen::VectorXd&)>& log_density_of_parameter,
                          const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, int samples, std::uint64_t seed,
                          Eigen::VectorXd* argmax = nullptr);

}  // namespace wsd

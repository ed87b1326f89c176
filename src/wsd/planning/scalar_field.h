// The scalar fields the objectives and the path measures weigh (docs/mathematics.md, "Planning"):
// a positive field f over the end-effector point, given by its log — the workspace density p of J2,
// the manipulability m of Jm, the reachability index R of Jr (dexterity/measure_fields.h) — and its
// normalisation f̃ = f / f_max to (0, 1] over the planning region (p̃, m̃, R̃).
//
// f_max is found numerically (MaximiseLogField): log f is evaluated on a full grid of the
// region's parameter box when it has at most 2 dimensions (the task plane: azimuth ψ × radius ρ,
// `samples` points in all), otherwise at `samples` uniform random points of the box; the best 4
// points are then refined by compass search (step halved down to 1e-6 of the box size) inside the
// box. If the true maximum is missed by this search, LogNormalised clamps log f̃ to ≤ 0, so costs
// stay ≥ 0; the found value is recorded in the results.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "wsd/density/density.h"

namespace wsd {

// log f(x) at the end-effector point x (base frame, metres); f > 0 everywhere.
class ScalarField {
 public:
  virtual ~ScalarField() = default;
  virtual double LogValue(const Eigen::Vector3d& point) const = 0;
};

// A field given as a log function (closed forms in tests, the uniform density).
class FunctionField : public ScalarField {
 public:
  explicit FunctionField(std::function<double(const Eigen::Vector3d&)> log_value) : log_value_(std::move(log_value)) {}
  double LogValue(const Eigen::Vector3d& point) const override { return log_value_(point); }

 private:
  std::function<double(const Eigen::Vector3d&)> log_value_;
};

// A 3-D workspace density of any density method (density/density.h), evaluated one point at a time.
class WorkspaceDensityField : public ScalarField {
 public:
  explicit WorkspaceDensityField(std::shared_ptr<const Density> density);
  double LogValue(const Eigen::Vector3d& point) const override { return density_->LogDensity(point); }
  const Density& density() const { return *density_; }

 private:
  std::shared_ptr<const Density> density_;
};

// log f̃(x) = min(0, log f(x) − log f_max).
class NormalisedField {
 public:
  NormalisedField(std::shared_ptr<const ScalarField> field, double log_max)
      : field_(std::move(field)), log_max_(log_max) {}
  double LogNormalised(const Eigen::Vector3d& point) const {
    const double value = field_->LogValue(point) - log_max_;
    return value < 0.0 ? value : 0.0;
  }
  double log_max() const { return log_max_; }

 private:
  std::shared_ptr<const ScalarField> field_;
  double log_max_;
};

// max of log_field(map(u)) over the box lo ≤ u ≤ hi, by the search described above; the
// maximiser is returned in *argmax when given.
double MaximiseLogField(const std::function<double(const Eigen::VectorXd&)>& log_field_of_parameter,
                        const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, int samples, std::uint64_t seed,
                        Eigen::VectorXd* argmax = nullptr);

}  // namespace wsd

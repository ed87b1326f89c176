// A workspace density p(x) over the task space (r = 2 planar, 3 spatial; base frame, metres): the one
// interface every density method's result implements (docs/architecture.md, "The density family").
// The density experiment's metrics, the `density:` map of plan and dexterity configs (planning's J2
// cost, the density maps) and the mixture files consume it; a method adds a class, not a case.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "wsd/gmm/gaussian_mixture.h"

namespace wsd {

class Density {
 public:
  virtual ~Density() = default;
  virtual int dim() const = 0;
  // Mixture components, grid cells, basis terms: the `components` column of density rows.
  virtual long long components() const = 0;
  // log p at each row of `points` (N × r); −∞ where p = 0 (off a bounded support).
  virtual Eigen::VectorXd LogDensities(const Eigen::MatrixXd& points) const = 0;
  // log p at one point (r entries): the planners' per-state call.
  virtual double LogDensity(Eigen::Ref<const Eigen::VectorXd> point) const = 0;
  // The Gaussian mixture a mixture method's density is (mixture JSON files), else nullptr.
  virtual const GaussianMixture* mixture() const { return nullptr; }
  // The density's file with `meta_json` (a JSON object text) as its "meta" member: mixture JSON or
  // the max-entropy density's file (docs/formats.md); empty for a density with no file format.
  virtual std::string ToJson(const std::string& meta_json) const { return ""; }
};

// A Gaussian mixture as a Density (agm-hom, gaussian, batch, em, a mixture JSON file).
class MixtureDensity : public Density {
 public:
  explicit MixtureDensity(GaussianMixture mixture) : mixture_(std::move(mixture)) {}
  int dim() const override { return mixture_.dim(); }
  long long components() const override { return mixture_.size(); }
  Eigen::VectorXd LogDensities(const Eigen::MatrixXd& points) const override { return mixture_.LogDensities(points); }
  double LogDensity(Eigen::Ref<const Eigen::VectorXd> point) const override { return mixture_.LogDensity(point); }
  const GaussianMixture* mixture() const override { return &mixture_; }
  std::string ToJson(const std::string& meta_json) const override { return mixture_.ToJson(meta_json); }

 private:
  GaussianMixture mixture_;
};

// What a method's Estimate returns: the density and how it was found.
struct DensityEstimate {
  std::shared_ptr<const Density> density;
  double seconds = 0.0;               // the whole estimate (moments, sampling, fit)
  int iterations = 0;                 // solver / EM iterations, 0 for closed forms
  bool converged = true;              // every fit stopped on a tolerance
  std::string termination = "exact";  // the last fit's termination word, "exact" for closed forms
  // Moment-matching fits (agm-hom): the residual F of the last level before and after its fit.
  std::optional<double> initial_residual, final_residual;
  // agm-hom: the last level's split before its fit (the `split_<run>.json` artifact).
  std::optional<GaussianMixture> initial_split;
  // A density of the manipulability-weighted measure (weight: manipulability): |Q| E[w] / Vol SO(d),
  // with which S(x) = solution_count_scale · p(x) is the mean IK solution count (docs/mathematics.md,
  // "Reachability without inverse kinematics"); written into the density file's meta.
  std::optional<double> solution_count_scale;
};

}  // namespace wsd

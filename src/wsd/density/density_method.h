// The density family: every way wsd estimates the workspace density of a chain, one registry entry
// each (docs/architecture.md, "Back-end families and the registry"):
//
//   agm-hom    order, depth, fitter, beta   exact moments to `order`, then AGM-HOM: (2r)^depth components
//   gaussian                                one Gaussian with the exact mean and covariance
//   batch      batches                      the batch mixture: batches^n components
//   em         components, samples, seed    EM on `samples` Monte Carlo points of the workspace
//   histogram  cells, samples, seed         a grid histogram of `samples` Monte Carlo points,
//                                           `cells` per axis, pseudocount ½ per cell (grid_density.h)
//
// The first four give a Gaussian mixture (gmm/workspace_density.h builds it from a DensitySpec);
// the planners' J2 cost and the mixture files need one, so only those four serve a `density:` map.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "wsd/core/registry.h"
#include "wsd/density/grid_density.h"
#include "wsd/gmm/workspace_density.h"
#include "wsd/kinematics/chain.h"

namespace wsd {

class ConfigNode;

// One density estimate: a mixture or a grid.
struct DensityEstimate {
  std::optional<WorkspaceDensity> mixture;  // agm-hom, gaussian, batch, em
  std::optional<GridDensity> grid;          // histogram
  double seconds = 0.0;                     // the whole estimate (moments, sampling, fit)

  long long components() const;  // mixture components or grid cells
  // log p̃ at each row of `points` (N × r).
  Eigen::VectorXd LogDensities(const Eigen::MatrixXd& points) const;
};

class DensityMethod {
 public:
  explicit DensityMethod(Selection selection) : selection_(std::move(selection)) {}
  virtual ~DensityMethod() = default;

  const Selection& selection() const { return selection_; }
  // The checks that depend on the chain (a degenerate workspace, batches per joint, the memory an
  // estimate needs): InputErrors with an empty source keyed by the option's name ("robot" for the
  // chain), for RethrowLocated.
  virtual void Validate(const Chain& chain) const = 0;
  // The spec of a mixture method, nullopt for a method that gives no Gaussian mixture.
  virtual std::optional<DensitySpec> MixtureSpec() const = 0;
  // The estimate. `support`, when given, is a sample whose bounding box a grid estimate spans (so
  // that held-out points of that sample fall inside it); else the grid spans its own samples.
  virtual DensityEstimate Estimate(const Chain& chain, const Eigen::MatrixXd* support) const = 0;

 private:
  Selection selection_;
};

const Registry<DensityMethod>& DensityMethods();

// The `density` map of a plan or dexterity config — {method: NAME, option: value, …}; missing: the
// paper's density, AGM-HOM order 4 depth 2 — as the spec of a mixture method validated for
// `chain`. Errors name the config file, key path and value; a method that gives no mixture is one.
DensitySpec DensitySpecFromConfig(const ConfigNode& node, const Chain& chain);

}  // namespace wsd

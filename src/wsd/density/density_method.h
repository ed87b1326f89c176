// The density family: every way wsd estimates the workspace density of a chain, one registry entry
// each, one file pair per method (docs/architecture.md, "The density family"):
//
//   agm-hom    order, depth, fitter, beta   exact moments to `order`, then AGM-HOM: (2r)^depth components
//   gaussian                                one Gaussian with the exact mean and covariance
//   batch      batches                      the batch mixture: batches^n components
//   em         components, samples, seed    EM on `samples` Monte Carlo points of the workspace
//   histogram  cells, samples, seed         a grid histogram of `samples` Monte Carlo points,
//                                           `cells` per axis, pseudocount ½ per cell (grid_density.h)
//   maxent     order, moments, samples,     the maximum-entropy density of the moments to `order` from the
//              seed, solver, cells          moment back end `moments` (maxent_method.h)
//
// A method's factory builds it from its validated options; its Estimate is a Density (density.h),
// which every consumer (the density experiment, a `density:` map, the mixture files) takes as is.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "wsd/core/registry.h"
#include "wsd/density/density.h"
#include "wsd/kinematics/chain.h"

namespace wsd {

class ConfigNode;

// The most Monte Carlo samples held in memory at once (EM training sets, reference sets): 1e8
// spatial points are 2.4 GB.
inline constexpr long long kMaxHeldSamples = 100000000;

class DensityMethod {
 public:
  explicit DensityMethod(Selection selection) : selection_(std::move(selection)) {}
  virtual ~DensityMethod() = default;

  const Selection& selection() const { return selection_; }
  // The highest moment order the estimate matches exactly (the `order` column), 0 for none.
  virtual int matched_order() const { return 0; }
  // The text of option `name` in a density row's column of that name: the option's value, "" for an
  // option the method lacks or that the chosen configuration does not use.
  virtual std::string OptionColumn(const std::string& name) const { return selection_.options.Format(name); }
  // Whether the estimate can be written as a file (Density::ToJson): `wsd density` refuses the
  // others before fitting.
  virtual bool WritesFile() const { return true; }
  // The checks that depend on the chain (a degenerate workspace, batches per joint, the memory an
  // estimate needs): InputErrors with an empty source keyed by the option's name ("robot" for the
  // chain), for RethrowLocated.
  virtual void Validate(const Chain& chain) const = 0;
  // The estimate. `support`, when given, is a sample whose bounding box a grid estimate spans (so
  // that held-out points of that sample fall inside it); else the grid spans its own samples.
  virtual DensityEstimate Estimate(const Chain& chain, const Eigen::MatrixXd* support) const = 0;

 private:
  Selection selection_;
};

using DensityMethodEntry = Registry<DensityMethod>::Entry;

const Registry<DensityMethod>& DensityMethods();

// The method `name` with `options` (defaults for the rest), validated for `chain` (errors: as
// Validate, keyed by the option's name); the default is the paper's density, AGM-HOM order 4 depth 2.
std::unique_ptr<DensityMethod> CreateDensityMethod(const Chain& chain, const std::string& name = "agm-hom",
                                                   const OptionValues& options = {});

// The `density` map of a plan or dexterity config — {method: NAME, option: value, …}; missing: the
// paper's density, AGM-HOM order 4 depth 2 — as a method validated for `chain`. Errors name the
// config file, key path and value.
std::unique_ptr<DensityMethod> DensityMethodFromConfig(const ConfigNode& node, const Chain& chain);

// A workspace flat along some direction (e.g. a DH chain with every α = 0) has no density in its
// task space: an InputError(source, key, chain name) then.
void RequireSpatialWorkspace(const Chain& chain, const std::string& source, const std::string& key);

// The options shared by the sampling methods (em, histogram): N Monte Carlo samples up to `highest`,
// and their seed.
OptionSpec SamplesOption(double highest, const std::string& help);
OptionSpec SeedOption(const std::string& help);

}  // namespace wsd

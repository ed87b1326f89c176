#include "wsd/gmm/workspace_density.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "wsd/core/errors.h"
#include "wsd/core/timing.h"
#include "wsd/gmm/agm_hom.h"
#include "wsd/gmm/batch_mixture.h"
#include "wsd/gmm/em.h"
#include "wsd/gmm/splitting.h"
#include "wsd/moments/moment_backend.h"
#include "wsd/moments/moment_recursion.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {

void RequireSpatialWorkspace(const Chain& chain, const std::string& source, const std::string& key) {
  // A workspace flat along some direction (e.g. a DH chain with every α = 0) has no density in
  // its task space: standardising would divide by a rounding-level variance.
  const MomentSet second = ChainMoments(chain, 2, UniformCharacteristics(chain, 2));
  const Eigen::VectorXd variances = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(second.Covariance()).eigenvalues();
  if (!(variances.minCoeff() > 1e-10 * variances.sum())) {
    throw InputError(source, key, chain.name(),
                     "the workspace is degenerate (its covariance has an eigenvalue " + ToText(variances.minCoeff()) +
                         " m², flat along some direction): it has no density in " + std::to_string(chain.task_dim()) +
                         "-D");
  }
}

void ValidateDensitySpec(const Chain& chain, const DensitySpec& spec) {
  const std::string source;  // the caller names where the spec came from (RethrowLocated)
  const std::string prefix;
  const std::vector<std::string> methods = {"agm-hom", "gaussian", "batch", "em"};
  if (std::find(methods.begin(), methods.end(), spec.method) == methods.end()) {
    throw InputError(source, prefix + "method", spec.method, "unknown method; valid: agm-hom, gaussian, batch, em");
  }
  if (spec.method == "agm-hom") {
    ValidateMomentOrder(spec.order, source, prefix + "order");
    if (spec.order < 2) throw InputError(source, prefix + "order", ToText(spec.order), "AGM-HOM needs order >= 2");
    if (spec.depth < 1) throw InputError(source, prefix + "depth", ToText(spec.depth), "must be >= 1");
    if (spec.depth > 4)
      throw InputError(source, prefix + "depth", ToText(spec.depth), "must be <= 4 ((2r)^4 components)");
    ValidateSplitBeta(spec.beta, source, prefix + "beta");
    CreateFitter(spec.fitter, spec.fit);
  }
  if (spec.method == "batch") ValidateBatches(chain, spec.batches, source, prefix + "batches");
  RequireSpatialWorkspace(chain, source, prefix + "robot");
  if (spec.method == "em") {
    if (spec.components < 1) throw InputError(source, prefix + "components", ToText(spec.components), "must be >= 1");
    if (spec.samples < spec.components) {
      throw InputError(source, prefix + "samples", ToText(spec.samples), "must be >= the component count");
    }
    if (spec.samples > kMaxHeldSamples) {
      throw InputError(source, prefix + "samples", ToText(spec.samples),
                       "must be <= " + ToText(kMaxHeldSamples) + " (EM holds every sample in memory)");
    }
    CheckResources(EmCost(static_cast<double>(spec.samples), spec.components, chain.task_dim()), source,
                   prefix + "components", ToText(spec.components),
                   "EM with " + ToText(spec.components) + " components on " + ToText(spec.samples) + " samples");
  }
}

WorkspaceDensity BuildWorkspaceDensity(const Chain& chain, const DensitySpec& spec) {
  ValidateDensitySpec(chain, spec);
  const Stopwatch watch;
  if (spec.method == "em") {
    const Eigen::MatrixXd samples = SampleWorkspace(chain, spec.samples, spec.seed);
    EmOptions options;
    options.components = spec.components;
    options.seed = spec.seed;
    EmResult em = FitEm(samples, options);
    return WorkspaceDensity{em.mixture,
                            spec.method,
                            {},
                            em.log_likelihood,
                            em.iterations,
                            em.converged,
                            em.converged ? "CONVERGENCE" : "NO_CONVERGENCE",
                            watch.Seconds(),
                            {}};
  }
  if (spec.method == "batch") {
    GaussianMixture mixture = BatchMixture(chain, spec.batches);
    return WorkspaceDensity{mixture, spec.method, {}, {}, 0, true, "exact", watch.Seconds(), {}};
  }
  const int order = spec.method == "gaussian" ? 2 : spec.order;
  const MomentSet moments = ChainMoments(chain, order, UniformCharacteristics(chain, order));
  if (spec.method == "gaussian") {
    return WorkspaceDensity{MomentGaussian(moments), spec.method, {}, {}, 0, true, "exact", watch.Seconds(), {}};
  }
  AgmHomOptions options;
  options.depth = spec.depth;
  options.beta = spec.beta;
  options.fitter = spec.fitter;
  options.fit = spec.fit;
  AgmHomResult fit = FitAgmHom(moments, options);
  int iterations = 0;
  bool converged = true;
  for (const FitSummary& summary : fit.fits) {
    iterations += summary.iterations;
    converged = converged && summary.converged;
  }
  return WorkspaceDensity{fit.mixture,
                          spec.method,
                          fit.fits,
                          {},
                          iterations,
                          converged,
                          fit.fits.back().termination,
                          watch.Seconds(),
                          fit.initial_split.components()};
}

GaussianMixture FitWorkspaceDensity(const Chain& chain, const DensitySpec& spec) {
  return BuildWorkspaceDensity(chain, spec).mixture;
}

}  // namespace wsd

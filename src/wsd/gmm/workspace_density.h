// The workspace density of a chain as a Gaussian mixture, by any of the gmm family's methods —
// the one call the rest of wsd (planning's J2 cost, the CLI, the harness) makes.
//
//   agm-hom   exact moments to `order` (§1.1), then AGM-HOM (agm_hom.h): (2r)^depth components
//   gaussian  one Gaussian with the exact mean and covariance
//   batch     the batch mixture (batch_mixture.h): batches^n components
//   em        EM (em.h) with `components` components on `samples` Monte Carlo points drawn
//             with `seed` (SampleWorkspace)
// The default spec is the paper's density: AGM-HOM, order 4, depth 2, ceres. The density family
// (density/density_method.h) names these methods, parses their options and adds the histogram.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "wsd/gmm/gaussian_mixture.h"
#include "wsd/gmm/mixture_fitter.h"
#include "wsd/kinematics/chain.h"

namespace wsd {

// The most Monte Carlo samples held in memory at once (EM training sets, reference sets): 1e8
// spatial points are 2.4 GB.
inline constexpr long long kMaxHeldSamples = 100000000;

struct DensitySpec {
  std::string method = "agm-hom";  // agm-hom | gaussian | batch | em
  int order = 4;                   // agm-hom: moment order D, 2 … kMaxMomentOrder
  int depth = 2;                   // agm-hom: s >= 1
  std::string fitter = "ceres";    // agm-hom: a MixtureFitter name
  double beta = 0.5;               // agm-hom: split factor in (0, 1)
  int components = 36;             // em
  int batches = 2;                 // batch: b per joint
  long long samples = 200000;      // em: Monte Carlo samples
  std::uint64_t seed = 1;          // em: samples and k-means++ seed
  FitOptions fit;                  // agm-hom fitter options
};

struct WorkspaceDensity {
  GaussianMixture mixture;
  std::string method;
  std::vector<FitSummary> fits;        // agm-hom: one per depth level
  std::vector<double> log_likelihood;  // em: training log-likelihood per iteration
  int iterations = 0;                  // total solver / EM iterations
  bool converged = true;
  std::string termination;                       // last fit's termination (agm-hom, em), else "exact"
  double seconds = 0.0;                          // moments + fit (em: sampling + EM)
  std::vector<GaussianComponent> initial_split;  // agm-hom: the last level's split before its fit
};

// Rejects bad values (unknown method or fitter, order, depth, β, components, batches, samples)
// with InputErrors with an empty source, keyed by the field's name ("order", "fitter", …; the
// degenerate-workspace error "robot"): the caller names where the spec came from (RethrowLocated).
void ValidateDensitySpec(const Chain& chain, const DensitySpec& spec);
// A workspace flat along some direction (e.g. a DH chain with every α = 0) has no density in its
// task space: an InputError(source, key, chain name) then.
void RequireSpatialWorkspace(const Chain& chain, const std::string& source, const std::string& key);

WorkspaceDensity BuildWorkspaceDensity(const Chain& chain, const DensitySpec& spec);
// The mixture only; the default spec gives the paper's density.
GaussianMixture FitWorkspaceDensity(const Chain& chain, const DensitySpec& spec = {});

}  // namespace wsd

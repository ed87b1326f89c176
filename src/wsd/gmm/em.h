// `em`: a Gaussian mixture fitted to samples by expectation–maximisation (a baseline of docs/mathematics.md, "Gaussian
// mixtures from moments"), full covariances, in Eigen.
//
//  - Initialisation: k-means++ seeding (Arthur & Vassilvitskii: each next centre drawn with
//    probability ∝ squared distance to the nearest chosen one), then Lloyd iterations until the
//    inertia changes by less than 1e-4 relative (at most 10), then one M-step from the hard labels.
//  - E-step: responsibilities γ_ni = exp(ℓ_i(x_n) − log p(x_n)) (log-sum-exp), and the mean
//    log-likelihood L = (1/N) Σ_n log p(x_n) of the current parameters, by the batched kernel of
//    GaussianMixture::Responsibilities. E-step, M-step sums and k-means assignment run in fixed
//    chunks over all cores (ParallelFor), combined in chunk order: results do not depend on the
//    thread count.
//  - M-step: N_i = Σ_n γ_ni, w_i = N_i / N, μ_i = Σ γ_ni x_n / N_i,
//    Σ_i = Σ γ_ni x_n x_nᵀ / N_i − μ_i μ_iᵀ + floor · I.
//  - Stop when L changes by less than `tolerance` nats per sample (scikit-learn's defaults:
//    tolerance 1e-3, floor 1e-6, 100 iterations), returning the parameters whose L was measured last.
// Without the floor EM never decreases L; the history makes that checkable.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "wsd/core/resource_limits.h"
#include "wsd/gmm/gaussian_mixture.h"

namespace wsd {

struct EmOptions {
  int components = 36;
  int max_iterations = 100;
  double tolerance = 1e-3;         // nats per sample
  double covariance_floor = 1e-6;  // added to every covariance diagonal (units of x²)
  std::uint64_t seed = 1;          // k-means++ seeding
};

struct EmResult {
  GaussianMixture mixture;
  std::vector<double> log_likelihood;  // mean log-likelihood per E-step, first to last
  int iterations = 0;                  // EM iterations (E-steps)
  bool converged = false;
  double seconds = 0.0;
};

// What FitEm holds and does (docs/limits.md, "Resource guards"): the samples, their features (1 + r + r(r+1)/2
// columns) and the N × K responsibilities, bytes ≈ 8 N (2 r + 1 + r(r+1)/2 + K); operations
// ≈ N K (r² + 10) per E/M step, for the iterations plus 10 k-means rounds.
ResourceEstimate EmCost(double samples, double components, int dim, int max_iterations = EmOptions{}.max_iterations);

// samples: N × r (N >= components). Bad options are WSD_CHECKs: callers validate user input.
// weights: null, or one positive weight per sample (a weighted sample of a measure, e.g. the
// manipulability-weighted workspace): the M-step's sums weigh each sample, and the log-likelihood is
// the weighted mean; k-means++ seeds on the unweighted points.
EmResult FitEm(const Eigen::MatrixXd& samples, const EmOptions& options, const Eigen::VectorXd* weights = nullptr);

}  // namespace wsd

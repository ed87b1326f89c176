// `monte-carlo`: N joint samples θ ~ U(limits) (moments/joint_samples.h: pseudo or sobol), batched
// FK, sample moments
//     m̂_k = (1/N) Σ_s x_s^k,   stderr_k = √((mean of x^{2k} − m̂_k²) / (N − 1)).
// With the manipulability weight (kinematics/pose_weight.h) the moments are those of the weighted
// measure, a ratio of sample means, with the delta-method standard error:
//     m̂_k = Σ_s w_s x_s^k / Σ_s w_s,
//     stderr_k² = Σ_s w_s² (x_s^k − m̂_k)² / (Σ_s w_s)²,
// and the total E[w] = (1/N) Σ_s w_s with its i.i.d. standard error. For `sobol` every stderr is
// the i.i.d. formula and so only nominal (the true error is usually smaller).
// Chunks of samples are spread over all cores and summed in chunk order: the result depends on
// the seed, not on the thread count.
#pragma once

#include <Eigen/Core>

#include "wsd/kinematics/pose_weight.h"
#include "wsd/moments/joint_samples.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {

class MonteCarloBackend : public MomentBackend {
 public:
  MonteCarloBackend(long long samples, std::uint64_t seed, Sampler sampler, SampleWeight weight = SampleWeight::kNone)
      : samples_(samples), seed_(seed), sampler_(sampler), weight_(weight) {}
  std::string name() const override { return "monte-carlo"; }
  MomentResult Compute(const Chain& chain, int order) const override;

 private:
  long long samples_;
  std::uint64_t seed_;
  Sampler sampler_;
  SampleWeight weight_;
};

// Joint samples θ ~ U(limits) (pseudo-random), one row per sample, and their end-effector points
// (task_dim columns), for the density family (EM, histograms, reference sets).
Eigen::MatrixXd SampleWorkspace(const Chain& chain, long long samples, std::uint64_t seed);

}  // namespace wsd

// `monte-carlo`: N joint samples θ ~ U(limits), batched FK, sample moments
//     m̂_k = (1/N) Σ_s x_s^k,   stderr_k = √((mean of x^{2k} − m̂_k²) / (N − 1)).
// Samplers: `pseudo` (xoshiro256++) or `sobol` (Boost.Random's Sobol sequence with a random shift
// modulo 1 drawn from the seed — randomised quasi-Monte Carlo, unbiased). For `sobol` the stderr
// is the i.i.d. formula and so only nominal (the true error is usually smaller).
// Samples are cut into fixed chunks seeded by (seed, chunk index) and spread over all cores: the
// result depends on the seed, not on the thread count.
#pragma once

#include <Eigen/Core>

#include "wsd/moments/moment_backend.h"

namespace wsd {

enum class Sampler { kPseudo, kSobol };

class MonteCarloBackend : public MomentBackend {
 public:
  MonteCarloBackend(long long samples, std::uint64_t seed, Sampler sampler)
      : samples_(samples), seed_(seed), sampler_(sampler) {}
  std::string name() const override { return "monte-carlo"; }
  MomentResult Compute(const Chain& chain, int order) const override;

 private:
  long long samples_;
  std::uint64_t seed_;
  Sampler sampler_;
};

// Joint samples θ ~ U(limits) (pseudo-random), one row per sample, and their end-effector points
// (task_dim columns), for the density family (EM, histograms, reference sets).
Eigen::MatrixXd SampleWorkspace(const Chain& chain, long long samples, std::uint64_t seed);

}  // namespace wsd

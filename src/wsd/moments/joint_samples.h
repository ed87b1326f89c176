// Joint samples θ ~ U(limits) for the sampling back ends (monte-carlo moments, reach maps):
// `pseudo` (xoshiro256++) or `sobol` (Boost.Random's Sobol sequence with a random shift modulo 1
// drawn from the seed — randomised quasi-Monte Carlo, unbiased). Samples are cut into fixed
// chunks of kSampleChunk, chunk c seeded by (seed, c) (pseudo) or starting at Sobol point
// c · kSampleChunk, so a result that sums chunks in a fixed order depends on the seed, not on the
// thread count.
#pragma once

#include <boost/random/sobol.hpp>
#include <cstdint>
#include <optional>
#include <vector>

#include "wsd/core/rng.h"
#include "wsd/kinematics/chain.h"

namespace wsd {

enum class Sampler { kPseudo, kSobol };

inline constexpr long long kSampleChunk = 1 << 16;  // samples per independently seeded chunk
inline constexpr int kSampleBatch = 256;            // samples per structure-of-arrays batch

// ⌈samples / kSampleChunk⌉ (no overflow near LLONG_MAX).
long long SampleChunkCount(long long samples);
// The samples of chunk `chunk`: kSampleChunk, or what is left of `samples` for the last chunk.
long long SamplesInChunk(long long samples, long long chunk);

// The joint samples of one chunk, batch after batch.
class JointSampleSource {
 public:
  JointSampleSource(const Chain& chain, Sampler sampler, std::uint64_t seed, long long chunk);
  // The next `count` <= kSampleBatch samples: theta[i * kSampleBatch + s] for joint i, in its limits.
  void Next(int count, double* theta);

 private:
  const Chain& chain_;
  Sampler sampler_;
  Xoshiro256 random_;
  std::optional<boost::random::sobol> sobol_;  // only for Sobol: its tables are costly to build
  std::vector<double> shift_;
};

}  // namespace wsd

// Joint samples θ ~ U(limits) for the sampling back ends (monte-carlo moments, reach maps):
// `pseudo` (xoshiro256++) or `sobol` (Boost.Random's Sobol sequence with a random shift modulo 1
// drawn from the seed — randomised quasi-Monte Carlo, unbiased). Samples are cut into fixed
// chunks of kSampleChunk, chunk c seeded by (seed, c) (pseudo) or starting at Sobol point
// c · kSampleChunk, so a result that sums chunks in a fixed order depends on the seed, not on the
// thread count. Several chunks may be drawn together, one per lane of the pseudo generator's
// vector kernel (kernels/uniform_lanes.h): each gets the samples it has when drawn alone.
#pragma once

#include <boost/random/sobol.hpp>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "wsd/core/rng.h"
#include "wsd/kernels/uniform_lanes.h"
#include "wsd/kinematics/chain.h"

namespace wsd {

enum class Sampler { kPseudo, kSobol };

inline constexpr long long kSampleChunk = 1 << 16;  // samples per independently seeded chunk
inline constexpr int kSampleBatch = 256;            // samples per structure-of-arrays batch

// ⌈samples / kSampleChunk⌉ (no overflow near LLONG_MAX).
long long SampleChunkCount(long long samples);
// The samples of chunk `chunk`: kSampleChunk, or what is left of `samples` for the last chunk.
long long SamplesInChunk(long long samples, long long chunk);

// Chunks first ... first + lanes − 1, drawn together: chunks of one group have equal sizes.
struct ChunkGroup {
  long long first;
  int lanes;
};
// The chunks of `samples` in groups of at most `max_lanes` (<= kUniformLanes) full chunks, in
// order; a last, partial chunk is a group of its own.
std::vector<ChunkGroup> SampleChunkGroups(long long samples, int max_lanes);
// The group size for this machine: kUniformLanes, or fewer where that would leave a worker
// thread without a group (1 when there are fewer full chunks than workers). Results do not
// depend on it.
int SampleGroupLanes(long long samples);

// The joint samples of one group of chunks, batch after batch.
class JointSampleSource {
 public:
  JointSampleSource(const Chain& chain, Sampler sampler, std::uint64_t seed, ChunkGroup group);
  JointSampleSource(const Chain& chain, Sampler sampler, std::uint64_t seed, long long chunk)
      : JointSampleSource(chain, sampler, seed, ChunkGroup{chunk, 1}) {}
  // The next `count` <= kSampleBatch samples of every lane l:
  // theta[l][i * kSampleBatch + s] for joint i, in its limits.
  void Next(int count, double* const* theta);
  // A source of one lane (a lone chunk).
  void Next(int count, double* theta) {
    if (lanes_ != 1) throw std::logic_error("JointSampleSource::Next: one array for several lanes");
    Next(count, &theta);
  }

 private:
  const Chain& chain_;
  Sampler sampler_;
  int lanes_;
  std::uint64_t state_[4 * kUniformLanes];   // pseudo: lane l's word w at state_[w * kUniformLanes + l]
  std::vector<boost::random::sobol> sobol_;  // sobol: one per lane (its tables are costly to build)
  std::vector<double> shift_;
};

}  // namespace wsd

#include "wsd/moments/joint_samples.h"

#include <algorithm>

#include "wsd/core/parallel.h"

namespace wsd {

long long SampleChunkCount(long long samples) { return samples / kSampleChunk + (samples % kSampleChunk != 0 ? 1 : 0); }

long long SamplesInChunk(long long samples, long long chunk) {
  return std::min(kSampleChunk, samples - chunk * kSampleChunk);
}

std::vector<ChunkGroup> SampleChunkGroups(long long samples, int max_lanes) {
  if (max_lanes < 1 || max_lanes > kUniformLanes) throw std::invalid_argument("SampleChunkGroups: lanes out of range");
  std::vector<ChunkGroup> groups;
  const long long full = samples / kSampleChunk;
  for (long long first = 0; first < full; first += max_lanes)
    groups.push_back({first, static_cast<int>(std::min<long long>(max_lanes, full - first))});
  if (samples % kSampleChunk != 0) groups.push_back({full, 1});
  return groups;
}

int SampleGroupLanes(long long samples) {
  const long long per_worker = samples / kSampleChunk / WorkerCount();
  return static_cast<int>(std::clamp<long long>(per_worker, 1, kUniformLanes));
}

JointSampleSource::JointSampleSource(const Chain& chain, Sampler sampler, std::uint64_t seed, ChunkGroup group)
    : chain_(chain), sampler_(sampler), lanes_(group.lanes) {
  if (lanes_ < 1 || lanes_ > kUniformLanes) throw std::invalid_argument("JointSampleSource: lanes out of range");
  if (sampler_ == Sampler::kPseudo) {
    for (int l = 0; l < kUniformLanes; ++l) {  // lanes past the group's step on lane 0's copy, unused
      const Xoshiro256 random(seed, static_cast<std::uint64_t>(group.first + (l < lanes_ ? l : 0)));
      for (int w = 0; w < 4; ++w) state_[w * kUniformLanes + l] = random.state(w);
    }
    return;
  }
  for (int l = 0; l < lanes_; ++l) {
    sobol_.emplace_back(chain.dof());
    sobol_.back().seed(static_cast<boost::uintmax_t>((group.first + l) * kSampleChunk));
  }
  Xoshiro256 shift_source(seed, ~0ULL);  // one random shift per joint, the same for all chunks
  for (int i = 0; i < chain.dof(); ++i) shift_.push_back(shift_source.Uniform());
}

void JointSampleSource::Next(int count, double* const* theta) {
  const int dof = chain_.dof();
  if (sampler_ == Sampler::kPseudo) {  // θ = lower + width · u while drawing: one pass over theta
    double* angles[kUniformLanes];
    for (int i = 0; i < dof; ++i) {
      for (int l = 0; l < lanes_; ++l) angles[l] = theta[l] + i * kSampleBatch;
      const double lower = chain_.joint(i).lower, width = chain_.joint(i).upper - lower;
      DrawUniformLanes(state_, lanes_, count, lower, width, angles);
    }
    return;
  }
  for (int l = 0; l < lanes_; ++l) {
    for (int s = 0; s < count; ++s) {
      for (int i = 0; i < dof; ++i) {
        double u = static_cast<double>(sobol_[l]() >> 11) * 0x1.0p-53 + shift_[i];
        theta[l][i * kSampleBatch + s] = u >= 1.0 ? u - 1.0 : u;
      }
    }
    for (int i = 0; i < dof; ++i) {
      const double lower = chain_.joint(i).lower, width = chain_.joint(i).upper - lower;
      double* angle = theta[l] + i * kSampleBatch;
      for (int s = 0; s < count; ++s) angle[s] = lower + width * angle[s];
    }
  }
}

}  // namespace wsd

#include "wsd/moments/joint_samples.h"

namespace wsd {

long long SampleChunkCount(long long samples) { return samples / kSampleChunk + (samples % kSampleChunk != 0 ? 1 : 0); }

long long SamplesInChunk(long long samples, long long chunk) {
  return std::min(kSampleChunk, samples - chunk * kSampleChunk);
}

JointSampleSource::JointSampleSource(const Chain& chain, Sampler sampler, std::uint64_t seed, long long chunk)
    : chain_(chain), sampler_(sampler), random_(seed, static_cast<std::uint64_t>(chunk)) {
  if (sampler_ == Sampler::kSobol) {
    sobol_.emplace(chain.dof());
    sobol_->seed(static_cast<boost::uintmax_t>(chunk * kSampleChunk));
    Xoshiro256 shift_source(seed, ~0ULL);  // one random shift per joint, the same for all chunks
    for (int i = 0; i < chain.dof(); ++i) shift_.push_back(shift_source.Uniform());
  }
}

void JointSampleSource::Next(int count, double* theta) {
  const int dof = chain_.dof();
  if (sampler_ == Sampler::kPseudo) {
    Xoshiro256 random = random_;     // a local copy stays in registers (theta cannot alias it)
    for (int i = 0; i < dof; ++i) {  // θ = lower + width · u in the drawing loop: one pass over theta
      const double lower = chain_.joint(i).lower, width = chain_.joint(i).upper - lower;
      double* angle = theta + i * kSampleBatch;
      for (int s = 0; s < count; ++s) angle[s] = lower + width * random.Uniform();
    }
    random_ = random;
    return;
  }
  for (int s = 0; s < count; ++s) {
    for (int i = 0; i < dof; ++i) {
      double u = static_cast<double>((*sobol_)() >> 11) * 0x1.0p-53 + shift_[i];
      theta[i * kSampleBatch + s] = u >= 1.0 ? u - 1.0 : u;
    }
  }
  for (int i = 0; i < dof; ++i) {
    const double lower = chain_.joint(i).lower, width = chain_.joint(i).upper - lower;
    double* angle = theta + i * kSampleBatch;
    for (int s = 0; s < count; ++s) angle[s] = lower + width * angle[s];
  }
}

}  // namespace wsd

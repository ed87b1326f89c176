#include "wsd/moments/monte_carlo_backend.h"

#include <boost/random/sobol.hpp>
#include <cmath>
#include <optional>
#include <vector>

#include "wsd/core/errors.h"
#include "wsd/core/parallel.h"
#include "wsd/core/rng.h"
#include "wsd/kernels/monomial_sums.h"
#include "wsd/kinematics/batch_fk.h"

namespace wsd {
namespace {

constexpr long long kChunk = 1 << 16;  // samples per independently seeded chunk
constexpr int kBatch = 256;            // samples per structure-of-arrays batch

// Fills unit[i * kBatch + s] in [0, 1) for joint i and sample s of samples [first, first + count).
class UnitSource {
 public:
  UnitSource(Sampler sampler, int dof, std::uint64_t seed, long long chunk, long long first)
      : sampler_(sampler), dof_(dof), random_(seed, static_cast<std::uint64_t>(chunk)) {
    if (sampler_ == Sampler::kSobol) {
      sobol_.emplace(dof);
      sobol_->seed(static_cast<boost::uintmax_t>(first));
      Xoshiro256 shift_source(seed, ~0ULL);  // one random shift per joint, the same for all chunks
      for (int i = 0; i < dof; ++i) shift_.push_back(shift_source.Uniform());
    }
  }
  void Fill(int count, double* unit) {
    if (sampler_ == Sampler::kPseudo) {
      Xoshiro256 random = random_;  // a local copy stays in registers (unit cannot alias it)
      for (int i = 0; i < dof_; ++i)
        for (int s = 0; s < count; ++s) unit[i * kBatch + s] = random.Uniform();
      random_ = random;
      return;
    }
    for (int s = 0; s < count; ++s) {
      for (int i = 0; i < dof_; ++i) {
        double u = static_cast<double>((*sobol_)() >> 11) * 0x1.0p-53 + shift_[i];
        unit[i * kBatch + s] = u >= 1.0 ? u - 1.0 : u;
      }
    }
  }

 private:
  Sampler sampler_;
  int dof_;
  Xoshiro256 random_;
  std::optional<boost::random::sobol> sobol_;  // only for Sobol: its tables are costly to build
  std::vector<double> shift_;
};

// One batch of samples: joint angles theta (joint-major, stride kBatch) and their points x, y, z.
struct Batch {
  explicit Batch(int dof) : theta(dof * kBatch), x(kBatch), y(kBatch), z(kBatch) {}
  std::vector<double> theta, x, y, z;
};

void DrawBatch(const Chain& chain, UnitSource* source, int n, Batch* batch) {
  source->Fill(n, batch->theta.data());
  for (int i = 0; i < chain.dof(); ++i) {
    const double lower = chain.joint(i).lower, width = chain.joint(i).upper - lower;
    double* angle = batch->theta.data() + i * kBatch;
    for (int s = 0; s < n; ++s) angle[s] = lower + width * angle[s];
  }
  BatchPositions(chain, batch->theta.data(), kBatch, n, batch->x.data(), batch->y.data(), batch->z.data());
}

// Sums of x^k and (x^k)² over one chunk, for every monomial of `basis`.
void AccumulateChunk(const Chain& chain, const MonomialBasis& basis, Sampler sampler, std::uint64_t seed,
                     long long chunk, long long first, long long count, double* sums, double* squares) {
  const int dof = chain.dof(), order = basis.order();
  UnitSource source(sampler, dof, seed, chunk, first);
  Batch batch(dof);
  std::vector<double> powers(3 * (order + 1) * kBatch);  // powers[(axis * (order+1) + e) * kBatch + s]
  for (long long done = 0; done < count; done += kBatch) {
    const int n = static_cast<int>(std::min<long long>(kBatch, count - done));
    DrawBatch(chain, &source, n, &batch);
    AccumulateMonomialSums(batch.x.data(), batch.y.data(), batch.z.data(), nullptr, n, basis.dim(), order,
                           basis.exponents().data(), basis.size(), kBatch, powers.data(), sums, squares);
  }
}

// ⌈samples / kChunk⌉ without the overflow of samples + kChunk − 1 near LLONG_MAX.
long long ChunkCount(long long samples) { return samples / kChunk + (samples % kChunk != 0 ? 1 : 0); }

}  // namespace

MomentResult MonteCarloBackend::Compute(const Chain& chain, int order) const {
  MomentSet moments(chain.task_dim(), order);
  const MonomialBasis& basis = moments.basis();
  const int size = basis.size();
  const long long chunks = ChunkCount(samples_);
  std::vector<double> sums(chunks * size, 0.0), squares(chunks * size, 0.0);
  ParallelFor(chunks, [&](long long chunk, int) {
    const long long first = chunk * kChunk;
    AccumulateChunk(chain, basis, sampler_, seed_, chunk, first, std::min(kChunk, samples_ - first),
                    &sums[chunk * size], &squares[chunk * size]);
  });
  const double n = static_cast<double>(samples_);
  for (int index = 0; index < size; ++index) {
    double sum = 0.0, square = 0.0;
    for (long long chunk = 0; chunk < chunks; ++chunk) {  // fixed order: reproducible totals
      sum += sums[chunk * size + index];
      square += squares[chunk * size + index];
    }
    const double mean = sum / n;
    moments.values()[index] = mean;
    const double variance = samples_ > 1 ? std::max(0.0, square / n - mean * mean) * n / (n - 1.0) : 0.0;
    moments.standard_errors()[index] = std::sqrt(variance / n);
  }
  moments.values()[0] = 1.0;
  moments.standard_errors()[0] = 0.0;
  return {moments, samples_};
}

Eigen::MatrixXd SampleWorkspace(const Chain& chain, long long samples, std::uint64_t seed) {
  const int dof = chain.dof();
  Eigen::MatrixXd points(samples, chain.task_dim());
  const long long chunks = ChunkCount(samples);
  ParallelFor(chunks, [&](long long chunk, int) {
    const long long first = chunk * kChunk, count = std::min(kChunk, samples - first);
    UnitSource source(Sampler::kPseudo, dof, seed, chunk, first);
    Batch batch(dof);
    for (long long done = 0; done < count; done += kBatch) {
      const int n = static_cast<int>(std::min<long long>(kBatch, count - done));
      DrawBatch(chain, &source, n, &batch);
      for (int s = 0; s < n; ++s) {
        const long long row = first + done + s;
        points(row, 0) = batch.x[s];
        points(row, 1) = batch.y[s];
        if (chain.task_dim() == 3) points(row, 2) = batch.z[s];
      }
    }
  });
  return points;
}

}  // namespace wsd

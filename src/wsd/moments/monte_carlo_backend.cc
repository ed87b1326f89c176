#include "wsd/moments/monte_carlo_backend.h"

#include <cmath>
#include <deque>
#include <optional>
#include <vector>

#include "wsd/core/parallel.h"
#include "wsd/kernels/monomial_sums.h"
#include "wsd/kinematics/batch_fk.h"

namespace wsd {
namespace {

// One batch of samples: joint angles theta (joint-major, stride kSampleBatch), their points x, y, z
// and, when weighted, their manipulability weights.
struct Batch {
  Batch(const Chain& chain, bool weighted)
      : chain(chain), theta(chain.dof() * kSampleBatch), x(kSampleBatch), y(kSampleBatch), z(kSampleBatch) {
    if (!weighted) return;
    pose_weights.emplace(chain, kSampleBatch);
    weight.resize(kSampleBatch);
  }
  // The points (and weights) of the n <= kSampleBatch samples in theta: batched FK, or the pose-weight kernel.
  void Evaluate(int n) {
    if (pose_weights) {
      pose_weights->Compute(theta.data(), kSampleBatch, n, x.data(), y.data(), z.data(), weight.data());
    } else {
      BatchPositions(chain, theta.data(), kSampleBatch, n, x.data(), y.data(), z.data());
    }
  }
  const Chain& chain;
  std::vector<double> theta, x, y, z, weight;
  std::optional<BatchPoseWeights> pose_weights;
};

// The batches of one group of chunks, one per lane.
class GroupBatches {
 public:
  GroupBatches(const Chain& chain, Sampler sampler, std::uint64_t seed, ChunkGroup group, bool weighted)
      : source_(chain, sampler, seed, group) {
    for (int l = 0; l < group.lanes; ++l) {
      batches_.emplace_back(chain, weighted);
      theta_[l] = batches_.back().theta.data();
    }
  }
  // Draws the next n samples of every lane and evaluates them.
  void Draw(int n) {
    source_.Next(n, theta_);
    for (Batch& batch : batches_) batch.Evaluate(n);
  }
  Batch& lane(int l) { return batches_[l]; }

 private:
  JointSampleSource source_;
  std::deque<Batch> batches_;  // not moved as it grows: theta_ points into them
  double* theta_[kUniformLanes];
};

// Per chunk: Σ v, Σ v², Σ w v for v = w x^k and every monomial, and Σ w, Σ w² (w = 1 unweighted).
struct ChunkSums {
  std::vector<double> sums, squares, cross;
  double weight = 0.0, weight_square = 0.0;
};

// The sums of every chunk of `group`, in lane order.
std::vector<ChunkSums> AccumulateGroup(const Chain& chain, const MonomialBasis& basis, Sampler sampler,
                                       SampleWeight weight, std::uint64_t seed, ChunkGroup group, long long count) {
  const int order = basis.order(), size = basis.size();
  const bool weighted = weight == SampleWeight::kManipulability;
  GroupBatches batches(chain, sampler, seed, group, weighted);
  std::vector<ChunkSums> out(group.lanes, ChunkSums{std::vector<double>(size, 0.0), std::vector<double>(size, 0.0),
                                                    std::vector<double>(weighted ? size : 0, 0.0)});
  std::vector<double> powers(3 * (order + 1) * kSampleBatch);  // powers[(axis * (order+1) + e) * kSampleBatch + s]
  for (long long done = 0; done < count; done += kSampleBatch) {
    const int n = static_cast<int>(std::min<long long>(kSampleBatch, count - done));
    batches.Draw(n);
    for (int l = 0; l < group.lanes; ++l) {
      const Batch& batch = batches.lane(l);
      ChunkSums& sums = out[l];
      if (weighted) {
        for (int s = 0; s < n; ++s) {
          sums.weight += batch.weight[s];
          sums.weight_square += batch.weight[s] * batch.weight[s];
        }
      }
      AccumulateMonomialSums(batch.x.data(), batch.y.data(), batch.z.data(), weighted ? batch.weight.data() : nullptr,
                             n, basis.dim(), order, basis.exponents().data(), size, kSampleBatch, powers.data(),
                             sums.sums.data(), sums.squares.data(), weighted ? sums.cross.data() : nullptr);
    }
  }
  if (!weighted) {
    for (ChunkSums& sums : out) sums.weight = sums.weight_square = static_cast<double>(count);
  }
  return out;
}

}  // namespace

MomentResult MonteCarloBackend::Compute(const Chain& chain, int order) const {
  MomentSet moments(chain.task_dim(), order);
  const MonomialBasis& basis = moments.basis();
  const int size = basis.size();
  const bool weighted = weight_ == SampleWeight::kManipulability;
  if (weighted) RequireWeightableChain(chain, "", "weight");
  const std::vector<ChunkGroup> groups = SampleChunkGroups(samples_, SampleGroupLanes(samples_));
  std::vector<ChunkSums> parts(SampleChunkCount(samples_));
  ParallelFor(static_cast<long long>(groups.size()), [&](long long g, int) {
    const ChunkGroup group = groups[g];
    std::vector<ChunkSums> sums =
        AccumulateGroup(chain, basis, sampler_, weight_, seed_, group, SamplesInChunk(samples_, group.first));
    for (int l = 0; l < group.lanes; ++l) parts[group.first + l] = std::move(sums[l]);
  });
  const double n = static_cast<double>(samples_);
  double weight = 0.0, weight_square = 0.0;
  for (const ChunkSums& part : parts) {  // fixed order: reproducible totals
    weight += part.weight;
    weight_square += part.weight_square;
  }
  for (int index = 0; index < size; ++index) {
    double sum = 0.0, square = 0.0, cross = 0.0;
    for (const ChunkSums& part : parts) {
      sum += part.sums[index];
      square += part.squares[index];
      if (weighted) cross += part.cross[index];
    }
    double mean, variance;
    if (weighted) {
      // Σ w² (x^k − m)² = Σ v² − 2 m Σ w v + m² Σ w²,  v = w x^k.
      mean = weight > 0.0 ? sum / weight : 0.0;
      const double spread = std::max(0.0, square - 2.0 * mean * cross + mean * mean * weight_square);
      variance = weight > 0.0 ? spread / (weight * weight) * n : 0.0;
    } else {
      mean = sum / n;
      variance = samples_ > 1 ? std::max(0.0, square / n - mean * mean) * n / (n - 1.0) : 0.0;
    }
    moments.values()[index] = mean;
    moments.standard_errors()[index] = std::sqrt(variance / n);
  }
  moments.values()[0] = 1.0;
  moments.standard_errors()[0] = 0.0;
  MomentResult result{moments, samples_};
  if (weighted) {
    result.total_weight = weight / n;
    const double spread =
        samples_ > 1 ? std::max(0.0, weight_square / n - result.total_weight * result.total_weight) : 0.0;
    result.total_weight_stderr = samples_ > 1 ? std::sqrt(spread / (n - 1.0)) : 0.0;
  }
  return result;
}

Eigen::MatrixXd SampleWorkspace(const Chain& chain, long long samples, std::uint64_t seed, Eigen::VectorXd* weights) {
  Eigen::MatrixXd points(samples, chain.task_dim());
  if (weights != nullptr) {
    RequireWeightableChain(chain, "", "weight");
    weights->resize(samples);
  }
  const long long chunks = SampleChunkCount(samples);
  ParallelFor(chunks, [&](long long chunk, int) {
    const long long first = chunk * kSampleChunk, count = SamplesInChunk(samples, chunk);
    JointSampleSource source(chain, Sampler::kPseudo, seed, chunk);
    Batch batch(chain, weights != nullptr);
    for (long long done = 0; done < count; done += kSampleBatch) {
      const int n = static_cast<int>(std::min<long long>(kSampleBatch, count - done));
      source.Next(n, batch.theta.data());
      batch.Evaluate(n);
      for (int s = 0; s < n; ++s) {
        const long long row = first + done + s;
        points(row, 0) = batch.x[s];
        points(row, 1) = batch.y[s];
        if (chain.task_dim() == 3) points(row, 2) = batch.z[s];
        if (weights != nullptr) (*weights)[row] = batch.weight[s];
      }
    }
  });
  return points;
}

}  // namespace wsd

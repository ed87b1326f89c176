#include "wsd/gmm/em.h"

#include <algorithm>
#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/core/parallel.h"
#include "wsd/core/rng.h"
#include "wsd/core/timing.h"
#include "wsd/gmm/fast_exp.h"

namespace wsd {
namespace {

constexpr long long kChunk = 8192;
constexpr int kLloydIterations = 10;

long long ChunkCount(long long n) { return (n + kChunk - 1) / kChunk; }

// Columns [1, x_a, x_a x_b (a <= b)] per sample: one GEMM with the responsibilities gives every
// component's zeroth, first and second raw moments.
Eigen::MatrixXd Features(const Eigen::MatrixXd& samples) {
  const int r = static_cast<int>(samples.cols());
  Eigen::MatrixXd features(samples.rows(), 1 + r + r * (r + 1) / 2);
  features.col(0).setOnes();
  features.middleCols(1, r) = samples;
  int next = 1 + r;
  for (int a = 0; a < r; ++a) {
    for (int b = a; b < r; ++b) features.col(next++) = samples.col(a).cwiseProduct(samples.col(b));
  }
  return features;
}

// Σ over chunks (in chunk order, so the result does not depend on the thread count) of
// weights.middleCols(chunk) * features.middleRows(chunk): K × F.
Eigen::MatrixXd WeightedSums(const Eigen::MatrixXd& weights, const Eigen::MatrixXd& features) {
  const long long n = features.rows(), chunks = ChunkCount(n);
  std::vector<Eigen::MatrixXd> partial(chunks);
  ParallelFor(chunks, [&](long long chunk, int) {
    const long long first = chunk * kChunk, count = std::min(kChunk, n - first);
    partial[chunk].noalias() = weights.middleCols(first, count) * features.middleRows(first, count);
  });
  Eigen::MatrixXd total = Eigen::MatrixXd::Zero(weights.rows(), features.cols());
  for (const Eigen::MatrixXd& p : partial) total += p;
  return total;
}

// Mixture from per-component sums [N_i, Σ x, Σ x_a x_b].
GaussianMixture MixtureFromSums(const Eigen::MatrixXd& sums, int r, double total, double floor) {
  std::vector<GaussianComponent> components;
  for (int i = 0; i < sums.rows(); ++i) {
    const double mass = sums(i, 0) + 10.0 * std::numeric_limits<double>::epsilon();
    GaussianComponent c{mass / total, sums.row(i).segment(1, r).transpose() / mass, Eigen::MatrixXd(r, r)};
    int next = 1 + r;
    for (int a = 0; a < r; ++a) {
      for (int b = a; b < r; ++b, ++next) c.covariance(a, b) = c.covariance(b, a) = sums(i, next) / mass - c.mean[a] * c.mean[b];
    }
    c.covariance.diagonal().array() += floor;
    components.push_back(std::move(c));
  }
  double weight_sum = 0.0;
  for (const GaussianComponent& c : components) weight_sum += c.weight;
  for (GaussianComponent& c : components) c.weight /= weight_sum;
  return GaussianMixture(std::move(components), "em");
}

// k-means++ seeding and Lloyd iterations; returns one-hot labels as a K × N weight matrix.
Eigen::MatrixXd KMeansLabels(const Eigen::MatrixXd& samples, int k, std::uint64_t seed) {
  const long long n = samples.rows();
  Xoshiro256 rng(seed, 0x6b6d65616e73ULL);
  Eigen::MatrixXd centres(k, samples.cols());
  centres.row(0) = samples.row(std::min<long long>(n - 1, static_cast<long long>(rng.Uniform() * n)));
  Eigen::VectorXd nearest = (samples.rowwise() - centres.row(0)).rowwise().squaredNorm();
  for (int c = 1; c < k; ++c) {
    std::vector<double> cumulative(n);
    double total = 0.0;
    for (long long s = 0; s < n; ++s) cumulative[s] = total += nearest[s];
    const long long pick = std::min<long long>(
        n - 1, std::upper_bound(cumulative.begin(), cumulative.end(), rng.Uniform() * total) - cumulative.begin());
    centres.row(c) = samples.row(pick);
    nearest = nearest.cwiseMin((samples.rowwise() - centres.row(c)).rowwise().squaredNorm());
  }
  std::vector<int> labels(n, 0);
  double previous_inertia = INFINITY;
  for (int iteration = 0; iteration < kLloydIterations; ++iteration) {
    std::vector<double> inertia(ChunkCount(n), 0.0);
    ParallelFor(ChunkCount(n), [&](long long chunk, int) {
      const long long first = chunk * kChunk, last = std::min(n, first + kChunk);
      const long long count = last - first;
      std::vector<double> best(count, INFINITY);
      for (int c = 0; c < k; ++c) {
        std::vector<double> distance(count, 0.0);
        for (int axis = 0; axis < samples.cols(); ++axis) {
          const double* x = samples.col(axis).data() + first;
          const double centre = centres(c, axis);
#pragma omp simd
          for (long long j = 0; j < count; ++j) distance[j] += (x[j] - centre) * (x[j] - centre);
        }
        for (long long j = 0; j < count; ++j) {
          if (distance[j] < best[j]) {
            best[j] = distance[j];
            labels[first + j] = c;
          }
        }
      }
      for (double value : best) inertia[chunk] += value;
    });
    double total_inertia = 0.0;
    for (double value : inertia) total_inertia += value;
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(k, samples.cols());
    Eigen::VectorXd counts = Eigen::VectorXd::Zero(k);
    for (long long s = 0; s < n; ++s) {
      sums.row(labels[s]) += samples.row(s);
      counts[labels[s]] += 1.0;
    }
    for (int c = 0; c < k; ++c) {
      if (counts[c] > 0) centres.row(c) = sums.row(c) / counts[c];
    }
    if (previous_inertia - total_inertia <= 1e-4 * total_inertia) break;
    previous_inertia = total_inertia;
  }
  Eigen::MatrixXd one_hot = Eigen::MatrixXd::Zero(k, n);
  for (long long s = 0; s < n; ++s) one_hot(labels[s], s) = 1.0;
  return one_hot;
}

}  // namespace

EmResult FitEm(const Eigen::MatrixXd& samples, const EmOptions& options) {
  const Stopwatch watch;
  const long long n = samples.rows();
  const int r = static_cast<int>(samples.cols()), k = options.components;
  WSD_CHECK(k >= 1 && n >= k, "EM needs at least as many samples as components");
  WSD_CHECK(options.max_iterations >= 1 && options.tolerance > 0.0 && options.covariance_floor >= 0.0, "EM options");
  const Eigen::MatrixXd features = Features(samples);
  GaussianMixture mixture =
      MixtureFromSums(WeightedSums(KMeansLabels(samples, k, options.seed), features), r, n, options.covariance_floor);
  EmResult result{mixture, {}, 0, false, 0.0};
  Eigen::MatrixXd terms;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    mixture.ComponentLogDensities(samples, &terms);  // K × N, becomes γ in place
    std::vector<double> chunk_log_likelihood(ChunkCount(n), 0.0);
    ParallelFor(ChunkCount(n), [&](long long chunk, int) {
      const long long first = chunk * kChunk, last = std::min(n, first + kChunk);
      for (long long s = first; s < last; ++s) {
        double* column = terms.col(s).data();
        double peak = column[0];
        for (int i = 1; i < k; ++i) peak = std::max(peak, column[i]);
        double sum = 0.0;
#pragma omp simd reduction(+ : sum)
        for (int i = 0; i < k; ++i) sum += FastExp(column[i] - peak);
        const double log_density = peak + std::log(sum);
#pragma omp simd
        for (int i = 0; i < k; ++i) column[i] = FastExp(column[i] - log_density);
        chunk_log_likelihood[chunk] += log_density;
      }
    });
    double log_likelihood = 0.0;
    for (double value : chunk_log_likelihood) log_likelihood += value;
    log_likelihood /= static_cast<double>(n);
    result.log_likelihood.push_back(log_likelihood);
    result.iterations = iteration + 1;
    result.mixture = mixture;
    if (iteration > 0 && std::abs(log_likelihood - result.log_likelihood[iteration - 1]) < options.tolerance) {
      result.converged = true;
      break;
    }
    mixture = MixtureFromSums(WeightedSums(terms, features), r, n, options.covariance_floor);
  }
  result.seconds = watch.Seconds();
  return result;
}

}  // namespace wsd

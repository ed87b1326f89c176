#include "wsd/gmm/em.h"

#include <algorithm>
#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/core/parallel.h"
#include "wsd/core/rng.h"
#include "wsd/core/timing.h"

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
// gamma.middleRows(chunk)ᵀ * features.middleRows(chunk): K × F.
Eigen::MatrixXd WeightedSums(const Eigen::MatrixXd& gamma, const Eigen::MatrixXd& features) {
  const long long n = features.rows(), chunks = ChunkCount(n);
  std::vector<Eigen::MatrixXd> partial(chunks);
  ParallelFor(chunks, [&](long long chunk, int) {
    const long long first = chunk * kChunk, count = std::min(kChunk, n - first);
    partial[chunk].noalias() = gamma.middleRows(first, count).transpose() * features.middleRows(first, count);
  });
  Eigen::MatrixXd total = Eigen::MatrixXd::Zero(gamma.cols(), features.cols());
  for (const Eigen::MatrixXd& p : partial) total += p;
  return total;
}

// The same sums for hard labels (γ_ni = 1 if labels[n] = i): K × F.
Eigen::MatrixXd LabelSums(const std::vector<int>& labels, int k, const Eigen::MatrixXd& features) {
  Eigen::MatrixXd total = Eigen::MatrixXd::Zero(k, features.cols());
  for (int f = 0; f < features.cols(); ++f) {
    const double* column = features.col(f).data();
    for (size_t s = 0; s < labels.size(); ++s) total(labels[s], f) += column[s];
  }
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
      for (int b = a; b < r; ++b, ++next)
        c.covariance(a, b) = c.covariance(b, a) = sums(i, next) / mass - c.mean[a] * c.mean[b];
    }
    c.covariance.diagonal().array() += floor;
    components.push_back(std::move(c));
  }
  double weight_sum = 0.0;
  for (const GaussianComponent& c : components) weight_sum += c.weight;
  for (GaussianComponent& c : components) c.weight /= weight_sum;
  return GaussianMixture(std::move(components), "em");
}

// Squared distances of samples [first, first + count) to `centre` into distance[0, count).
void SquaredDistances(const Eigen::MatrixXd& samples, long long first, long long count, const double* centre,
                      double* distance) {
  std::fill(distance, distance + count, 0.0);
  for (int axis = 0; axis < samples.cols(); ++axis) {
    const double* x = samples.col(axis).data() + first;
    const double c = centre[axis];
#pragma omp simd
    for (long long j = 0; j < count; ++j) distance[j] += (x[j] - c) * (x[j] - c);
  }
}

// k-means++ seeding and Lloyd iterations; returns the label of every sample.
std::vector<int> KMeansLabels(const Eigen::MatrixXd& samples, int k, std::uint64_t seed) {
  const long long n = samples.rows(), chunks = ChunkCount(n);
  const int r = static_cast<int>(samples.cols());
  Xoshiro256 rng(seed, 0x6b6d65616e73ULL);
  // Centres row by row (k × r, row-major) so that one centre is r contiguous values.
  std::vector<double> centres(static_cast<size_t>(k) * r);
  auto set_centre = [&](int c, long long sample) {
    for (int axis = 0; axis < r; ++axis) centres[c * r + axis] = samples(sample, axis);
  };
  set_centre(0, std::min<long long>(n - 1, static_cast<long long>(rng.Uniform() * n)));
  std::vector<double> nearest(n), cumulative(n);
  ParallelFor(chunks, [&](long long chunk, int) {
    const long long first = chunk * kChunk;
    SquaredDistances(samples, first, std::min(kChunk, n - first), centres.data(), nearest.data() + first);
  });
  for (int c = 1; c < k; ++c) {
    double total = 0.0;
    for (long long s = 0; s < n; ++s) cumulative[s] = total += nearest[s];
    const long long pick = std::min<long long>(
        n - 1, std::upper_bound(cumulative.begin(), cumulative.end(), rng.Uniform() * total) - cumulative.begin());
    set_centre(c, pick);
    ParallelFor(chunks, [&](long long chunk, int) {
      const long long first = chunk * kChunk, count = std::min(kChunk, n - first);
      std::vector<double> distance(count);
      SquaredDistances(samples, first, count, &centres[c * r], distance.data());
      for (long long j = 0; j < count; ++j) nearest[first + j] = std::min(nearest[first + j], distance[j]);
    });
  }
  std::vector<int> labels(n, 0);
  // Per chunk: inertia, and per centre the coordinate sums (r) and the count, for the update.
  std::vector<double> inertia(chunks);
  std::vector<std::vector<double>> partial(chunks, std::vector<double>(static_cast<size_t>(k) * (r + 1)));
  double previous_inertia = INFINITY;
  for (int iteration = 0; iteration < kLloydIterations; ++iteration) {
    ParallelFor(chunks, [&](long long chunk, int) {
      const long long first = chunk * kChunk, count = std::min(kChunk, n - first);
      std::vector<double> best(count, INFINITY), distance(count);
      for (int c = 0; c < k; ++c) {
        SquaredDistances(samples, first, count, &centres[c * r], distance.data());
        for (long long j = 0; j < count; ++j) {
          if (distance[j] < best[j]) {
            best[j] = distance[j];
            labels[first + j] = c;
          }
        }
      }
      std::vector<double>& sums = partial[chunk];
      std::fill(sums.begin(), sums.end(), 0.0);
      inertia[chunk] = 0.0;
      for (long long j = 0; j < count; ++j) {
        inertia[chunk] += best[j];
        double* entry = &sums[labels[first + j] * (r + 1)];
        for (int axis = 0; axis < r; ++axis) entry[axis] += samples(first + j, axis);
        entry[r] += 1.0;
      }
    });
    double total_inertia = 0.0;
    std::vector<double> sums(static_cast<size_t>(k) * (r + 1), 0.0);
    for (long long chunk = 0; chunk < chunks; ++chunk) {
      total_inertia += inertia[chunk];
      for (size_t i = 0; i < sums.size(); ++i) sums[i] += partial[chunk][i];
    }
    for (int c = 0; c < k; ++c) {
      const double count = sums[c * (r + 1) + r];
      if (count == 0.0) continue;
      for (int axis = 0; axis < r; ++axis) centres[c * r + axis] = sums[c * (r + 1) + axis] / count;
    }
    if (previous_inertia - total_inertia <= 1e-4 * total_inertia) break;
    previous_inertia = total_inertia;
  }
  return labels;
}

}  // namespace

ResourceEstimate EmCost(double samples, double components, int dim, int max_iterations) {
  const double features = 1.0 + dim + dim * (dim + 1) / 2.0;
  return {8.0 * samples * (dim + features + components),
          samples * components * (dim * dim + 10.0) * (max_iterations + 10.0)};
}

EmResult FitEm(const Eigen::MatrixXd& samples, const EmOptions& options, const Eigen::VectorXd* weights) {
  const Stopwatch watch;
  const long long n = samples.rows();
  const int r = static_cast<int>(samples.cols()), k = options.components;
  WSD_CHECK(k >= 1 && n >= k, "EM needs at least as many samples as components");
  WSD_CHECK(options.max_iterations >= 1 && options.tolerance > 0.0 && options.covariance_floor >= 0.0, "EM options");
  WSD_CHECK(weights == nullptr || weights->size() == n, "one weight per sample");
  Eigen::MatrixXd features = Features(samples);
  double total = static_cast<double>(n);
  if (weights != nullptr) {  // every feature row times its sample's weight: weighted component sums
    features.array().colwise() *= weights->array();
    total = weights->sum();
  }
  GaussianMixture mixture = MixtureFromSums(LabelSums(KMeansLabels(samples, k, options.seed), k, features), r, total,
                                            options.covariance_floor);
  EmResult result{mixture, {}, 0, false, 0.0};
  Eigen::MatrixXd gamma;  // N × K, reused by every E-step
  Eigen::VectorXd log_densities;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    mixture.Responsibilities(samples, &gamma, &log_densities);
    const double log_likelihood = weights == nullptr ? log_densities.mean() : weights->dot(log_densities) / total;
    result.log_likelihood.push_back(log_likelihood);
    result.iterations = iteration + 1;
    result.mixture = mixture;
    if (iteration > 0 && std::abs(log_likelihood - result.log_likelihood[iteration - 1]) < options.tolerance) {
      result.converged = true;
      break;
    }
    mixture = MixtureFromSums(WeightedSums(gamma, features), r, total, options.covariance_floor);
  }
  result.seconds = watch.Seconds();
  return result;
}

}  // namespace wsd

#include "wsd/gmm/gaussian_mixture.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/parallel.h"
#include "wsd/core/rng.h"
#include "wsd/kernels/mixture_log_density.h"

namespace wsd {
namespace {

constexpr long long kParallelChunk = 8192;  // points per parallel chunk

std::string ComponentKey(size_t i, const char* field) { return "components[" + std::to_string(i) + "]." + field; }

std::string MatrixText(const Eigen::MatrixXd& m) {
  std::ostringstream out;
  out.precision(6);
  out << "[";
  for (int i = 0; i < m.rows(); ++i) {
    out << (i ? ", [" : "[");
    for (int j = 0; j < m.cols(); ++j) out << (j ? ", " : "") << m(i, j);
    out << "]";
  }
  out << "]";
  return out.str();
}

}  // namespace

GaussianMixture::GaussianMixture(std::vector<GaussianComponent> components, const std::string& source)
    : components_(std::move(components)) {
  if (components_.empty()) throw InputError(source, "components", "[]", "a mixture needs at least one component");
  dim_ = static_cast<int>(components_[0].mean.size());
  if (dim_ < 1 || dim_ > 3) {
    throw InputError(source, ComponentKey(0, "mean"), ToText(dim_) + " entries", "the dimension must be 1, 2 or 3");
  }
  coefficients_.assign(MixtureRowCount(dim_) * components_.size(), 0.0);
  double total = 0.0;
  for (size_t i = 0; i < components_.size(); ++i) {
    const GaussianComponent& c = components_[i];
    if (!(c.weight >= 0.0) || !std::isfinite(c.weight)) {
      throw InputError(source, ComponentKey(i, "weight"), ToText(c.weight), "weights must be finite and >= 0");
    }
    total += c.weight;
    if (c.mean.size() != dim_ || !c.mean.allFinite()) {
      throw InputError(source, ComponentKey(i, "mean"), MatrixText(c.mean.transpose()),
                       "expected " + ToText(dim_) + " finite entries");
    }
    if (c.covariance.rows() != dim_ || c.covariance.cols() != dim_ || !c.covariance.allFinite()) {
      throw InputError(source, ComponentKey(i, "covariance"), MatrixText(c.covariance),
                       "expected a finite " + ToText(dim_) + " x " + ToText(dim_) + " matrix");
    }
    const double size = c.covariance.cwiseAbs().maxCoeff();
    if ((c.covariance - c.covariance.transpose()).cwiseAbs().maxCoeff() > 1e-9 * size) {
      throw InputError(source, ComponentKey(i, "covariance"), MatrixText(c.covariance), "not symmetric");
    }
    Eigen::LLT<Eigen::MatrixXd> llt(c.covariance);
    if (llt.info() != Eigen::Success || !(llt.matrixL().toDenseMatrix().diagonal().minCoeff() > 0.0)) {
      throw InputError(source, ComponentKey(i, "covariance"), MatrixText(c.covariance), "not positive definite");
    }
    const Eigen::MatrixXd inverse = llt.matrixL().solve(Eigen::MatrixXd::Identity(dim_, dim_));
    int row_of_coefficients = 0;
    const auto put = [&](double value) { coefficients_[row_of_coefficients++ * components_.size() + i] = value; };
    for (int axis = 0; axis < dim_; ++axis) put(c.mean[axis]);
    for (int row = 0; row < dim_; ++row)
      for (int col = 0; col <= row; ++col) put(inverse(row, col));
    const Eigen::MatrixXd factor = llt.matrixL();
    put(std::log(c.weight) - 0.5 * dim_ * std::log(2.0 * M_PI) - factor.diagonal().array().log().sum());
  }
  if (std::abs(total - 1.0) > 1e-9) {
    throw InputError(source, "components[*].weight", "sum " + ToText(total), "weights must sum to 1");
  }
}

MixtureRows GaussianMixture::Rows() const {
  MixtureRows rows;
  rows.dim = dim_;
  rows.size = size();
  for (int j = 0; j < MixtureRowCount(dim_); ++j) rows.row[j] = &coefficients_[j * components_.size()];
  return rows;
}

// Runs the kernel over `points` in parallel chunks of kParallelChunk; log p into `log_densities`
// (length N), and γ into `gamma` (N × K, column-major) unless null.
void GaussianMixture::EvaluateBatch(const Eigen::MatrixXd& points, double* log_densities, double* gamma) const {
  WSD_CHECK(points.cols() == dim_, "points must be N x dim");
  const long long count = points.rows();
  const long long chunks = (count + kParallelChunk - 1) / kParallelChunk;
  const MixtureRows rows = Rows();
  auto run = [&](long long chunk, int) {
    const long long first = chunk * kParallelChunk, n = std::min(kParallelChunk, count - first);
    const double* columns[3];
    for (int axis = 0; axis < 3; ++axis) columns[axis] = points.data() + std::min(axis, dim_ - 1) * count + first;
    MixtureLogDensities(rows, columns, n, log_densities + first, gamma == nullptr ? nullptr : gamma + first, count);
  };
  if (chunks <= 1) {
    if (count > 0) run(0, 0);
  } else {
    ParallelFor(chunks, run);
  }
}

namespace {
// A point without NaN coordinates whose quadratic form overflowed (|x| beyond about 1e154, or ±inf)
// lies infinitely far out: its log density is -inf, where the kernel's inf - inf gives NaN.
double FarPointLogDensity(double log_density, const double* point, long long stride, int dim) {
  if (!std::isnan(log_density)) return log_density;
  for (int axis = 0; axis < dim; ++axis)
    if (std::isnan(point[axis * stride])) return log_density;
  return -std::numeric_limits<double>::infinity();
}
}  // namespace

double GaussianMixture::LogDensity(Eigen::Ref<const Eigen::VectorXd> point) const {
  WSD_CHECK(point.size() == dim_, "point dimension");
  return FarPointLogDensity(MixtureLogDensityAt(Rows(), point.data()), point.data(), 1, dim_);
}

double GaussianMixture::Density(const Eigen::VectorXd& point) const { return std::exp(LogDensity(point)); }

Eigen::VectorXd GaussianMixture::LogDensities(const Eigen::MatrixXd& points) const {
  Eigen::VectorXd result(points.rows());
  EvaluateBatch(points, result.data(), nullptr);
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    result[i] = FarPointLogDensity(result[i], points.data() + i, points.rows(), dim_);
  return result;
}

Eigen::VectorXd GaussianMixture::Densities(const Eigen::MatrixXd& points) const {
  return LogDensities(points).array().exp();
}

void GaussianMixture::Responsibilities(const Eigen::MatrixXd& points, Eigen::MatrixXd* gamma,
                                       Eigen::VectorXd* log_densities) const {
  gamma->resize(points.rows(), size());
  log_densities->resize(points.rows());
  EvaluateBatch(points, log_densities->data(), gamma->data());
}

Eigen::MatrixXd GaussianMixture::Sample(long long count, std::uint64_t seed) const {
  std::vector<Eigen::MatrixXd> factors;
  std::vector<double> cumulative;
  double total = 0.0;
  for (const GaussianComponent& c : components_) {
    factors.push_back(Eigen::LLT<Eigen::MatrixXd>(c.covariance).matrixL());
    cumulative.push_back(total += c.weight);
  }
  Eigen::MatrixXd samples(count, dim_);
  const long long chunks = (count + kParallelChunk - 1) / kParallelChunk;
  ParallelFor(chunks, [&](long long chunk, int) {
    Xoshiro256 rng(seed, static_cast<std::uint64_t>(chunk));
    const long long first = chunk * kParallelChunk, last = std::min(count, first + kParallelChunk);
    Eigen::VectorXd normal(dim_);
    for (long long s = first; s < last; ++s) {
      const double u = rng.Uniform() * total;
      const int i =
          std::min<int>(size() - 1, std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
      for (int axis = 0; axis < dim_; ++axis) normal[axis] = rng.Normal();
      samples.row(s) = (components_[i].mean + factors[i] * normal).transpose();
    }
  });
  return samples;
}

Eigen::VectorXd GaussianMixture::Mean() const {
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(dim_);
  for (const GaussianComponent& c : components_) mean += c.weight * c.mean;
  return mean;
}

Eigen::MatrixXd GaussianMixture::Covariance() const {
  const Eigen::VectorXd mean = Mean();
  Eigen::MatrixXd second = Eigen::MatrixXd::Zero(dim_, dim_);
  for (const GaussianComponent& c : components_) second += c.weight * (c.covariance + c.mean * c.mean.transpose());
  return second - mean * mean.transpose();
}

GaussianMixture GaussianMixture::Marginal(const std::vector<int>& axes) const {
  WSD_CHECK(!axes.empty() && std::is_sorted(axes.begin(), axes.end()) &&
                std::adjacent_find(axes.begin(), axes.end()) == axes.end() && axes.front() >= 0 && axes.back() < dim_,
            "marginal axes must be distinct, ascending and inside the dimension");
  const int k = static_cast<int>(axes.size());
  std::vector<GaussianComponent> marginal;
  for (const GaussianComponent& c : components_) {
    GaussianComponent m{c.weight, Eigen::VectorXd(k), Eigen::MatrixXd(k, k)};
    for (int a = 0; a < k; ++a) {
      m.mean[a] = c.mean[axes[a]];
      for (int b = 0; b < k; ++b) m.covariance(a, b) = c.covariance(axes[a], axes[b]);
    }
    marginal.push_back(std::move(m));
  }
  return GaussianMixture(std::move(marginal));
}

GaussianMixture::Slice GaussianMixture::SliceAt(int axis, double value) const {
  WSD_CHECK(dim_ >= 2 && axis >= 0 && axis < dim_, "slice axis");
  std::vector<int> rest;
  for (int a = 0; a < dim_; ++a) {
    if (a != axis) rest.push_back(a);
  }
  const int k = dim_ - 1;
  std::vector<GaussianComponent> conditional;
  std::vector<double> log_terms;
  for (const GaussianComponent& c : components_) {
    const double variance = c.covariance(axis, axis), offset = value - c.mean[axis];
    log_terms.push_back(std::log(c.weight) - 0.5 * std::log(2.0 * M_PI * variance) - 0.5 * offset * offset / variance);
    GaussianComponent q{0.0, Eigen::VectorXd(k), Eigen::MatrixXd(k, k)};
    for (int a = 0; a < k; ++a) {
      const double cross_a = c.covariance(rest[a], axis);
      q.mean[a] = c.mean[rest[a]] + cross_a * offset / variance;
      for (int b = 0; b < k; ++b) {
        q.covariance(a, b) = c.covariance(rest[a], rest[b]) - cross_a * c.covariance(axis, rest[b]) / variance;
      }
    }
    conditional.push_back(std::move(q));
  }
  const double peak = *std::max_element(log_terms.begin(), log_terms.end());
  double sum = 0.0;
  for (double t : log_terms) sum += std::exp(t - peak);
  for (size_t i = 0; i < conditional.size(); ++i) conditional[i].weight = std::exp(log_terms[i] - peak) / sum;
  return Slice{GaussianMixture(std::move(conditional)), std::exp(peak) * sum};
}

std::string GaussianMixture::ToJson(const std::string& meta_json) const {
  nlohmann::ordered_json root;
  root["dim"] = dim_;
  root["components"] = nlohmann::ordered_json::array();
  for (const GaussianComponent& c : components_) {
    nlohmann::ordered_json entry;
    entry["weight"] = c.weight;
    entry["mean"] = std::vector<double>(c.mean.data(), c.mean.data() + dim_);
    nlohmann::ordered_json covariance = nlohmann::ordered_json::array();
    for (int i = 0; i < dim_; ++i) {
      std::vector<double> row(dim_);
      for (int j = 0; j < dim_; ++j) row[j] = c.covariance(i, j);
      covariance.push_back(row);
    }
    entry["covariance"] = covariance;
    root["components"].push_back(entry);
  }
  root["meta"] = nlohmann::ordered_json::parse(meta_json);
  return root.dump(2) + "\n";
}

GaussianMixture GaussianMixture::FromJson(const std::string& text, const std::string& source) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {  // the position, never the file's bytes
    throw InputError(source, "byte " + std::to_string(error.byte), "", "malformed JSON");
  } catch (const nlohmann::json::exception&) {  // numbers beyond double's range
    throw InputError(source, "(document)", "", "malformed JSON (a number beyond the range of a double?)");
  }
  auto number = [&](const nlohmann::json& node, const std::string& key) {
    if (!node.is_number()) throw InputError(source, key, node.dump(), "expected a number");
    return node.get<double>();
  };
  if (root.is_object() && root.contains("method") && root["method"] == "maxent")
    throw InputError(source, "method", "\"maxent\"",
                     "this is a maximum-entropy density file, not a Gaussian mixture (a mixture file has dim and "
                     "components; wsd.read_density reads either)");
  if (!root.is_object() || !root.contains("dim") || !root["dim"].is_number_integer()) {
    throw InputError(source, "dim", root.is_object() && root.contains("dim") ? root["dim"].dump() : "(missing)",
                     "expected an integer 1, 2 or 3");
  }
  const nlohmann::json& dim_node = root["dim"];
  const bool in_range = dim_node.is_number_unsigned()
                            ? dim_node.get<unsigned long long>() >= 1 && dim_node.get<unsigned long long>() <= 3
                            : dim_node.get<long long>() >= 1 && dim_node.get<long long>() <= 3;
  if (!in_range) throw InputError(source, "dim", dim_node.dump(), "expected 1, 2 or 3");
  const int dim = dim_node.get<int>();
  if (!root.contains("components") || !root["components"].is_array()) {
    throw InputError(source, "components", root.contains("components") ? root["components"].dump() : "(missing)",
                     "expected a list of components");
  }
  std::vector<GaussianComponent> components;
  const nlohmann::json& list = root["components"];
  for (size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& entry = list[i];
    const std::string prefix = "components[" + std::to_string(i) + "].";
    if (!entry.is_object())
      throw InputError(source, "components[" + std::to_string(i) + "]", entry.dump(), "expected an object");
    for (const char* key : {"weight", "mean", "covariance"}) {
      if (!entry.contains(key)) throw InputError(source, prefix + key, "(missing)", "required");
    }
    GaussianComponent c{number(entry["weight"], prefix + "weight"), Eigen::VectorXd(dim), Eigen::MatrixXd(dim, dim)};
    const nlohmann::json& mean = entry["mean"];
    if (!mean.is_array() || static_cast<int>(mean.size()) != dim) {
      throw InputError(source, prefix + "mean", mean.dump(), "expected " + ToText(dim) + " numbers (dim)");
    }
    for (int a = 0; a < dim; ++a) c.mean[a] = number(mean[a], prefix + "mean");
    const nlohmann::json& covariance = entry["covariance"];
    bool square = covariance.is_array() && static_cast<int>(covariance.size()) == dim;
    for (int a = 0; square && a < dim; ++a)
      square = covariance[a].is_array() && static_cast<int>(covariance[a].size()) == dim;
    if (!square) {
      throw InputError(source, prefix + "covariance", covariance.dump(),
                       "expected a " + ToText(dim) + " x " + ToText(dim) + " matrix (dim)");
    }
    for (int a = 0; a < dim; ++a) {
      for (int b = 0; b < dim; ++b) c.covariance(a, b) = number(covariance[a][b], prefix + "covariance");
    }
    components.push_back(std::move(c));
  }
  return GaussianMixture(std::move(components), source);
}

GaussianMixture GaussianMixture::ReadJsonFile(const std::string& path) {
  // 64 MiB: a mixture of 10^5 components in 3-D is about 20 MB of JSON.
  constexpr size_t kMaxMixtureBytes = size_t{64} << 20;
  return FromJson(ReadFileAtMost(path, kMaxMixtureBytes, "is a folder, not a mixture file",
                                 "cannot open the mixture file", "a mixture file may hold at most 64 MiB"),
                  path);
}

}  // namespace wsd

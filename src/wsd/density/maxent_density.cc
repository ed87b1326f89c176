#include "wsd/density/maxent_density.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "wsd/core/errors.h"
#include "wsd/core/monomials.h"
#include "wsd/core/rng.h"
#include "wsd/core/timing.h"
#include "wsd/kernels/polynomial_log_density.h"
#include "wsd/kinematics/pose_weight.h"
#include "wsd/kinematics/reach_box.h"
#include "wsd/moments/affine_moments.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {
namespace {

// Horner-ordered coefficients (kernels/polynomial_log_density.h) of Σ c_k z^k.
std::vector<double> HornerCoefficients(int dim, int order, const MonomialBasis& basis, const Eigen::VectorXd& c) {
  std::vector<double> horner(PolynomialTermCount(dim, order));
  for (int position = 0; position < static_cast<int>(horner.size()); ++position) {
    int k[3] = {0, 0, 0};
    HornerExponent(dim, order, position, k);
    horner[position] = c[basis.Index(k[0], k[1], k[2])];
  }
  return horner;
}

// Cells per axis of the sampler's proposal.
int SamplerCells(int dim) { return dim == 2 ? 64 : 16; }

}  // namespace

MaxEntDensity::MaxEntDensity(int dim, int order, Eigen::VectorXd center, Eigen::MatrixXd transform,
                             Eigen::VectorXd lower, Eigen::VectorXd upper, Eigen::VectorXd coefficients,
                             double log_normalizer, const std::string& source)
    : dim_(dim),
      order_(order),
      center_(std::move(center)),
      transform_(std::move(transform)),
      lower_(std::move(lower)),
      upper_(std::move(upper)),
      coefficients_(std::move(coefficients)),
      log_normalizer_(log_normalizer) {
  if (dim_ != 2 && dim_ != 3) throw InputError(source, "dimension", ToText(dim_), "expected 2 or 3");
  if (order_ < 0 || order_ > 2 * kMaxMomentOrder) {
    throw InputError(source, "order", ToText(order_), "expected 0 … " + ToText(2 * kMaxMomentOrder));
  }
  auto require = [&](bool ok, const std::string& key, const std::string& problem) {
    if (!ok) throw InputError(source, key, "", problem);
  };
  require(center_.size() == dim_ && center_.allFinite(), "center", "expected dimension finite numbers");
  require(transform_.rows() == dim_ && transform_.cols() == dim_ && transform_.allFinite(), "transform",
          "expected a finite dimension × dimension matrix");
  require(lower_.size() == dim_ && upper_.size() == dim_ && lower_.allFinite() && upper_.allFinite() &&
              (lower_.array() < upper_.array()).all(),
          "support", "expected finite lower < upper, dimension numbers each");
  const MonomialBasis basis(dim_, order_);
  require(coefficients_.size() == basis.size() && coefficients_.allFinite(), "coefficients",
          "expected one finite coefficient per exponent");
  require(std::isfinite(log_normalizer_), "log_normalizer", "expected a finite number");
  horner_ = HornerCoefficients(dim_, order_, basis, coefficients_);
  if (order_ >= 1) {
    const MonomialBasis lower_basis(dim_, order_ - 1);
    for (int a = 0; a < dim_; ++a) {
      Eigen::VectorXd partial = Eigen::VectorXd::Zero(lower_basis.size());
      for (int index = 0; index < basis.size(); ++index) {
        Exponent k = basis.exponent(index);
        if (k[a] == 0) continue;
        const double factor = k[a];
        --k[a];
        partial[lower_basis.Index(k)] += factor * coefficients_[index];
      }
      derivative_.push_back(HornerCoefficients(dim_, order_ - 1, lower_basis, partial));
    }
  }
  transform_rows_.resize(dim_ * dim_);
  for (int a = 0; a < dim_; ++a) {
    for (int b = 0; b < dim_; ++b) transform_rows_[a * dim_ + b] = transform_(a, b);
  }
}

PolynomialDensityView MaxEntDensity::View(const double** rows) const {
  for (std::size_t a = 0; a < 3; ++a) rows[a] = a < derivative_.size() ? derivative_[a].data() : nullptr;
  return {dim_,          order_,        horner_.data(), rows, center_.data(), transform_rows_.data(),
          lower_.data(), upper_.data(), log_normalizer_};
}

Eigen::VectorXd MaxEntDensity::LogDensities(const Eigen::MatrixXd& points) const {
  return LogDensitiesAndGradients(points, nullptr);
}

Eigen::VectorXd MaxEntDensity::LogDensitiesAndGradients(const Eigen::MatrixXd& points,
                                                        Eigen::MatrixXd* gradient) const {
  WSD_CHECK(points.cols() == dim_, "points must be N x dim");
  Eigen::VectorXd out(points.rows());
  const double* columns[3] = {};
  for (int a = 0; a < dim_; ++a) columns[a] = points.col(a).data();
  const double* rows[3];
  const PolynomialDensityView view = View(rows);
  double* gradient_columns[3] = {};
  if (gradient != nullptr) {
    gradient->resize(points.rows(), dim_);
    for (int a = 0; a < dim_; ++a) gradient_columns[a] = gradient->col(a).data();
  }
  PolynomialLogDensities(view, columns, points.rows(), out.data(), gradient != nullptr ? gradient_columns : nullptr);
  return out;
}

double MaxEntDensity::LogDensity(Eigen::Ref<const Eigen::VectorXd> point) const {
  WSD_CHECK(point.size() >= dim_, "a point of dim coordinates");
  double x[3] = {point[0], point[1], dim_ == 3 ? point[2] : 0.0};
  const double* rows[3];
  return PolynomialLogDensityAt(View(rows), x);
}

Eigen::MatrixXd MaxEntDensity::Sample(long long count, std::uint64_t seed) const {
  // The cells of the box in z: the support maps onto T(lower − center) … T(upper − center).
  const Eigen::VectorXd z_lower = transform_ * (lower_ - center_), z_upper = transform_ * (upper_ - center_);
  const Eigen::VectorXd z_min = z_lower.cwiseMin(z_upper), z_max = z_lower.cwiseMax(z_upper);
  const int cells = SamplerCells(dim_);
  const long long cell_count = dim_ == 2 ? cells * cells : cells * cells * cells;
  const Eigen::VectorXd width = (z_max - z_min) / cells;
  std::vector<double> bound(cell_count);
  auto cell_box = [&](long long cell, double* lo, double* hi) {
    long long rest = cell;
    for (int a = dim_ - 1; a >= 0; --a) {
      const int i = static_cast<int>(rest % cells);
      rest /= cells;
      lo[a] = z_min[a] + i * width[a];
      hi[a] = z_min[a] + (i + 1) * width[a];
    }
  };
  double top = -std::numeric_limits<double>::infinity();
  for (long long cell = 0; cell < cell_count; ++cell) {
    double lo[3], hi[3];
    cell_box(cell, lo, hi);
    bound[cell] = PolynomialUpperBound(dim_, order_, horner_.data(), lo, hi);
    top = std::max(top, bound[cell]);
  }
  std::vector<double> cumulative(cell_count);
  double total = 0.0;
  for (long long cell = 0; cell < cell_count; ++cell) cumulative[cell] = total += std::exp(bound[cell] - top);
  // x = center + T⁻¹ z for the accepted points.
  const Eigen::MatrixXd inverse = transform_.inverse();
  Xoshiro256 rng(seed);
  Eigen::MatrixXd samples(count, dim_);
  for (long long n = 0; n < count;) {
    const double pick = rng.Uniform() * total;
    const long long cell = std::min<long long>(
        cell_count - 1, std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    double lo[3], hi[3], z[3] = {0.0, 0.0, 0.0};
    cell_box(cell, lo, hi);
    for (int a = 0; a < dim_; ++a) z[a] = lo[a] + rng.Uniform() * (hi[a] - lo[a]);
    const double accept = std::exp(PolynomialAt(dim_, order_, horner_.data(), z) - bound[cell]);
    if (rng.Uniform() >= accept) continue;
    const Eigen::VectorXd x = center_ + inverse * Eigen::Map<const Eigen::VectorXd>(z, dim_);
    samples.row(n++) = x.transpose().cwiseMax(lower_.transpose()).cwiseMin(upper_.transpose());
  }
  return samples;
}

std::string MaxEntDensity::ToJson(const std::string& meta_json) const {
  nlohmann::ordered_json root;
  root["method"] = "maxent";
  root["dimension"] = dim_;
  root["order"] = order_;
  root["center"] = std::vector<double>(center_.data(), center_.data() + dim_);
  nlohmann::ordered_json transform = nlohmann::ordered_json::array();
  for (int a = 0; a < dim_; ++a) {
    transform.push_back(
        std::vector<double>(transform_rows_.begin() + a * dim_, transform_rows_.begin() + (a + 1) * dim_));
  }
  root["transform"] = transform;
  root["support"] = {{"lower", std::vector<double>(lower_.data(), lower_.data() + dim_)},
                     {"upper", std::vector<double>(upper_.data(), upper_.data() + dim_)}};
  const MonomialBasis basis(dim_, order_);
  nlohmann::ordered_json exponents = nlohmann::ordered_json::array();
  for (const Exponent& k : basis.exponents()) exponents.push_back(std::vector<int>(k.begin(), k.begin() + dim_));
  root["exponents"] = exponents;
  root["coefficients"] = std::vector<double>(coefficients_.data(), coefficients_.data() + coefficients_.size());
  root["log_normalizer"] = log_normalizer_;
  root["solver"] = nlohmann::ordered_json::parse(solver_json_);
  root["meta"] = nlohmann::ordered_json::parse(meta_json);
  return root.dump(2) + "\n";
}

MaxEntDensity MaxEntDensity::FromJson(const std::string& text, const std::string& source) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(source, "(document)", "", std::string("malformed JSON: ") + error.what());
  }
  if (!root.is_object()) throw InputError(source, "(document)", "", "expected a JSON object");
  auto member = [&](const std::string& key) -> const nlohmann::json& {
    if (!root.contains(key)) throw InputError(source, key, "(missing)", "required");
    return root[key];
  };
  auto integer = [&](const std::string& key) {
    const nlohmann::json& node = member(key);
    if (!node.is_number_integer()) throw InputError(source, key, node.dump().substr(0, 40), "expected an integer");
    return node.get<long long>();
  };
  auto numbers = [&](const nlohmann::json& node, const std::string& key, long long size) {
    if (!node.is_array() || static_cast<long long>(node.size()) != size) {
      throw InputError(source, key, node.dump().substr(0, 40), "expected " + ToText(size) + " numbers");
    }
    Eigen::VectorXd values(size);
    for (long long i = 0; i < size; ++i) {
      if (!node[i].is_number()) throw InputError(source, key, node[i].dump().substr(0, 40), "expected a number");
      values[i] = node[i].get<double>();
    }
    return values;
  };
  if (member("method") != "maxent")
    throw InputError(source, "method", member("method").dump().substr(0, 40), "expected \"maxent\"");
  const long long dim = integer("dimension"), order = integer("order");
  if (dim != 2 && dim != 3) throw InputError(source, "dimension", ToText(dim), "expected 2 or 3");
  if (order < 0 || order > 2 * kMaxMomentOrder) {
    throw InputError(source, "order", ToText(order), "expected 0 … " + ToText(2 * kMaxMomentOrder));
  }
  const nlohmann::json& transform_node = member("transform");
  if (!transform_node.is_array() || static_cast<long long>(transform_node.size()) != dim) {
    throw InputError(source, "transform", transform_node.dump().substr(0, 40), "expected dimension rows");
  }
  Eigen::MatrixXd transform(dim, dim);
  for (long long a = 0; a < dim; ++a) transform.row(a) = numbers(transform_node[a], "transform", dim).transpose();
  const nlohmann::json& support = member("support");
  if (!support.is_object() || !support.contains("lower") || !support.contains("upper")) {
    throw InputError(source, "support", support.dump().substr(0, 40), "expected {lower: [...], upper: [...]}");
  }
  const MonomialBasis basis(static_cast<int>(dim), static_cast<int>(order));
  const nlohmann::json& exponents = member("exponents");
  const Eigen::VectorXd listed = numbers(member("coefficients"), "coefficients",
                                         exponents.is_array() ? static_cast<long long>(exponents.size()) : -1);
  Eigen::VectorXd coefficients = Eigen::VectorXd::Zero(basis.size());
  std::vector<bool> seen(basis.size(), false);
  for (std::size_t i = 0; i < exponents.size(); ++i) {
    const std::string key = "exponents[" + std::to_string(i) + "]";
    const Eigen::VectorXd k = numbers(exponents[i], key, dim);
    Exponent e{0, 0, 0};
    for (long long a = 0; a < dim; ++a) {
      if (k[a] != std::floor(k[a]) || k[a] < 0 || k[a] > order) {
        throw InputError(source, key, exponents[i].dump().substr(0, 40), "expected whole numbers 0 … order");
      }
      e[a] = static_cast<int>(k[a]);
    }
    const int index = basis.Index(e);
    if (index < 0 || seen[index])
      throw InputError(source, key, exponents[i].dump().substr(0, 40), "above the order or repeated");
    seen[index] = true;
    coefficients[index] = listed[i];
  }
  const nlohmann::json& normalizer = member("log_normalizer");
  if (!normalizer.is_number())
    throw InputError(source, "log_normalizer", normalizer.dump().substr(0, 40), "expected a number");
  MaxEntDensity density(static_cast<int>(dim), static_cast<int>(order), numbers(member("center"), "center", dim),
                        transform, numbers(support["lower"], "support.lower", dim),
                        numbers(support["upper"], "support.upper", dim), coefficients, normalizer.get<double>(),
                        source);
  if (root.contains("solver") && root["solver"].is_object()) density.set_solver_json(root["solver"].dump());
  return density;
}

std::string MaxEntFit::SolverJson(const MaxEntOptions& options) const {
  nlohmann::ordered_json solver;
  solver["solver"] = options.solver.solver;
  solver["moments"] = options.moments;
  solver["termination"] = TerminationName(solution.termination);
  solver["message"] = solution.message;
  solver["iterations"] = solution.iterations;
  solver["nodes"] = solution.nodes;
  solver["validation_nodes"] = solution.validation_nodes;
  solver["moment_mismatch"] = solution.moment_mismatch;
  solver["mass_change"] = solution.mass_change;
  solver["entropy"] = solution.entropy;
  if (options.weighted()) {
    solver["weight"] = {{"name", options.weight},
                        {"total_weight", total_weight},
                        {"total_weight_stderr", total_weight_stderr},
                        {"joint_box_volume", joint_box_volume},
                        {"rotation_group_volume", rotation_group_volume},
                        {"solution_count_scale", SolutionCountScale()}};
  }
  solver["moment_seconds"] = moment_seconds;
  solver["solve_seconds"] = solve_seconds;
  return solver.dump();
}

std::string MaxEntOptions::MomentBackendName() const {
  return weighted() && moments == "exact" ? "monte-carlo" : moments;
}

OptionValues MaxEntOptions::MomentBackendOptions() const {
  OptionValues values;
  if (MomentBackendName() == "monte-carlo") {
    values.Set("samples", samples);
    values.Set("seed", static_cast<long long>(seed));
  }
  if (weighted()) values.Set("weight", weight);
  return values;
}

MaxEntFit FitMaxEntDensity(const Chain& chain, const MaxEntOptions& options) {
  MaxEntFit fit;
  const int dim = chain.task_dim();
  const ReachBox box = ChainReachBox(chain);
  const Eigen::VectorXd center = 0.5 * (box.lower + box.upper);
  const Eigen::VectorXd scale = (2.0 / (box.upper - box.lower).array()).matrix();
  const Eigen::MatrixXd transform = scale.asDiagonal();
  Stopwatch watch;
  const MomentResult moment_result =
      MomentBackend::Create(options.MomentBackendName(), options.MomentBackendOptions())->Compute(chain, options.order);
  const MomentSet& x_moments = moment_result.moments;
  if (options.weighted()) {
    fit.total_weight = moment_result.total_weight;
    fit.total_weight_stderr = moment_result.total_weight_stderr;
    fit.joint_box_volume = JointBoxVolume(chain);
    fit.rotation_group_volume = RotationGroupVolume(chain);
  }
  const MomentSet z_moments = AffineMoments(x_moments, transform, -(transform * center));
  fit.moment_seconds = watch.Seconds();
  const LegendreBasis basis(dim, options.order);
  const Stopwatch solve_watch;
  fit.solution = SolveMaxEnt(basis, basis.BasisMoments(z_moments.values(), z_moments.basis()), options.solver);
  fit.solve_seconds = solve_watch.Seconds();
  if (!fit.solution.ok()) return fit;
  Eigen::VectorXd coefficients = basis.ToMonomials(fit.solution.lambda);
  const double log_det = scale.array().log().sum();
  fit.density.emplace(dim, options.order, center, transform, box.lower, box.upper, std::move(coefficients),
                      fit.solution.log_partition - log_det);
  fit.density->set_solver_json(fit.SolverJson(options));
  return fit;
}

}  // namespace wsd

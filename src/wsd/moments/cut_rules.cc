#include "wsd/moments/cut_rules.h"

#include <ceres/ceres.h>

#include <bitset>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "wsd/core/errors.h"
#include "wsd/core/monomials.h"
#include "wsd/core/rng.h"

namespace wsd {
namespace {

using Partition = std::vector<int>;  // p_1 >= … >= p_s >= 1: the monomial Π ξ_i^{2 p_i}

// Every partition of each j = 0 … order/2 into at most `dim` parts.
std::vector<Partition> EvenPatterns(int order, int dim) {
  std::vector<Partition> patterns;
  Partition current;
  std::function<void(int, int)> grow = [&](int left, int largest) {
    if (left == 0) {
      patterns.push_back(current);
      return;
    }
    if (static_cast<int>(current.size()) == dim) return;
    for (int part = std::min(left, largest); part >= 1; --part) {
      current.push_back(part);
      grow(left - part, part);
      current.pop_back();
    }
  };
  for (int j = 0; j <= order / 2; ++j) grow(j, j);
  return patterns;
}

double PatternTarget(const Partition& pattern) {
  double value = 1.0;
  for (int part : pattern) value /= 2 * part + 1;
  return value;
}

// Σ over the points of one family of Π ξ_i^{2 p_i}, for the family's radius r and scaled radius t.
template <typename T>
T FamilySum(const CutFamilySpec& family, int dim, const Partition& pattern, const T& r, const T& t) {
  const int s = static_cast<int>(pattern.size());
  if (family.kind == CutFamilyKind::kCentre) return T(s == 0 ? 1.0 : 0.0);
  const int m = family.nonzeros;
  if (s > m) return T(0.0);
  int degree = 0;
  for (int part : pattern) degree += 2 * part;
  const double supports = std::ldexp(Binomial(dim - s, m - s), m);  // supersets of the pattern's support, signs
  using std::pow;
  if (family.kind == CutFamilyKind::kConjugate) return supports * pow(r, degree);
  T sum = double(m - s) * pow(r, degree);  // the scaled entry off the pattern's support
  for (int part : pattern) sum += pow(r, degree - 2 * part) * pow(t, 2 * part);
  return supports * sum;
}

// The layout's free parameters, in order: per family [radius][scaled radius][weight], each when not fixed.
struct Unknowns {
  std::vector<int> radius, scaled, weight;  // index into the parameter vector, or -1 when fixed
  int count = 0;
};

Unknowns Index(const std::vector<CutFamilySpec>& layout) {
  Unknowns unknowns;
  for (const CutFamilySpec& family : layout) {
    const bool has_radius = family.kind != CutFamilyKind::kCentre;
    unknowns.radius.push_back(has_radius && family.radius == 0.0 ? unknowns.count++ : -1);
    unknowns.scaled.push_back(
        family.kind == CutFamilyKind::kScaledConjugate && family.scaled_radius == 0.0 ? unknowns.count++ : -1);
    unknowns.weight.push_back(family.weight == 0.0 ? unknowns.count++ : -1);
  }
  return unknowns;
}

struct MomentEquations {
  const std::vector<CutFamilySpec>* layout;
  const Unknowns* unknowns;
  const std::vector<Partition>* patterns;
  int dim;

  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    const T* x = parameters[0];
    for (size_t e = 0; e < patterns->size(); ++e) {
      T sum(-PatternTarget((*patterns)[e]));
      for (size_t f = 0; f < layout->size(); ++f) {
        const CutFamilySpec& family = (*layout)[f];
        const T r = unknowns->radius[f] >= 0 ? x[unknowns->radius[f]] : T(family.radius);
        const T t = unknowns->scaled[f] >= 0 ? x[unknowns->scaled[f]] : T(family.scaled_radius);
        const T w = unknowns->weight[f] >= 0 ? x[unknowns->weight[f]] : T(family.weight);
        sum += w * FamilySum(family, dim, (*patterns)[e], r, t);
      }
      residuals[e] = sum;
    }
    return true;
  }
};

// The points of one family, appended as columns.
void AppendPoints(const CutFamily& family, int dim, std::vector<Eigen::VectorXd>* points) {
  if (family.kind == CutFamilyKind::kCentre) {
    points->push_back(Eigen::VectorXd::Zero(dim));
    return;
  }
  const int m = family.nonzeros;
  for (unsigned support = 0; support < (1u << dim); ++support) {
    if (static_cast<int>(std::bitset<32>(support).count()) != m) continue;
    std::vector<int> axes;
    for (int i = 0; i < dim; ++i)
      if (support & (1u << i)) axes.push_back(i);
    const int scaled_choices = family.kind == CutFamilyKind::kScaledConjugate ? m : 1;
    for (int scaled = 0; scaled < scaled_choices; ++scaled) {
      for (unsigned signs = 0; signs < (1u << m); ++signs) {
        Eigen::VectorXd point = Eigen::VectorXd::Zero(dim);
        for (int j = 0; j < m; ++j) {
          const bool is_scaled = family.kind == CutFamilyKind::kScaledConjugate && j == scaled;
          point[axes[j]] = ((signs >> j) & 1u ? -1.0 : 1.0) * (is_scaled ? family.scaled_radius : family.radius);
        }
        points->push_back(point);
      }
    }
  }
}

// The table of layouts, one per (order, n), each solved at first use. Found by a search over every
// subset of {centre; conjugate m = 1 … n with free radius; conjugate m = 1 … n with radius 1
// ("corners", on the box surface); scaled conjugate m = 2 … n; a second axes family} with exactly
// as many unknowns as equations, in increasing point count: the first subset with a positive-weight
// solution inside the box is listed. The closed-form CUT4 (axes + diagonals) needs r1 > 1 from
// n = 6 on, so CUT4 at n = 6 uses m = 2 conjugates instead; (6, 3) is the check set of docs/mathematics.md, "CUT rules"
// (its radius-1 diagonals carry the fixed weight 0.002). (8, 6): the search found no solution within ten minutes, so
// there is no entry — not a proof that none exists. n = 1: every family is ±r, so the rules are Gauss–Legendre's.
std::vector<std::vector<CutFamilySpec>> Layouts(int order, int dim);

}  // namespace

int CutFamilySize(const CutFamilySpec& family, int dim) {
  if (family.kind == CutFamilyKind::kCentre) return 1;
  const int m = family.nonzeros;
  const int size = static_cast<int>(std::ldexp(Binomial(dim, m), m));
  return family.kind == CutFamilyKind::kScaledConjugate ? m * size : size;
}

std::optional<CutRule> SolveCutLayout(int order, int dim, const std::vector<CutFamilySpec>& layout) {
  WSD_CHECK(order >= 0 && order % 2 == 0 && dim >= 1, "CUT orders are even, dimensions positive");
  for (const CutFamilySpec& family : layout)
    WSD_CHECK(family.kind == CutFamilyKind::kCentre || (family.nonzeros >= 1 && family.nonzeros <= dim),
              "a conjugate family has 1 … n nonzero entries");
  const std::vector<Partition> patterns = EvenPatterns(order, dim);
  const Unknowns unknowns = Index(layout);
  int total_points = 0;
  for (const CutFamilySpec& family : layout) total_points += CutFamilySize(family, dim);

  Xoshiro256 random(1000 * order + dim);
  for (int start = 0; start < 64; ++start) {
    std::vector<double> x(unknowns.count);
    for (size_t f = 0; f < layout.size(); ++f) {
      if (unknowns.radius[f] >= 0) x[unknowns.radius[f]] = 0.3 + 0.7 * random.Uniform();
      if (unknowns.scaled[f] >= 0) x[unknowns.scaled[f]] = 0.3 + 0.7 * random.Uniform();
      if (unknowns.weight[f] >= 0) x[unknowns.weight[f]] = (0.5 + random.Uniform()) / total_points;
    }
    ceres::Problem problem;
    auto* cost = new ceres::DynamicAutoDiffCostFunction<MomentEquations, 8>(
        new MomentEquations{&layout, &unknowns, &patterns, dim});
    cost->AddParameterBlock(unknowns.count);
    cost->SetNumResiduals(static_cast<int>(patterns.size()));
    problem.AddResidualBlock(cost, nullptr, x.data());
    for (size_t f = 0; f < layout.size(); ++f) {
      for (int index : {unknowns.radius[f], unknowns.scaled[f]}) {
        if (index < 0) continue;
        problem.SetParameterLowerBound(x.data(), index, 1e-3);
        problem.SetParameterUpperBound(x.data(), index, 1.0);
      }
      if (unknowns.weight[f] >= 0) problem.SetParameterLowerBound(x.data(), unknowns.weight[f], 0.0);
    }
    ceres::Solver::Options options;
    options.max_num_iterations = 200;
    options.function_tolerance = 1e-30;
    options.gradient_tolerance = 1e-30;
    options.parameter_tolerance = 1e-18;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (!(summary.final_cost < 1e-28)) continue;

    CutRule rule{order, dim, {}, {}};
    bool positive = true;
    std::vector<Eigen::VectorXd> points;
    std::vector<double> weights;
    for (size_t f = 0; f < layout.size(); ++f) {
      const CutFamilySpec& spec = layout[f];
      CutFamily family{spec.kind,
                       spec.nonzeros,
                       unknowns.radius[f] >= 0 ? x[unknowns.radius[f]] : spec.radius,
                       unknowns.scaled[f] >= 0 ? x[unknowns.scaled[f]] : spec.scaled_radius,
                       unknowns.weight[f] >= 0 ? x[unknowns.weight[f]] : spec.weight,
                       CutFamilySize(spec, dim)};
      positive = positive && family.weight > 1e-10;
      AppendPoints(family, dim, &points);
      weights.insert(weights.end(), family.points, family.weight);
      rule.families.push_back(family);
    }
    if (!positive) continue;
    rule.rule.points.resize(dim, static_cast<int>(points.size()));
    for (size_t j = 0; j < points.size(); ++j) rule.rule.points.col(j) = points[j];
    rule.rule.weights = Eigen::Map<const Eigen::VectorXd>(weights.data(), weights.size());
    return rule;
  }
  return std::nullopt;
}

std::vector<int> CutOrders() { return {4, 6, 8}; }

const CutRule* FindCutRule(int order, int dim) {
  static std::mutex mutex;
  static std::map<std::pair<int, int>, std::unique_ptr<CutRule>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_pair(order, dim);
  auto found = cache.find(key);
  if (found != cache.end()) return found->second.get();
  std::unique_ptr<CutRule>& entry = cache[key];
  for (const auto& layout : Layouts(order, dim)) {
    if (auto rule = SolveCutLayout(order, dim, layout)) {
      entry = std::make_unique<CutRule>(std::move(*rule));
      break;
    }
  }
  return entry.get();
}

std::string DescribeCutRule(const CutRule& rule) {
  std::ostringstream out;
  out.precision(6);
  for (const CutFamily& family : rule.families) {
    if (&family != &rule.families.front()) out << "; ";
    if (family.kind == CutFamilyKind::kCentre)
      out << "centre";
    else if (family.kind == CutFamilyKind::kConjugate)
      out << "conjugate m=" << family.nonzeros << " r=" << family.radius;
    else
      out << "scaled m=" << family.nonzeros << " r=" << family.radius << " t=" << family.scaled_radius;
    out << " w=" << family.weight << " (" << family.points << " points)";
  }
  return out.str();
}

namespace {

std::vector<std::vector<CutFamilySpec>> Layouts(int order, int dim) {
  const CutFamilySpec centre{CutFamilyKind::kCentre};
  const auto conjugate = [](int m) { return CutFamilySpec{CutFamilyKind::kConjugate, m}; };
  const auto corners = [](int m) { return CutFamilySpec{CutFamilyKind::kConjugate, m, 1.0}; };  // radius 1: on the box
  const auto scaled = [](int m) { return CutFamilySpec{CutFamilyKind::kScaledConjugate, m}; };
  const int n = dim;
  switch (order * 10 + dim) {
    case 41:
      return {{centre, conjugate(1)}};  // 3 points (= Gauss–Legendre 3)
    case 42:
    case 43:
    case 44:
    case 45:
      return {{conjugate(1), conjugate(n)}};  // 2n + 2^n: the closed form
    case 46:
      return {{conjugate(2), conjugate(6)}};  // 124; axes would need r > 1
    case 61:
      return {{conjugate(1), conjugate(1)}};  // 4 (= Gauss–Legendre 4)
    case 62:
      return {{centre, conjugate(1), conjugate(2), corners(2)}};  // 13
    case 63:                                                      // 35: the documented check set
      return {{centre, conjugate(1), conjugate(3), conjugate(2),
               CutFamilySpec{CutFamilyKind::kConjugate, 3, 1.0, 0.0, 0.002}}};
    case 64:
      return {{centre, conjugate(1), conjugate(3), conjugate(4)}};  // 57
    case 65:
      return {{centre, conjugate(2), conjugate(4), conjugate(5)}};  // 153
    case 66:
      return {{conjugate(1), conjugate(3), conjugate(6), corners(6)}};  // 300
    case 81:
      return {{centre, conjugate(1), conjugate(1)}};  // 5 (= Gauss–Legendre 5)
    case 82:
      return {{conjugate(1), conjugate(2), scaled(2), conjugate(1)}};  // 20
    case 83:
      return {{centre, conjugate(1), conjugate(2), conjugate(3), corners(3), scaled(3)}};  // 59
    case 84:
      return {{conjugate(1), conjugate(2), conjugate(3), conjugate(4), corners(4), scaled(4)}};  // 160
    case 85:
      return {{centre, conjugate(2), conjugate(3), conjugate(4), conjugate(5), scaled(5)}};  // 393
    default:
      return {};
  }
}

}  // namespace
}  // namespace wsd

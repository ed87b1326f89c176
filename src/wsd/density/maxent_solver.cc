#include "wsd/density/maxent_solver.h"

#include <nlopt.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "wsd/core/errors.h"
#include "wsd/gmm/nlopt_algorithms.h"
#include "wsd/kernels/tensor_grid.h"
#include "wsd/moments/quadrature_rules.h"

namespace wsd {
namespace {

constexpr double kArmijo = 1e-4;
constexpr int kMaxHalvings = 40;
constexpr double kRefinement = 1.5;
// Near the optimum the mismatch stops at a rounding floor: Newton's at that of the quadrature sums
// (1e-12 … 1e-9), NLopt's at that of F, whose relative precision ε leaves a gradient of about √ε
// (1e-8 … 6e-8 on planar-3, ur10e and panda at orders 4-8). A mismatch within kFloorFactor of the
// tolerance at which the solver stalled is converged: its effect on any log-likelihood,
// ½ Δmᵀ H⁻¹ Δm, is far below the grid's tolerance.
constexpr double kFloorFactor = 1000.0;
constexpr int kStallIterations = 5;

// Whether a solver's final moment mismatch is converged: within the gradient tolerance, or — when
// the solver stopped because its steps no longer decrease the dual (Newton: the mismatch has not
// halved over kStallIterations steps; NLopt: a success code on its step or value tolerance) — within
// kFloorFactor of it, the rounding floor of the quadrature sums. One rule for both solvers.
bool MismatchAccepted(double mismatch, const MaxEntSolverOptions& options, bool stalled) {
  return mismatch <= options.gradient_tolerance || (stalled && mismatch <= kFloorFactor * options.gradient_tolerance);
}

// A number in a message, %.3g.
std::string Short(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

int CubeSide(int degree) { return degree + 1; }

// Index of exponent k in a dense cube of side `side` (kernels/tensor_grid.h), dim 2 or 3.
int CubeIndex(int dim, int side, const Exponent& k) {
  return dim == 2 ? k[0] * side + k[1] : (k[0] * side + k[1]) * side + k[2];
}

// The products E[φ_a φ_b] = Σ_l Π γ E[φ_l] as (a, b, terms) lists into the cube of degree 2D.
struct ProductTerm {
  int cube;
  double weight;
};
struct ProductPair {
  int a, b;
  int begin, end;  // into terms
};
struct Products {
  std::vector<ProductPair> pairs;
  std::vector<ProductTerm> terms;
};

// Every pair a <= b of basis functions with |a|, |b| <= `order`.
Products BuildProducts(const LegendreBasis& basis, int order) {
  Products products;
  const int dim = basis.dim(), side = CubeSide(2 * basis.order());
  const int count = basis.functions().DegreeEnd(order);
  for (int a = 0; a < count; ++a) {
    const Exponent& ka = basis.functions().exponent(a);
    for (int b = a; b < count; ++b) {
      const Exponent& kb = basis.functions().exponent(b);
      ProductPair pair{a, b, static_cast<int>(products.terms.size()), 0};
      const int l2_top = dim == 3 ? ka[2] + kb[2] : 0;
      for (int l0 = std::abs(ka[0] - kb[0]); l0 <= ka[0] + kb[0]; l0 += 2) {
        for (int l1 = std::abs(ka[1] - kb[1]); l1 <= ka[1] + kb[1]; l1 += 2) {
          for (int l2 = std::abs(ka[2] - kb[2]); l2 <= l2_top; l2 += 2) {
            const double weight =
                basis.Product(ka[0], kb[0], l0) * basis.Product(ka[1], kb[1], l1) * basis.Product(ka[2], kb[2], l2);
            products.terms.push_back({CubeIndex(dim, side, Exponent{l0, l1, l2}), weight});
          }
        }
      }
      pair.end = static_cast<int>(products.terms.size());
      products.pairs.push_back(pair);
    }
  }
  return products;
}

// The matrix E[φ_a φ_b] from basis moments in a cube (the Hessian before the outer product).
Eigen::MatrixXd SecondMoments(const Products& products, const std::vector<double>& cube, int size) {
  Eigen::MatrixXd second(size, size);
  for (const ProductPair& pair : products.pairs) {
    double sum = 0.0;
    for (int t = pair.begin; t < pair.end; ++t) sum += products.terms[t].weight * cube[products.terms[t].cube];
    second(pair.a, pair.b) = second(pair.b, pair.a) = sum;
  }
  return second;
}

// One Gauss–Legendre tensor rule of the dual: p's exponent, log Z and moments.
class DualGrid {
 public:
  DualGrid(const LegendreBasis& basis, int nodes) : basis_(basis), nodes_(nodes) {
    const QuadratureRule rule = GaussLegendreRule(nodes);
    std::vector<double> points(nodes);
    weights_.resize(nodes);
    for (int i = 0; i < nodes; ++i) {
      points[i] = rule.points(0, i);
      weights_[i] = 2.0 * rule.weights[i];  // ∫ over [−1, 1]: the rule's weights sum to 1
    }
    table_ = LegendreBasis::Table(2 * basis.order(), points);
    const long long size =
        basis.dim() == 2 ? static_cast<long long>(nodes) * nodes : static_cast<long long>(nodes) * nodes * nodes;
    f_.resize(size);
    const int side = CubeSide(basis.order());
    coefficients_.assign(basis.dim() == 2 ? side * side : side * side * side, 0.0);
  }

  int nodes() const { return nodes_; }

  // log Z(λ); leaves the normalised weights q_i = w_i p(z_i) for Moments.
  double LogPartition(const Eigen::VectorXd& lambda) {
    const int dim = basis_.dim(), side = CubeSide(basis_.order());
    for (int k = 0; k < basis_.size(); ++k) {
      coefficients_[CubeIndex(dim, side, basis_.functions().exponent(k))] = k == 0 ? 0.0 : lambda[k];
    }
    TensorExpand(dim, basis_.order(), nodes_, table_.data(), coefficients_.data(), f_.data());
    const double shift = *std::max_element(f_.begin(), f_.end());
    if (!std::isfinite(shift)) return std::numeric_limits<double>::quiet_NaN();
    const double total = ExpWeights(dim, nodes_, weights_.data(), f_.data(), shift, f_.data());
    const double inverse = 1.0 / total;
    for (double& q : f_) q *= inverse;
    return shift + std::log(total);
  }

  // E_p[φ_l] for |l| <= degree, into a cube of side degree + 1 (after LogPartition).
  void Moments(int degree, std::vector<double>* cube) const {
    const int side = CubeSide(degree);
    cube->assign(basis_.dim() == 2 ? side * side : side * side * side, 0.0);
    TensorContract(basis_.dim(), degree, nodes_, table_.data(), f_.data(), cube->data());
  }

  // E_p[φ_k] for the basis functions, from a cube of degree `degree`.
  Eigen::VectorXd BasisMoments(const std::vector<double>& cube, int degree) const {
    Eigen::VectorXd moments(basis_.size());
    for (int k = 0; k < basis_.size(); ++k) {
      moments[k] = cube[CubeIndex(basis_.dim(), CubeSide(degree), basis_.functions().exponent(k))];
    }
    return moments;
  }

 private:
  const LegendreBasis& basis_;
  int nodes_;
  std::vector<double> weights_, table_, f_, coefficients_;
};

double Dual(DualGrid& grid, const Eigen::VectorXd& lambda, const Eigen::VectorXd& m) {
  return grid.LogPartition(lambda) - lambda.tail(lambda.size() - 1).dot(m.tail(m.size() - 1));
}

// The moment matrix E[φ_a φ_b], |a|, |b| <= D/2, of the target moments: positive definite for
// moments of a density.
bool Realisable(const LegendreBasis& basis, const Eigen::VectorXd& m, std::string* message) {
  const int half = basis.order() / 2;
  const Products products = BuildProducts(basis, half);
  const int side = CubeSide(2 * basis.order());
  std::vector<double> cube(basis.dim() == 2 ? side * side : side * side * side, 0.0);
  for (int k = 0; k < basis.size(); ++k) cube[CubeIndex(basis.dim(), side, basis.functions().exponent(k))] = m[k];
  const Eigen::MatrixXd second = SecondMoments(products, cube, basis.functions().DegreeEnd(half));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(second, Eigen::EigenvaluesOnly);
  const double smallest = eigen.eigenvalues().minCoeff(), largest = eigen.eigenvalues().maxCoeff();
  if (std::isfinite(smallest) && smallest > 1e-13 * largest) return true;
  *message = "the moment matrix of order " + std::to_string(half) + " is not positive definite (smallest eigenvalue " +
             Short(smallest) + "): no density has these moments";
  return false;
}

struct RuleFit {
  MaxEntTermination termination = MaxEntTermination::kConverged;
  std::string message;
  int iterations = 0;
  double log_partition = 0.0, dual = 0.0;
};

RuleFit NewtonOnRule(DualGrid& grid, const LegendreBasis& basis, const Products& products, const Eigen::VectorXd& m,
                     const MaxEntSolverOptions& options, Eigen::VectorXd* lambda, std::vector<double>* duals) {
  RuleFit fit;
  const int size = basis.size(), free = size - 1, degree = 2 * basis.order();
  std::vector<double> cube;
  double value = Dual(grid, *lambda, m);
  std::vector<double> mismatches;
  for (;;) {
    if (!std::isfinite(value)) {
      fit.termination = MaxEntTermination::kNotFinite;
      fit.message = "the dual is not finite";
      return fit;
    }
    grid.Moments(degree, &cube);
    const Eigen::VectorXd mean = grid.BasisMoments(cube, degree);
    const Eigen::VectorXd gradient = (mean - m).tail(free);
    const double mismatch = gradient.cwiseAbs().maxCoeff();
    fit.dual = value;
    mismatches.push_back(mismatch);
    const bool stalled =
        mismatches.size() > kStallIterations && mismatch > 0.5 * mismatches[mismatches.size() - 1 - kStallIterations];
    if (MismatchAccepted(mismatch, options, stalled)) break;
    if (fit.iterations >= options.max_iterations) {
      fit.termination = MaxEntTermination::kIterationLimit;
      fit.message = "no convergence in " + std::to_string(options.max_iterations) + " iterations (moment mismatch " +
                    Short(mismatch) + ")";
      return fit;
    }
    const Eigen::MatrixXd second = SecondMoments(products, cube, size);
    const Eigen::MatrixXd hessian =
        second.bottomRightCorner(free, free) - mean.tail(free) * mean.tail(free).transpose();
    const Eigen::LLT<Eigen::MatrixXd> cholesky(hessian);
    if (cholesky.info() != Eigen::Success) {
      fit.termination = MaxEntTermination::kHessianNotPositive;
      fit.message =
          "the Hessian Cov_p[φ] is not positive definite on the " + std::to_string(grid.nodes()) + "-node rule";
      return fit;
    }
    const Eigen::VectorXd step = cholesky.solve(-gradient);
    const double slope = gradient.dot(step);
    double t = 1.0, trial = 0.0;
    Eigen::VectorXd candidate = *lambda;
    bool accepted = false;
    for (int halving = 0; halving < kMaxHalvings && !accepted; ++halving, t *= 0.5) {
      candidate.tail(free) = lambda->tail(free) + t * step;
      trial = Dual(grid, candidate, m);
      // Near the optimum F changes by less than its rounding: a full step that does not raise F
      // beyond that is taken.
      const double rounding = 1e-14 * (1.0 + std::abs(value));
      accepted =
          std::isfinite(trial) && (trial <= value + kArmijo * t * slope || (t == 1.0 && trial <= value + rounding));
    }
    ++fit.iterations;
    if (!accepted) {
      fit.termination = MaxEntTermination::kNoDecrease;
      fit.message = "no decrease of the dual along the Newton direction (moment mismatch " + Short(mismatch) + ")";
      Dual(grid, *lambda, m);
      return fit;
    }
    *lambda = candidate;
    value = trial;
    if (duals != nullptr) duals->push_back(value);
  }
  fit.log_partition = grid.LogPartition(*lambda);
  return fit;
}

struct NloptData {
  DualGrid* grid = nullptr;
  const Eigen::VectorXd* m = nullptr;
  int degree = 0;
  int evaluations = 0;
  std::vector<double> cube;
};

double NloptDual(unsigned n, const double* x, double* gradient, void* data) {
  NloptData& d = *static_cast<NloptData*>(data);
  ++d.evaluations;
  Eigen::VectorXd lambda(n + 1);
  lambda[0] = 0.0;
  for (unsigned i = 0; i < n; ++i) lambda[i + 1] = x[i];
  const double value = Dual(*d.grid, lambda, *d.m);
  if (gradient != nullptr) {
    d.grid->Moments(d.degree, &d.cube);
    const Eigen::VectorXd mean = d.grid->BasisMoments(d.cube, d.degree);
    for (unsigned i = 0; i < n; ++i) gradient[i] = mean[i + 1] - (*d.m)[i + 1];
  }
  return std::isfinite(value) ? value : HUGE_VAL;
}

RuleFit NloptOnRule(DualGrid& grid, const LegendreBasis& basis, const Eigen::VectorXd& m,
                    const MaxEntSolverOptions& options, nlopt_algorithm algorithm, Eigen::VectorXd* lambda) {
  RuleFit fit;
  const int free = basis.size() - 1;
  NloptData data;
  data.grid = &grid;
  data.m = &m;
  data.degree = basis.order();
  std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(nlopt_create(algorithm, free), nlopt_destroy);
  nlopt_set_min_objective(opt.get(), NloptDual, &data);
  nlopt_set_ftol_abs(opt.get(), 0.0);
  nlopt_set_ftol_rel(opt.get(), 1e-15);
  nlopt_set_xtol_rel(opt.get(), 1e-14);
  nlopt_set_maxeval(opt.get(), 50 * options.max_iterations);
  std::vector<double> x(lambda->data() + 1, lambda->data() + 1 + free);
  double value = 0.0;
  const nlopt_result result = nlopt_optimize(opt.get(), x.data(), &value);
  fit.iterations = data.evaluations;
  for (int i = 0; i < free; ++i) (*lambda)[i + 1] = x[i];
  fit.log_partition = grid.LogPartition(*lambda);
  grid.Moments(basis.order(), &data.cube);
  const double mismatch = (grid.BasisMoments(data.cube, basis.order()) - m).tail(free).cwiseAbs().maxCoeff();
  fit.dual = fit.log_partition - lambda->tail(free).dot(m.tail(free));
  if (!std::isfinite(fit.dual)) {
    fit.termination = MaxEntTermination::kNotFinite;
    fit.message = "the dual is not finite";
  } else {
    // Any stop but the evaluation cap means NLopt can make no more progress: it stalled.
    const bool stalled = result != NLOPT_MAXEVAL_REACHED && result != NLOPT_MAXTIME_REACHED;
    if (!MismatchAccepted(mismatch, options, stalled)) {
      fit.termination = stalled ? MaxEntTermination::kNoDecrease : MaxEntTermination::kIterationLimit;
      fit.message = std::string("nlopt stopped (") + nlopt_result_to_string(result) + ") at moment mismatch " +
                    Short(mismatch) + ", above " +
                    Short(stalled ? kFloorFactor * options.gradient_tolerance : options.gradient_tolerance);
    }
  }
  return fit;
}

}  // namespace

const char* TerminationName(MaxEntTermination termination) {
  switch (termination) {
    case MaxEntTermination::kConverged:
      return "converged";
    case MaxEntTermination::kNotRealisable:
      return "not-realisable";
    case MaxEntTermination::kHessianNotPositive:
      return "hessian-not-positive";
    case MaxEntTermination::kNoDecrease:
      return "no-decrease";
    case MaxEntTermination::kIterationLimit:
      return "iteration-limit";
    case MaxEntTermination::kUnderResolved:
      return "under-resolved";
    case MaxEntTermination::kNotFinite:
      return "not-finite";
  }
  return "unknown";
}

std::vector<std::string> MaxEntSolverNames() {
  // MMA and CCSAQ (conservative approximations for constrained problems) were left 10⁻⁴ … 10⁻²
  // from the optimum by the evaluation cap at orders 6 and 8 on planar-3, ur10e and panda: not
  // offered.
  const std::vector<std::string> too_slow = {"LD_MMA", "LD_CCSAQ"};
  std::vector<std::string> names{"newton"};
  for (const NloptAlgorithm& algorithm : NloptAlgorithms())
    if (algorithm.gradient_based() && std::find(too_slow.begin(), too_slow.end(), algorithm.name) == too_slow.end())
      names.push_back(std::string("nlopt:") + algorithm.name);
  return names;
}

int MaxEntMaxCheckNodes(int dim) { return dim == 2 ? 800 : 160; }

int MaxEntMaxNodes(int dim) { return static_cast<int>((MaxEntMaxCheckNodes(dim) - 1) / kRefinement); }

MaxEntQuadrature EvaluateMaxEnt(const LegendreBasis& basis, const Eigen::VectorXd& lambda, int nodes) {
  DualGrid grid(basis, nodes);
  MaxEntQuadrature result;
  result.log_partition = grid.LogPartition(lambda);
  std::vector<double> cube;
  grid.Moments(basis.order(), &cube);
  result.moments = grid.BasisMoments(cube, basis.order());
  return result;
}

MaxEntSolution SolveMaxEnt(const LegendreBasis& basis, const Eigen::VectorXd& basis_moments,
                           const MaxEntSolverOptions& options) {
  WSD_CHECK(basis_moments.size() == basis.size(), "one target moment per basis function");
  MaxEntSolution solution;
  solution.lambda = Eigen::VectorXd::Zero(basis.size());
  if (!basis_moments.allFinite()) {
    solution.termination = MaxEntTermination::kNotFinite;
    solution.message = "the target moments are not finite";
    return solution;
  }
  if (!Realisable(basis, basis_moments, &solution.message)) {
    solution.termination = MaxEntTermination::kNotRealisable;
    return solution;
  }
  const bool newton = options.solver == "newton";
  const NloptAlgorithm* nlopt =
      options.solver.rfind("nlopt:", 0) == 0 ? FindNloptAlgorithm(options.solver.substr(6)) : nullptr;
  WSD_CHECK(newton || (nlopt != nullptr && nlopt->gradient_based()), "a solver of MaxEntSolverNames()");
  const Products products = newton ? BuildProducts(basis, basis.order()) : Products{};
  const int max_nodes = MaxEntMaxNodes(basis.dim());
  const bool automatic = options.nodes == 0;
  int nodes = automatic ? std::min(max_nodes, 2 * basis.order() + 4) : options.nodes;
  const int free = basis.size() - 1;
  for (;;) {
    DualGrid grid(basis, nodes);
    std::vector<double> duals;
    const Eigen::VectorXd start = solution.lambda;
    const RuleFit fit = newton ? NewtonOnRule(grid, basis, products, basis_moments, options, &solution.lambda, &duals)
                               : NloptOnRule(grid, basis, basis_moments, options,
                                             static_cast<nlopt_algorithm>(nlopt->id), &solution.lambda);
    solution.iterations += fit.iterations;
    solution.nodes = nodes;
    solution.dual = duals;
    solution.log_partition = fit.log_partition;
    solution.entropy = fit.dual;
    // The next rule of the automatic refinement: 1.5× the nodes, at most max_nodes.
    const int next = std::min(max_nodes, static_cast<int>(std::ceil(kRefinement * nodes)) + 1);
    if (fit.termination != MaxEntTermination::kConverged) {
      // A rule too coarse for p's exponent aliases it: its Cov_p[φ] can lose definiteness. The
      // automatic rule retries on the finer rule from where this one started.
      if (automatic && fit.termination == MaxEntTermination::kHessianNotPositive && next > nodes) {
        solution.lambda = start;
        nodes = next;
        continue;
      }
      solution.termination = fit.termination;
      solution.message = fit.message;
      return solution;
    }
    // The check rule is finer than any fitting rule may be (MaxEntMaxNodes).
    const int finer = static_cast<int>(std::ceil(kRefinement * nodes)) + 1;
    const MaxEntQuadrature check = EvaluateMaxEnt(basis, solution.lambda, finer);
    const double log_partition_change = check.log_partition - fit.log_partition;
    solution.validation_nodes = finer;
    solution.mass_change = std::abs(std::expm1(log_partition_change));
    solution.moment_mismatch = (check.moments - basis_moments).tail(free).cwiseAbs().maxCoeff();
    const auto stable = [&](double tolerance) {
      return std::isfinite(check.log_partition) && std::abs(log_partition_change) <= tolerance &&
             solution.moment_mismatch <= tolerance + options.gradient_tolerance;
    };
    if (stable(options.grid_tolerance)) return solution;
    if (automatic && next > nodes) {
      nodes = next;
      continue;
    }
    // No finer fitting rule: the fit stands if it is resolved to the accuracy that matters.
    if (stable(options.likelihood_tolerance)) return solution;
    solution.termination = MaxEntTermination::kUnderResolved;
    solution.message = "the fit on " + std::to_string(nodes) + " nodes per axis changes on " + std::to_string(finer) +
                       " (log Z, and so every log-likelihood, by " + Short(log_partition_change) + "; moments by " +
                       Short(solution.moment_mismatch) + "), beyond the tolerance " +
                       Short(options.likelihood_tolerance) +
                       (automatic ? " on the finest fitting rule" : "; choose more cells, or 0 (automatic)");
    return solution;
  }
}

}  // namespace wsd

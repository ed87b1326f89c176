#include "wsd/gmm/nlopt_fitter.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "wsd/core/errors.h"
#include "wsd/core/timing.h"
#include "wsd/gmm/moment_residual.h"
#include "wsd/gmm/nlopt_algorithms.h"

namespace wsd {
namespace {

struct Objective {
  const MomentResidual* residual;
  Eigen::VectorXd residuals;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian;
  int evaluations = 0;
};

// F = Σ ρ², ∇F = 2 Jᵀ ρ.
double Evaluate(unsigned n, const double* x, double* gradient, void* data) {
  Objective& objective = *static_cast<Objective*>(data);
  ++objective.evaluations;
  objective.residual->Linearize(x, objective.residuals.data(), gradient ? objective.jacobian.data() : nullptr);
  if (gradient) Eigen::Map<Eigen::VectorXd>(gradient, n) = 2.0 * objective.jacobian.transpose() * objective.residuals;
  return objective.residuals.squaredNorm();
}

}  // namespace

std::vector<std::string> NloptAlgorithmNames() {
  std::vector<std::string> names;
  for (const NloptAlgorithm& algorithm : NloptAlgorithms()) names.push_back(algorithm.name);
  return names;
}

GaussianMixture NloptFitter::Fit(const MomentSet& target, const GaussianMixture& initial, FitSummary* summary) const {
  const Stopwatch watch;
  const MomentResidual residual(target, initial.size(), DefaultOrderWeights(target.order()));
  Eigen::VectorXd params = residual.Encode(initial);
  const NloptAlgorithm* algorithm = FindNloptAlgorithm(algorithm_);
  WSD_CHECK(algorithm != nullptr, "an algorithm of NloptAlgorithmNames()");
  const nlopt_algorithm id = static_cast<nlopt_algorithm>(algorithm->id);
  const bool gradient_based = algorithm->gradient_based();
  const unsigned n = static_cast<unsigned>(residual.parameter_count());
  nlopt_opt opt = nlopt_create(id, n);
  WSD_CHECK(opt != nullptr, "nlopt_create");
  Objective objective{
      &residual, Eigen::VectorXd(residual.residual_count()),
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>(residual.residual_count(), n)};
  nlopt_set_min_objective(opt, Evaluate, &objective);
  nlopt_set_ftol_rel(opt, options_.function_tolerance);
  nlopt_set_xtol_rel(opt, 1e-12);
  nlopt_set_maxeval(opt, gradient_based ? options_.max_iterations : options_.max_evaluations);
  nlopt_set_initial_step1(opt, 0.05);  // parameters are O(1) in standardised coordinates
  if (options_.min_cholesky_diagonal > 0.0) {
    const double floor = std::log(options_.min_cholesky_diagonal);
    std::vector<double> lower(n, -HUGE_VAL);
    for (int c = 0; c < residual.components(); ++c) {
      for (int offset : residual.LogDiagonalOffsets()) {
        const int index = c * residual.block_size() + offset;
        lower[index] = floor;
        params[index] = std::max(params[index], floor);  // start inside the feasible set
      }
    }
    nlopt_set_lower_bounds(opt, lower.data());
  }
  const double initial_value = residual.Objective(params.data());
  double final_value = initial_value;
  const nlopt_result result = nlopt_optimize(opt, params.data(), &final_value);
  nlopt_destroy(opt);
  *summary = FitSummary{name(),
                        initial.size(),
                        objective.evaluations,
                        initial_value,
                        result > 0 ? final_value : residual.Objective(params.data()),
                        nlopt_result_to_string(result),
                        result == NLOPT_SUCCESS || result == NLOPT_FTOL_REACHED || result == NLOPT_XTOL_REACHED ||
                            result == NLOPT_STOPVAL_REACHED,
                        watch.Seconds()};
  return residual.Decode(params.data());
}

}  // namespace wsd

#include "wsd/gmm/ceres_fitter.h"

#include <ceres/ceres.h>

#include "wsd/core/timing.h"
#include "wsd/gmm/moment_residual.h"

namespace wsd {
namespace {

class MomentCost : public ceres::CostFunction {
 public:
  explicit MomentCost(const MomentResidual* residual) : residual_(residual) {
    mutable_parameter_block_sizes()->push_back(residual->parameter_count());
    set_num_residuals(residual->residual_count());
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    residual_->Linearize(parameters[0], residuals, jacobians ? jacobians[0] : nullptr);
    return true;
  }

 private:
  const MomentResidual* residual_;
};

}  // namespace

GaussianMixture CeresFitter::Fit(const MomentSet& target, const GaussianMixture& initial, FitSummary* summary) const {
  const Stopwatch watch;
  const MomentResidual residual(target, initial.size(), OrderWeights(options_, target.order()));
  Eigen::VectorXd params = residual.Encode(initial);
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  MomentCost cost(&residual);
  problem.AddResidualBlock(&cost, nullptr, params.data());
  ceres::Solver::Options solver_options;
  solver_options.trust_region_strategy_type = dogleg_ ? ceres::DOGLEG : ceres::LEVENBERG_MARQUARDT;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options_.max_iterations;
  solver_options.function_tolerance = options_.function_tolerance;
  solver_options.gradient_tolerance = 1e-16;
  solver_options.parameter_tolerance = 1e-14;
  solver_options.logging_type = ceres::SILENT;
  solver_options.num_threads = 1;
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(solver_options, &problem, &ceres_summary);
  GaussianMixture fitted = residual.Decode(params.data());
  *summary = FitSummary{name(),
                        initial.size(),
                        static_cast<int>(ceres_summary.iterations.size()) - 1,
                        2.0 * ceres_summary.initial_cost,
                        2.0 * ceres_summary.final_cost,
                        ceres::TerminationTypeToString(ceres_summary.termination_type),
                        ceres_summary.termination_type == ceres::CONVERGENCE,
                        watch.Seconds()};
  return fitted;
}

}  // namespace wsd

#include "wsd/gmm/ceres_fitter.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "wsd/core/timing.h"
#include "wsd/gmm/moment_residual.h"

namespace wsd {
namespace {

// One residual block over K parameter blocks, one per component ([a_c, μ_c, ℓ_c]), so that the
// Jacobian reaches Ceres in per-component column blocks.
class MomentCost : public ceres::CostFunction {
 public:
  explicit MomentCost(const MomentResidual* residual) : residual_(residual) {
    for (int c = 0; c < residual->components(); ++c) mutable_parameter_block_sizes()->push_back(residual->block_size());
    set_num_residuals(residual->residual_count());
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int p = residual_->block_size(), k = residual_->components(), m = residual_->residual_count();
    const int n = residual_->parameter_count();
    std::vector<double> params(n);
    for (int c = 0; c < k; ++c) std::copy(parameters[c], parameters[c] + p, params.begin() + c * p);
    if (jacobians == nullptr) {
      residual_->Linearize(params.data(), residuals, nullptr);
      return true;
    }
    std::vector<double> jacobian(static_cast<size_t>(m) * n);
    residual_->Linearize(params.data(), residuals, jacobian.data());
    for (int c = 0; c < k; ++c) {
      if (jacobians[c] == nullptr) continue;
      for (int row = 0; row < m; ++row) {
        const double* source = &jacobian[static_cast<size_t>(row) * n + c * p];
        std::copy(source, source + p, jacobians[c] + row * p);
      }
    }
    return true;
  }

 private:
  const MomentResidual* residual_;
};

}  // namespace

GaussianMixture CeresFitter::Fit(const MomentSet& target, const GaussianMixture& initial, FitSummary* summary) const {
  const Stopwatch watch;
  const MomentResidual residual(target, initial.size(), DefaultOrderWeights(target.order()));
  Eigen::VectorXd params = residual.Encode(initial);
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  MomentCost cost(&residual);
  std::vector<double*> blocks;
  for (int c = 0; c < residual.components(); ++c) blocks.push_back(params.data() + c * residual.block_size());
  problem.AddResidualBlock(&cost, nullptr, blocks);
  if (options_.min_cholesky_diagonal > 0.0) {
    const double floor = std::log(options_.min_cholesky_diagonal);
    for (double* block : blocks) {
      for (int offset : residual.LogDiagonalOffsets()) {
        block[offset] = std::max(block[offset], floor);  // start inside the feasible set
        problem.SetParameterLowerBound(block, offset, floor);
      }
    }
  }
  ceres::Solver::Options solver_options;
  solver_options.trust_region_strategy_type = dogleg_ ? ceres::DOGLEG : ceres::LEVENBERG_MARQUARDT;
  // LM: conjugate gradients on the normal equations with a per-component block-Jacobi
  // preconditioner (J has at most C(D + r, r) − 1 rows, so CG converges in few products with J
  // and Jᵀ, O(m·n) each); a factorisation of the n × n normal matrix would cost O(n³) per step.
  // Dogleg needs an exact solve: dense normal Cholesky.
  solver_options.linear_solver_type = dogleg_ ? ceres::DENSE_NORMAL_CHOLESKY : ceres::CGNR;
  solver_options.preconditioner_type = ceres::JACOBI;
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

#include "wsd/density/maxent_method.h"

#include <stdexcept>

#include "wsd/core/errors.h"
#include "wsd/core/timing.h"
#include "wsd/density/maxent_density.h"
#include "wsd/kinematics/pose_weight.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {
namespace {

class MaxEnt : public DensityMethod {
 public:
  explicit MaxEnt(const Selection& selection) : DensityMethod(selection) {
    const OptionValues& o = selection.options;
    options_.order = static_cast<int>(o.Int("order"));
    options_.moments = o.Text("moments");
    options_.samples = o.Int("samples");
    options_.seed = static_cast<std::uint64_t>(o.Int("seed"));
    options_.weight = o.Text("weight");
    options_.solver.solver = o.Text("solver");
    options_.solver.nodes = static_cast<int>(o.Int("cells"));
  }

  int matched_order() const override { return options_.order; }
  // samples and seed are the Monte Carlo back end's: blank for any other; moments is the back end
  // the fit uses (a weighted fit of exact moments takes monte-carlo).
  std::string OptionColumn(const std::string& name) const override {
    if ((name == "samples" || name == "seed") && !MonteCarlo()) return "";
    if (name == "moments") return options_.MomentBackendName();
    return DensityMethod::OptionColumn(name);
  }

  void Validate(const Chain& chain) const override {
    ValidateMomentOrder(options_.order, "", "order");
    RequireSpatialWorkspace(chain, "", "robot");
    if (options_.weighted()) RequireWeightableChain(chain, "", "weight");
    try {
      MomentBackend::Create(options_.MomentBackendName(), options_.MomentBackendOptions());
    } catch (const InputError& error) {
      // A back end without a weight option (convolution, cut:K) is named by the moments key.
      const std::string key = error.key() == "name" || error.key() == "weight" ? "moments" : error.key();
      throw InputError("", key, key == "moments" ? options_.moments : error.value(),
                       error.key() == "weight" ? "the moment back end cannot weigh its samples (weighted maxent takes "
                                                 "monte-carlo, gauss-legendre:m or cut-joint:K)"
                                               : error.problem());
    }
    if (options_.solver.nodes > MaxEntMaxNodes(chain.task_dim())) {
      throw InputError("", "cells", ToText(options_.solver.nodes),
                       "at most " + ToText(MaxEntMaxNodes(chain.task_dim())) + " nodes per axis in " +
                           ToText(chain.task_dim()) + "-D (0: automatic)");
    }
  }

  DensityEstimate Estimate(const Chain& chain, const Eigen::MatrixXd*) const override {
    const Stopwatch watch;
    MaxEntFit fit = FitMaxEntDensity(chain, options_);
    if (!fit.density) {
      throw std::runtime_error("maxent " + std::string(TerminationName(fit.solution.termination)) + ": " +
                               fit.solution.message);
    }
    DensityEstimate estimate;
    estimate.iterations = fit.solution.iterations;
    estimate.termination = TerminationName(fit.solution.termination);
    estimate.final_residual = fit.solution.moment_mismatch;
    estimate.density = std::make_shared<MaxEntDensity>(std::move(*fit.density));
    estimate.seconds = watch.Seconds();
    return estimate;
  }

 private:
  bool MonteCarlo() const { return options_.MomentBackendName() == "monte-carlo"; }
  MaxEntOptions options_;
};

}  // namespace

DensityMethodEntry MaxEntMethod() {
  std::string solvers;
  for (const std::string& name : MaxEntSolverNames()) solvers += (solvers.empty() ? "" : ", ") + name;
  return {{"maxent",
           {},
           "the maximum-entropy density of the moments to `order` on the reach box (no sampling with exact moments)",
           {{"order", OptionType::kInteger, "8", 2, kMaxMomentOrder, {}, "moment order D"},
            {"moments", OptionType::kText, "exact", 0, 0, {}, "moment back end (wsd moments --help lists them)"},
            SamplesOption(kMaxHeldSamples, "monte-carlo moments: samples"),
            SeedOption("monte-carlo moments: seed"),
            {"weight", OptionType::kText, "none", 0, 0, SampleWeightNames(),
             "manipulability: the reachability density (mean IK solution count; exact moments become monte-carlo)"},
            {"solver", OptionType::kText, "newton", 0, 0, MaxEntSolverNames(), "dual solver: " + solvers},
            {"cells",
             OptionType::kInteger,
             "0",
             0,
             800,
             {},
             "Gauss-Legendre nodes per axis of the fitting rule (0: automatic)"}}},
          [](const Selection& selection) { return std::make_unique<MaxEnt>(selection); }};
}

}  // namespace wsd

#include "wsd/density/maxent_method.h"

#include <stdexcept>

#include "wsd/core/errors.h"
#include "wsd/core/timing.h"
#include "wsd/density/maxent_density.h"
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
    options_.solver.solver = o.Text("solver");
    options_.solver.nodes = static_cast<int>(o.Int("cells"));
  }

  int matched_order() const override { return options_.order; }
  // samples and seed are the Monte Carlo back end's: blank for any other.
  std::string OptionColumn(const std::string& name) const override {
    if ((name == "samples" || name == "seed") && !MonteCarlo()) return "";
    return DensityMethod::OptionColumn(name);
  }

  void Validate(const Chain& chain) const override {
    ValidateMomentOrder(options_.order, "", "order");
    RequireSpatialWorkspace(chain, "", "robot");
    OptionValues backend_options;
    if (MonteCarlo()) {
      backend_options.Set("samples", options_.samples);
      backend_options.Set("seed", static_cast<long long>(options_.seed));
    }
    try {
      MomentBackend::Create(options_.moments, backend_options);
    } catch (const InputError& error) {
      throw InputError("", error.key() == "name" ? "moments" : error.key(), error.value(), error.problem());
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
  bool MonteCarlo() const { return options_.moments == "monte-carlo"; }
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
            {"solver", OptionType::kText, "newton", 0, 0, MaxEntSolverNames(), "dual solver: " + solvers},
            {"cells",
             OptionType::kInteger,
             "0",
             0,
             532,
             {},
             "Gauss-Legendre nodes per axis of the fitting rule (0: automatic; at most 106 in 3-D)"}}},
          [](const Selection& selection) { return std::make_unique<MaxEnt>(selection); }};
}

}  // namespace wsd

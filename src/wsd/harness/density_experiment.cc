#include "wsd/harness/density_experiment.h"

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/resource_limits.h"
#include "wsd/core/timing.h"
#include "wsd/density/accuracy.h"
#include "wsd/density/density_method.h"
#include "wsd/harness/records.h"
#include "wsd/harness/robot_entry.h"
#include "wsd/moments/moment_cost.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {
namespace {

struct DensityRun {
  Selection selection;  // the method and its options, validated by the registry
  OptionOrigin origin;  // the config block, for errors
};

// One run per entry of `methods:` and combination of its list-valued options (the registry's
// expansion, in the entry's option order), validated for `chain` before any work starts. A method's
// samples are drawn with the experiment's `seed`.
std::vector<DensityRun> PlanRuns(const ConfigNode& config, const Chain& chain, std::uint64_t seed) {
  const Registry<DensityMethod>& methods = DensityMethods();
  const ConfigNode list = config["methods"];
  if (!list.IsSequence() || list.size() == 0) list.Fail("methods must be a non-empty list of density methods");
  std::vector<DensityRun> runs;
  for (const ConfigNode& entry : list.Items()) {
    if (entry.Has("seed")) entry["seed"].Fail("the samples' seed is the experiment's `seed`");
    const OptionOrigin origin = OptionOrigin::Config(entry);
    for (Selection& selection : methods.Expand(entry)) {
      // The kind scores densities against samples of the plain workspace measure.
      if (selection.options.Has("weight") && selection.options.Text("weight") != "none") {
        throw InputError(entry.source(), entry.path() + ".weight", selection.options.Text("weight"),
                         "the density kind scores against samples of the unweighted workspace; the reachability "
                         "density is measured by kind: reach-accuracy (experiments/reach_maps)");
      }
      if (selection.options.Has("seed")) selection.options.Set("seed", static_cast<long long>(seed));
      try {
        methods.Create(selection)->Validate(chain);
      } catch (const InputError& error) {
        RethrowLocated(error, origin);
      }
      runs.push_back({std::move(selection), origin});
    }
  }
  return runs;
}

// The per-method blocks of the old dialect, refused with the one key that replaced them.
void RefuseMethodBlocks(const ConfigNode& config) {
  for (const char* key : {"agm_hom", "gaussian", "batch", "em", "histogram"}) {
    if (config.Has(key))
      config[key].Fail(
          std::string("per-method blocks are gone: list the method under methods:, e.g. methods: [{name: ") +
          (std::string(key) == "agm_hom" ? "agm-hom, order: [4, 6], depth: [1, 2]" : key) + "}]");
  }
}

// The runs of one config: per robot (in order) the runs of PlanRuns. The Monte Carlo reference of
// a robot is drawn by its first run in a process and kept for the robot's other runs.
class DensityPlan : public RunPlan {
 public:
  DensityPlan(const ConfigNode& config, const ExperimentContext& context) : experiment_(context.name) {
    RefuseMethodBlocks(config);
    config.RequireOnlyKeys({"kind", "name", "description", "robots", "reference_samples", "reference_seed",
                            "grid_cells", "seed", "methods", "artifacts"});
    reference_samples_ = config["reference_samples"].AsInt();
    if (reference_samples_ < 1000 || reference_samples_ > kMaxHeldSamples)
      config["reference_samples"].Fail("must be from 1000 to " + ToText(kMaxHeldSamples));
    for (const char* key : {"seed", "reference_seed"})
      if (config.Get(key, 0LL) < 0) config[key].Fail("must be non-negative");
    const std::uint64_t seed = static_cast<std::uint64_t>(config.Get("seed", 1LL));
    reference_seed_ = static_cast<std::uint64_t>(config.Get("reference_seed", 987654321LL));
    if (reference_seed_ == seed) config["reference_seed"].Fail("must differ from seed");
    grid_cells_ = config.Has("grid_cells") ? config["grid_cells"].AsInt32() : 32;
    if (grid_cells_ < 1 || grid_cells_ > 256) config["grid_cells"].Fail("must be 1 ... 256");
    const ConfigNode artifacts = config["artifacts"];
    if (!artifacts.IsNull()) {
      artifacts.RequireOnlyKeys({"mixtures", "samples"});
      write_mixtures_ = artifacts.Get("mixtures", false);
      written_samples_ = artifacts.Get("samples", 0LL);
      if (written_samples_ < 0 || written_samples_ > reference_samples_)
        artifacts["samples"].Fail("must be from 0 to reference_samples (" + ToText(reference_samples_) + ")");
    }
    const ConfigNode robots = config["robots"];
    if (!robots.IsSequence() || robots.size() == 0) robots.Fail("robots must be a non-empty list");
    for (size_t i = 0; i < robots.size(); ++i) {
      RobotEntry robot = RobotEntryFromConfig(robots[i]);
      for (DensityRun& run : PlanRuns(config, robot.chain, seed)) runs_.push_back({robots_.size(), std::move(run)});
      robots_.push_back(std::move(robot));
    }
  }

  long long size() const override { return static_cast<long long>(runs_.size()); }

  std::vector<std::string> ParameterColumns() const override {
    return {"experiment", "robot",   "method", "fitter",  "order",  "depth",     "beta",
            "batches",    "samples", "cells",  "moments", "solver", "components"};
  }

  std::vector<std::string> ResultColumns() const override {
    return {"mixture_components", "time_s",         "iterations", "converged",       "termination", "initial_residual",
            "final_residual",     "log_likelihood", "hellinger",  "total_variation", "kl",          "ise"};
  }

  std::vector<std::string> Describe(long long index) const override {
    const auto& [robot, run] = runs_[static_cast<size_t>(index)];
    const std::unique_ptr<DensityMethod> method = DensityMethods().Create(run.selection);
    const int order = method->matched_order();
    std::vector<std::string> columns = {experiment_, robots_[robot].label, run.selection.entry->name};
    for (const char* option :
         {"fitter", "order", "depth", "beta", "batches", "samples", "cells", "moments", "solver", "components"})
      columns.push_back(std::string(option) == "order" ? (order > 0 ? ToText(order) : "")
                                                       : method->OptionColumn(option));
    return columns;
  }

  RunResult Run(long long index, const ExperimentContext& context) override {
    const auto& [robot, run] = runs_[static_cast<size_t>(index)];
    const Chain& chain = robots_[robot].chain;
    if (reference_robot_ != robot) {
      reference_ = SampleWorkspace(chain, reference_samples_, reference_seed_);
      reference_grid_.emplace(GridDensity::FromSamples(reference_, grid_cells_, 0.0));
      reference_robot_ = robot;
    }
    const DensityEstimate estimate = DensityMethods().Create(run.selection)->Estimate(chain, &reference_);
    const Density& density = *estimate.density;
    const LogDensityFunction model = [&](const Eigen::MatrixXd& x) { return density.LogDensities(x); };
    DensityAccuracy accuracy = GridMetrics(model, *reference_grid_);
    accuracy.log_likelihood = HeldOutLogLikelihood(model, reference_);
    WriteArtifacts(context, chain, estimate);
    const auto optional = [](const std::optional<double>& value) { return value ? FormatNumber(*value) : ""; };
    RunResult result;
    result.values = {ToText(density.components()),
                     FormatNumber(estimate.seconds),
                     ToText(estimate.iterations),
                     estimate.converged ? "1" : "0",
                     estimate.termination,
                     optional(estimate.initial_residual),
                     optional(estimate.final_residual),
                     FormatNumber(accuracy.log_likelihood),
                     FormatNumber(accuracy.hellinger),
                     FormatNumber(accuracy.total_variation),
                     FormatNumber(accuracy.kl),
                     FormatNumber(accuracy.ise)};
    return result;
  }

 private:
  // The optional per-run files of `artifacts:` (see density_experiment.h), named by the run index.
  void WriteArtifacts(const ExperimentContext& context, const Chain& chain, const DensityEstimate& estimate) const {
    const std::string stem = context.out_dir + "/";
    const std::string run = ToText(context.run);
    const std::string meta = nlohmann::json{{"run", context.run}, {"robot", chain.name()}}.dump();
    const std::string file = write_mixtures_ ? estimate.density->ToJson(meta) : "";
    if (!file.empty()) {
      const bool mixture = estimate.density->mixture() != nullptr;
      WriteFileAtomically(stem + (mixture ? "mixture_" : "density_") + run + ".json", file);
      if (estimate.initial_split)
        WriteFileAtomically(stem + "split_" + run + ".json", estimate.initial_split->ToJson(meta));
    }
    if (written_samples_ == 0) return;
    static const char* const kAxes[] = {"x", "y", "z"};
    std::string text;
    for (Eigen::Index axis = 0; axis < reference_.cols(); ++axis) text += std::string(axis ? "," : "") + kAxes[axis];
    text += "\n";
    for (long long i = 0; i < written_samples_; ++i) {
      for (Eigen::Index axis = 0; axis < reference_.cols(); ++axis)
        text += (axis ? "," : "") + FormatNumber(reference_(static_cast<Eigen::Index>(i), axis));
      text += "\n";
    }
    WriteFileAtomically(stem + "samples_" + run + ".csv", text);
  }

  std::string experiment_;
  long long reference_samples_ = 0;
  std::uint64_t reference_seed_ = 0;
  int grid_cells_ = 32;
  bool write_mixtures_ = false;
  long long written_samples_ = 0;
  std::vector<RobotEntry> robots_;
  std::vector<std::pair<size_t, DensityRun>> runs_;  // robot index, run
  size_t reference_robot_ = static_cast<size_t>(-1);
  Eigen::MatrixXd reference_;
  std::optional<GridDensity> reference_grid_;
};

}  // namespace

std::unique_ptr<RunPlan> MakeDensityPlan(const ConfigNode& config, const ExperimentContext& context) {
  return std::make_unique<DensityPlan>(config, context);
}

}  // namespace wsd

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
#include "wsd/gmm/workspace_density.h"
#include "wsd/harness/records.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_cost.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {
namespace {

constexpr double kHistogramPseudocount = 0.5;

struct DensityRun {
  DensitySpec spec;  // method "histogram" is handled here, not by the gmm family
  int cells = 0;
  OptionOrigin origin;  // the config block, for errors
};

void Validate(const Chain& chain, const DensityRun& run) {
  try {
    ValidateDensitySpec(chain, run.spec);
  } catch (const InputError& error) {
    RethrowLocated(error, run.origin);
  }
}

std::vector<int> Ints(const ConfigNode& node) {
  std::vector<int> values;
  for (const ConfigNode& item : node.Items()) values.push_back(item.AsInt32());
  return values;
}

// Every run of one robot, validated before any work starts.
std::vector<DensityRun> PlanRuns(const ConfigNode& config, const Chain& chain, std::uint64_t seed) {
  std::vector<DensityRun> runs;
  auto base = [&](const ConfigNode& node, const std::string& method) {
    DensityRun run;
    run.spec.method = method;
    run.spec.seed = seed;
    run.origin = {config.source(), node.path() + ".method", node.path() + "."};
    return run;
  };
  const ConfigNode agm = config["agm_hom"];
  if (!agm.IsNull()) {
    agm.RequireOnlyKeys({"orders", "depths", "beta", "fitters"});
    const double beta = agm.Get("beta", 0.5);
    for (const ConfigNode& entry : agm["fitters"].Items()) {
      if (entry.IsMap()) entry.RequireOnlyKeys({"name", "depths"});
      const std::string fitter = entry.IsMap() ? entry["name"].AsString() : entry.AsString();
      const ConfigNode depths = entry.IsMap() && entry.Has("depths") ? entry["depths"] : agm["depths"];
      for (int order : Ints(agm["orders"])) {
        for (int depth : Ints(depths)) {
          DensityRun run = base(agm, "agm-hom");
          run.spec.fitter = fitter;
          run.spec.order = order;
          run.spec.depth = depth;
          run.spec.beta = beta;
          Validate(chain, run);
          runs.push_back(run);
        }
      }
    }
  }
  if (config.Get("gaussian", false)) runs.push_back(base(config["gaussian"], "gaussian"));
  if (!config["batch"].IsNull()) {
    for (int b : Ints(config["batch"]["batches"])) {
      DensityRun run = base(config["batch"], "batch");
      run.spec.batches = b;
      Validate(chain, run);
      runs.push_back(run);
    }
  }
  for (const char* method : {"em", "histogram"}) {
    const ConfigNode node = config[method];
    if (node.IsNull()) continue;
    const bool em = std::string(method) == "em";
    node.RequireOnlyKeys({em ? "components" : "cells", "samples"});
    for (int size : Ints(node[em ? "components" : "cells"])) {
      for (const ConfigNode& samples : node["samples"].Items()) {
        DensityRun run = base(node, method);
        run.spec.samples = samples.AsInt();
        if (em) {
          run.spec.components = size;
          Validate(chain, run);
        } else {
          if (size < 1 || size > 256) node["cells"].Fail("cells per axis must be 1 ... 256");
          if (run.spec.samples < 1) samples.Fail("must be >= 1");
          RequireSpatialWorkspace(chain, config.source(), node.path());
          CheckResources(SampleWorkspaceCost(chain, static_cast<double>(run.spec.samples)), config.source(),
                         samples.path(), ToText(run.spec.samples), "histogram samples of " + chain.name());
          run.cells = size;
        }
        runs.push_back(run);
      }
    }
  }
  return runs;
}

// The runs of one config: per robot (in order) the runs of PlanRuns. The Monte Carlo reference of
// a robot is drawn by its first run in a process and kept for the robot's other runs.
class DensityPlan : public RunPlan {
 public:
  DensityPlan(const ConfigNode& config, const ExperimentContext& context) : experiment_(context.name) {
    config.RequireOnlyKeys({"kind", "name", "description", "robots", "reference_samples", "reference_seed",
                            "grid_cells", "seed", "agm_hom", "gaussian", "batch", "em", "histogram", "artifacts"});
    reference_samples_ = config["reference_samples"].AsInt();
    if (reference_samples_ < 1000 || reference_samples_ > kMaxHeldSamples)
      config["reference_samples"].Fail("must be from 1000 to " + ToText(kMaxHeldSamples));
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
      Chain chain = ResolveConfigRobot(robots[i]);
      for (DensityRun& run : PlanRuns(config, chain, seed)) runs_.push_back({chains_.size(), std::move(run)});
      chains_.push_back(std::move(chain));
    }
  }

  long long size() const override { return static_cast<long long>(runs_.size()); }

  std::vector<std::string> ParameterColumns() const override {
    return {"experiment", "robot", "method", "fitter", "order", "depth", "beta", "batches", "samples", "cells"};
  }

  std::vector<std::string> ResultColumns() const override {
    return {"components", "time_s", "iterations", "converged", "termination", "initial_residual", "final_residual",
            "log_likelihood", "hellinger", "total_variation", "kl", "ise"};
  }

  std::vector<std::string> Describe(long long index) const override {
    const auto& [robot, run] = runs_[static_cast<size_t>(index)];
    const DensitySpec& spec = run.spec;
    const bool agm = spec.method == "agm-hom";
    return {experiment_, chains_[robot].name(), spec.method, agm ? spec.fitter : "",
            agm ? ToText(spec.order) : spec.method == "gaussian" || spec.method == "batch" ? "2" : "",
            agm ? ToText(spec.depth) : "", agm ? ToText(spec.beta) : "",
            spec.method == "batch" ? ToText(spec.batches) : "",
            spec.method == "em" || spec.method == "histogram" ? ToText(spec.samples) : "",
            spec.method == "histogram" ? ToText(run.cells) : ""};
  }

  RunResult Run(long long index, const ExperimentContext& context) override {
    const auto& [robot, run] = runs_[static_cast<size_t>(index)];
    const Chain& chain = chains_[robot];
    if (reference_robot_ != robot) {
      reference_ = SampleWorkspace(chain, reference_samples_, reference_seed_);
      reference_grid_.emplace(GridDensity::FromSamples(reference_, grid_cells_, 0.0));
      reference_robot_ = robot;
    }
    const DensitySpec& spec = run.spec;
    DensityAccuracy accuracy;
    std::optional<WorkspaceDensity> density;  // the mixture methods; empty for the histogram
    long long components = 0;
    double seconds = 0.0;
    if (spec.method == "histogram") {
      const Stopwatch watch;
      const GridDensity histogram =
          GridDensity::FromSamplesOnGrid(SampleWorkspace(chain, spec.samples, spec.seed),
                                         GridDensity::FromSamples(reference_, run.cells, 0.0), kHistogramPseudocount);
      seconds = watch.Seconds();
      components = histogram.cell_count();
      const LogDensityFunction model = [&](const Eigen::MatrixXd& x) { return histogram.LogDensities(x); };
      accuracy = GridMetrics(model, *reference_grid_);
      accuracy.log_likelihood = HeldOutLogLikelihood(model, reference_);
    } else {
      density = BuildWorkspaceDensity(chain, spec);
      seconds = density->seconds;
      components = density->mixture.size();
      const LogDensityFunction model = [&](const Eigen::MatrixXd& x) { return density->mixture.LogDensities(x); };
      accuracy = GridMetrics(model, *reference_grid_);
      accuracy.log_likelihood = HeldOutLogLikelihood(model, reference_);
    }
    WriteArtifacts(context, chains_[robot], density ? &*density : nullptr);
    const bool has_fits = density && !density->fits.empty();
    RunResult result;
    result.values = {ToText(components), CsvNumber(seconds), density ? ToText(density->iterations) : "0",
                     !density || density->converged ? "1" : "0", density ? density->termination : "exact",
                     has_fits ? CsvNumber(density->fits.back().initial_residual) : "",
                     has_fits ? CsvNumber(density->fits.back().final_residual) : "", CsvNumber(accuracy.log_likelihood),
                     CsvNumber(accuracy.hellinger), CsvNumber(accuracy.total_variation), CsvNumber(accuracy.kl),
                     CsvNumber(accuracy.ise)};
    return result;
  }

 private:
  // The optional per-run files of `artifacts:` (see density_experiment.h), named by the run index.
  void WriteArtifacts(const ExperimentContext& context, const Chain& chain, const WorkspaceDensity* density) const {
    const std::string stem = context.out_dir + "/";
    const std::string run = ToText(context.run);
    if (write_mixtures_ && density) {
      const std::string meta = nlohmann::json{{"run", context.run}, {"robot", chain.name()}}.dump();
      WriteFileAtomically(stem + "mixture_" + run + ".json", density->mixture.ToJson(meta));
      if (!density->initial_split.empty())
        WriteFileAtomically(stem + "split_" + run + ".json", GaussianMixture(density->initial_split).ToJson(meta));
    }
    if (written_samples_ == 0) return;
    static const char* const kAxes[] = {"x", "y", "z"};
    std::string text;
    for (Eigen::Index axis = 0; axis < reference_.cols(); ++axis) text += std::string(axis ? "," : "") + kAxes[axis];
    text += "\n";
    for (long long i = 0; i < written_samples_; ++i) {
      for (Eigen::Index axis = 0; axis < reference_.cols(); ++axis)
        text += (axis ? "," : "") + CsvNumber(reference_(static_cast<Eigen::Index>(i), axis));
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
  std::vector<Chain> chains_;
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

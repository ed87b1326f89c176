#include "wsd/harness/density_experiment.h"

#include <cstdio>
#include <functional>
#include <optional>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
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

const std::vector<std::string> kColumns = {
    "experiment", "robot", "method", "fitter", "order", "depth", "beta", "components", "batches", "samples", "cells",
    "time_s", "iterations", "converged", "termination", "initial_residual", "final_residual", "log_likelihood",
    "hellinger", "total_variation", "kl", "ise", "status", "error"};

struct Run {
  DensitySpec spec;  // method "histogram" is handled here, not by the gmm family
  int cells = 0;
  OptionOrigin origin;  // the config block, for errors
};

void Validate(const Chain& chain, const Run& run) {
  try {
    ValidateDensitySpec(chain, run.spec);
  } catch (const InputError& error) {
    RethrowLocated(error, run.origin);
  }
}

// "agm-hom ceres D=4 s=2", "em K=36 N=100000", … for the progress lines.
std::string RunLabel(const Run& run) {
  const DensitySpec& spec = run.spec;
  if (spec.method == "agm-hom") return "agm-hom " + spec.fitter + " D=" + ToText(spec.order) + " s=" + ToText(spec.depth);
  if (spec.method == "batch") return "batch b=" + ToText(spec.batches);
  if (spec.method == "em") return "em K=" + ToText(spec.components) + " N=" + ToText(spec.samples);
  if (spec.method == "histogram") return "histogram cells=" + ToText(run.cells) + " N=" + ToText(spec.samples);
  return spec.method;
}

std::vector<int> Ints(const ConfigNode& node) {
  std::vector<int> values;
  for (size_t i = 0; i < node.size(); ++i) values.push_back(node[i].AsInt32());
  return values;
}

// Every run of one robot, validated before any work starts.
std::vector<Run> PlanRuns(const ConfigNode& config, const Chain& chain, std::uint64_t seed) {
  std::vector<Run> runs;
  auto base = [&](const ConfigNode& node, const std::string& method) {
    Run run;
    run.spec.method = method;
    run.spec.seed = seed;
    run.origin = {config.source(), node.path() + ".method", node.path() + "."};
    return run;
  };
  const ConfigNode agm = config["agm_hom"];
  if (!agm.IsNull()) {
    agm.RequireOnlyKeys({"orders", "depths", "beta", "fitters"});
    const double beta = agm.Get("beta", 0.5);
    for (size_t f = 0; f < agm["fitters"].size(); ++f) {
      const ConfigNode entry = agm["fitters"][f];
      if (entry.IsMap()) entry.RequireOnlyKeys({"name", "depths"});
      const std::string fitter = entry.IsMap() ? entry["name"].AsString() : entry.AsString();
      const ConfigNode depths = entry.IsMap() && entry.Has("depths") ? entry["depths"] : agm["depths"];
      for (int order : Ints(agm["orders"])) {
        for (int depth : Ints(depths)) {
          Run run = base(agm, "agm-hom");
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
      Run run = base(config["batch"], "batch");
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
      for (size_t s = 0; s < node["samples"].size(); ++s) {
        Run run = base(node, method);
        run.spec.samples = node["samples"][s].AsInt();
        if (em) {
          run.spec.components = size;
          Validate(chain, run);
        } else {
          if (size < 1 || size > 256) node["cells"].Fail("cells per axis must be 1 ... 256");
          if (run.spec.samples < 1) node["samples"][s].Fail("must be >= 1");
          RequireSpatialWorkspace(chain, config.source(), node.path());
          CheckResources(SampleWorkspaceCost(chain, static_cast<double>(run.spec.samples)), config.source(),
                         node["samples"][s].path(), ToText(run.spec.samples),
                         "histogram samples of " + chain.name());
          run.cells = size;
        }
        runs.push_back(run);
      }
    }
  }
  return runs;
}

}  // namespace

int RunDensityExperiment(const ConfigNode& config, const ExperimentContext& context) {
  config.RequireOnlyKeys({"kind", "name", "description", "robots", "reference_samples", "reference_seed", "grid_cells",
                          "seed", "agm_hom", "gaussian", "batch", "em", "histogram"});
  const long long reference_samples = config["reference_samples"].AsInt();
  if (reference_samples < 1000 || reference_samples > kMaxHeldSamples)
    config["reference_samples"].Fail("must be from 1000 to " + ToText(kMaxHeldSamples));
  const std::uint64_t seed = static_cast<std::uint64_t>(config.Get("seed", 1LL));
  const std::uint64_t reference_seed = static_cast<std::uint64_t>(config.Get("reference_seed", 987654321LL));
  if (reference_seed == seed) config["reference_seed"].Fail("must differ from seed");
  const int grid_cells = config.Has("grid_cells") ? config["grid_cells"].AsInt32() : 32;
  if (grid_cells < 1 || grid_cells > 256) config["grid_cells"].Fail("must be 1 ... 256");

  std::vector<std::pair<Chain, std::vector<Run>>> plan;
  long long total = 0, done = 0;
  const ConfigNode robots = config["robots"];
  for (size_t i = 0; i < robots.size(); ++i) {
    Chain chain = ResolveConfigRobot(robots[i]);
    std::vector<Run> runs = PlanRuns(config, chain, seed);
    total += static_cast<long long>(runs.size());
    plan.emplace_back(chain, std::move(runs));
  }

  if (!PrepareOutput(context, config,
                "{\"seed\": " + std::to_string(seed) + ", \"reference_seed\": " + std::to_string(reference_seed) + "}")) return 0;
  CsvWriter rows(context.out_dir + "/rows.csv", kColumns);
  int failures = 0;
  for (const auto& [chain, runs] : plan) {
    const Eigen::MatrixXd reference = SampleWorkspace(chain, reference_samples, reference_seed);
    const GridDensity reference_grid = GridDensity::FromSamples(reference, grid_cells, 0.0);
    for (const Run& run : runs) {
      const DensitySpec& spec = run.spec;
      std::vector<std::string> row = {context.name, chain.name(), spec.method};
      const bool agm = spec.method == "agm-hom";
      row.push_back(agm ? spec.fitter : "");
      row.push_back(agm ? ToText(spec.order) : spec.method == "gaussian" || spec.method == "batch" ? "2" : "");
      row.push_back(agm ? ToText(spec.depth) : "");
      row.push_back(agm ? ToText(spec.beta) : "");
      try {
        DensityAccuracy accuracy;
        std::optional<WorkspaceDensity> density;  // the mixture methods; empty for the histogram
        long long components = 0;
        double seconds = 0.0;
        if (spec.method == "histogram") {
          const Stopwatch watch;
          const GridDensity histogram = GridDensity::FromSamplesOnGrid(
              SampleWorkspace(chain, spec.samples, spec.seed),
              GridDensity::FromSamples(reference, run.cells, 0.0), kHistogramPseudocount);
          seconds = watch.Seconds();
          components = histogram.cell_count();
          const LogDensityFunction model = [&](const Eigen::MatrixXd& x) { return histogram.LogDensities(x); };
          accuracy = GridMetrics(model, reference_grid);
          accuracy.log_likelihood = HeldOutLogLikelihood(model, reference);
        } else {
          density = BuildWorkspaceDensity(chain, spec);
          seconds = density->seconds;
          components = density->mixture.size();
          const LogDensityFunction model = [&](const Eigen::MatrixXd& x) { return density->mixture.LogDensities(x); };
          accuracy = GridMetrics(model, reference_grid);
          accuracy.log_likelihood = HeldOutLogLikelihood(model, reference);
        }
        const bool has_fits = density && !density->fits.empty();
        row.insert(row.end(), {ToText(components), spec.method == "batch" ? ToText(spec.batches) : "",
                               spec.method == "em" || spec.method == "histogram" ? ToText(spec.samples) : "",
                               spec.method == "histogram" ? ToText(run.cells) : "", CsvNumber(seconds),
                               density ? ToText(density->iterations) : "0", !density || density->converged ? "1" : "0",
                               density ? density->termination : "exact",
                               has_fits ? CsvNumber(density->fits.back().initial_residual) : "",
                               has_fits ? CsvNumber(density->fits.back().final_residual) : "",
                               CsvNumber(accuracy.log_likelihood), CsvNumber(accuracy.hellinger),
                               CsvNumber(accuracy.total_variation), CsvNumber(accuracy.kl), CsvNumber(accuracy.ise), "ok", ""});
        std::fprintf(stderr, "[%lld/%lld] %s %s: K=%lld t=%.3fs LL=%.4f\n", ++done, total, chain.name().c_str(),
                     RunLabel(run).c_str(), components, seconds, accuracy.log_likelihood);
      } catch (const std::exception& error) {
        ++failures;
        row.resize(kColumns.size() - 2);
        row.insert(row.end(), {"failed", CsvField(error.what())});
        std::fprintf(stderr, "[%lld/%lld] %s %s: failed: %s\n", ++done, total, chain.name().c_str(), RunLabel(run).c_str(),
                     error.what());
      }
      rows.Row(row);
    }
  }
  std::fprintf(stderr, "wrote %s/rows.csv (%lld runs, %d failed)\n", context.out_dir.c_str(), done, failures);
  return failures == 0 ? 0 : 1;
}

}  // namespace wsd

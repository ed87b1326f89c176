#include "wsd/harness/reach_maps.h"

#include <algorithm>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/format.h"
#include "wsd/core/resource_limits.h"
#include "wsd/core/timing.h"
#include "wsd/harness/progress.h"
#include "wsd/harness/robot_entry.h"
#include "wsd/reach/reach_map.h"
#include "wsd/reach/reach_map_file.h"

namespace wsd {
namespace {

// A scalar or a non-empty list, as its items.
std::vector<ConfigNode> Values(const ConfigNode& node, const std::string& what) {
  std::vector<ConfigNode> values;
  if (node.IsSequence()) {
    if (node.size() == 0) node.Fail("expected a non-empty list of " + what);
    for (size_t i = 0; i < node.size(); ++i) values.push_back(node[i]);
  } else {
    values.push_back(node);
  }
  return values;
}

std::string PositionsFileName(long long run) { return "positions_" + std::to_string(run) + ".csv"; }
std::string CapabilityFileName(long long run) { return "capability_" + std::to_string(run) + ".h5"; }

class ReachMapsPlan : public RunPlan {
 public:
  ReachMapsPlan(const ConfigNode& config, const ExperimentContext& context) : experiment_(context.name) {
    config.RequireOnlyKeys({"kind", "name", "description", "robots", "cells", "samples", "weights", "orientation_cells",
                            "sampler", "seed"});
    const ConfigNode robots = config["robots"];
    if (!robots.IsSequence() || robots.size() == 0) robots.Fail("expected a non-empty list of robots");
    for (size_t i = 0; i < robots.size(); ++i) robots_.push_back(RobotEntryFromConfig(robots[i]));
    ReachMapOptions base;
    const ConfigNode sampler = config["sampler"];
    const std::string sampler_name = config.Get("sampler", "pseudo");
    if (sampler_name != "pseudo" && sampler_name != "sobol") sampler.Fail("expected pseudo or sobol");
    base.sampler = sampler_name == "sobol" ? Sampler::kSobol : Sampler::kPseudo;
    const long long seed = config.Get("seed", 1LL);
    if (seed < 0) config["seed"].Fail("must be non-negative");
    base.seed = static_cast<std::uint64_t>(seed);
    base.orientation_cells = config.Get("orientation_cells", 72LL);
    std::vector<ConfigNode> cells = Values(config["cells"], "cell edges");
    std::vector<ConfigNode> samples =
        config.Has("samples") ? Values(config["samples"], "sample counts") : std::vector<ConfigNode>{};
    std::vector<ConfigNode> weights =
        config.Has("weights") ? Values(config["weights"], "weights") : std::vector<ConfigNode>{};
    std::vector<SampleWeight> weight_values;
    for (const ConfigNode& node : weights)
      weight_values.push_back(ParseSampleWeight(node.AsString(), node.source(), node.path()));
    if (weight_values.empty()) weight_values.push_back(SampleWeight::kManipulability);
    std::vector<long long> sample_values;
    for (const ConfigNode& node : samples) sample_values.push_back(node.AsInt());
    if (sample_values.empty()) sample_values.push_back(base.samples);
    double operations = 0.0;
    for (size_t r = 0; r < robots_.size(); ++r) {
      for (const ConfigNode& cell : cells) {
        for (size_t s = 0; s < sample_values.size(); ++s) {
          for (SampleWeight weight : weight_values) {
            ReachMapOptions options = base;
            options.cell = cell.AsDouble();
            options.samples = sample_values[s];
            options.weight = weight;
            // Errors name the key of the option at fault.
            const auto key_of = [&](const std::string& option) -> ConfigNode {
              if (option == "cell") return cell;
              if (option == "samples") return samples.empty() ? config["samples"] : samples[s];
              if (option == "weight") return config["weights"];
              if (option == "orientation_cells") return config["orientation_cells"];
              return config["robots"][r];
            };
            try {
              ValidateReachMapOptions(robots_[r].chain, options);
            } catch (const InputError& error) {
              const ConfigNode node = key_of(error.key());
              throw InputError(config.source(), node.path(), error.value(), error.problem());
            }
            const ResourceEstimate cost = ReachMapCost(robots_[r].chain, options);
            CheckResources({cost.bytes, 0.0}, config.source(), cell.path(), ToText(options.cell),
                           "the reach map of " + robots_[r].label);
            operations += cost.operations;
            runs_.push_back({r, options});
          }
        }
      }
    }
    CheckResources({0.0, operations}, config.source(), "samples", ToText(sample_values.front()),
                   "every reach map of the experiment");
  }

  long long size() const override { return static_cast<long long>(runs_.size()); }

  std::vector<std::string> ParameterColumns() const override {
    return {"experiment", "robot", "cell", "samples", "weight", "orientation_cells", "sampler", "seed"};
  }
  std::vector<std::string> ResultColumns() const override {
    return {"time_s", "samples_per_s", "cells_hit", "S_max", "total_weight", "positions_file", "capability_file"};
  }

  std::vector<std::string> Describe(long long index) const override {
    const MapRun& run = runs_[static_cast<size_t>(index)];
    const ReachMapOptions& o = run.options;
    return {experiment_,
            robots_[run.robot].label,
            FormatNumber(o.cell),
            std::to_string(o.samples),
            SampleWeightName(o.weight),
            std::to_string(o.orientation_cells),
            o.sampler == Sampler::kSobol ? "sobol" : "pseudo",
            std::to_string(o.seed)};
  }

  // The resource model's operations of the map (reach/reach_map.h), for the progress ETA.
  RunWork WorkEstimate(long long index) const override {
    const MapRun& run = runs_[static_cast<size_t>(index)];
    return {ReachMapCost(robots_[run.robot].chain, run.options).operations + kOperationsPerRun, "reach-map"};
  }

  // A resume redoes a run whose map files are gone.
  std::vector<std::string> Artifacts(long long, long long run) const override {
    return {PositionsFileName(run), CapabilityFileName(run)};
  }

  RunResult Run(long long index, const ExperimentContext& context) override {
    const MapRun& run = runs_[static_cast<size_t>(index)];
    const Stopwatch clock;
    const ReachMap map = BuildReachMap(robots_[run.robot].chain, run.options);
    const double seconds = clock.Seconds();
    long long hit = 0;
    double s_max = 0.0, weight = 0.0;
    for (long long c = 0; c < map.grid.size(); ++c) {
      if (map.hits[c] == 0) continue;
      ++hit;
      s_max = std::max(s_max, map.SolutionCount(c));
      weight += map.Weight(map.weight_sum[c]);
    }
    const std::string positions = PositionsFileName(context.run), capability = CapabilityFileName(context.run);
    WriteReachMap(map, robots_[run.robot].chain.name(), context.out_dir, positions, capability);
    RunResult result;
    result.values = {FormatNumber(seconds),
                     FormatNumber(static_cast<double>(run.options.samples) / std::max(seconds, 1e-9)),
                     std::to_string(hit),
                     FormatNumber(s_max),
                     FormatNumber(weight / static_cast<double>(run.options.samples)),
                     positions,
                     capability};
    return result;
  }

 private:
  struct MapRun {
    size_t robot;
    ReachMapOptions options;
  };
  std::string experiment_;
  std::vector<RobotEntry> robots_;
  std::vector<MapRun> runs_;
};

}  // namespace

std::unique_ptr<RunPlan> MakeReachMapsPlan(const ConfigNode& config, const ExperimentContext& context) {
  return std::make_unique<ReachMapsPlan>(config, context);
}

}  // namespace wsd

// wsd plan --config FILE [--planner NAME [--params K=V,...]] [--out DIR]
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/core/config_node.h"
#include "wsd/harness/plan_choices.h"
#include "wsd/harness/run_engine.h"
#include "wsd/planning/planners.h"

namespace wsd {

int PlanCommand(const Args& args) {
  ArgParser parser("wsd plan --config FILE [--planner NAME [--params K=V,...]] [--out DIR]",
                   "Plans every objective of FILE (a `kind: plan` experiment: j1, j2, jm, jr) with every OMPL\n"
                   "planner of its `planners` list (rrt-star by default; --planner replaces the list; every name\n"
                   "in docs/planning.md), seed by seed — one run per objective, planner and seed, as\n"
                   "`wsd run FILE` does — and writes\n"
                   "rows.csv, meta.json, summary.json and the path/tree/costs/trajectory CSVs to DIR, by default\n"
                   "results/<experiment>/<UTC stamp>/. Example:\n"
                   "  wsd plan --config experiments/pass_ur10e/experiment.yaml --out /tmp/pass\n"
                   "  wsd plan --config experiments/pass_ur10e/experiment.yaml --planner bit-star \\\n"
                   "      --params samples_per_batch=200 --out /tmp/pass-bit");
  parser.Option("--config", "FILE", "plan experiment YAML")
      .Option("--planner", "NAME",
              "the one OMPL planner of every run, instead of FILE's planners (rrt-star, bit-star, ...)", "", true)
      .Option("--params", "K=V,...", "its OMPL parameters (with --planner)", "", true)
      .Option("--out", "DIR", "output folder", "", true);
  if (!parser.Parse(args)) return 0;
  RunOptions options;
  options.file = parser.String("--config");
  RequirePlanKind(ConfigNode::LoadFile(options.file));
  if (parser.FlagSet("--out")) options.out_dir = parser.String("--out");
  if (parser.FlagSet("--params") && !parser.FlagSet("--planner"))
    throw InputError("command line", "--params", parser.String("--params"), "needs --planner NAME");
  if (parser.FlagSet("--planner")) {
    std::vector<std::pair<std::string, std::string>> params;
    if (parser.FlagSet("--params")) {
      std::stringstream list(parser.String("--params"));
      for (std::string item; std::getline(list, item, ',');) {
        const size_t equals = item.find('=');
        if (equals == std::string::npos || equals == 0)
          throw InputError("command line", "--params", parser.String("--params"), "expected KEY=VALUE,...");
        params.emplace_back(item.substr(0, equals), item.substr(equals + 1));
      }
    }
    const PlannerChoice planner =
        CheckedPlanner(parser.String("--planner"), params, OptionOrigin{"command line", "--planner", "--params "});
    // The command line's planner replaces the config's `planners`.
    options.edit = [planner](const ConfigNode& config) {
      nlohmann::json json = config.ToJson();
      nlohmann::json entry = {{"name", planner.name}};
      for (const auto& [key, value] : planner.params) entry[key] = value;
      json["planners"] = nlohmann::json::array({entry});
      return ConfigNode::Parse(json.dump(), config.source());
    };
  }
  return RunExperimentFile(options);
}

}  // namespace wsd

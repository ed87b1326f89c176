// wsd plan --config FILE [--planner NAME [--params K=V,...]] [--out DIR]
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/core/config_node.h"
#include "wsd/harness/run_engine.h"
#include "wsd/planning/planners.h"

namespace wsd {

int PlanCommand(const Args& args) {
  ArgParser parser("wsd plan --config FILE [--planner NAME [--params K=V,...]] [--out DIR]",
                   "Plans with each planner entry's OMPL planner (rrt-star by default, --planner for all; every\n"
                   "name in docs/planning.md) and J1 or J2 cost in FILE (a `kind: plan` experiment), seed by\n"
                   "seed — one run per planner and seed, as `wsd run FILE` does — and writes\n"
                   "rows.csv, meta.json, summary.json and the path/tree/costs/trajectory CSVs to DIR, by default\n"
                   "results/<experiment>/<UTC stamp>/. Example:\n"
                   "  wsd plan --config experiments/pass_ur10e/experiment.yaml --out /tmp/pass\n"
                   "  wsd plan --config experiments/pass_ur10e/experiment.yaml --planner bit-star \\\n"
                   "      --params samples_per_batch=200 --out /tmp/pass-bit");
  parser.Option("--config", "FILE", "plan experiment YAML")
      .Option("--planner", "NAME", "the OMPL planner of every planner entry (rrt-star, bit-star, ...)", "", true)
      .Option("--params", "K=V,...", "its OMPL parameters (with --planner)", "", true)
      .Option("--out", "DIR", "output folder", "", true);
  if (!parser.Parse(args)) return 0;
  RunOptions options;
  options.file = parser.String("--config");
  const ConfigNode config = ConfigNode::LoadFile(options.file);
  if (!config.IsMap()) config.Fail("a plan file must be a map with `kind: plan`");
  if (config["kind"].AsString() != "plan")
    config["kind"].Fail("wsd plan runs `kind: plan` files (use wsd run for others)");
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
    // Every planner entry takes the command line's planner: the top-level `planner` and no entry's own.
    options.edit = [planner](const ConfigNode& config) {
      nlohmann::json json = config.ToJson();
      json["planner"] = {{"name", planner.name}, {"params", nlohmann::json::object()}};
      for (const auto& [key, value] : planner.params) json["planner"]["params"][key] = value;
      if (json.contains("planners") && json["planners"].is_array())
        for (nlohmann::json& entry : json["planners"])
          if (entry.is_object()) entry.erase("planner");
      return ConfigNode::Parse(json.dump(), config.source());
    };
  }
  return RunExperimentFile(options);
}

}  // namespace wsd

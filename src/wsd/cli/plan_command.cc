// wsd plan --config FILE [--out DIR]
#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/core/config_node.h"
#include "wsd/harness/run_engine.h"

namespace wsd {

int PlanCommand(const Args& args) {
  ArgParser parser("wsd plan --config FILE [--out DIR]",
                   "Plans with the OMPL planner (rrt-star by default; docs/planning.md) and the J1 or J2 cost of\n"
                   "each planner entry in FILE (a `kind: plan`\n"
                   "experiment), seed by seed — one run per planner and seed, as `wsd run FILE` does — and writes\n"
                   "rows.csv, meta.json, summary.json and the path/tree/costs/trajectory CSVs to DIR, by default\n"
                   "results/<experiment>/<UTC stamp>/. Example:\n"
                   "  wsd plan --config experiments/pass_ur10e/experiment.yaml --out /tmp/pass");
  parser.Option("--config", "FILE", "plan experiment YAML").Option("--out", "DIR", "output folder", "", true);
  if (!parser.Parse(args)) return 0;
  RunOptions options;
  options.file = parser.String("--config");
  const ConfigNode config = ConfigNode::LoadFile(options.file);
  if (!config.IsMap()) config.Fail("a plan file must be a map with `kind: plan`");
  if (config["kind"].AsString() != "plan") config["kind"].Fail("wsd plan runs `kind: plan` files (use wsd run for others)");
  if (parser.FlagSet("--out")) options.out_dir = parser.String("--out");
  return RunExperimentFile(options);
}

}  // namespace wsd

// wsd plan --config FILE [--out DIR]
#include <filesystem>

#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/core/build_info.h"
#include "wsd/core/config_node.h"
#include "wsd/harness/plan_experiment.h"

namespace wsd {

int PlanCommand(const Args& args) {
  ArgParser parser("wsd plan --config FILE [--out DIR]",
                   "Plans with RRT* under the J1 and J2 costs of each planner in FILE (a `kind: plan`\n"
                   "experiment), seed by seed, and writes summary.json, path/tree/costs/trajectory CSVs and\n"
                   "meta.json to DIR, by default results/<experiment>/<UTC stamp>/. Example:\n"
                   "  wsd plan --config experiments/pass_ur10e/experiment.yaml --out /tmp/pass");
  parser.Option("--config", "FILE", "plan experiment YAML").Option("--out", "DIR", "output folder", "", true);
  if (!parser.Parse(args)) return 0;
  const std::string path = parser.String("--config");
  const ConfigNode config = ConfigNode::LoadFile(path);
  if (!config.IsMap()) config.Fail("a plan file must be a map with `kind: plan`");
  if (config.Get("kind", "plan") != "plan") config["kind"].Fail("wsd plan runs `kind: plan` files (use wsd run for others)");
  std::string name = config.Get("name", "");
  if (name.empty()) name = std::filesystem::path(path).parent_path().filename().string();
  if (name.empty() || name == "." || name == "..") name = std::filesystem::path(path).stem().string();
  const std::string out_dir = parser.FlagSet("--out") ? parser.String("--out") : "results/" + name + "/" + UtcStamp();
  return RunPlanKind(config, ExperimentContext{name, path, out_dir});
}

}  // namespace wsd

#include "wsd/harness/experiment.h"

#include <filesystem>

#include "wsd/core/build_info.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/harness/density_experiment.h"
#include "wsd/harness/dexterity_experiment.h"
#include "wsd/harness/moments_experiment.h"
#include "wsd/harness/plan_experiment.h"
#include "wsd/harness/records.h"

namespace wsd {

const std::vector<ExperimentKind>& ExperimentKinds() {
  static const std::vector<ExperimentKind> kinds = {
      {"moments", RunMomentsExperiment},
      {"density", RunDensityExperiment},
      {"plan", RunPlanKind},
      {"dexterity-maps", RunDexterityMapsKind},
      {"dexterity-paths", RunDexterityPathsKind},
  };
  return kinds;
}

int RunExperimentFile(const std::string& path, const std::string& out_dir_override, bool validate_only) {
  const ConfigNode config = ConfigNode::LoadFile(path);
  if (!config.IsMap()) config.Fail("an experiment file must be a map with a `kind`");
  const ConfigNode kind = config["kind"];
  const std::string kind_name = kind.AsString();
  std::string valid;
  for (const ExperimentKind& entry : ExperimentKinds()) {
    if (kind_name == entry.kind) {
      std::string name = config.Get("name", "");
      if (name.empty()) name = std::filesystem::path(path).parent_path().filename().string();
      if (name.empty() || name == "." || name == "..") name = std::filesystem::path(path).stem().string();
      ExperimentContext context{name, path, out_dir_override.empty() ? "results/" + name + "/" + UtcStamp() : out_dir_override,
                                validate_only};
      return entry.run(config, context);
    }
    valid += (valid.empty() ? "" : ", ") + std::string(entry.kind);
  }
  kind.Fail("unknown experiment kind (valid: " + valid + ")");
}

bool PrepareOutput(const ExperimentContext& context, const ConfigNode& config, const std::string& extra_json) {
  if (context.validate_only) return false;
  MakeDirectories(context.out_dir, "--out");
  WriteMetaJson(context.out_dir, config, extra_json);
  return true;
}

}  // namespace wsd

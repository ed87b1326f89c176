#include "wsd/harness/experiment.h"

#include <algorithm>
#include <filesystem>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/resource_limits.h"
#include "wsd/harness/density_experiment.h"
#include "wsd/harness/dexterity_maps.h"
#include "wsd/harness/dexterity_paths.h"
#include "wsd/harness/moments_experiment.h"
#include "wsd/harness/plan_experiment.h"
#include "wsd/harness/reach_accuracy.h"
#include "wsd/harness/reach_maps.h"

namespace wsd {

std::vector<std::string> RunStatusNames() { return {"ok", "failed", "unsupported", "unreached"}; }

bool IsRunStatus(const std::string& text) {
  const std::vector<std::string> names = RunStatusNames();
  return std::find(names.begin(), names.end(), text) != names.end();
}
RunWork RunPlan::WorkEstimate(long long) const { return {kOperationsPerRun, ""}; }

const std::vector<ExperimentKind>& ExperimentKinds() {
  static const std::vector<ExperimentKind> kinds = {
      {"moments", MakeMomentsPlan, nullptr},
      {"density", MakeDensityPlan, nullptr},
      {"plan", MakePlanKindPlan, nullptr},
      {"dexterity-maps", MakeDexterityMapsPlan, FinishDexterityMaps},
      {"dexterity-paths", MakeDexterityPathsPlan, FinishDexterityPaths},
      {"reach-maps", MakeReachMapsPlan, nullptr},
      {"reach-accuracy", MakeReachAccuracyPlan, nullptr},
  };
  return kinds;
}

const ExperimentKind& FindExperimentKind(const ConfigNode& config) {
  if (!config.IsMap()) config.Fail("an experiment file must be a map with a `kind`");
  const ConfigNode kind = config["kind"];
  const std::string kind_name = kind.AsString();
  std::string valid;
  for (const ExperimentKind& entry : ExperimentKinds()) {
    if (kind_name == entry.kind) return entry;
    valid += (valid.empty() ? "" : ", ") + std::string(entry.kind);
  }
  kind.Fail("unknown experiment kind (valid: " + valid + ")");
}

const ExperimentKind* FindExperimentKind(const std::string& kind) {
  for (const ExperimentKind& entry : ExperimentKinds())
    if (kind == entry.kind) return &entry;
  return nullptr;
}

std::string ExperimentName(const ConfigNode& config, const std::string& path) {
  std::string name = config.Get("name", "");
  if (name.empty()) name = std::filesystem::path(path).parent_path().filename().string();
  if (name.empty() || name == "." || name == "..") name = std::filesystem::path(path).stem().string();
  return name;
}

long long RunCountProduct(long long a, long long b) {
  if (a <= 0 || b <= 0) return 0;
  if (a > kRunCountCap / b) return kRunCountCap;
  return a * b;
}

}  // namespace wsd

// `wsd run FILE`: an experiment or sweep from YAML. The file's `kind` picks the runner; every
// runner validates the whole config before its first run, writes its outputs under `out_dir`,
// records a failed run as a status and goes on, and returns the process exit code (0 all runs
// succeeded, 1 some run failed).
#pragma once

#include <string>
#include <vector>

namespace wsd {

class ConfigNode;

struct ExperimentContext {
  std::string name;         // the config's `name`, else its folder's name
  std::string config_path;  // the YAML file
  std::string out_dir;      // results/<experiment>/<UTC stamp>/ unless --out was given
  bool validate_only = false;  // validate the whole config, then stop: no folder, no run
};

using ExperimentRunner = int (*)(const ConfigNode& config, const ExperimentContext& context);

struct ExperimentKind {
  const char* kind;
  ExperimentRunner run;
};

// The table `wsd run` dispatches on; a new kind adds one line to it (experiment.cc).
const std::vector<ExperimentKind>& ExperimentKinds();

// Reads the file, picks the runner by `kind` and runs it with the output folder (default
// results/<name>/<UTC stamp>, name = the config's `name` or its folder's name). With
// `validate_only` the runner stops after validating the whole config (returns 0, writes nothing).
int RunExperimentFile(const std::string& path, const std::string& out_dir_override, bool validate_only = false);

// For runners, once the whole config is validated (so bad input leaves no folder behind): makes
// the output folder and writes meta.json with `extra_json` (e.g. the seeds). Returns false, and
// writes nothing, when the context is validate_only: the runner then returns 0 without running.
[[nodiscard]] bool PrepareOutput(const ExperimentContext& context, const ConfigNode& config,
                                 const std::string& extra_json = "{}");

}  // namespace wsd

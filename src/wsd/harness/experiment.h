// Experiment kinds (docs/formats.md, "Runs and sweeps"): how `wsd run FILE` turns a config into runs.
//
// A kind implements RunPlan for ONE config (a sweep point; the engine of run_engine.h substitutes
// the `sweep:` values and removes the `sweep` key before the kind sees it):
//
//   - MakePlan(config, context) parses and validates the whole config and throws InputError on bad
//     input. It must be cheap — no fits, no sampling: the engine plans every sweep point before the
//     first run (so bad input leaves no folder behind), and again, lazily, when it reaches a point.
//     Put expensive shared work (a reference sample, a fitted density) in a cache of the plan,
//     filled by the first Run that needs it.
//   - size() runs, numbered 0 … size() − 1 in a fixed order (the run list of this config).
//   - ParameterColumns() / Describe(i): the run's resolved parameters, as CSV values. They make the
//     run's key (canonical JSON of the non-empty parameters plus the sweep values), so two runs of
//     one config must differ in some parameter. Describe does no work.
//   - WorkEstimate(i): what run i is estimated to cost (the resource model's operations,
//     core/resource_limits.h, and its family, e.g. the back end), cheap, no work; the progress ETA
//     weighs the runs by it (progress.h). The default counts every run alike (kOperationsPerRun,
//     one family).
//   - ResultColumns() / Run(i, context): does run i and returns its result values (fewer than the
//     columns leave the rest empty) and status. Throwing UnsupportedError records the run as
//     `unsupported`, any other exception as `failed` with its message; the sweep goes on. Per-run
//     artifacts go into context.out_dir, named after the run's parameters (use SafeFileName) or
//     its index context.run (unique over the sweep and its shards).
//
// A new kind is one RunPlan subclass and one line in ExperimentKinds() (experiment.cc); the engine
// provides everything else — rows.csv (run, run_key, sweep.<path> columns, the kind's columns,
// status, error), meta.json, --list, --shard, --resume, --retry-failed, --max-runs, merge and
// progress.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "wsd/harness/progress.h"

namespace wsd {

class ConfigNode;

struct ExperimentContext {
  std::string name;            // the config's `name`, else its folder's name
  std::string config_path;     // the YAML file
  std::string out_dir;         // the results folder (empty while only planning or listing)
  long long run = -1;          // in Run: the run's index in the whole run list (rows.csv `run`)
  long long sweep_points = 1;  // the points of the config's sweep (1: no sweep)
  long long sweep_point = 0;   // the point this plan is (file names of kinds that write per-run files)
};

struct RunResult {
  std::vector<std::string> values;  // in ResultColumns() order; missing trailing values stay empty
  std::string status = "ok";        // a RunStatusNames() entry
  std::string error;
};

// The statuses a rows.csv record may hold: "ok", "failed", "unsupported", "unreached" (a planner
// that did not reach its goal). A reader takes nothing else (not "OKAY", not "Failed").
std::vector<std::string> RunStatusNames();
bool IsRunStatus(const std::string& text);

class RunPlan {
 public:
  virtual ~RunPlan() = default;
  virtual long long size() const = 0;
  virtual std::vector<std::string> ParameterColumns() const = 0;
  virtual std::vector<std::string> ResultColumns() const = 0;
  virtual std::vector<std::string> Describe(long long index) const = 0;
  virtual RunWork WorkEstimate(long long index) const;
  virtual RunResult Run(long long index, const ExperimentContext& context) = 0;
  // The files (names inside the results folder) that run `index` writes and a later step reads —
  // `run` is its index in the whole run list (context.run). A resume redoes a recorded run one of
  // whose artifacts is missing. None by default.
  virtual std::vector<std::string> Artifacts(long long /*index*/, long long /*run*/) const { return {}; }
};

using PlanFactory = std::unique_ptr<RunPlan> (*)(const ConfigNode& config, const ExperimentContext& context);

// A kind whose outputs span its runs (the maps of dexterity-maps, the tables of dexterity-paths)
// writes them once the folder holds every run of the list, none failed: at the end of `wsd run`
// without --shard, of the --resume that completes the folder, and of `wsd merge`. Such a kind takes
// no `sweep:` (one experiment per folder).
using FolderFinisher = void (*)(const std::string& out_dir);

struct ExperimentKind {
  const char* kind;
  PlanFactory make_plan;
  FolderFinisher finish;  // kinds with outputs over all runs, else nullptr
};

// The table `wsd run` dispatches on.
const std::vector<ExperimentKind>& ExperimentKinds();
// The entry for `config`'s `kind` key; an InputError listing the valid kinds otherwise.
const ExperimentKind& FindExperimentKind(const ConfigNode& config);
// The entry named `kind`, nullptr when there is none.
const ExperimentKind* FindExperimentKind(const std::string& kind);
// The experiment's name: the config's `name`, else the config file's folder name, else its stem.
std::string ExperimentName(const ConfigNode& config, const std::string& path);

// Saturating product for run counts: a × b, or kRunCountCap when that is larger.
constexpr long long kRunCountCap = 1LL << 62;
long long RunCountProduct(long long a, long long b);

}  // namespace wsd

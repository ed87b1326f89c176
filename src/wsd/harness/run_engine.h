// `wsd run FILE`: the sweep engine (docs/formats.md, "Runs and sweeps" and "Results folder").
//
// 1. The whole run list is planned and validated (run_list.h) before anything is written, so bad
//    input leaves no folder behind; a list longer than max_runs (this shard's runs) is refused.
// 2. The results folder: --resume DIR reuses DIR; --out DIR must be new or empty (a folder holding
//    wsd's results marker, core/files.h kOwnedMarker, is replaced only with --force; other non-empty
//    folders, files and special files are refused); by default results/<name>/<UTC stamp>[-2, -3, …],
//    created with an exclusive mkdir so two runs started in the same second never share one. Every
//    new folder gets the marker.
// 3. meta.json (build, machine, resolved config, config_hash = FNV-1a 64 of the canonical JSON of
//    the config, runs_total, shard, "complete": false) is written first and rewritten with
//    "complete": true and the counts when every run of the shard has a row; a folder whose
//    meta.json says false is incomplete (killed, or an I/O fault: exit 1 naming the file).
// 4. Runs i with i % shard_count == shard_index, in index order, each appended to rows.csv as one
//    whole record (files.h AppendFile), progress on stderr.
// Resume: DIR's meta.json must hold the same config_hash and shard, else exit 2 with one line; a
// torn last line of rows.csv is dropped; a row whose status is not a run status is exit 2; runs
// with a row are skipped (failed ones re-run with retry_failed, and runs whose artifacts are
// missing re-run, their old rows removed); rows stay in run order.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "wsd/core/config_node.h"

namespace wsd {

class ConfigNode;

struct RunOptions {
  static constexpr long long kDefaultMaxRuns = 100000;

  std::string file;
  // The config itself when it is not read from `file` (the Python module's dicts and YAML text);
  // `file` then only names it in messages and meta.json, and robot files resolve beside it.
  std::optional<ConfigNode> config;
  std::string out_dir;     // --out; empty for the default folder
  std::string resume_dir;  // --resume
  bool retry_failed = false;
  bool force = false;
  bool list = false;    // print the run list (index, key) and its count, run nothing
  int shard_index = 0;  // --shard K/N
  int shard_count = 1;
  long long max_runs = kDefaultMaxRuns;
  bool report_folder = true;  // end with "wrote OUT/rows.csv (…)"; false for a folder the caller removes
  // Applied to the config right after it is read (command-line overrides such as `wsd plan
  // --planner`); meta.json records the edited config.
  std::function<ConfigNode(const ConfigNode&)> edit;
};

// Parses "K/N" (0 <= K < N) into options; an InputError naming --shard otherwise.
void ParseShard(const std::string& text, RunOptions* options);

// Returns the exit code: 0 every run ok (or unsupported), 1 some run failed.
int RunExperimentFile(const RunOptions& options);

// Plans and validates the whole run list of `path` (every sweep point) and writes nothing; an
// InputError on bad input. Returns the number of runs.
long long ValidateExperimentFile(const std::string& path);
// The same for a config already parsed, as if read from `path` (robot files resolve beside it).
long long ValidateExperiment(const ConfigNode& config, const std::string& path);

// FNV-1a 64-bit hash of `text`, as 16 hex digits.
std::string HashText(const std::string& text);

}  // namespace wsd

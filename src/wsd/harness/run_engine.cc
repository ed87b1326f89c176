#include "wsd/harness/run_engine.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <unordered_set>
#include <utility>
#include <vector>

#include "wsd/core/build_info.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/interrupt.h"
#include "wsd/core/resource_limits.h"
#include "wsd/harness/progress.h"
#include "wsd/harness/records.h"
#include "wsd/harness/results_folder.h"
#include "wsd/harness/run_list.h"

namespace wsd {
namespace {

namespace fs = std::filesystem;

long long ShardSize(long long total, int index, int count) {
  return total <= index ? 0 : (total - index + count - 1) / count;
}

// A new folder results/<name>/<stamp>, or <stamp>-2, -3, … when that exists (exclusive mkdir).
std::string MakeUniqueFolder(const std::string& base) {
  MakeDirectories(fs::path(base).parent_path().string());
  for (int attempt = 1;; ++attempt) {
    const std::string path = attempt == 1 ? base : base + "-" + std::to_string(attempt);
    if (::mkdir(path.c_str(), 0755) == 0) return path;
    if (errno != EEXIST) throw InputError(path, "", "", std::string("cannot create folder: ") + std::strerror(errno));
  }
}

// State of a results folder being resumed: the runs it holds, the largest of their indices (a
// run redone below it is sorted back into place) and whether rows were dropped (failed runs
// retried, runs whose artifacts are missing).
struct Recorded {
  std::unordered_set<long long> done;
  long long failed = 0, unsupported = 0, last = -1;
  bool rewrite = false;
};

Recorded ReadForResume(const std::string& dir, const std::string& hash, const RunOptions& options, RunList* list,
                       const std::vector<std::string>& header) {
  // Everything is read and checked before anything in the folder is modified.
  CheckResultsFolderEntries(dir, "--resume");
  const ResultsMeta meta = ReadMetaJson(dir, "--resume");
  const std::string meta_path = dir + "/meta.json";
  if (meta.config_hash != hash)
    throw InputError(meta_path, "config_hash", meta.config_hash,
                     "the results were made by a different config (this config's hash is " + hash +
                         "); resume with the same config, or start a new folder");
  const std::string shard = std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count);
  if (ShardText(meta) != shard)
    throw InputError(meta_path, "shard", ShardText(meta), "the folder holds another shard than --shard " + shard);
  const std::string rows_path = dir + "/rows.csv";
  if (FileKind(rows_path).empty()) {  // killed between meta.json and the header
    WriteFileAtomically(rows_path, CsvLine(header));
    return {};
  }
  std::string text = ReadFile(rows_path, "--resume");
  const size_t end = text.rfind('\n');
  const size_t kept = end == std::string::npos ? 0 : end + 1;
  const bool torn = kept != text.size();  // a torn last record: dropped once the rest is checked
  text.resize(kept);
  const std::string header_line = CsvLine(header);
  if (text.empty()) {
    WriteFileAtomically(rows_path, header_line);
    return {};
  }
  if (text.compare(0, header_line.size(), header_line) != 0)
    throw InputError(rows_path, "header", "", "the columns differ from this config's; start a new folder");
  Recorded recorded;
  std::string rewritten = header_line;
  const long long total = list->size();
  size_t start = header_line.size();
  for (long long line_number = 2; start < text.size(); ++line_number) {
    const size_t stop = text.find('\n', start);
    const std::string line = text.substr(start, stop - start);
    start = stop + 1;
    const std::vector<std::string> fields = ParseCsvLine(line);
    const std::string where = "line " + std::to_string(line_number);
    char* parse_end = nullptr;
    const long long index = fields.size() == header.size() ? std::strtoll(fields[0].c_str(), &parse_end, 10) : -1;
    if (fields.size() != header.size() || parse_end == fields[0].c_str() || *parse_end != '\0' || index < 0 ||
        index >= total || index % options.shard_count != options.shard_index)
      throw InputError(rows_path, where, "", "a damaged row (wrong field count or run index); start a new folder");
    if (list->Key(index) != fields[1])
      throw InputError(rows_path, where, fields[1],
                       "the run key differs from this config's run " + std::to_string(index));
    if (!recorded.done.insert(index).second)
      throw InputError(rows_path, where, fields[0], "run recorded twice; start a new folder");
    const std::string& status = fields[fields.size() - 2];
    if (!IsRunStatus(status)) {
      std::string names;
      for (const std::string& name : RunStatusNames()) names += (names.empty() ? "" : ", ") + name;
      throw InputError(rows_path, where + ": status", status, "not a run status (" + names + "); a damaged row");
    }
    if (status == "failed" && options.retry_failed) {
      recorded.done.erase(index);
      recorded.rewrite = true;
      continue;
    }
    const std::vector<std::string> artifacts = list->Artifacts(index);
    const auto lost = std::find_if(artifacts.begin(), artifacts.end(),
                                   [&](const std::string& file) { return FileKind(dir + "/" + file).empty(); });
    if (lost != artifacts.end()) {
      std::fprintf(stderr, "run %lld: its file %s is missing; the run is redone\n", index,
                   ShownPath(dir + "/" + *lost).c_str());
      recorded.done.erase(index);
      recorded.rewrite = true;
      continue;
    }
    recorded.last = std::max(recorded.last, index);
    recorded.failed += status == "failed";
    recorded.unsupported += status == "unsupported";
    rewritten += line + "\n";
  }
  if (recorded.rewrite)
    WriteFileAtomically(rows_path, rewritten);
  else if (torn)
    TruncateRegularFile(rows_path, kept);
  return recorded;
}

// Rewrites rows.csv with its records sorted by run index (after re-running failed runs).
void SortRows(const std::string& rows_path) {
  const std::string text = ReadFile(rows_path);
  const size_t header_end = text.find('\n') + 1;
  std::vector<std::pair<long long, std::string>> records;
  for (size_t start = header_end; start < text.size();) {
    const size_t stop = text.find('\n', start);
    const std::string line = text.substr(start, stop - start + 1);
    records.emplace_back(std::strtoll(line.c_str(), nullptr, 10), line);
    start = stop + 1;
  }
  std::stable_sort(records.begin(), records.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string sorted = text.substr(0, header_end);
  for (const auto& record : records) sorted += record.second;
  WriteFileAtomically(rows_path, sorted);
}

// A kind whose outputs span its runs writes them into one folder: one experiment, no sweep points.
void RefuseSweepOfFinishingKind(const ConfigNode& config, const ExperimentKind& kind) {
  if (kind.finish && config.Has("sweep"))
    config["sweep"].Fail(std::string("sweep axes are not available for kind ") + kind.kind +
                         " (its files span every run: one experiment per folder)");
}

// Applies the config's `limits:` (core/resource_limits.h, every kind) and returns the config
// without it: limits govern the command, not its results, so they are no part of the config hash
// and a resume may raise them.
ConfigNode TakeLimits(const ConfigNode& config) {
  if (!config.IsMap() || !config.Has("limits")) return config;
  ApplyConfigLimits(config["limits"]);
  nlohmann::json json = config.ToJson();
  json.erase("limits");
  return ConfigNode::Parse(json.dump(), config.source());
}

}  // namespace

void ParseShard(const std::string& text, RunOptions* options) {
  const size_t slash = text.find('/');
  constexpr long long kMaxShards = 1000000000;  // as a meta.json's shard (docs/limits.md)
  auto number = [&](const std::string& part) {
    if (part.empty() || part.size() > 10 || part.find_first_not_of("0123456789") != std::string::npos) return -1LL;
    return std::stoll(part);
  };
  const long long index = slash == std::string::npos ? -1 : number(text.substr(0, slash));
  const long long count = slash == std::string::npos ? -1 : number(text.substr(slash + 1));
  if (index < 0 || count < 1 || index >= count || count > kMaxShards)
    throw InputError("command line", "--shard", text,
                     "expected K/N with 0 <= K < N <= 1000000000 (shard K of N: runs i with i mod N = K)");
  options->shard_index = static_cast<int>(index);
  options->shard_count = static_cast<int>(count);
}

std::string HashText(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

long long ValidateExperimentFile(const std::string& path) {
  return ValidateExperiment(ConfigNode::LoadFile(path), path);
}

long long ValidateExperiment(const ConfigNode& original, const std::string& path) {
  const LimitsScope scope;
  const ConfigNode config = TakeLimits(original);
  const ExperimentKind& kind = FindExperimentKind(config);
  RefuseSweepOfFinishingKind(config, kind);
  RunList list(config, kind, ExperimentContext{ExperimentName(config, path), path, ""});
  if (list.sweep().points() > RunOptions::kDefaultMaxRuns)
    throw InputError(path, "sweep", std::to_string(list.sweep().points()) + " points",
                     "more runs than the limit of " + std::to_string(RunOptions::kDefaultMaxRuns));
  list.PlanAll();
  if (list.size() <= RunOptions::kDefaultMaxRuns) list.RequireDistinctKeys();
  return list.size();
}

int RunExperimentFile(const RunOptions& options) {
  if (!options.out_dir.empty()) RefuseOutputOverInputs(options.out_dir, {options.file}, "--out");
  const LimitsScope scope;
  const ConfigNode read = options.config ? *options.config : ConfigNode::LoadFile(options.file);
  const ConfigNode config = TakeLimits(options.edit ? options.edit(read) : read);
  const ExperimentKind& kind = FindExperimentKind(config);
  const std::string name = ExperimentName(config, options.file);
  RefuseSweepOfFinishingKind(config, kind);
  RunList list(config, kind, ExperimentContext{name, options.file, ""});
  const bool resuming = !options.resume_dir.empty();
  if (resuming && !options.out_dir.empty())
    throw InputError("command line", "--out", options.out_dir, "give --out or --resume DIR, not both");
  if (options.retry_failed && !resuming) throw InputError("command line", "--retry-failed", "", "needs --resume DIR");
  if (options.force && resuming)
    throw InputError("command line", "--force", "", "cannot be combined with --resume (it keeps the recorded runs)");
  if (list.sweep().points() > RunCountProduct(options.max_runs, options.shard_count))
    throw InputError(options.file, "sweep", std::to_string(list.sweep().points()) + " points",
                     "more runs than the limit of " + std::to_string(options.max_runs) + " (raise it with --max-runs)");
  list.PlanAll();
  const long long total = list.size();
  const long long in_shard = ShardSize(total, options.shard_index, options.shard_count);
  if (in_shard > options.max_runs)
    throw InputError(options.file, "runs", std::to_string(in_shard),
                     "more runs than the limit of " + std::to_string(options.max_runs) + " (raise it with --max-runs)");
  list.RequireDistinctKeys();
  const std::string hash = HashText(config.ToJson().dump());
  // --list is bounded like a run: the same limits, checked before a line is printed.
  if (options.list) {
    const long long total = list.List(options.shard_index, options.shard_count, stdout);
    std::printf("# config_hash %s\n", hash.c_str());
    if (options.shard_count == 1)
      std::printf("# %lld runs\n", total);
    else
      std::printf("# %lld of %lld runs (shard %d/%d)\n", ShardSize(total, options.shard_index, options.shard_count),
                  total, options.shard_index, options.shard_count);
    CheckStdout();
    return 0;
  }
  const std::vector<std::string> header = list.Header();

  Recorded recorded;
  std::string out_dir;
  std::optional<FolderLock> lock;  // held until the command ends (files.h FolderLock)
  if (resuming) {
    out_dir = options.resume_dir;
    lock.emplace(out_dir, "--resume");
    recorded = ReadForResume(out_dir, hash, options, &list, header);
  } else if (!options.out_dir.empty()) {
    out_dir = options.out_dir;
    lock = PrepareResultsFolder(out_dir, "--out", options.force);
  } else {
    out_dir = MakeUniqueFolder("results/" + SafeFileName(name, options.file, "name") + "/" + UtcStamp());
    lock.emplace(out_dir, "--out");
    MarkFolderOwned(out_dir, kResultsMarkerKind);
  }
  list.set_out_dir(out_dir);
  nlohmann::json meta = MetaJson(config);
  meta["experiment"] = name;
  meta["kind"] = kind.kind;
  meta["config_hash"] = hash;
  meta["runs_total"] = total;
  meta["shard"] = {{"index", options.shard_index}, {"count", options.shard_count}};
  meta["runs_in_shard"] = in_shard;
  meta["complete"] = false;
  const std::string rows_path = out_dir + "/rows.csv";
  long long done = 0, failed = 0, unsupported = 0;
  try {
    WriteFileAtomically(out_dir + "/meta.json", meta.dump(2) + "\n");
    AppendFile rows(rows_path, !resuming);
    if (!resuming) rows.Append(CsvLine(header));
    std::vector<RunWork> work;  // of the runs to do, in order: the ETA's weights
    for (long long index = options.shard_index; index < total; index += options.shard_count)
      if (!recorded.done.count(index)) work.push_back(list.WorkEstimate(index));
    Progress progress(std::move(work), name);
    bool out_of_order = false;  // a run redone below a recorded one
    for (long long index = options.shard_index; index < total; index += options.shard_count) {
      if (recorded.done.count(index)) continue;
      out_of_order = out_of_order || index < recorded.last;
      CheckInterrupt();  // between runs: the Python host's Ctrl-C
      std::string status;
      const std::string record = list.RunRecord(index, list.context(), &status);
      rows.Append(record);
      ++done;
      if (status == "failed") {
        ++failed;
        const std::vector<std::string> fields = ParseCsvLine(record.substr(0, record.size() - 1));
        progress.Note("run " + std::to_string(index) + " failed: " + fields.back());
      }
      unsupported += status == "unsupported";
      progress.Update(done, failed);
    }
    rows.Close();
    progress.Finish(done, failed);
    if (out_of_order) SortRows(rows_path);
    failed += recorded.failed;
    unsupported += recorded.unsupported;
    meta["complete"] = true;
    meta["runs_failed"] = failed;
    meta["runs_unsupported"] = unsupported;
    WriteFileAtomically(out_dir + "/meta.json", meta.dump(2) + "\n");
    if (kind.finish && options.shard_count == 1) {
      if (failed == 0)
        kind.finish(out_dir);
      else
        std::fprintf(stderr, "%lld runs failed: the experiment's files need every run (--resume %s --retry-failed)\n",
                     failed, out_dir.c_str());
    }
  } catch (const IoError& error) {
    throw IoError(out_dir, std::string(error.what()) + " (the results folder is incomplete)");
  }
  const std::string resumed = resuming ? ", " + std::to_string(done) + " run now" : "";
  if (options.report_folder)
    std::fprintf(stderr, "wrote %s (%lld runs%s, %lld failed, %lld unsupported)\n", ShownPath(rows_path).c_str(),
                 in_shard, resumed.c_str(), failed, unsupported);
  return failed ? 1 : 0;
}

}  // namespace wsd

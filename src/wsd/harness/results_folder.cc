#include "wsd/harness/results_folder.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/harness/experiment.h"
#include "wsd/harness/records.h"

namespace wsd {
namespace {

namespace fs = std::filesystem;

// "3, 7, 12" — at most `shown` of them, then "… (N in all)".
std::string IndexList(const std::vector<long long>& indices, size_t shown = 20) {
  std::string text;
  for (size_t i = 0; i < indices.size() && i < shown; ++i) text += (i ? ", " : "") + std::to_string(indices[i]);
  if (indices.size() > shown) text += ", ... (" + std::to_string(indices.size()) + " in all)";
  return text;
}

struct ShardRows {
  std::string header;
  std::vector<std::pair<long long, std::string>> records;  // run index, whole line with '\n'
};

ShardRows ReadRows(const std::string& dir) {
  const std::string path = dir + "/rows.csv";
  const std::string text = ReadFile(path, "DIR");
  ShardRows rows;
  const size_t header_end = text.find('\n');
  if (header_end == std::string::npos) throw InputError(path, "", "", "has no header line");
  rows.header = text.substr(0, header_end + 1);
  for (size_t start = header_end + 1; start < text.size();) {
    const size_t stop = text.find('\n', start);
    if (stop == std::string::npos) break;  // a torn last line (a shard killed mid-write): not a row
    const std::string line = text.substr(start, stop - start + 1);
    char* end = nullptr;
    const long long index = std::strtoll(line.c_str(), &end, 10);
    if (end == line.c_str() || *end != ',') throw InputError(path, "", line.substr(0, 40), "a row without a run index");
    rows.records.emplace_back(index, line);
    start = stop + 1;
  }
  return rows;
}

}  // namespace

void PrepareResultsFolder(const std::string& dir, const std::string& key, bool force) {
  MakeDirectories(dir, key);  // refuses files and special files
  if (!FolderHasEntries(dir)) return;
  if (!force)
    throw InputError(dir, key, "",
                     "the folder is not empty; continue it with --resume DIR, replace it with --force, "
                     "or choose a new folder");
  if (!PathExists((fs::path(dir) / "meta.json").string()))
    throw InputError(dir, key, "",
                     "the folder is not empty and holds no meta.json (not a wsd results folder); "
                     "refusing to empty it, even with --force");
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    fs::remove_all(entry.path(), error);
    if (error) throw InputError(entry.path().string(), key, "", "cannot remove: " + error.message());
  }
}

nlohmann::json ReadMetaJson(const std::string& dir, const std::string& key) {
  const std::string path = dir + "/meta.json";
  if (!PathExists(path)) throw InputError(dir, key, "", "not a results folder (no meta.json)");
  try {
    return nlohmann::json::parse(ReadFile(path, key));
  } catch (const nlohmann::json::exception&) {
    throw InputError(path, key, "", "is not valid JSON");
  }
}

std::string ShardText(const nlohmann::json& meta) {
  if (!meta.contains("shard") || !meta["shard"].is_object()) return "0/1";
  return std::to_string(meta["shard"].value("index", 0)) + "/" + std::to_string(meta["shard"].value("count", 1));
}

int MergeResults(const std::string& out_dir, const std::vector<std::string>& shard_dirs, bool force) {
  if (shard_dirs.empty()) throw InputError("command line", "DIR", "", "give at least one shard folder");
  std::vector<nlohmann::json> metas;
  for (const std::string& dir : shard_dirs) metas.push_back(ReadMetaJson(dir, "DIR"));
  const nlohmann::json& first = metas.front();
  for (size_t i = 1; i < metas.size(); ++i) {
    const std::string path = shard_dirs[i] + "/meta.json";
    if (metas[i].value("config_hash", "") != first.value("config_hash", ""))
      throw InputError(path, "config_hash", metas[i].value("config_hash", ""),
                       "differs from " + shard_dirs[0] + " (" + first.value("config_hash", "") +
                           "): the shards come from different configs");
    if (metas[i].value("build", nlohmann::json()) != first.value("build", nlohmann::json()))
      throw InputError(path, "build", metas[i].value("build", nlohmann::json()).dump(),
                       "differs from " + shard_dirs[0] + ": the shards were run by different builds");
  }
  std::vector<ShardRows> shards;
  for (const std::string& dir : shard_dirs) shards.push_back(ReadRows(dir));
  for (size_t i = 1; i < shards.size(); ++i)
    if (shards[i].header != shards[0].header)
      throw InputError(shard_dirs[i] + "/rows.csv", "header", "", "differs from " + shard_dirs[0] + "/rows.csv");

  const long long total = first.value("runs_total", -1LL);
  if (total < 0 || total > (1LL << 32))
    throw InputError(shard_dirs[0] + "/meta.json", "runs_total", std::to_string(total), "missing or out of range");
  std::vector<const std::string*> by_index(static_cast<size_t>(total), nullptr);
  std::vector<long long> duplicated, out_of_range;
  for (const ShardRows& shard : shards) {
    for (const auto& [index, line] : shard.records) {
      if (index < 0 || index >= total) {
        out_of_range.push_back(index);
      } else if (by_index[static_cast<size_t>(index)]) {
        duplicated.push_back(index);
      } else {
        by_index[static_cast<size_t>(index)] = &line;
      }
    }
  }
  std::vector<long long> missing;
  for (long long index = 0; index < total; ++index)
    if (!by_index[static_cast<size_t>(index)]) missing.push_back(index);
  if (!missing.empty() || !duplicated.empty() || !out_of_range.empty()) {
    std::sort(duplicated.begin(), duplicated.end());
    duplicated.erase(std::unique(duplicated.begin(), duplicated.end()), duplicated.end());
    std::string problem = "cannot merge " + std::to_string(total) + " runs:";
    if (!missing.empty()) problem += " missing runs " + IndexList(missing) + ";";
    if (!duplicated.empty()) problem += " runs recorded twice " + IndexList(duplicated) + ";";
    if (!out_of_range.empty()) problem += " run indices out of range " + IndexList(out_of_range) + ";";
    problem.pop_back();
    throw std::runtime_error(problem);
  }

  // Artifacts: every other file of every shard, once.
  std::map<std::string, std::string> artifacts;
  for (const std::string& dir : shard_dirs) {
    for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
      const std::string file = entry.path().filename().string();
      const bool leftover = file.find(".tmp.") != std::string::npos;  // of an atomic write killed midway
      if (file == "rows.csv" || file == "meta.json" || leftover || !entry.is_regular_file()) continue;
      const std::string content = ReadFile(entry.path().string(), "DIR");
      const auto [found, inserted] = artifacts.emplace(file, content);
      if (!inserted && found->second != content)
        throw InputError(entry.path().string(), "DIR", "", "another shard holds a different file of this name");
    }
  }

  PrepareResultsFolder(out_dir, "OUT", force);
  std::string rows = shards[0].header;
  long long failed = 0;
  for (const std::string* line : by_index) {
    rows += *line;
    const std::vector<std::string> fields = ParseCsvLine(line->substr(0, line->size() - 1));
    failed += fields.size() >= 2 && fields[fields.size() - 2] == "failed";
  }
  for (const auto& [file, content] : artifacts) WriteFileAtomically(out_dir + "/" + file, content);
  WriteFileAtomically(out_dir + "/rows.csv", rows);
  nlohmann::json meta = first;
  meta.erase("shard");
  meta.erase("runs_in_shard");
  meta["runs_failed"] = failed;
  meta["complete"] = true;
  meta["merged_from"] = nlohmann::json::array();
  for (size_t i = 0; i < shard_dirs.size(); ++i)
    meta["merged_from"].push_back({{"folder", shard_dirs[i]},
                                   {"shard", ShardText(metas[i])},
                                   {"date_utc", metas[i].value("date_utc", "")},
                                   {"complete", metas[i].value("complete", false)}});
  WriteFileAtomically(out_dir + "/meta.json", meta.dump(2) + "\n");
  const ExperimentKind* kind = FindExperimentKind(meta.value("kind", ""));
  if (kind != nullptr && kind->finish != nullptr && failed == 0) kind->finish(out_dir);
  std::fprintf(stderr, "merged %zu folders into %s/rows.csv (%lld runs, %lld failed)\n", shard_dirs.size(),
               out_dir.c_str(), total, failed);
  return failed ? 1 : 0;
}

}  // namespace wsd

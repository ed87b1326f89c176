#include "wsd/harness/results_folder.h"

#include <algorithm>
#include <cerrno>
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
  long long line_number = 1;
  for (size_t start = header_end + 1; start < text.size();) {
    const size_t stop = text.find('\n', start);
    if (stop == std::string::npos) break;  // a torn last line (a shard killed mid-write): not a row
    const std::string line = text.substr(start, stop - start + 1);
    ++line_number;
    char* end = nullptr;
    errno = 0;
    const long long index = std::strtoll(line.c_str(), &end, 10);
    if (end == line.c_str() || *end != ',' || errno == ERANGE)
      throw InputError(path, "line " + std::to_string(line_number), "", "a row without a run index");
    const std::vector<std::string> fields = ParseCsvLine(line.substr(0, line.size() - 1));
    if (fields.size() < 2 || !IsRunStatus(fields[fields.size() - 2]))
      throw InputError(path, "line " + std::to_string(line_number) + ": status",
                       fields.size() < 2 ? "" : fields[fields.size() - 2], "not a run status; a damaged row");
    rows.records.emplace_back(index, line);
    start = stop + 1;
  }
  return rows;
}

}  // namespace

FolderLock PrepareResultsFolder(const std::string& dir, const std::string& key, bool force) {
  MakeDirectories(dir, key);  // refuses symlinks, files and special files
  FolderLock lock(dir, key);
  if (FolderHasEntries(dir)) {
    if (!force)
      throw InputError(dir, key, "",
                       "the folder is not empty; continue it with --resume DIR, replace it with --force, "
                       "or choose a new folder");
    if (!FolderOwnedAs(dir, kResultsMarkerKind))
      throw InputError(dir, key, "",
                       std::string("the folder is not empty and holds no ") + kOwnedMarker +
                           " marker of a wsd results folder (wsd did not write it, or wrote it before folders "
                           "were marked); refusing to empty it, even with --force");
    std::error_code error;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
      fs::remove_all(entry.path(), error);  // a symlink is removed, never its target
      if (error) throw InputError(entry.path().string(), key, "", "cannot remove: " + error.message());
    }
  }
  MarkFolderOwned(dir, kResultsMarkerKind);
  return lock;
}

void CheckResultsFolderEntries(const std::string& dir, const std::string& key) {
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::string kind = FileKind(it->path().string());
    if (kind != "a regular file" && kind != "a folder")
      throw InputError(it->path().string(), key, "",
                       "is " + kind +
                           " inside a results folder; wsd reads and writes only regular files there "
                           "(remove it or copy the file itself)");
  }
  if (error) throw InputError(dir, key, "", "cannot list the folder: " + error.message());
}

namespace {
[[noreturn]] void BadMeta(const std::string& path, const std::string& key, const std::string& value,
                          const std::string& problem) {
  throw InputError(path, key, value, problem);  // OneLine cuts it and counts what it left out
}

long long MetaInteger(const nlohmann::json& object, const std::string& name, const std::string& path, long long low,
                      long long high) {
  const nlohmann::json& value = object.at(name);
  if (!value.is_number_integer())
    BadMeta(path, name, value.dump(), "expected an integer (" + std::string(value.type_name()) + " given)");
  const long long number =
      value.is_number_unsigned() && value.get<unsigned long long>() > (1ULL << 62) ? high + 1 : value.get<long long>();
  if (number < low || number > high)
    BadMeta(path, name, value.dump(), "out of range (" + std::to_string(low) + " ... " + std::to_string(high) + ")");
  return number;
}
}  // namespace

ResultsMeta ParseMetaJson(const std::string& text, const std::string& path, const std::string& key) {
  ResultsMeta meta;
  try {
    meta.json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw InputError(path, key, "",
                     "is not valid JSON (at byte " + std::to_string(error.byte) + "); a damaged or foreign meta.json");
  } catch (const nlohmann::json::exception&) {
    throw InputError(path, key, "", "is not valid JSON; a damaged or foreign meta.json");
  }
  if (!meta.json.is_object())
    BadMeta(path, "(top level)", "", "expected a JSON object (" + std::string(meta.json.type_name()) + " given)");
  const nlohmann::json& json = meta.json;
  auto require = [&](const std::string& name) {
    if (!json.contains(name)) BadMeta(path, name, "", "missing; not a wsd results folder, or a damaged one");
    return json.at(name);
  };
  const nlohmann::json hash = require("config_hash");
  if (!hash.is_string() || hash.get<std::string>().empty() || hash.get<std::string>().size() > 64)
    BadMeta(path, "config_hash", hash.dump(), "expected a string of at most 64 characters");
  meta.config_hash = hash.get<std::string>();
  require("runs_total");
  meta.runs_total = MetaInteger(json, "runs_total", path, 0, kMaxRunsTotal);
  if (json.contains("shard")) {
    const nlohmann::json& shard = json.at("shard");
    if (!shard.is_object() || !shard.contains("index") || !shard.contains("count"))
      BadMeta(path, "shard", shard.dump(), "expected {\"index\": K, \"count\": N}");
    meta.shard_count = static_cast<int>(MetaInteger(shard, "count", path + ": shard", 1, 1000000000));
    meta.shard_index = static_cast<int>(MetaInteger(shard, "index", path + ": shard", 0, meta.shard_count - 1));
  }
  if (json.contains("complete")) {
    if (!json.at("complete").is_boolean())
      BadMeta(path, "complete", json.at("complete").dump(), "expected true or false");
    meta.complete = json.at("complete").get<bool>();
  }
  if (json.contains("date_utc")) {
    if (!json.at("date_utc").is_string()) BadMeta(path, "date_utc", json.at("date_utc").dump(), "expected a string");
    meta.date_utc = json.at("date_utc").get<std::string>();
  }
  meta.build = require("build");
  if (!meta.build.is_object()) BadMeta(path, "build", meta.build.dump(), "expected a JSON object");
  return meta;
}

ResultsMeta ReadMetaJson(const std::string& dir, const std::string& key) {
  const std::string path = dir + "/meta.json";
  if (FileKind(path).empty()) throw InputError(dir, key, "", "not a results folder (no meta.json)");
  return ParseMetaJson(ReadFile(path, key, 16 << 20), path, key);
}

std::string ShardText(const ResultsMeta& meta) {
  return std::to_string(meta.shard_index) + "/" + std::to_string(meta.shard_count);
}

int MergeResults(const std::string& out_dir, const std::vector<std::string>& shard_dirs, bool force) {
  if (shard_dirs.empty()) throw InputError("command line", "DIR", "", "give at least one shard folder");
  RefuseOutputOverInputs(out_dir, shard_dirs, "OUT");
  std::vector<FolderLock> shard_locks;
  for (const std::string& dir : shard_dirs) {
    shard_locks.emplace_back(dir, "DIR", FolderLock::Mode::kShared);
    CheckResultsFolderEntries(dir, "DIR");
  }
  std::vector<ResultsMeta> metas;
  for (const std::string& dir : shard_dirs) metas.push_back(ReadMetaJson(dir, "DIR"));
  const ResultsMeta& first = metas.front();
  for (size_t i = 1; i < metas.size(); ++i) {
    const std::string path = shard_dirs[i] + "/meta.json";
    if (metas[i].config_hash != first.config_hash)
      throw InputError(
          path, "config_hash", metas[i].config_hash,
          "differs from " + shard_dirs[0] + " (" + first.config_hash + "): the shards come from different configs");
    if (metas[i].build != first.build)
      throw InputError(path, "build", metas[i].build.dump(),
                       "differs from " + shard_dirs[0] + ": the shards were run by different builds");
    if (metas[i].runs_total != first.runs_total)
      throw InputError(path, "runs_total", std::to_string(metas[i].runs_total),
                       "differs from " + shard_dirs[0] + " (" + std::to_string(first.runs_total) + ")");
  }
  std::vector<ShardRows> shards;
  for (const std::string& dir : shard_dirs) shards.push_back(ReadRows(dir));
  for (size_t i = 1; i < shards.size(); ++i)
    if (shards[i].header != shards[0].header)
      throw InputError(shard_dirs[i] + "/rows.csv", "header", "", "differs from " + shard_dirs[0] + "/rows.csv");

  // Rows sorted by run index; memory is per row held, never per run index of runs_total.
  const long long total = first.runs_total;
  std::vector<std::pair<long long, const std::string*>> rows_by_index;
  for (const ShardRows& shard : shards)
    for (const auto& [index, line] : shard.records) rows_by_index.emplace_back(index, &line);
  std::stable_sort(rows_by_index.begin(), rows_by_index.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<long long> duplicated, out_of_range, missing;
  long long missing_count = 0, next = 0;
  for (size_t i = 0; i < rows_by_index.size(); ++i) {
    const long long index = rows_by_index[i].first;
    if (index < 0 || index >= total) {
      out_of_range.push_back(index);
      continue;
    }
    if (i > 0 && rows_by_index[i - 1].first == index) {
      if (duplicated.empty() || duplicated.back() != index) duplicated.push_back(index);
      continue;
    }
    for (; next < index; ++next, ++missing_count)
      if (missing.size() < 20) missing.push_back(next);
    next = index + 1;
  }
  for (; next < total && missing.size() < 20; ++next, ++missing_count) missing.push_back(next);
  missing_count += total - next;
  if (missing_count > 0 || !duplicated.empty() || !out_of_range.empty()) {
    std::string problem = "cannot merge " + std::to_string(total) + " runs:";
    if (missing_count > 0) {
      problem += " missing runs " + IndexList(missing);
      if (missing_count > static_cast<long long>(missing.size()))
        problem += ", ... (" + std::to_string(missing_count) + " in all)";
      problem += ";";
    }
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
      if (file == "rows.csv" || file == "meta.json" || file == kOwnedMarker || leftover ||
          FileKind(entry.path().string()) != "a regular file")
        continue;
      const std::string content = ReadFile(entry.path().string(), "DIR");
      const auto [found, inserted] = artifacts.emplace(file, content);
      if (!inserted && found->second != content)
        throw InputError(entry.path().string(), "DIR", "", "another shard holds a different file of this name");
    }
  }

  const bool out_existed = PathExists(out_dir);
  const FolderLock out_lock = PrepareResultsFolder(out_dir, "OUT", force);
  std::string rows = shards[0].header;
  long long failed = 0;
  for (const auto& [index, line] : rows_by_index) {
    rows += *line;
    const std::vector<std::string> fields = ParseCsvLine(line->substr(0, line->size() - 1));
    failed += fields.size() >= 2 && fields[fields.size() - 2] == "failed";
  }
  nlohmann::json meta = first.json;
  meta.erase("shard");
  meta.erase("runs_in_shard");
  meta["runs_failed"] = failed;
  meta["complete"] = true;
  meta["merged_from"] = nlohmann::json::array();
  for (size_t i = 0; i < shard_dirs.size(); ++i)
    meta["merged_from"].push_back({{"folder", shard_dirs[i]},
                                   {"shard", ShardText(metas[i])},
                                   {"date_utc", metas[i].date_utc},
                                   {"complete", metas[i].complete}});
  // A failure from here on (a full disk, a finisher that finds an artifact missing) leaves OUT as
  // it was before the merge: emptied by PrepareResultsFolder, so everything in it is this merge's.
  try {
    for (const auto& [file, content] : artifacts) WriteFileAtomically(out_dir + "/" + file, content);
    WriteFileAtomically(out_dir + "/rows.csv", rows);
    WriteFileAtomically(out_dir + "/meta.json", meta.dump(2) + "\n");
    const ExperimentKind* kind = FindExperimentKind(meta.value("kind", ""));
    if (kind != nullptr && kind->finish != nullptr && failed == 0) kind->finish(out_dir);
  } catch (...) {
    std::error_code error;
    for (const fs::directory_entry& entry : fs::directory_iterator(out_dir, error)) fs::remove_all(entry.path(), error);
    if (!out_existed) fs::remove(out_dir, error);
    throw;
  }
  std::fprintf(stderr, "merged %zu folders into %s (%lld runs, %lld failed)\n", shard_dirs.size(),
               ShownPath(out_dir + "/rows.csv").c_str(), total, failed);
  return failed ? 1 : 0;
}

}  // namespace wsd

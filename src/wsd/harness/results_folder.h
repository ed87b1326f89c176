// Results folders (docs/formats.md, "Results folder"): rows.csv + meta.json + per-run artifacts, and the
// checks shared by `wsd run` (new folders, --resume) and `wsd merge`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "wsd/core/files.h"

namespace wsd {

// Makes `dir` a fresh output folder and locks it (files.h FolderLock) for the caller's whole
// command: created when missing; an existing empty folder is used; a folder holding the results
// marker (files.h kOwnedMarker, kind "results") is emptied only when `force`; anything else — a
// non-empty folder wsd did not write (even one with a meta.json), a symlink, a file, a FIFO, a
// device — is an InputError naming `key` (the flag) and nothing is touched. The prepared folder
// gets the marker. The lock is taken before the folder is looked into, so two writers never share it.
constexpr char kResultsMarkerKind[] = "results";
FolderLock PrepareResultsFolder(const std::string& dir, const std::string& key, bool force);

// Refuses (InputError naming the entry and `key`) a results folder holding anything but regular
// files and folders — a symlink, a FIFO, a device — so nothing read, copied or rewritten from it
// can reach outside it or block. Called before a folder is resumed or merged.
void CheckResultsFolderEntries(const std::string& dir, const std::string& key);

// The keys of a results folder's meta.json that wsd reads back, each checked for its type and
// range; `json` is the whole object.
struct ResultsMeta {
  nlohmann::json json;
  std::string config_hash;
  long long runs_total = 0;
  int shard_index = 0, shard_count = 1;  // a whole run is shard 0/1 (also when `shard` is absent)
  bool complete = false;
  std::string date_utc;
  nlohmann::json build;  // an object
};
// The largest runs_total read back: the run-count cap of a config (experiment.h kRunCountCap) is
// far beyond what a folder can hold; merge never allocates per run index, only per row.
constexpr long long kMaxRunsTotal = 1LL << 40;

// Parses the text of a meta.json (`path` names it in messages): an InputError (exit 2, one line
// naming `path` and the key) when it is not a JSON object or a key has the wrong type or range.
ResultsMeta ParseMetaJson(const std::string& text, const std::string& path, const std::string& key);
// dir/meta.json read (O_NOFOLLOW, at most 16 MiB) and parsed; an InputError naming `key` when it
// is missing.
ResultsMeta ReadMetaJson(const std::string& dir, const std::string& key);

// "K/N" of a meta.json's shard (a whole run is "0/1").
std::string ShardText(const ResultsMeta& meta);

// `wsd merge OUT DIR...`: the shards of one config into one folder. Every DIR must hold a
// meta.json with the same config_hash (else exit 2 naming the folder) and build (git commit,
// build type, compiler; else exit 2) and rows.csv with the same header; every run index
// 0 … runs_total − 1 must appear exactly once over all shards — otherwise the missing and the
// duplicated indices are listed on one line and the exit code is 1, with nothing written. OUT
// gets rows.csv in run order, the shards' other files (artifacts; a name in two shards must
// have one content) and a meta.json with the shards listed. OUT must not be, hold or lie inside a
// shard (exit 2); the shards are only read (each locked shared), and a merge that fails while
// writing removes what it wrote. Returns the exit code (0, or 1 when some run failed).
int MergeResults(const std::string& out_dir, const std::vector<std::string>& shard_dirs, bool force);

}  // namespace wsd

// Results folders (docs/formats.md, "Results folder"): rows.csv + meta.json + per-run artifacts, and the
// checks shared by `wsd run` (new folders, --resume) and `wsd merge`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace wsd {

// Makes `dir` a fresh output folder: created when missing; an existing empty folder (or a symlink
// to one) is used; a folder with a meta.json is emptied only when `force`; anything else — a
// non-empty folder that is not a results folder, a file, a FIFO, a device — is an InputError
// naming `key` (the flag) and nothing is touched.
void PrepareResultsFolder(const std::string& dir, const std::string& key, bool force);

// dir/meta.json parsed; an InputError naming `key` when it is missing or not JSON.
nlohmann::json ReadMetaJson(const std::string& dir, const std::string& key);

// "K/N" of a meta.json's shard (a whole run is "0/1").
std::string ShardText(const nlohmann::json& meta);

// `wsd merge OUT DIR...`: the shards of one config into one folder. Every DIR must hold a
// meta.json with the same config_hash (else exit 2 naming the folder) and build (git commit,
// build type, compiler; else exit 2) and rows.csv with the same header; every run index
// 0 … runs_total − 1 must appear exactly once over all shards — otherwise the missing and the
// duplicated indices are listed on one line and the exit code is 1, with nothing written. OUT
// gets rows.csv in run order, the shards' other files (artifacts; a name in two shards must
// have one content) and a meta.json with the shards listed. Returns the exit code (0, or 1 when
// some run failed).
int MergeResults(const std::string& out_dir, const std::vector<std::string>& shard_dirs, bool force);

}  // namespace wsd

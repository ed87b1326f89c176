#include "wsd/harness/records.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <thread>

#include "wsd/core/build_info.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/parallel.h"

namespace wsd {

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns)
    : out_(path), columns_(columns.size()) {
  if (!out_) throw InputError(path, "", "", "cannot write file");
  Row(columns);
}

void CsvWriter::Row(const std::vector<std::string>& values) {
  WSD_CHECK(values.size() <= columns_, "more values than columns");
  for (size_t i = 0; i < columns_; ++i) {
    if (i) out_ << ',';
    if (i < values.size()) out_ << CsvField(values[i]);
  }
  out_ << '\n';
  out_.flush();
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string CsvNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

void WriteMetaJson(const std::string& out_dir, const ConfigNode& config, const std::string& extra_json) {
  nlohmann::json meta;
  meta["git_commit"] = GitCommit();
  meta["build_type"] = BuildType();
  meta["compiler"] = CompilerName();
  meta["cpu"] = CpuModel();
  meta["hardware_threads"] = std::thread::hardware_concurrency();
  meta["worker_threads"] = WorkerCount();
  meta["date_utc"] = UtcIsoTime();
  meta["config_file"] = config.source();
  meta["config"] = nlohmann::json::parse(config.ToJson());
  meta["extra"] = nlohmann::json::parse(extra_json);
  WriteFileAtomically(out_dir + "/meta.json", meta.dump(2) + "\n");
}

}  // namespace wsd

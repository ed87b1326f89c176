#include "wsd/harness/records.h"

#include <thread>

#include "wsd/core/build_info.h"
#include "wsd/core/config_node.h"
#include "wsd/core/parallel.h"

namespace wsd {

std::string CsvField(const std::string& text) {
  bool quote = false;
  std::string field;
  field.reserve(text.size());
  for (char c : text) {
    if (c == ',' || c == '"') quote = true;
    field += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? ' ' : c;
  }
  if (!quote) return field;
  std::string quoted = "\"";
  for (char c : field) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string CsvLine(const std::vector<std::string>& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    line += CsvField(fields[i]);
  }
  line += '\n';
  return line;
}

std::vector<std::string> ParseCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<std::map<std::string, std::string>> ReadCsvRecords(const std::string& path, const std::string& key) {
  const std::string text = ReadFile(path, key);
  std::vector<std::map<std::string, std::string>> records;
  std::vector<std::string> header;
  for (size_t start = 0; start < text.size();) {
    const size_t stop = text.find('\n', start);
    if (stop == std::string::npos) break;
    const std::vector<std::string> fields = ParseCsvLine(text.substr(start, stop - start));
    start = stop + 1;
    if (header.empty()) {
      header = fields;
      continue;
    }
    std::map<std::string, std::string> record;
    for (size_t c = 0; c < header.size() && c < fields.size(); ++c) record[header[c]] = fields[c];
    records.push_back(std::move(record));
  }
  return records;
}

nlohmann::json BuildJson() {
  return {{"git_commit", GitCommit()}, {"build_type", BuildType()}, {"compiler", CompilerName()}};
}

nlohmann::json MetaJson(const ConfigNode& config) {
  nlohmann::json meta;
  meta["build"] = BuildJson();
  meta["cpu"] = CpuModel();
  meta["hardware_threads"] = std::thread::hardware_concurrency();
  meta["worker_threads"] = WorkerCount();
  meta["date_utc"] = UtcIsoTime();
  meta["config_file"] = config.source();
  meta["config"] = config.ToJson();
  return meta;
}

}  // namespace wsd

// Result records (docs/formats.md, "Results folder"): the one CSV format of the project and meta.json.
//
// CSV: comma-separated, one record per line; a field holding a comma or a quote is quoted with
// quotes doubled; line breaks and other control characters inside a field are written as spaces,
// so a record is always exactly one line (what makes rows.csv appendable and a torn tail
// detectable). Numbers are written to round-trip.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "wsd/core/files.h"
#include "wsd/core/format.h"  // FormatNumber: every number of a record

namespace wsd {

class ConfigNode;

// rows.csv of a whole-experiment kind: the header, then one whole line per Row (files.h AppendFile).
class CsvWriter {
 public:
  CsvWriter(const std::string& path, std::vector<std::string> columns);
  // One row; values in column order (fewer values leave the rest empty).
  void Row(std::vector<std::string> values);

 private:
  AppendFile file_;
  size_t columns_;
};

// Quotes a CSV field when it holds a comma or quote; control characters become spaces.
std::string CsvField(const std::string& text);
// One record: the fields joined by commas, ending in '\n'.
std::string CsvLine(const std::vector<std::string>& fields);
// Splits one record (without its '\n') into fields, undoing the quoting of CsvField.
std::vector<std::string> ParseCsvLine(const std::string& line);

// The build and machine description of meta.json: git commit, build type, compiler, CPU, threads,
// date, the config file and the resolved config.
nlohmann::json MetaJson(const ConfigNode& config);
// The part of MetaJson that must agree between shards before they are merged.
nlohmann::json BuildJson();

}  // namespace wsd

// Result records (docs/formats.md, "Results folder"): the one CSV format of the project and meta.json.
//
// CSV: comma-separated, one record per line; a field holding a comma or a quote is quoted with
// quotes doubled; line breaks and other control characters inside a field are written as spaces,
// so a record is always exactly one line (what makes rows.csv appendable and a torn tail
// detectable). Numbers are written to round-trip.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "wsd/core/files.h"
#include "wsd/core/format.h"  // FormatNumber: every number of a record

namespace wsd {

class ConfigNode;

// Quotes a CSV field when it holds a comma or quote; control characters become spaces.
std::string CsvField(const std::string& text);
// One record: the fields joined by commas, ending in '\n'.
std::string CsvLine(const std::vector<std::string>& fields);
// Splits one record (without its '\n') into fields, undoing the quoting of CsvField.
std::vector<std::string> ParseCsvLine(const std::string& line);
// The whole records of the CSV file `path` (its first line the header) by column name; a torn last
// line is left out. `key` names the file in an InputError (files.h ReadFile).
std::vector<std::map<std::string, std::string>> ReadCsvRecords(const std::string& path, const std::string& key);

// The build and machine description of meta.json: git commit, build type, compiler, CPU, threads,
// date, the config file and the resolved config.
nlohmann::json MetaJson(const ConfigNode& config);
// The part of MetaJson that must agree between shards before they are merged.
nlohmann::json BuildJson();

}  // namespace wsd

// Result records (docs/formats.md, "Results folder"): rows.csv, one row per run, flushed as each row finishes so a crash
// keeps what is done; and meta.json (git commit, build type, compiler, CPU, date, seeds, config).
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace wsd {

class ConfigNode;

class CsvWriter {
 public:
  CsvWriter(const std::string& path, std::vector<std::string> columns);
  // One row; values in column order (fewer values leave the rest empty). Flushed at once.
  void Row(const std::vector<std::string>& values);

 private:
  std::ofstream out_;
  size_t columns_;
};

// Quotes a CSV field when it holds a comma, quote or newline.
std::string CsvField(const std::string& text);
// A number as CSV text, with enough digits to round-trip.
std::string CsvNumber(double value);

// Writes out_dir/meta.json: build and machine description, `extra` (a JSON object text, e.g.
// seeds) and the resolved config.
void WriteMetaJson(const std::string& out_dir, const ConfigNode& config, const std::string& extra_json = "{}");

}  // namespace wsd

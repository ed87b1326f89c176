// A read-only view of one node of a YAML document that remembers where it came from, so every
// error names the file, the key path and the value ("robot.yaml: joints[1].limits = [90, -90]: ...").
// yaml-cpp stays behind this seam: no other header includes it.
//
// Parse accepts one YAML document and converts it once into JSON values (ToJson): plain scalars
// become null, booleans, integers or numbers by the one parser of parse.h (".5", "+1", "1.", "02"),
// anything else text. A second document, a duplicate key, a non-text key or a tree that expands
// (through aliases) to more than kMaxConfigNodes nodes is an InputError before any work starts.
// Numbers are read by that same parser (ParseInteger / ParseNumber): no overflow, no trailing text.
#pragma once

#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace wsd {

// The most nodes a config may expand to.
inline constexpr long long kMaxConfigNodes = 100000;

class ConfigNode {
 public:
  // Reads a YAML file; a missing file or a syntax error is an InputError naming the file (and line).
  static ConfigNode LoadFile(const std::string& path);
  // Parses YAML text; `source` names it in errors.
  static ConfigNode Parse(const std::string& text, const std::string& source);

  bool IsMap() const;
  bool IsSequence() const;
  bool IsScalar() const;
  bool IsNull() const;  // also true for a missing key
  bool Has(const std::string& key) const;

  // A map entry; a missing key gives a null node whose errors still name the key path.
  ConfigNode operator[](const std::string& key) const;
  // A sequence element.
  ConfigNode operator[](size_t index) const;
  // Elements of a sequence or entries of a map (0 for a missing key); a scalar is an InputError
  // ("orders: 4" where a list is expected).
  size_t size() const;
  // The elements of a required, non-empty list; a missing key, a scalar or [] is an InputError.
  std::vector<ConfigNode> Items() const;
  std::vector<std::string> Keys() const;

  // Typed scalars; a wrong type or a missing required key is an InputError.
  double AsDouble() const;
  long long AsInt() const;
  int AsInt32() const;  // an integer that fits in int, else an InputError
  bool AsBool() const;
  std::string AsString() const;
  std::vector<double> AsDoubles() const;  // a sequence of numbers
  // Defaults for optional keys.
  double Get(const std::string& key, double fallback) const;
  long long Get(const std::string& key, long long fallback) const;
  long long Get(const std::string& key, int fallback) const { return Get(key, static_cast<long long>(fallback)); }
  bool Get(const std::string& key, bool fallback) const;
  std::string Get(const std::string& key, const char* fallback) const;
  std::string Get(const std::string& key, const std::string& fallback) const { return Get(key, fallback.c_str()); }

  // Rejects keys outside `allowed` (catches typos such as "limts"); requires a map.
  void RequireOnlyKeys(const std::vector<std::string>& allowed) const;

  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }
  // The node written back as compact YAML ("[90, -90]"), for error messages and meta.json.
  std::string Text() const;
  // The node as JSON values (converted once at Parse for the document), for meta.json.
  nlohmann::json ToJson() const;

  // A copy of this document with the node at `key_path` ("robots[0].limits_deg", "methods[0].depth")
  // replaced by `value` (for sweep points). The path must name an existing node: otherwise an
  // InputError naming `error_key` (the option that gave the path) and the path.
  ConfigNode Replaced(const std::string& key_path, const ConfigNode& value, const std::string& error_key) const;
  // A copy of this map without `key`.
  ConfigNode Without(const std::string& key) const;

  // Throws an InputError naming this node's source, key path and value.
  [[noreturn]] void Fail(const std::string& problem) const;

 private:
  struct Impl;
  ConfigNode(std::shared_ptr<const Impl> impl, std::string source, std::string path);
  std::shared_ptr<const Impl> impl_;
  std::string source_;
  std::string path_;
};

}  // namespace wsd

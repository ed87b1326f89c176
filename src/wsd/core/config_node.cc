#include "wsd/core/config_node.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/parse.h"

namespace wsd {

struct ConfigNode::Impl {
  YAML::Node node;
  nlohmann::json json;  // the node as values, converted once (null for child views)
};

namespace {
// The largest config file LoadFile reads (docs/limits.md): the largest config of the repository
// is under 3 KiB, a 64-joint robot about 4 KiB, a sweep listing 1000 values per axis about 20 KiB;
// yaml-cpp needs about 0.5 s for 256 KiB of flow maps, and seconds for a megabyte.
constexpr size_t kMaxConfigBytes = 256 * 1024;

std::string Join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

bool IsPlainInteger(const std::string& text) {
  size_t i = text.size() > 1 && (text[0] == '+' || text[0] == '-') ? 1 : 0;
  if (i == text.size()) return false;
  for (; i < text.size(); ++i)
    if (text[i] < '0' || text[i] > '9') return false;
  return true;
}

// A scalar as a JSON value: plain (unquoted) scalars may be null, booleans, integers or numbers
// (read by the one parser of parse.h); everything else, and every quoted scalar, is text.
nlohmann::json ScalarJson(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() == "!") return text;
  if (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL") return nullptr;
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  if (IsPlainInteger(text)) {
    const ParsedInteger integer = ParseInteger(text);
    if (integer.value) return *integer.value;
  }
  const ParsedNumber number = ParseNumber(text);
  if (number.value) return *number.value;
  return text;
}

// Converts a YAML tree to JSON once, counting every node visited: an alias is expanded where it
// is used, so a small file can stand for an exponentially large tree ("billion laughs"); the walk
// stops at kMaxConfigNodes. Duplicate keys and non-text keys are errors.
class JsonConverter {
 public:
  explicit JsonConverter(std::string source) : source_(std::move(source)) {}

  nlohmann::json Convert(const YAML::Node& node, const std::string& path) {
    if (++visited_ > kMaxConfigNodes) {
      throw InputError(source_, path.empty() ? "(top level)" : path, "",
                       "the document expands to more than " + std::to_string(kMaxConfigNodes) +
                           " nodes (aliases are expanded where they are used)");
    }
    if (!node.IsDefined() || node.IsNull()) return nullptr;
    if (node.IsScalar()) return ScalarJson(node);
    if (node.IsSequence()) {
      nlohmann::json list = nlohmann::json::array();
      for (size_t i = 0; i < node.size(); ++i) list.push_back(Convert(node[i], path + "[" + std::to_string(i) + "]"));
      return list;
    }
    nlohmann::json map = nlohmann::json::object();
    for (const auto& entry : node) {
      if (!entry.first.IsScalar())
        throw InputError(source_, path.empty() ? "(top level)" : path, "", "a map key must be text");
      const std::string& key = entry.first.Scalar();
      const std::string child = Join(path, key);
      if (map.contains(key)) throw InputError(source_, child, "", "duplicate key '" + key + "' (each key once)");
      map[key] = Convert(entry.second, child);
    }
    return map;
  }

 private:
  std::string source_;
  long long visited_ = 0;
};
}  // namespace

ConfigNode::ConfigNode(std::shared_ptr<const Impl> impl, std::string source, std::string path)
    : impl_(std::move(impl)), source_(std::move(source)), path_(std::move(path)) {}

ConfigNode ConfigNode::LoadFile(const std::string& path) {
  const std::string text = ReadFileAtMost(path, kMaxConfigBytes, "is a folder, not a file", "cannot open file",
                                          "a config file may hold at most " + std::to_string(kMaxConfigBytes / 1024) +
                                              " KiB (yaml-cpp would take seconds to parse more)");
  return Parse(text, path);
}

namespace {

// Sees a stream's documents go by without building them; remembers where the last one started.
class DocumentStarts : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { last = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  YAML::Mark last = YAML::Mark::null_mark();
};

// The one document of `text` (an undefined node when there is none). Not YAML::LoadAll: on a ','
// at the top level yaml-cpp 0.7 hands out the same empty document for ever without consuming the
// token, and LoadAll collects them until the memory is gone; the parser is asked for two at most.
YAML::Node OnlyDocument(const std::string& text, const std::string& source) {
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  DocumentStarts starts;
  if (!parser.HandleNextDocument(starts)) return YAML::Node();
  const YAML::Mark first = starts.last;
  if (parser.HandleNextDocument(starts)) {
    if (starts.last.pos == first.pos) {
      throw InputError(source, "line " + std::to_string(first.line + 1), "",
                       "YAML syntax error: a ',' outside any [list] or {map}");
    }
    throw InputError(source, "document 2", "",
                     "a second YAML document (after '---') is not allowed: one document per file");
  }
  return YAML::Load(text);
}

}  // namespace

ConfigNode ConfigNode::Parse(const std::string& text, const std::string& source) {
  const YAML::Node root = [&] {
    try {
      return OnlyDocument(text, source);
    } catch (const YAML::DeepRecursion& error) {  // yaml-cpp's own message is "bad file"
      throw InputError(source, "line " + std::to_string(error.mark.line + 1), "",
                       "YAML nested too deeply (yaml-cpp stops at depth " + std::to_string(error.depth()) + ")");
    } catch (const YAML::Exception& error) {
      throw InputError(source, "line " + std::to_string(error.mark.line + 1), "", "YAML syntax error: " + error.msg);
    }
  }();
  // The one conversion to values: it also rejects alias bombs and duplicate keys up front.
  auto impl = std::make_shared<Impl>(Impl{root, JsonConverter(source).Convert(root, "")});
  return ConfigNode(std::move(impl), source, "");
}

// A missing key yields an invalid yaml-cpp node, whose type queries throw: ask IsDefined first.
bool ConfigNode::IsMap() const { return impl_->node.IsDefined() && impl_->node.IsMap(); }
bool ConfigNode::IsSequence() const { return impl_->node.IsDefined() && impl_->node.IsSequence(); }
bool ConfigNode::IsScalar() const { return impl_->node.IsDefined() && impl_->node.IsScalar(); }
bool ConfigNode::IsNull() const { return !impl_->node.IsDefined() || impl_->node.IsNull(); }
bool ConfigNode::Has(const std::string& key) const { return IsMap() && impl_->node[key].IsDefined(); }

ConfigNode ConfigNode::operator[](const std::string& key) const {
  if (!IsMap() && !IsNull()) Fail("expected a map with key '" + key + "'");
  // Copy-construct: assigning an invalid node (a missing key) to a yaml-cpp node throws.
  const YAML::Node child = IsMap() ? impl_->node[key] : YAML::Node();
  return ConfigNode(std::make_shared<Impl>(Impl{child, nullptr}), source_, Join(path_, key));
}

ConfigNode ConfigNode::operator[](size_t index) const {
  if (!IsSequence()) Fail("expected a list");
  if (index >= impl_->node.size()) Fail("list has no element " + std::to_string(index));
  return ConfigNode(std::make_shared<Impl>(Impl{impl_->node[index], nullptr}), source_,
                    path_ + "[" + std::to_string(index) + "]");
}

size_t ConfigNode::size() const {
  if (IsScalar()) Fail("expected a list, not a single value (write [value] for a list of one)");
  return IsNull() ? 0 : impl_->node.size();
}

std::vector<ConfigNode> ConfigNode::Items() const {
  if (IsNull()) Fail("required list is missing");
  if (!IsSequence()) Fail("expected a list (write [value] for a list of one)");
  if (size() == 0) Fail("an empty list: give at least one value");
  std::vector<ConfigNode> items;
  for (size_t i = 0; i < size(); ++i) items.push_back((*this)[i]);
  return items;
}

std::vector<std::string> ConfigNode::Keys() const {
  std::vector<std::string> keys;
  if (!IsMap()) return keys;
  for (const auto& entry : impl_->node) keys.push_back(entry.first.Scalar());
  return keys;
}

double ConfigNode::AsDouble() const {
  if (IsNull()) Fail("required number is missing");
  if (!IsScalar()) Fail("expected a number");
  const ParsedNumber parsed = ParseNumber(impl_->node.Scalar());
  if (!parsed.value) Fail(parsed.problem);
  return *parsed.value;
}

long long ConfigNode::AsInt() const {
  if (IsNull()) Fail("required integer is missing");
  if (!IsScalar()) Fail("expected an integer");
  const ParsedInteger parsed = ParseInteger(impl_->node.Scalar());
  if (!parsed.value) Fail(parsed.problem);
  return *parsed.value;
}

int ConfigNode::AsInt32() const {
  const long long value = AsInt();
  if (value < -2147483647LL || value > 2147483647LL) Fail("integer out of range");
  return static_cast<int>(value);
}

bool ConfigNode::AsBool() const {
  if (IsNull()) Fail("required boolean is missing");
  const std::string text = IsScalar() ? impl_->node.Scalar() : "";
  if (text == "true" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "no" || text == "off") return false;
  Fail("expected true or false");
}

std::string ConfigNode::AsString() const {
  if (IsNull()) Fail("required text is missing");
  if (!IsScalar()) Fail("expected text");
  return impl_->node.Scalar();
}

std::vector<double> ConfigNode::AsDoubles() const {
  if (IsNull()) Fail("required list of numbers is missing");
  if (!IsSequence()) Fail("expected a list of numbers");
  std::vector<double> values;
  for (size_t i = 0; i < size(); ++i) values.push_back((*this)[i].AsDouble());
  return values;
}

double ConfigNode::Get(const std::string& key, double fallback) const {
  ConfigNode child = (*this)[key];
  return child.IsNull() ? fallback : child.AsDouble();
}
long long ConfigNode::Get(const std::string& key, long long fallback) const {
  ConfigNode child = (*this)[key];
  return child.IsNull() ? fallback : child.AsInt();
}
bool ConfigNode::Get(const std::string& key, bool fallback) const {
  ConfigNode child = (*this)[key];
  return child.IsNull() ? fallback : child.AsBool();
}
std::string ConfigNode::Get(const std::string& key, const char* fallback) const {
  ConfigNode child = (*this)[key];
  return child.IsNull() ? std::string(fallback) : child.AsString();
}

void ConfigNode::RequireOnlyKeys(const std::vector<std::string>& allowed) const {
  if (!IsMap()) Fail("expected a map");
  for (const std::string& key : Keys()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string valid;
      for (const std::string& name : allowed) valid += (valid.empty() ? "" : ", ") + name;
      (*this)[key].Fail("unknown key (valid keys: " + valid + ")");
    }
  }
}

std::string ConfigNode::Text() const {
  if (IsNull()) return "";
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << impl_->node;
  return out.c_str();
}

nlohmann::json ConfigNode::ToJson() const {
  if (path_.empty()) return impl_->json;
  return JsonConverter(source_).Convert(impl_->node, path_);
}

ConfigNode ConfigNode::Replaced(const std::string& key_path, const ConfigNode& value,
                                const std::string& error_key) const {
  const YAML::Node root = YAML::Clone(impl_->node);
  YAML::Node parent = root;
  std::string last_key;
  long long last_index = -1;
  auto unknown = [&](const std::string& why) -> void { throw InputError(source_, error_key, "", why); };
  auto descend = [&]() {
    if (last_index >= 0) {
      if (!parent.IsSequence() || static_cast<size_t>(last_index) >= parent.size())
        unknown("unknown key path (no such list element)");
      parent.reset(parent[static_cast<size_t>(last_index)]);
    } else if (!last_key.empty()) {
      if (!parent.IsMap() || !parent[last_key].IsDefined())
        unknown("unknown key path (no key '" + last_key + "' in the config)");
      parent.reset(parent[last_key]);
    }
    last_key.clear();
    last_index = -1;
  };
  size_t i = 0;
  while (i < key_path.size()) {
    if (key_path[i] == '.') {
      descend();
      ++i;
    } else if (key_path[i] == '[') {
      descend();
      const size_t close = key_path.find(']', i);
      if (close == std::string::npos) unknown("malformed key path");
      const std::string digits = key_path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
        unknown("malformed key path (list index)");
      last_index = std::stoll(digits);
      i = close + 1;
    } else {
      const size_t end = key_path.find_first_of(".[", i);
      last_key = key_path.substr(i, end == std::string::npos ? std::string::npos : end - i);
      i = end == std::string::npos ? key_path.size() : end;
    }
  }
  if (last_index < 0 && last_key.empty()) unknown("malformed key path");
  const YAML::Node copy = YAML::Clone(value.impl_->node);
  if (last_index >= 0) {
    if (!parent.IsSequence() || static_cast<size_t>(last_index) >= parent.size())
      unknown("unknown key path (no such list element)");
    parent[static_cast<size_t>(last_index)] = copy;
  } else {
    if (!parent.IsMap() || !parent[last_key].IsDefined())
      unknown("unknown key path (no key '" + last_key + "' in the config)");
    parent[last_key] = copy;
  }
  return ConfigNode(std::make_shared<Impl>(Impl{root, JsonConverter(source_).Convert(root, path_)}), source_, path_);
}

ConfigNode ConfigNode::Without(const std::string& key) const {
  YAML::Node copy = YAML::Clone(impl_->node);
  if (copy.IsMap()) copy.remove(key);
  return ConfigNode(std::make_shared<Impl>(Impl{copy, JsonConverter(source_).Convert(copy, path_)}), source_, path_);
}

void ConfigNode::Fail(const std::string& problem) const {
  throw InputError(source_, path_.empty() ? "(top level)" : path_, Text(), problem);
}

}  // namespace wsd

#include "wsd/core/registry.h"

#include <algorithm>
#include <cmath>

#include "wsd/core/config_node.h"
#include "wsd/core/format.h"
#include "wsd/core/parse.h"

namespace wsd {
namespace {

std::string Join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

std::string RangeText(const OptionSpec& spec) {
  if (spec.type == OptionType::kText) return "";
  const bool low = std::isfinite(spec.lowest), high = std::isfinite(spec.highest);
  const auto bound = [&](double x) {
    return spec.type == OptionType::kInteger ? std::to_string(static_cast<long long>(x)) : FormatOptionValue(x);
  };
  if (low && high) return "from " + bound(spec.lowest) + " to " + bound(spec.highest);
  if (low) return ">= " + bound(spec.lowest);
  if (high) return "<= " + bound(spec.highest);
  return "";
}

const char* TypeWord(OptionType type) {
  switch (type) {
    case OptionType::kInteger:
      return "an integer";
    case OptionType::kNumber:
      return "a number";
    case OptionType::kText:
      return "text";
  }
  return "";
}

// Checks a typed value against its spec; the error names `source`, `key` and the value.
OptionValue Check(const OptionSpec& spec, OptionValue value, const std::string& source, const std::string& key) {
  const std::string shown = FormatOptionValue(value);
  if (spec.type == OptionType::kNumber && std::holds_alternative<long long>(value))
    value = static_cast<double>(std::get<long long>(value));
  const bool right_type = (spec.type == OptionType::kInteger && std::holds_alternative<long long>(value)) ||
                          (spec.type == OptionType::kNumber && std::holds_alternative<double>(value)) ||
                          (spec.type == OptionType::kText && std::holds_alternative<std::string>(value));
  if (!right_type) throw InputError(source, key, shown, std::string("expected ") + TypeWord(spec.type));
  if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), shown) == spec.choices.end())
    throw InputError(source, key, shown, "must be one of " + Join(spec.choices));
  if (spec.type == OptionType::kText) return value;
  bool in_range = false;
  if (spec.type == OptionType::kInteger) {
    // In integers: a double holds 9.2e18 + 512 as 9.2e18, so the comparison in doubles let seeds up
    // to 512 above the stated maximum through. A bound beyond the integers is no bound.
    const long long x = std::get<long long>(value);
    constexpr double kIntegerLimit = 9.2233720368547758e18;
    in_range = (spec.lowest < -kIntegerLimit || x >= static_cast<long long>(spec.lowest)) &&
               (spec.highest >= kIntegerLimit || x <= static_cast<long long>(spec.highest));
  } else {
    const double x = std::get<double>(value);
    in_range = x >= spec.lowest && x <= spec.highest;
  }
  if (!in_range) throw InputError(source, key, shown, "must be " + RangeText(spec));
  return value;
}

// Parses text for a spec (the one number parser of parse.h), then checks it.
OptionValue ParseText(const OptionSpec& spec, const std::string& text, const std::string& source,
                      const std::string& key) {
  if (spec.type == OptionType::kInteger) {
    const ParsedInteger parsed = ParseInteger(text);
    if (!parsed.value) throw InputError(source, key, text, parsed.problem);
    return Check(spec, *parsed.value, source, key);
  }
  if (spec.type == OptionType::kNumber) {
    const ParsedNumber parsed = ParseNumber(text);
    if (!parsed.value) throw InputError(source, key, text, parsed.problem);
    return Check(spec, *parsed.value, source, key);
  }
  return Check(spec, text, source, key);
}

const OptionSpec* FindOption(const EntrySpec& entry, const std::string& name) {
  for (const OptionSpec& spec : entry.options)
    if (spec.name == name) return &spec;
  return nullptr;
}

std::string OptionList(const EntrySpec& entry) {
  std::vector<std::string> names;
  for (const OptionSpec& spec : entry.options) names.push_back(spec.name);
  return names.empty() ? "it takes no options" : "its options: " + Join(names);
}

}  // namespace

std::string FlagName(const std::string& option) {
  std::string flag = "--" + option;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

std::string FormatOptionValue(const OptionValue& value) {
  if (const auto* integer = std::get_if<long long>(&value)) return std::to_string(*integer);
  if (const auto* number = std::get_if<double>(&value)) return FormatNumber(*number);
  return std::get<std::string>(value);
}

const OptionValue& OptionValues::Get(const std::string& name) const {
  const auto found = values_.find(name);
  WSD_CHECK(found != values_.end(), "undeclared option " + name);
  return found->second;
}

long long OptionValues::Int(const std::string& name) const {
  const OptionValue& value = Get(name);
  WSD_CHECK(std::holds_alternative<long long>(value), "option " + name + " is not an integer");
  return std::get<long long>(value);
}

double OptionValues::Number(const std::string& name) const {
  const OptionValue& value = Get(name);
  if (const auto* integer = std::get_if<long long>(&value)) return static_cast<double>(*integer);
  WSD_CHECK(std::holds_alternative<double>(value), "option " + name + " is not a number");
  return std::get<double>(value);
}

const std::string& OptionValues::Text(const std::string& name) const {
  const OptionValue& value = Get(name);
  WSD_CHECK(std::holds_alternative<std::string>(value), "option " + name + " is not text");
  return std::get<std::string>(value);
}

std::string OptionValues::Format(const std::string& name) const {
  const auto found = values_.find(name);
  return found == values_.end() ? "" : FormatOptionValue(found->second);
}

std::string OptionOrigin::Key(const std::string& option) const {
  return option_prefix == "--" ? FlagName(option) : option_prefix + option;
}

OptionOrigin OptionOrigin::Flags(const std::string& name_flag) { return {"command line", name_flag, "--"}; }

OptionOrigin OptionOrigin::Config(const ConfigNode& entry) {
  const std::string prefix = entry.path().empty() ? "" : entry.path() + ".";
  return {entry.source(), entry.IsMap() ? prefix + "name" : entry.path(), prefix};
}

void RethrowLocated(const InputError& error, const OptionOrigin& origin) {
  if (!error.source().empty()) throw;
  const std::string key = error.key() == "name" ? origin.name_key : origin.Key(error.key());
  if (dynamic_cast<const UnsupportedError*>(&error))
    throw UnsupportedError(origin.source, key, error.value(), error.problem());
  throw InputError(origin.source, key, error.value(), error.problem());
}

RegistryBase::RegistryBase(std::string family, std::vector<EntrySpec> specs)
    : family_(std::move(family)), specs_(std::move(specs)) {}

std::vector<std::string> RegistryBase::Names() const {
  std::vector<std::string> names;
  for (const EntrySpec& entry : specs_) {
    if (entry.parameter.name.empty()) {
      names.push_back(entry.name);
    } else if (entry.parameter.choices.empty() || entry.parameter.type != OptionType::kText) {
      names.push_back(entry.Placeholder());
    } else {
      if (!entry.parameter.fallback.empty()) names.push_back(entry.name);
      for (const std::string& choice : entry.parameter.choices) names.push_back(entry.name + ":" + choice);
    }
  }
  return names;
}

std::vector<OptionSpec> RegistryBase::AllOptions() const {
  std::vector<OptionSpec> all;
  for (const EntrySpec& entry : specs_)
    for (const OptionSpec& spec : entry.options)
      if (std::none_of(all.begin(), all.end(), [&](const OptionSpec& seen) { return seen.name == spec.name; }))
        all.push_back(spec);
  return all;
}

std::string RegistryBase::Help() const {
  std::string text;
  for (const EntrySpec& entry : specs_) {
    std::string left = "  " + entry.Placeholder();
    left.resize(std::max<size_t>(left.size() + 1, 26), ' ');
    text += left + entry.help + "\n";
    if (!entry.parameter.name.empty() && !entry.parameter.choices.empty())
      text += std::string(26, ' ') + entry.parameter.name + ": " + Join(entry.parameter.choices) + "\n";
    for (const OptionSpec& spec : entry.options) {
      std::string line = "      " + FlagName(spec.name);
      line.resize(std::max<size_t>(line.size() + 1, 26), ' ');
      std::string details = spec.fallback.empty() ? "required" : "default " + spec.fallback;
      if (!spec.choices.empty()) details += "; " + Join(spec.choices);
      if (!RangeText(spec).empty()) details += "; " + RangeText(spec);
      text += line + spec.help + " (" + details + ")\n";
    }
  }
  return text;
}

namespace {

// The entry of `name` and its parameter (parsed), or an InputError naming origin.name_key.
const EntrySpec& FindEntry(const std::vector<EntrySpec>& specs, const std::string& family,
                           const std::vector<std::string>& names, const std::string& name, const OptionOrigin& origin,
                           Selection* selection) {
  const auto colon = name.find(':');
  const std::string base = name.substr(0, colon);
  for (const EntrySpec& entry : specs) {
    if (entry.name != base) continue;
    const OptionSpec& parameter = entry.parameter;
    selection->entry = &entry;
    selection->name = base;
    if (parameter.name.empty()) {
      if (colon != std::string::npos)
        throw InputError(origin.source, origin.name_key, name, "'" + base + "' takes no parameter");
      return entry;
    }
    std::string text = colon == std::string::npos ? parameter.fallback : name.substr(colon + 1);
    if (text.empty())
      throw InputError(origin.source, origin.name_key, name,
                       "'" + base + "' needs a parameter: " + entry.Placeholder());
    OptionValue value;
    try {
      value = ParseText(parameter, text, origin.source, origin.name_key);
    } catch (const InputError& error) {
      std::string problem = "the parameter " + parameter.name + " (" + parameter.help + ") " + error.problem();
      if (!parameter.choices.empty() && problem.find(" one of ") == std::string::npos)
        problem += " (valid: " + Join(parameter.choices) + ")";
      throw InputError(origin.source, origin.name_key, name, problem);
    }
    selection->options.Set(parameter.name, value);
    if (colon != std::string::npos) selection->name = base + ":" + FormatOptionValue(value);
    return entry;
  }
  throw InputError(origin.source, origin.name_key, name, "unknown " + family + " (valid: " + Join(names) + ")");
}

// Fills the defaults of options not given.
void FillDefaults(const EntrySpec& entry, const OptionOrigin& origin, Selection* selection) {
  for (const OptionSpec& spec : entry.options) {
    if (selection->options.Has(spec.name)) continue;
    if (spec.fallback.empty())
      throw InputError(origin.source, origin.Key(spec.name), "",
                       "required option of " + selection->name + " is missing");
    selection->options.Set(spec.name, ParseText(spec, spec.fallback, "", spec.name));
  }
}

}  // namespace

Selection RegistryBase::Select(const std::string& name, const std::map<std::string, std::string>& given,
                               const OptionOrigin& origin) const {
  Selection selection;
  const EntrySpec& entry = FindEntry(specs_, family_, Names(), name, origin, &selection);
  for (const auto& [option, text] : given) {
    const OptionSpec* spec = FindOption(entry, option);
    if (spec == nullptr)
      throw InputError(origin.source, origin.Key(option), text,
                       "not an option of " + entry.Placeholder() + " (" + OptionList(entry) + ")");
    selection.options.Set(option, ParseText(*spec, text, origin.source, origin.Key(option)));
  }
  FillDefaults(entry, origin, &selection);
  return selection;
}

Selection RegistryBase::Select(const std::string& name, const OptionValues& given) const {
  const OptionOrigin origin;
  Selection selection;
  const EntrySpec& entry = FindEntry(specs_, family_, Names(), name, origin, &selection);
  for (const auto& [option, value] : given.values()) {
    const OptionSpec* spec = FindOption(entry, option);
    if (spec == nullptr)
      throw InputError("", option, FormatOptionValue(value), "not an option of " + entry.Placeholder());
    selection.options.Set(option, Check(*spec, value, "", option));
  }
  FillDefaults(entry, origin, &selection);
  return selection;
}

std::vector<Selection> RegistryBase::Expand(const ConfigNode& node, const std::vector<std::string>& extra_keys) const {
  const OptionOrigin origin = OptionOrigin::Config(node);
  if (node.IsScalar()) return {Select(node.AsString(), std::map<std::string, std::string>{}, origin)};
  if (!node.IsMap()) node.Fail("expected a " + family_ + " name or a map with its `name` and options");
  std::vector<std::string> keys = extra_keys;
  keys.push_back("name");
  return ExpandOptions(node["name"].AsString(), node, keys, origin);
}

std::vector<Selection> RegistryBase::ExpandOptions(const std::string& name, const ConfigNode& node,
                                                   const std::vector<std::string>& extra_keys,
                                                   const OptionOrigin& origin) const {
  if (!node.IsMap()) node.Fail("expected a map of " + name + "'s options");
  Selection base;
  const EntrySpec& entry = FindEntry(specs_, family_, Names(), name, origin, &base);
  for (const std::string& key : node.Keys()) {
    if (std::count(extra_keys.begin(), extra_keys.end(), key)) continue;
    if (FindOption(entry, key) == nullptr)
      node[key].Fail("unknown key '" + key + "' of " + entry.Placeholder() + " (" + OptionList(entry) + ")");
  }
  // Expanded in the entry's declaration order, so the cases' order does not depend on the config's.
  std::vector<Selection> cases{base};
  for (const OptionSpec& option : entry.options) {
    if (!node.Has(option.name)) continue;
    const std::string& key = option.name;
    const ConfigNode value = node[key];
    std::vector<OptionValue> values;
    if (value.IsSequence()) {
      if (value.size() == 0) value.Fail("an empty list: give at least one value");
      for (size_t i = 0; i < value.size(); ++i)
        values.push_back(ParseText(option, value[i].AsString(), value.source(), value[i].path()));
    } else {
      values.push_back(ParseText(option, value.AsString(), value.source(), value.path()));
    }
    if (static_cast<long long>(cases.size()) * static_cast<long long>(values.size()) > kMaxCases)
      node.Fail("expands to more than " + std::to_string(kMaxCases) + " cases (the product of its lists)");
    std::vector<Selection> expanded;
    for (const Selection& item : cases)
      for (const OptionValue& choice : values) {
        expanded.push_back(item);
        expanded.back().options.Set(key, choice);
      }
    cases = std::move(expanded);
  }
  for (Selection& item : cases) FillDefaults(entry, origin, &item);
  return cases;
}

}  // namespace wsd

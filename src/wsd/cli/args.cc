#include "wsd/cli/args.h"

#include <algorithm>
#include <cstdio>

#include "wsd/core/errors.h"
#include "wsd/core/parse.h"

namespace wsd {
namespace {
[[noreturn]] void Bad(const std::string& flag, const std::string& value, const std::string& problem) {
  throw InputError("command line", flag, value, problem);
}
}  // namespace

ArgParser::ArgParser(std::string usage, std::string description)
    : usage_(std::move(usage)), description_(std::move(description)) {}

ArgParser& ArgParser::Option(const std::string& name, const std::string& value_name, const std::string& help,
                             const std::string& fallback, bool optional) {
  Spec spec;
  spec.name = name;
  spec.value_name = value_name;
  spec.help = help;
  spec.fallback = fallback;
  spec.optional = optional || !fallback.empty();
  specs_.push_back(spec);
  return *this;
}

ArgParser& ArgParser::Flag(const std::string& name, const std::string& help) {
  Spec spec;
  spec.name = name;
  spec.help = help;
  spec.is_flag = spec.optional = true;
  specs_.push_back(spec);
  return *this;
}

ArgParser& ArgParser::Positional(const std::string& name, const std::string& help) {
  Spec spec;
  spec.name = name;
  spec.help = help;
  spec.positional = true;
  specs_.push_back(spec);
  return *this;
}

ArgParser& ArgParser::Rest(const std::string& name, const std::string& help) {
  rest_name_ = name;
  rest_help_ = help;
  return *this;
}

const ArgParser::Spec* ArgParser::Find(const std::string& name) const {
  for (const Spec& spec : specs_)
    if (spec.name == name) return &spec;
  return nullptr;
}

bool ArgParser::Parse(const std::vector<std::string>& args) {
  size_t next_positional = 0;
  std::vector<const Spec*> positionals;
  for (const Spec& spec : specs_)
    if (spec.positional) positionals.push_back(&spec);
  bool only_positionals = false;  // after "--"
  // The next positional argument, or the rest list, or an error.
  const auto take_positional = [&](const std::string& arg) {
    if (next_positional < positionals.size())
      values_[positionals[next_positional++]->name] = arg;
    else if (!rest_name_.empty())
      rest_values_.push_back(arg);
    else
      Bad("argument", arg, "unexpected argument (see --help)");
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (!only_positionals && arg == "--") {
      only_positionals = true;
      continue;
    }
    if (only_positionals) {
      take_positional(arg);
      continue;
    }
    if (arg == "--help" || arg == "-h") {
      std::fputs(Help().c_str(), stdout);
      return false;
    }
    if (arg.rfind("--", 0) == 0) {
      const auto equals = arg.find('=');
      const std::string name = arg.substr(0, equals);
      const Spec* spec = Find(name);
      if (!spec || spec->positional) Bad(name, "", "unknown option (see --help)");
      if (values_.count(name)) Bad(name, values_[name], "given twice (once is enough)");
      if (spec->is_flag) {
        if (equals != std::string::npos) Bad(name, arg.substr(equals + 1), "this flag takes no value");
        values_[name] = "1";
        continue;
      }
      if (equals != std::string::npos)
        values_[name] = arg.substr(equals + 1);
      else if (i + 1 < args.size())
        values_[name] = args[++i];
      else
        Bad(name, "", "needs a value: " + name + " " + spec->value_name);
      if (values_[name].empty()) Bad(name, "", "an empty value (give " + name + " " + spec->value_name + ")");
      continue;
    }
    if (arg.size() > 1 && arg[0] == '-')
      Bad("argument", arg, "unknown option (see --help; put -- before an argument that starts with -)");
    if (arg.empty()) Bad("argument", "", "an empty argument (see --help)");
    take_positional(arg);
  }
  if (!rest_name_.empty() && rest_values_.empty())
    Bad(rest_name_, "", "missing argument " + rest_name_ + " (give at least one; see --help)");
  for (const Spec& spec : specs_) {
    if (!spec.optional && !values_.count(spec.name)) {
      Bad(spec.name, "",
          spec.positional ? "missing argument " + spec.name + " (see --help)"
                          : "required option is missing (see --help)");
    }
  }
  return true;
}

bool ArgParser::Has(const std::string& name) const {
  const Spec* spec = Find(name);
  return values_.count(name) || (spec && !spec->fallback.empty());
}

bool ArgParser::FlagSet(const std::string& name) const { return values_.count(name) > 0; }

std::string ArgParser::String(const std::string& name) const {
  const auto found = values_.find(name);
  if (found != values_.end()) return found->second;
  const Spec* spec = Find(name);
  WSD_CHECK(spec != nullptr, "undeclared option " + name);
  return spec->fallback;
}

long long ArgParser::Int(const std::string& name) const {
  const std::string text = String(name);
  const ParsedInteger parsed = ParseInteger(text);
  if (!parsed.value) Bad(name, text, parsed.problem);
  return *parsed.value;
}

int ArgParser::Int32(const std::string& name) const {
  const long long value = Int(name);
  if (value < -2147483647LL || value > 2147483647LL) Bad(name, String(name), "integer out of range");
  return static_cast<int>(value);
}

double ArgParser::Double(const std::string& name) const {
  const std::string text = String(name);
  const ParsedNumber parsed = ParseNumber(text);
  if (!parsed.value) Bad(name, text, parsed.problem);
  return *parsed.value;
}

std::string ArgParser::Help() const {
  std::string text = "usage: " + usage_ + "\n\n" + description_ + "\n";
  bool header = false;
  for (const Spec& spec : specs_) {
    if (!header) {
      text += "\narguments and options:\n";
      header = true;
    }
    std::string left = "  " + spec.name + (spec.value_name.empty() ? "" : " " + spec.value_name);
    if (left.size() < 26)
      left.resize(26, ' ');
    else
      left += "\n" + std::string(26, ' ');
    text += left + spec.help;
    if (!spec.fallback.empty()) text += " (default: " + spec.fallback + ")";
    text += "\n";
  }
  if (!rest_name_.empty()) {
    std::string left = "  " + rest_name_ + "...";
    left.resize(std::max<size_t>(left.size(), 26), ' ');
    text += left + rest_help_ + "\n";
  }
  return text +
         "  --help                  this text\n  --                      every argument after it is a positional one\n";
}

void AddRegistryOptions(const RegistryBase& registry, ArgParser* parser) {
  for (const OptionSpec& spec : registry.AllOptions()) {
    // Entries that share an option may differ in its default (agm-hom's --order 4, maxent's 8):
    // then each default is named with its entry.
    std::string owners, defaults;
    bool one_default = true;
    for (const EntrySpec& entry : registry.specs())
      for (const OptionSpec& option : entry.options)
        if (option.name == spec.name) {
          owners += (owners.empty() ? "" : ", ") + entry.Placeholder();
          defaults += (defaults.empty() ? "" : ", ") + entry.Placeholder() + " " + option.fallback;
          one_default = one_default && option.fallback == spec.fallback;
        }
    parser->Option(FlagName(spec.name), "VALUE",
                   owners + ": " + spec.help + " (default " + (one_default ? spec.fallback : defaults) + ")", "", true);
  }
}

std::map<std::string, std::string> RegistryFlags(const RegistryBase& registry, const ArgParser& parser) {
  std::map<std::string, std::string> given;
  for (const OptionSpec& spec : registry.AllOptions())
    if (parser.FlagSet(FlagName(spec.name))) given[spec.name] = parser.String(FlagName(spec.name));
  return given;
}

}  // namespace wsd

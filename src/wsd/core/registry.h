// The back-end registry pattern (docs/architecture.md, "Back-end families and the registry").
//
// Every family (moment back ends, mixture fitters, …) is one Registry<Product>: a list of entries,
// each declaring its name — optionally with a parameter after a colon, "cut:K", "nlopt:ALGORITHM" —
// a help line, its options (type, default, range or choices, help) and a factory. The registry
//  - parses and validates option values from command-line flags, a config node or typed values,
//    and reports a bad one as an InputError naming the file or flag, the key path and the value;
//  - hands the factory plain, valid OptionValues: numerical code never sees where a value came from;
//  - derives Names(), the flags and --help text, the expansion of list-valued config options into
//    one case per combination, and the CSV option columns.
// Families list their entries explicitly (a function building the Registry), because static
// libraries drop self-registering objects at link time.
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "wsd/core/errors.h"

namespace wsd {

class ConfigNode;

enum class OptionType { kInteger, kNumber, kText };

struct OptionSpec {
  std::string name;  // config key (snake_case); the flag is "--" + name with '_' → '-'
  OptionType type = OptionType::kInteger;
  std::string fallback;                                      // the default as a user would write it; empty: required
  double lowest = -std::numeric_limits<double>::infinity();  // inclusive range (integers, numbers)
  double highest = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // the allowed values as text (empty: any in range)
  std::string help;
};

// "--angular-nodes" for "angular_nodes".
std::string FlagName(const std::string& option);

// A typed option value.
using OptionValue = std::variant<long long, double, std::string>;
// An option value as text: integers in decimal, numbers in the shortest form that reads back to the
// same double, text as is.
std::string FormatOptionValue(const OptionValue& value);

// The validated options of one back end, by name (the parameter too, under its spec's name).
class OptionValues {
 public:
  OptionValues() = default;
  OptionValues(std::initializer_list<std::pair<const std::string, OptionValue>> values) : values_(values) {}

  bool Has(const std::string& name) const { return values_.count(name) > 0; }
  // The value of a declared option of the right type (a wrong name or type is a bug: WSD_CHECK).
  long long Int(const std::string& name) const;
  double Number(const std::string& name) const;
  const std::string& Text(const std::string& name) const;
  std::string Format(const std::string& name) const;  // FormatOptionValue, "" when absent
  void Set(const std::string& name, OptionValue value) { values_[name] = std::move(value); }
  const std::map<std::string, OptionValue>& values() const { return values_; }

 private:
  const OptionValue& Get(const std::string& name) const;
  std::map<std::string, OptionValue> values_;
};

// One entry's declaration, without its factory.
struct EntrySpec {
  std::string name;      // before the colon: "cut"
  OptionSpec parameter;  // after the colon; parameter.name empty: takes none ("K" in "cut:K")
  std::string help;
  std::vector<OptionSpec> options;
  // The placeholder name "cut:K", or the name itself.
  std::string Placeholder() const { return parameter.name.empty() ? name : name + ":" + parameter.name; }
};

// A back end chosen by name with validated options: what the factory receives.
struct Selection {
  const EntrySpec* entry = nullptr;
  std::string name;  // canonical: "cut:6", "ceres:lm"
  OptionValues options;
};

// Where option values come from, for error messages: a file or "command line", the key of the
// back-end name ("--backend", "backends[2].name") and the key of each option ("--cells",
// "backends[2].cells").
struct OptionOrigin {
  std::string source = "";
  std::string name_key = "name";
  std::string option_prefix = "";  // config: "backends[2]."; flags: "--" (with '_' → '-')
  std::string Key(const std::string& option) const;
  // Command-line flags: OptionOrigin::Flags("--backend").
  static OptionOrigin Flags(const std::string& name_flag);
  // A config entry: its node's source and path.
  static OptionOrigin Config(const ConfigNode& entry);
};

// An InputError raised by numerical code about one of its options (empty source, key = the
// option's name, or "name" for the back end itself), re-raised naming where the option came from.
[[noreturn]] void RethrowLocated(const InputError& error, const OptionOrigin& origin);

// The family-independent part of a registry.
class RegistryBase {
 public:
  RegistryBase(std::string family, std::vector<EntrySpec> specs);

  // Every name, for help, errors and conformance suites: a text parameter with choices lists each
  // choice ("ceres:lm", "ceres:dogleg"), and the bare name too when the parameter has a default
  // ("ceres"); any other parameter appears as its placeholder ("gauss-legendre:m", "cut:K").
  std::vector<std::string> Names() const;
  const std::vector<EntrySpec>& specs() const { return specs_; }
  // The union of every entry's options, in entry order (first declaration wins): the CLI flags and
  // the CSV option columns.
  std::vector<OptionSpec> AllOptions() const;
  // "  cut:K   help\n      --cells C   help (default: 64; 2 … 4096)\n" for every entry.
  std::string Help() const;

  // From text values (command-line flags: option name → text); unknown options are errors.
  Selection Select(const std::string& name, const std::map<std::string, std::string>& given,
                   const OptionOrigin& origin) const;
  // From typed values (code, tests); defaults fill what is not given.
  Selection Select(const std::string& name, const OptionValues& given = {}) const;
  // From a config entry: a name ("exact") or a map {name: NAME, option: value or [values…], …};
  // one Selection per combination of list-valued options. `extra_keys` are keys the caller handles
  // itself (e.g. "orders"); anything else that is not an option of the entry is an error.
  std::vector<Selection> Expand(const ConfigNode& entry, const std::vector<std::string>& extra_keys = {}) const;
  // As Expand, for a config map holding only options (and `extra_keys`) of the back end `name`
  // chosen by the caller, e.g. the block `em: {components: [12, 36], samples: 100000}`; `origin`
  // names the keys in errors.
  std::vector<Selection> ExpandOptions(const std::string& name, const ConfigNode& options,
                                       const std::vector<std::string>& extra_keys, const OptionOrigin& origin) const;

  // The most cases one config entry may expand to.
  static constexpr long long kMaxCases = 100000;

 protected:
  std::string family_;
  std::vector<EntrySpec> specs_;
};

template <typename Product>
class Registry : public RegistryBase {
 public:
  using Factory = std::function<std::unique_ptr<Product>(const Selection&)>;
  struct Entry {
    EntrySpec spec;
    Factory create;
  };

  Registry(std::string family, std::vector<Entry> entries) : RegistryBase(std::move(family), Specs(entries)) {
    for (Entry& entry : entries) factories_.push_back(std::move(entry.create));
  }

  std::unique_ptr<Product> Create(const Selection& selection) const {
    for (size_t i = 0; i < specs_.size(); ++i)
      if (&specs_[i] == selection.entry) return factories_[i](selection);
    WSD_CHECK(false, "selection from another registry: " + selection.name);
    return nullptr;
  }

 private:
  static std::vector<EntrySpec> Specs(const std::vector<Entry>& entries) {
    std::vector<EntrySpec> specs;
    for (const Entry& entry : entries) specs.push_back(entry.spec);
    return specs;
  }
  std::vector<Factory> factories_;
};

}  // namespace wsd

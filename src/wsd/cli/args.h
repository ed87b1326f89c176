// A small command-line parser for the `wsd` subcommands: long options with values
// ("--order 4" or "--order=4"), flags, positionals (and one trailing list of them), `--` (every
// argument after it is a positional, so a folder named "-x" or "--out" can be given), and a
// generated --help. Options and flags may come anywhere among the positionals. Every bad value —
// an option given twice, an empty value ("--out ''") — is an InputError("command line", "--flag",
// value, problem), which main turns into exit code 2. Numbers are read by the one parser of
// core/parse.h.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "wsd/core/registry.h"

namespace wsd {

class ArgParser {
 public:
  ArgParser(std::string usage, std::string description);

  // An option with a value; `fallback` empty means required (unless `optional`).
  ArgParser& Option(const std::string& name, const std::string& value_name, const std::string& help,
                    const std::string& fallback = "", bool optional = false);
  ArgParser& Flag(const std::string& name, const std::string& help);
  ArgParser& Positional(const std::string& name, const std::string& help);
  // Every positional after the declared ones (at least one): `wsd merge OUT DIR...`.
  ArgParser& Rest(const std::string& name, const std::string& help);

  // Parses; returns false when --help was asked for (the help text is already printed).
  bool Parse(const std::vector<std::string>& args);

  bool Has(const std::string& name) const;  // given on the command line, or has a fallback
  bool FlagSet(const std::string& name) const;
  std::string String(const std::string& name) const;
  long long Int(const std::string& name) const;  // integer (ParseInteger: "1e6" when integral)
  int Int32(const std::string& name) const;      // an integer that fits in int, else an error
  double Double(const std::string& name) const;
  const std::vector<std::string>& RestValues() const { return rest_values_; }
  std::string Help() const;

 private:
  struct Spec {
    std::string name, value_name, help, fallback;
    bool is_flag = false, optional = false, positional = false;
  };
  const Spec* Find(const std::string& name) const;
  std::string usage_, description_;
  std::vector<Spec> specs_;
  std::map<std::string, std::string> values_;
  std::string rest_name_, rest_help_;
  std::vector<std::string> rest_values_;
};

// Declares one optional flag per option of a registry (RegistryBase::AllOptions), e.g. --cells.
void AddRegistryOptions(const RegistryBase& registry, ArgParser* parser);
// The registry's option flags that were given, option name → text, for RegistryBase::Select.
std::map<std::string, std::string> RegistryFlags(const RegistryBase& registry, const ArgParser& parser);

}  // namespace wsd

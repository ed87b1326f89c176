#include "wsd/moments/moment_backend.h"

#include <functional>

#include "wsd/core/errors.h"
#include "wsd/moments/exact_backend.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {
namespace {

// A back end's entry in the factory: the name before ':' and, when it takes one, the meaning of
// the parameter after it (e.g. "cut" with parameter "K").
struct BackendEntry {
  std::string name;
  std::string parameter;  // empty: takes no parameter
  std::function<std::unique_ptr<MomentBackend>(const std::string& parameter, const MomentOptions&)> create;
};

[[noreturn]] void FailOption(const MomentOptions& options, const std::string& key, const std::string& value,
                             const std::string& problem) {
  throw InputError(options.source, options.key_prefix + key, value, problem);
}

std::unique_ptr<MomentBackend> CreateMonteCarlo(const std::string&, const MomentOptions& options) {
  if (options.samples < 1) FailOption(options, "samples", ToText(options.samples), "must be at least 1");
  Sampler sampler;
  if (options.sampler == "pseudo") sampler = Sampler::kPseudo;
  else if (options.sampler == "sobol") sampler = Sampler::kSobol;
  else FailOption(options, "sampler", options.sampler, "unknown sampler (valid: pseudo, sobol)");
  return std::make_unique<MonteCarloBackend>(options.samples, options.seed, sampler);
}

const std::vector<BackendEntry>& Registry() {
  static const std::vector<BackendEntry> entries = {
      {"exact", "", [](const std::string&, const MomentOptions&) { return std::make_unique<ExactBackend>(); }},
      {"monte-carlo", "", CreateMonteCarlo},
  };
  return entries;
}

std::string ValidNames() {
  std::string text;
  for (const std::string& name : MomentBackend::Names()) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

std::vector<std::string> MomentBackend::Names() {
  std::vector<std::string> names;
  for (const BackendEntry& entry : Registry())
    names.push_back(entry.parameter.empty() ? entry.name : entry.name + ":" + entry.parameter);
  return names;
}

std::unique_ptr<MomentBackend> MomentBackend::Create(const std::string& name, const MomentOptions& options) {
  const auto colon = name.find(':');
  const std::string base = name.substr(0, colon);
  const std::string parameter = colon == std::string::npos ? "" : name.substr(colon + 1);
  for (const BackendEntry& entry : Registry()) {
    if (entry.name != base) continue;
    if (entry.parameter.empty() != parameter.empty()) {
      FailOption(options, "backend", name,
                 entry.parameter.empty() ? "'" + base + "' takes no parameter"
                                         : "'" + base + "' needs a parameter: " + base + ":" + entry.parameter);
    }
    return entry.create(parameter, options);
  }
  FailOption(options, "backend", name, "unknown moment back end (valid: " + ValidNames() + ")");
}

void ValidateMomentOrder(long long order, const std::string& source, const std::string& key) {
  if (order < 1 || order > kMaxMomentOrder) {
    throw InputError(source, key, ToText(order),
                     "moment order must be between 1 and " + std::to_string(kMaxMomentOrder) +
                         " (the supported maximum)");
  }
}

}  // namespace wsd

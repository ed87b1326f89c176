#include "wsd/moments/moment_backend.h"

#include <algorithm>
#include <functional>

#include "wsd/core/errors.h"
#include "wsd/moments/convolution_backend.h"
#include "wsd/moments/cut_backend.h"
#include "wsd/moments/cut_joint_backend.h"
#include "wsd/moments/cut_rules.h"
#include "wsd/moments/exact_backend.h"
#include "wsd/moments/gauss_legendre_backend.h"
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

// The key of an option as the user wrote it: "--angular-nodes" on the command line, else
// "<prefix>angular_nodes" (a config entry).
std::string OptionKey(const MomentOptions& options, std::string key) {
  if (options.key_prefix == "--") std::replace(key.begin(), key.end(), '_', '-');
  return options.key_prefix + key;
}

// A short decimal count ("8"), or -1 for anything else.
int ParseCount(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 6 &&
                      std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  return digits ? std::stoi(text) : -1;
}

// The integer after ':' in a back-end name, within [lowest, highest].
int IntegerParameter(const MomentOptions& options, const std::string& name, const std::string& parameter,
                     int lowest, int highest) {
  const int value = ParseCount(parameter);
  if (value < lowest || value > highest) {
    FailOption(options, "backend", name + ":" + parameter,
               "the parameter must be an integer from " + std::to_string(lowest) + " to " + std::to_string(highest));
  }
  return value;
}

// cut:K and cut-joint:K take K among the CUT orders of the rule table.
int CutOrder(const MomentOptions& options, const std::string& name, const std::string& parameter) {
  const std::vector<int> orders = CutOrders();
  std::string valid;
  for (int order : orders) valid += (valid.empty() ? "" : ", ") + std::to_string(order);
  const int order = ParseCount(parameter);
  if (std::find(orders.begin(), orders.end(), order) == orders.end()) {
    FailOption(options, "backend", name + ":" + parameter, "no CUT rule of order " + parameter + " (valid K: " + valid + ")");
  }
  return order;
}

std::unique_ptr<MomentBackend> CreateGaussLegendre(const std::string& parameter, const MomentOptions& options) {
  return std::make_unique<GaussLegendreBackend>(IntegerParameter(options, "gauss-legendre", parameter, 1, 1000));
}

std::unique_ptr<MomentBackend> CreateCut(const std::string& parameter, const MomentOptions& options) {
  const int order = CutOrder(options, "cut", parameter);
  return std::make_unique<CutBackend>(order, FindCutRule(order, 1));
}

std::unique_ptr<MomentBackend> CreateCutJoint(const std::string& parameter, const MomentOptions& options) {
  return std::make_unique<CutJointBackend>(CutOrder(options, "cut-joint", parameter), options);
}

std::unique_ptr<MomentBackend> CreateConvolution(const std::string&, const MomentOptions& options) {
  const std::string cells_key = OptionKey(options, "cells"), nodes_key = OptionKey(options, "angular_nodes");
  if (options.cells < 2 || options.cells > 4096)
    throw InputError(options.source, cells_key, ToText(options.cells), "grid cells per axis must be from 2 to 4096");
  if (options.angular_nodes < 0 || options.angular_nodes > 100000)
    throw InputError(options.source, nodes_key, ToText(options.angular_nodes),
                     "angular nodes must be from 1 to 100000 (or 0 for automatic)");
  return std::make_unique<ConvolutionBackend>(options.cells, options.angular_nodes, options.source, cells_key,
                                              nodes_key);
}

const std::vector<BackendEntry>& Registry() {
  static const std::vector<BackendEntry> entries = {
      {"exact", "", [](const std::string&, const MomentOptions&) { return std::make_unique<ExactBackend>(); }},
      {"monte-carlo", "", CreateMonteCarlo},
      {"gauss-legendre", "m", CreateGaussLegendre},
      {"cut", "K", CreateCut},
      {"cut-joint", "K", CreateCutJoint},
      {"convolution", "", CreateConvolution},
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

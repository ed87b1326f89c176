#include "wsd/gmm/mixture_fitter.h"

#include <algorithm>

#include "wsd/core/errors.h"
#include "wsd/gmm/ceres_fitter.h"
#include "wsd/gmm/moment_residual.h"
#include "wsd/gmm/nlopt_fitter.h"

namespace wsd {
namespace {

std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

std::vector<std::string> MixtureFitter::Names() {
  std::vector<std::string> names = {"ceres", "ceres:dogleg"};
  for (const std::string& algorithm : NloptAlgorithmNames()) names.push_back("nlopt:" + algorithm);
  return names;
}

std::unique_ptr<MixtureFitter> MixtureFitter::Create(const std::string& name, const FitOptions& options) {
  const std::string key = options.key_prefix + "fitter";
  if (options.max_iterations < 1) {
    throw InputError(options.source, options.key_prefix + "max_iterations", ToText(options.max_iterations), "must be >= 1");
  }
  if (options.max_evaluations < 1) {
    throw InputError(options.source, options.key_prefix + "max_evaluations", ToText(options.max_evaluations), "must be >= 1");
  }
  if (!(options.min_cholesky_diagonal >= 0.0 && options.min_cholesky_diagonal < 1.0)) {
    throw InputError(options.source, options.key_prefix + "min_cholesky_diagonal", ToText(options.min_cholesky_diagonal),
                     "must be in [0, 1) (standardised coordinates)");
  }
  if (!(options.function_tolerance > 0.0)) {
    throw InputError(options.source, options.key_prefix + "function_tolerance", ToText(options.function_tolerance), "must be > 0");
  }
  for (double weight : options.order_weights) {
    if (!(weight > 0.0)) throw InputError(options.source, options.key_prefix + "order_weights", ToText(weight), "each must be > 0");
  }
  if (name == "ceres" || name == "ceres:lm") return std::make_unique<CeresFitter>(options, false);
  if (name == "ceres:dogleg") return std::make_unique<CeresFitter>(options, true);
  if (name.rfind("nlopt:", 0) == 0) {
    const std::string algorithm = name.substr(6);
    const std::vector<std::string> algorithms = NloptAlgorithmNames();
    if (std::find(algorithms.begin(), algorithms.end(), algorithm) == algorithms.end()) {
      throw InputError(options.source, key, name, "unknown NLopt algorithm; valid: " + JoinNames(algorithms));
    }
    return std::make_unique<NloptFitter>(options, algorithm);
  }
  throw InputError(options.source, key, name, "unknown fitter; valid: " + JoinNames(Names()));
}

std::vector<double> MixtureFitter::OrderWeights(const FitOptions& options, int order) {
  if (options.order_weights.empty()) return DefaultOrderWeights(order);
  if (static_cast<int>(options.order_weights.size()) != order) {
    throw InputError(options.source, options.key_prefix + "order_weights", ToText(options.order_weights.size()) + " values",
                     "expected one weight per moment order 1 … " + ToText(order));
  }
  return options.order_weights;
}

}  // namespace wsd

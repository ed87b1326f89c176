#include "wsd/gmm/mixture_fitter.h"

#include "wsd/core/errors.h"
#include "wsd/gmm/ceres_fitter.h"
#include "wsd/gmm/nlopt_fitter.h"

namespace wsd {
namespace {

std::vector<OptionSpec> FitOptionSpecs() {
  const FitOptions defaults;
  return {{"max_iterations",
           OptionType::kInteger,
           std::to_string(defaults.max_iterations),
           1,
           1e7,
           {},
           "solver iterations (nlopt gradient-based: objective evaluations)"},
          {"max_evaluations",
           OptionType::kInteger,
           std::to_string(defaults.max_evaluations),
           1,
           1e9,
           {},
           "objective evaluations of a derivative-free nlopt algorithm"},
          {"function_tolerance",
           OptionType::kNumber,
           FormatOptionValue(defaults.function_tolerance),
           1e-300,
           1,
           {},
           "stop when the residual changes by less than this fraction"},
          {"min_cholesky_diagonal",
           OptionType::kNumber,
           FormatOptionValue(defaults.min_cholesky_diagonal),
           0,
           0.999,
           {},
           "lower bound on every Cholesky diagonal entry, standardised coordinates"}};
}

FitOptions FitOptionsOf(const OptionValues& values) {
  FitOptions options;
  options.max_iterations = static_cast<int>(values.Int("max_iterations"));
  options.max_evaluations = static_cast<int>(values.Int("max_evaluations"));
  options.function_tolerance = values.Number("function_tolerance");
  options.min_cholesky_diagonal = values.Number("min_cholesky_diagonal");
  return options;
}

Registry<MixtureFitter> Build() {
  using Entry = Registry<MixtureFitter>::Entry;
  std::vector<Entry> entries;
  entries.push_back({{"ceres",
                      {"METHOD", OptionType::kText, "lm", 0, 0, {"lm", "dogleg"}, "trust-region strategy"},
                      "Ceres, automatic differentiation: Levenberg-Marquardt (lm) or dogleg",
                      FitOptionSpecs()},
                     [](const Selection& selection) {
                       return std::make_unique<CeresFitter>(FitOptionsOf(selection.options),
                                                            selection.options.Text("METHOD") == "dogleg");
                     }});
  entries.push_back({{"nlopt",
                      {"ALGORITHM", OptionType::kText, "", 0, 0, NloptAlgorithmNames(), "NLopt algorithm"},
                      "NLopt, gradients from the same templated residual (LD_*) or derivative-free (LN_*)",
                      FitOptionSpecs()},
                     [](const Selection& selection) {
                       return std::make_unique<NloptFitter>(FitOptionsOf(selection.options),
                                                            selection.options.Text("ALGORITHM"));
                     }});
  return Registry<MixtureFitter>("fitter", std::move(entries));
}

}  // namespace

const Registry<MixtureFitter>& MixtureFitters() {
  static const Registry<MixtureFitter> registry = Build();
  return registry;
}

std::vector<std::string> MixtureFitter::Names() { return MixtureFitters().Names(); }

std::unique_ptr<MixtureFitter> MixtureFitter::Create(const std::string& name, const FitOptions& options) {
  const OptionValues values = {{"max_iterations", static_cast<long long>(options.max_iterations)},
                               {"max_evaluations", static_cast<long long>(options.max_evaluations)},
                               {"function_tolerance", options.function_tolerance},
                               {"min_cholesky_diagonal", options.min_cholesky_diagonal}};
  return MixtureFitters().Create(MixtureFitters().Select(name, values));
}

}  // namespace wsd

#include "wsd/moments/moment_backend.h"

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

// The `weight` option of the back ends that can weigh their samples or nodes (pose_weight.h).
OptionSpec WeightOption() {
  return {"weight",
          OptionType::kText,
          "none",
          0,
          0,
          SampleWeightNames(),
          "weigh each configuration by its manipulability sqrt(det(J J^T)) (reachability, docs/mathematics.md)"};
}

SampleWeight WeightOf(const Selection& selection) {
  return ParseSampleWeight(selection.options.Text("weight"), "", "weight");
}

// K of cut:K and cut-joint:K: one of the CUT orders of the rule table.
OptionSpec CutOrderParameter() {
  OptionSpec spec{"K", OptionType::kInteger, "", 1, 1000, {}, "CUT rule order"};
  for (int order : CutOrders()) spec.choices.push_back(std::to_string(order));
  return spec;
}

Registry<MomentBackend> Build() {
  using Entry = Registry<MomentBackend>::Entry;
  const OptionSpec none;
  std::vector<Entry> entries;
  entries.push_back({{"exact", none, "the exact recursion with closed-form characteristic functions", {}},
                     [](const Selection&) { return std::make_unique<ExactBackend>(); }});
  entries.push_back(
      {{"monte-carlo",
        none,
        "sample moments of N joint samples, with standard errors",
        {{"samples", OptionType::kInteger, "100000", 1, 1e11, {}, "number of samples N"},
         {"seed", OptionType::kInteger, "1", 0, 9.2e18, {}, "seed of the generator (sobol: of its random shift)"},
         {"sampler", OptionType::kText, "pseudo", 0, 0, {"pseudo", "sobol"}, "pseudo-random or Sobol points"},
         WeightOption()}},
       [](const Selection& selection) {
         const OptionValues& o = selection.options;
         return std::make_unique<MonteCarloBackend>(o.Int("samples"), static_cast<std::uint64_t>(o.Int("seed")),
                                                    o.Text("sampler") == "sobol" ? Sampler::kSobol : Sampler::kPseudo,
                                                    WeightOf(selection));
       }});
  entries.push_back({{"gauss-legendre",
                      {"m", OptionType::kInteger, "", 1, 1000, {}, "nodes per joint"},
                      "the recursion with an m-node Gauss-Legendre rule per joint (weighted: the m^n tensor rule)",
                      {WeightOption()}},
                     [](const Selection& selection) {
                       return std::make_unique<GaussLegendreBackend>(static_cast<int>(selection.options.Int("m")),
                                                                     WeightOf(selection));
                     }});
  entries.push_back({{"cut", CutOrderParameter(), "the recursion with a 1-D CUT rule of order K per joint", {}},
                     [](const Selection& selection) {
                       const int order = static_cast<int>(selection.options.Int("K"));
                       return std::make_unique<CutBackend>(order, FindCutRule(order, 1));
                     }});
  entries.push_back(
      {{"cut-joint", CutOrderParameter(), "one n-D CUT rule of order K over the joint box", {WeightOption()}},
       [](const Selection& selection) {
         return std::make_unique<CutJointBackend>(static_cast<int>(selection.options.Int("K")), WeightOf(selection));
       }});
  entries.push_back(
      {{"convolution",
        none,
        "moments of a grid density pushed from tip to base",
        {{"cells", OptionType::kInteger, "64", 2, 4096, {}, "grid cells per axis"},
         {"angular_nodes", OptionType::kInteger, "0", 0, 100000, {}, "nodes per joint angle (0: from the order)"}}},
       [](const Selection& selection) {
         const OptionValues& o = selection.options;
         return std::make_unique<ConvolutionBackend>(static_cast<int>(o.Int("cells")),
                                                     static_cast<int>(o.Int("angular_nodes")));
       }});
  return Registry<MomentBackend>("moment back end", std::move(entries));
}

}  // namespace

const Registry<MomentBackend>& MomentBackends() {
  static const Registry<MomentBackend> registry = Build();
  return registry;
}

std::vector<std::string> MomentBackend::Names() { return MomentBackends().Names(); }

std::unique_ptr<MomentBackend> MomentBackend::Create(const std::string& name, const OptionValues& options) {
  return MomentBackends().Create(MomentBackends().Select(name, options));
}

void ValidateMomentOrder(long long order, const std::string& source, const std::string& key) {
  if (order < 1 || order > kMaxMomentOrder) {
    throw InputError(
        source, key, ToText(order),
        "moment order must be between 1 and " + std::to_string(kMaxMomentOrder) + " (the supported maximum)");
  }
}

}  // namespace wsd

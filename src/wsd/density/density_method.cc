#include "wsd/density/density_method.h"

#include <limits>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/monomials.h"
#include "wsd/core/resource_limits.h"
#include "wsd/core/timing.h"
#include "wsd/gmm/mixture_fitter.h"
#include "wsd/moments/moment_cost.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {
namespace {

constexpr double kHistogramPseudocount = 0.5;
constexpr double kMaxInteger = 9.2e18;                                  // below 2^63
constexpr double kUnbounded = std::numeric_limits<double>::infinity();  // checked by the method

// agm-hom, gaussian, batch, em: the gmm family's DensitySpec, built and validated by gmm.
class MixtureMethod : public DensityMethod {
 public:
  explicit MixtureMethod(const Selection& selection) : DensityMethod(selection) {
    const OptionValues& o = selection.options;
    spec_.method = selection.entry->name;
    if (o.Has("order")) spec_.order = static_cast<int>(o.Int("order"));
    if (o.Has("depth")) spec_.depth = static_cast<int>(o.Int("depth"));
    if (o.Has("fitter")) spec_.fitter = o.Text("fitter");
    if (o.Has("beta")) spec_.beta = o.Number("beta");
    if (o.Has("batches")) spec_.batches = static_cast<int>(o.Int("batches"));
    if (o.Has("components")) spec_.components = static_cast<int>(o.Int("components"));
    if (o.Has("samples")) spec_.samples = o.Int("samples");
    if (o.Has("seed")) spec_.seed = static_cast<std::uint64_t>(o.Int("seed"));
  }

  void Validate(const Chain& chain) const override { ValidateDensitySpec(chain, spec_); }
  std::optional<DensitySpec> MixtureSpec() const override { return spec_; }
  DensityEstimate Estimate(const Chain& chain, const Eigen::MatrixXd*) const override {
    DensityEstimate estimate;
    estimate.mixture = BuildWorkspaceDensity(chain, spec_);
    estimate.seconds = estimate.mixture->seconds;
    return estimate;
  }

 private:
  DensitySpec spec_;
};

class HistogramMethod : public DensityMethod {
 public:
  explicit HistogramMethod(const Selection& selection)
      : DensityMethod(selection),
        cells_(static_cast<int>(selection.options.Int("cells"))),
        samples_(selection.options.Int("samples")),
        seed_(static_cast<std::uint64_t>(selection.options.Int("seed"))) {}

  void Validate(const Chain& chain) const override {
    RequireSpatialWorkspace(chain, "", "robot");
    CheckResources(SampleWorkspaceCost(chain, static_cast<double>(samples_)), "", "samples", ToText(samples_),
                   "histogram samples of " + chain.name());
  }
  std::optional<DensitySpec> MixtureSpec() const override { return std::nullopt; }
  DensityEstimate Estimate(const Chain& chain, const Eigen::MatrixXd* support) const override {
    const Stopwatch watch;
    const Eigen::MatrixXd samples = SampleWorkspace(chain, samples_, seed_);
    DensityEstimate estimate;
    estimate.grid = GridDensity::FromSamplesOnGrid(
        samples, GridDensity::FromSamples(support != nullptr ? *support : samples, cells_, 0.0), kHistogramPseudocount);
    estimate.seconds = watch.Seconds();
    return estimate;
  }

 private:
  int cells_;
  long long samples_;
  std::uint64_t seed_;
};

OptionSpec SamplesOption(double highest, const std::string& help) {
  return {"samples", OptionType::kInteger, "200000", 1, highest, {}, help};
}

OptionSpec SeedOption(const std::string& help) { return {"seed", OptionType::kInteger, "1", 0, kMaxInteger, {}, help}; }

Registry<DensityMethod> Build() {
  using Entry = Registry<DensityMethod>::Entry;
  const OptionSpec none;
  const auto mixture = [](const Selection& selection) { return std::make_unique<MixtureMethod>(selection); };
  std::string fitters;
  for (const std::string& name : MixtureFitter::Names()) fitters += (fitters.empty() ? "" : ", ") + name;
  std::vector<Entry> entries;
  entries.push_back({{"agm-hom",
                      none,
                      "exact moments, then AGM-HOM: (2r)^depth Gaussians fitted to them",
                      {{"order", OptionType::kInteger, "4", 2, kMaxMomentOrder, {}, "moment order D"},
                       {"depth", OptionType::kInteger, "2", 1, 4, {}, "split and fit levels s"},
                       {"fitter", OptionType::kText, "ceres", 0, 0, {}, "mixture fitter: " + fitters},
                       {"beta", OptionType::kNumber, "0.5", -kUnbounded, kUnbounded, {}, "split factor in (0, 1)"}}},
                     mixture});
  entries.push_back({{"gaussian", none, "one Gaussian with the exact mean and covariance", {}}, mixture});
  entries.push_back({{"batch",
                      none,
                      "the batch mixture: one Gaussian per joint-batch cell",
                      {{"batches", OptionType::kInteger, "2", 1, 1000, {}, "batches per joint b (b^n components)"}}},
                     mixture});
  entries.push_back({{"em",
                      none,
                      "EM on Monte Carlo samples of the workspace",
                      {{"components", OptionType::kInteger, "36", 1, 1e6, {}, "mixture components K"},
                       SamplesOption(kMaxHeldSamples, "Monte Carlo training samples"),
                       SeedOption("seed of the training samples and of k-means++")}},
                     mixture});
  entries.push_back({{"histogram",
                      none,
                      "a grid histogram of Monte Carlo samples (pseudocount 1/2 per cell); no mixture",
                      {{"cells", OptionType::kInteger, "32", 1, 256, {}, "grid cells per axis"},
                       SamplesOption(kMaxInteger, "Monte Carlo samples (bounded by the memory limit)"),
                       SeedOption("seed of the samples")}},
                     [](const Selection& selection) { return std::make_unique<HistogramMethod>(selection); }});
  return Registry<DensityMethod>("density method", std::move(entries));
}

}  // namespace

long long DensityEstimate::components() const { return mixture ? mixture->mixture.size() : grid->cell_count(); }

Eigen::VectorXd DensityEstimate::LogDensities(const Eigen::MatrixXd& points) const {
  return mixture ? mixture->mixture.LogDensities(points) : grid->LogDensities(points);
}

const Registry<DensityMethod>& DensityMethods() {
  static const Registry<DensityMethod> registry = Build();
  return registry;
}

DensitySpec DensitySpecFromConfig(const ConfigNode& node, const Chain& chain) {
  if (node.IsNull()) {
    DensitySpec spec;
    ValidateDensitySpec(chain, spec);
    return spec;
  }
  if (!node.IsMap()) node.Fail("density is a map {method: agm-hom | gaussian | batch | em, options...}");
  const std::string prefix = node.path().empty() ? "" : node.path() + ".";
  const OptionOrigin origin{node.source(), prefix + "method", prefix};
  const std::string name = node.Has("method") ? node["method"].AsString() : "agm-hom";
  const std::vector<Selection> cases = DensityMethods().ExpandOptions(name, node, {"method"}, origin);
  if (cases.size() != 1) node.Fail("one density: a list of option values is for experiments");
  const std::unique_ptr<DensityMethod> method = DensityMethods().Create(cases.front());
  const std::optional<DensitySpec> spec = method->MixtureSpec();
  if (!spec) {
    throw InputError(node.source(), origin.name_key, name,
                     "gives no Gaussian mixture; a density map needs one of agm-hom, gaussian, batch, em");
  }
  try {
    method->Validate(chain);
  } catch (const InputError& error) {
    RethrowLocated(error, origin);
  }
  return *spec;
}

}  // namespace wsd

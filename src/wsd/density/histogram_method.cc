#include "wsd/density/histogram_method.h"

#include "wsd/core/errors.h"
#include "wsd/core/resource_limits.h"
#include "wsd/core/timing.h"
#include "wsd/density/grid_density.h"
#include "wsd/moments/moment_cost.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {
namespace {

constexpr double kHistogramPseudocount = 0.5;
constexpr double kMaxInteger = 9.2e18;  // below 2^63

class Histogram : public DensityMethod {
 public:
  explicit Histogram(const Selection& selection)
      : DensityMethod(selection),
        cells_(static_cast<int>(selection.options.Int("cells"))),
        samples_(selection.options.Int("samples")),
        seed_(static_cast<std::uint64_t>(selection.options.Int("seed"))) {}

  bool WritesFile() const override { return false; }  // a grid has no density file format

  void Validate(const Chain& chain) const override {
    RequireSpatialWorkspace(chain, "", "robot");
    CheckResources(SampleWorkspaceCost(chain, static_cast<double>(samples_)), "", "samples", ToText(samples_),
                   "histogram samples of " + chain.name());
  }

  DensityEstimate Estimate(const Chain& chain, const Eigen::MatrixXd* support) const override {
    const Stopwatch watch;
    const Eigen::MatrixXd samples = SampleWorkspace(chain, samples_, seed_);
    DensityEstimate estimate;
    estimate.density = std::make_shared<GridDensity>(GridDensity::FromSamplesOnGrid(
        samples, GridDensity::FromSamples(support != nullptr ? *support : samples, cells_, 0.0),
        kHistogramPseudocount));
    estimate.seconds = watch.Seconds();
    return estimate;
  }

 private:
  int cells_;
  long long samples_;
  std::uint64_t seed_;
};

}  // namespace

DensityMethodEntry HistogramMethod() {
  return {{"histogram",
           {},
           "a grid histogram of Monte Carlo samples (pseudocount 1/2 per cell)",
           {{"cells", OptionType::kInteger, "32", 1, 256, {}, "grid cells per axis"},
            SamplesOption(kMaxInteger, "Monte Carlo samples (bounded by the memory limit)"),
            SeedOption("seed of the samples")}},
          [](const Selection& selection) { return std::make_unique<Histogram>(selection); }};
}

}  // namespace wsd

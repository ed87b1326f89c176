#include "wsd/density/histogram_method.h"

#include "wsd/core/errors.h"
#include "wsd/core/resource_limits.h"
#include "wsd/core/timing.h"
#include "wsd/density/grid_density.h"
#include "wsd/kinematics/pose_weight.h"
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
        seed_(static_cast<std::uint64_t>(selection.options.Int("seed"))),
        weighted_(selection.options.Text("weight") == "manipulability") {}

  bool WritesFile() const override { return false; }  // a grid has no density file format

  void Validate(const Chain& chain) const override {
    RequireSpatialWorkspace(chain, "", "robot");
    if (weighted_) RequireWeightableChain(chain, "", "weight");
    CheckResources(SampleWorkspaceCost(chain, static_cast<double>(samples_)), "", "samples", ToText(samples_),
                   "histogram samples of " + chain.name());
  }

  DensityEstimate Estimate(const Chain& chain, const Eigen::MatrixXd* support) const override {
    const Stopwatch watch;
    Eigen::VectorXd weights;
    const Eigen::MatrixXd samples = SampleWorkspace(chain, samples_, seed_, weighted_ ? &weights : nullptr);
    DensityEstimate estimate;
    estimate.density = std::make_shared<GridDensity>(GridDensity::FromSamplesOnGrid(
        samples, GridDensity::FromSamples(support != nullptr ? *support : samples, cells_, 0.0), kHistogramPseudocount,
        weighted_ ? &weights : nullptr));
    if (weighted_) estimate.solution_count_scale = JointBoxVolume(chain) * weights.mean() / RotationGroupVolume(chain);
    estimate.seconds = watch.Seconds();
    return estimate;
  }

 private:
  int cells_;
  long long samples_;
  std::uint64_t seed_;
  bool weighted_;
};

}  // namespace

DensityMethodEntry HistogramMethod() {
  return {{"histogram",
           {},
           "a grid histogram of Monte Carlo samples (pseudocount 1/2 per cell)",
           {{"cells", OptionType::kInteger, "32", 1, 256, {}, "grid cells per axis"},
            SamplesOption(kMaxInteger, "Monte Carlo samples (bounded by the memory limit)"),
            SeedOption("seed of the samples"),
            {"weight", OptionType::kText, "none", 0, 0, SampleWeightNames(),
             "manipulability: the histogram of the weighted samples (the reachability density)"}}},
          [](const Selection& selection) { return std::make_unique<Histogram>(selection); }};
}

}  // namespace wsd

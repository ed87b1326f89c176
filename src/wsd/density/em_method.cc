#include "wsd/density/em_method.h"

#include "wsd/core/errors.h"
#include "wsd/core/resource_limits.h"
#include "wsd/core/timing.h"
#include "wsd/gmm/em.h"
#include "wsd/kinematics/pose_weight.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {
namespace {

class Em : public DensityMethod {
 public:
  explicit Em(const Selection& selection)
      : DensityMethod(selection),
        samples_(selection.options.Int("samples")),
        weighted_(selection.options.Text("weight") == "manipulability") {
    options_.components = static_cast<int>(selection.options.Int("components"));
    options_.seed = static_cast<std::uint64_t>(selection.options.Int("seed"));
  }

  void Validate(const Chain& chain) const override {
    RequireSpatialWorkspace(chain, "", "robot");
    if (weighted_) RequireWeightableChain(chain, "", "weight");
    if (samples_ < options_.components)
      throw InputError("", "samples", ToText(samples_), "must be >= the component count");
    CheckResources(EmCost(static_cast<double>(samples_), options_.components, chain.task_dim()), "", "components",
                   ToText(options_.components),
                   "EM with " + ToText(options_.components) + " components on " + ToText(samples_) + " samples");
  }

  DensityEstimate Estimate(const Chain& chain, const Eigen::MatrixXd*) const override {
    const Stopwatch watch;
    Eigen::VectorXd weights;
    const Eigen::MatrixXd samples = SampleWorkspace(chain, samples_, options_.seed, weighted_ ? &weights : nullptr);
    EmResult em = FitEm(samples, options_, weighted_ ? &weights : nullptr);
    DensityEstimate estimate;
    estimate.iterations = em.iterations;
    estimate.converged = em.converged;
    estimate.termination = em.converged ? "CONVERGENCE" : "NO_CONVERGENCE";
    estimate.density = std::make_shared<MixtureDensity>(std::move(em.mixture));
    if (weighted_) estimate.solution_count_scale = JointBoxVolume(chain) * weights.mean() / RotationGroupVolume(chain);
    estimate.seconds = watch.Seconds();
    return estimate;
  }

 private:
  long long samples_;
  bool weighted_;
  EmOptions options_;
};

}  // namespace

DensityMethodEntry EmMethod() {
  return {{"em",
           {},
           "EM on Monte Carlo samples of the workspace",
           {{"components", OptionType::kInteger, "36", 1, 1e6, {}, "mixture components K"},
            SamplesOption(kMaxHeldSamples, "Monte Carlo training samples"),
            SeedOption("seed of the training samples and of k-means++"),
            {"weight", OptionType::kText, "none", 0, 0, SampleWeightNames(),
             "manipulability: EM on the weighted samples (the reachability density)"}}},
          [](const Selection& selection) { return std::make_unique<Em>(selection); }};
}

}  // namespace wsd

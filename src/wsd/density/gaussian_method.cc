#include "wsd/density/gaussian_method.h"

#include "wsd/core/timing.h"
#include "wsd/gmm/agm_hom.h"
#include "wsd/moments/moment_recursion.h"

namespace wsd {
namespace {

class Gaussian : public DensityMethod {
 public:
  using DensityMethod::DensityMethod;
  int matched_order() const override { return 2; }
  void Validate(const Chain& chain) const override { RequireSpatialWorkspace(chain, "", "robot"); }
  DensityEstimate Estimate(const Chain& chain, const Eigen::MatrixXd*) const override {
    const Stopwatch watch;
    const MomentSet moments = ChainMoments(chain, 2, UniformCharacteristics(chain, 2));
    DensityEstimate estimate;
    estimate.density = std::make_shared<MixtureDensity>(MomentGaussian(moments));
    estimate.seconds = watch.Seconds();
    return estimate;
  }
};

}  // namespace

DensityMethodEntry GaussianMethod() {
  return {{"gaussian", {}, "one Gaussian with the exact mean and covariance", {}},
          [](const Selection& selection) { return std::make_unique<Gaussian>(selection); }};
}

}  // namespace wsd

#include "wsd/density/agm_hom_method.h"

#include <limits>

#include "wsd/core/timing.h"
#include "wsd/gmm/agm_hom.h"
#include "wsd/gmm/mixture_fitter.h"
#include "wsd/gmm/splitting.h"
#include "wsd/moments/moment_backend.h"
#include "wsd/moments/moment_recursion.h"

namespace wsd {
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();  // β: checked by ValidateSplitBeta

class AgmHom : public DensityMethod {
 public:
  explicit AgmHom(const Selection& selection) : DensityMethod(selection) {
    const OptionValues& o = selection.options;
    order_ = static_cast<int>(o.Int("order"));
    options_.depth = static_cast<int>(o.Int("depth"));
    options_.fitter = o.Text("fitter");
    options_.beta = o.Number("beta");
  }

  int matched_order() const override { return order_; }

  void Validate(const Chain& chain) const override {
    ValidateMomentOrder(order_, "", "order");
    ValidateSplitBeta(options_.beta, "", "beta");
    CreateFitter(options_.fitter, options_.fit);
    RequireSpatialWorkspace(chain, "", "robot");
  }

  DensityEstimate Estimate(const Chain& chain, const Eigen::MatrixXd*) const override {
    const Stopwatch watch;
    const MomentSet moments = ChainMoments(chain, order_, UniformCharacteristics(chain, order_));
    AgmHomResult fit = FitAgmHom(moments, options_);
    DensityEstimate estimate;
    for (const FitSummary& summary : fit.fits) {
      estimate.iterations += summary.iterations;
      estimate.converged = estimate.converged && summary.converged;
    }
    estimate.termination = fit.fits.back().termination;
    estimate.initial_residual = fit.fits.back().initial_residual;
    estimate.final_residual = fit.fits.back().final_residual;
    estimate.initial_split = std::move(fit.initial_split);
    estimate.density = std::make_shared<MixtureDensity>(std::move(fit.mixture));
    estimate.seconds = watch.Seconds();
    return estimate;
  }

 private:
  int order_ = 4;
  AgmHomOptions options_;
};

}  // namespace

DensityMethodEntry AgmHomMethod() {
  std::string fitters;
  for (const std::string& name : MixtureFitter::Names()) fitters += (fitters.empty() ? "" : ", ") + name;
  return {{"agm-hom",
           {},
           "exact moments, then AGM-HOM: (2r)^depth Gaussians fitted to them",
           // Declared fitter first: a `methods:` entry expands fitter × order × depth, fitter outermost.
           {{"fitter", OptionType::kText, "ceres", 0, 0, {}, "mixture fitter: " + fitters},
            {"order", OptionType::kInteger, "4", 2, kMaxMomentOrder, {}, "moment order D"},
            {"depth", OptionType::kInteger, "2", 1, 4, {}, "split and fit levels s"},
            {"beta", OptionType::kNumber, "0.5", -kUnbounded, kUnbounded, {}, "split factor in (0, 1)"}}},
          [](const Selection& selection) { return std::make_unique<AgmHom>(selection); }};
}

}  // namespace wsd

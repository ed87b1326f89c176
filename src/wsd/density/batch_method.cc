#include "wsd/density/batch_method.h"

#include "wsd/core/timing.h"
#include "wsd/gmm/batch_mixture.h"

namespace wsd {
namespace {

class Batch : public DensityMethod {
 public:
  explicit Batch(const Selection& selection)
      : DensityMethod(selection), batches_(static_cast<int>(selection.options.Int("batches"))) {}
  int matched_order() const override { return 2; }
  void Validate(const Chain& chain) const override {
    ValidateBatches(chain, batches_, "", "batches");
    RequireSpatialWorkspace(chain, "", "robot");
  }
  DensityEstimate Estimate(const Chain& chain, const Eigen::MatrixXd*) const override {
    const Stopwatch watch;
    DensityEstimate estimate;
    estimate.density = std::make_shared<MixtureDensity>(BatchMixture(chain, batches_));
    estimate.seconds = watch.Seconds();
    return estimate;
  }

 private:
  int batches_;
};

}  // namespace

DensityMethodEntry BatchMethod() {
  return {{"batch",
           {},
           "the batch mixture: one Gaussian per joint-batch cell",
           {{"batches", OptionType::kInteger, "2", 1, 1000, {}, "batches per joint b (b^n components)"}}},
          [](const Selection& selection) { return std::make_unique<Batch>(selection); }};
}

}  // namespace wsd

#include "wsd/gmm/agm_hom.h"

#include <Eigen/Cholesky>

#include "wsd/core/errors.h"
#include "wsd/core/timing.h"
#include "wsd/gmm/splitting.h"
#include "wsd/moments/affine_moments.h"

namespace wsd {
namespace {

GaussianMixture MapBack(const GaussianMixture& standard, const Eigen::MatrixXd& factor, const Eigen::VectorXd& mean) {
  std::vector<GaussianComponent> components;
  for (const GaussianComponent& c : standard.components()) {
    Eigen::MatrixXd covariance = factor * c.covariance * factor.transpose();
    covariance = 0.5 * (covariance + covariance.transpose());
    components.push_back({c.weight, factor * c.mean + mean, covariance});
  }
  return GaussianMixture(std::move(components), "fitted mixture");
}

}  // namespace

GaussianMixture MomentGaussian(const MomentSet& target) {
  WSD_CHECK(target.order() >= 2, "a Gaussian needs moments of order 2");
  return GaussianMixture({{1.0, target.Mean(), target.Covariance()}}, "moment Gaussian");
}

std::unique_ptr<MixtureFitter> CreateFitter(const std::string& name, const FitOptions& options) {
  try {
    return MixtureFitter::Create(name, options);
  } catch (const InputError& error) {  // the fitter's name is the option `fitter` here
    throw InputError("", error.key() == "name" ? "fitter" : error.key(), error.value(), error.problem());
  }
}

AgmHomResult FitAgmHom(const MomentSet& target, const AgmHomOptions& options) {
  const Stopwatch watch;
  if (options.depth < 1) throw InputError("", "depth", ToText(options.depth), "must be >= 1");
  ValidateSplitBeta(options.beta, "", "beta");
  const std::unique_ptr<MixtureFitter> fitter = CreateFitter(options.fitter, options.fit);
  WSD_CHECK(target.order() >= 2, "AGM-HOM needs moments of order >= 2");
  const int r = target.dim();
  const Eigen::VectorXd mean = target.Mean();
  const Eigen::LLT<Eigen::MatrixXd> llt(target.Covariance());
  WSD_CHECK(llt.info() == Eigen::Success, "the target covariance must be positive definite");
  const Eigen::MatrixXd factor = llt.matrixL();
  const Eigen::MatrixXd inverse = llt.matrixL().solve(Eigen::MatrixXd::Identity(r, r));
  const MomentSet standard = AffineMoments(target, inverse, -inverse * mean);

  GaussianMixture current({{1.0, Eigen::VectorXd::Zero(r), Eigen::MatrixXd::Identity(r, r)}});
  GaussianMixture split = current;
  std::vector<FitSummary> fits;
  for (int level = 0; level < options.depth; ++level) {
    split = SplitMixture(current, options.beta);
    FitSummary summary;
    current = fitter->Fit(standard, split, &summary);
    fits.push_back(summary);
  }
  return AgmHomResult{MapBack(current, factor, mean), MapBack(split, factor, mean), fits, watch.Seconds()};
}

}  // namespace wsd

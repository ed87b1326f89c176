// `nlopt:ALGORITHM`: the moment fit F(θ) minimised by an NLopt local optimiser. Gradient-based
// algorithms (LD_*) get ∇F = 2 Jᵀρ from MomentResidual::Linearize (the same residual template);
// derivative-free ones (LN_*) see F only. Unconstrained, since the parameterisation already keeps
// weights on the simplex and covariances positive definite.
#pragma once

#include <string>
#include <vector>

#include "wsd/gmm/mixture_fitter.h"

namespace wsd {

// The supported algorithm names: every entry of nlopt_algorithms.h.
std::vector<std::string> NloptAlgorithmNames();

class NloptFitter : public MixtureFitter {
 public:
  // `algorithm` must be one of NloptAlgorithmNames() (checked by MixtureFitter::Create).
  NloptFitter(FitOptions options, std::string algorithm)
      : options_(std::move(options)), algorithm_(std::move(algorithm)) {}
  std::string name() const override { return "nlopt:" + algorithm_; }
  GaussianMixture Fit(const MomentSet& target, const GaussianMixture& initial, FitSummary* summary) const override;

 private:
  FitOptions options_;
  std::string algorithm_;
};

}  // namespace wsd

// `ceres`: the moment fit as a nonlinear least-squares problem for Ceres Solver — residuals ρ_k of
// moment_residual.h in one residual block over one parameter block per component, Jacobian from
// MomentResidual::Linearize (per-component autodiff, softmax chain rule). Trust region
// Levenberg–Marquardt (default; inexact steps by CGNR with block-Jacobi preconditioning, cost
// O(m·n) per CG iteration for m residuals and n parameters) or dogleg (exact steps by dense normal
// Cholesky, O(n³): use it for small mixtures only). The problem is usually underdetermined
// (K·P parameters, C(D + r, r) − 1 residuals); LM's damping picks a small step, so the fit stays
// close to its start — which is what keeps the split structure of AGM-HOM.
#pragma once

#include "wsd/gmm/mixture_fitter.h"

namespace wsd {

class CeresFitter : public MixtureFitter {
 public:
  CeresFitter(FitOptions options, bool dogleg) : options_(std::move(options)), dogleg_(dogleg) {}
  std::string name() const override { return dogleg_ ? "ceres:dogleg" : "ceres"; }
  GaussianMixture Fit(const MomentSet& target, const GaussianMixture& initial, FitSummary* summary) const override;

 private:
  FitOptions options_;
  bool dogleg_;
};

}  // namespace wsd

// The mixture-fitter family (docs/mathematics.md, "Gaussian mixtures from moments"): every way of fitting a Gaussian
// mixture's parameters to target raw moments sits behind this interface, and all of them minimise the same objective
//     F(θ) = Σ_{d=1..D} ω_d Σ_{|k|=d} (M_k(θ) − m_k)²
// over the softmax / log-Cholesky parameters θ of moment_residual.h (weights on the simplex and
// covariances positive definite by construction), starting from a given mixture and keeping its
// component count.
//
// Contract: Fit works in whatever coordinates the target is given in; AGM-HOM (agm_hom.h) calls it
// in standardised coordinates, where every order is O(1). Fit is const and thread-compatible. Not
// converging is a status in the FitSummary, never an exception. Fitters and their options are
// declared in one registry (MixtureFitters(), core/registry.h), which validates them in Create.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "wsd/core/registry.h"
#include "wsd/gmm/gaussian_mixture.h"
#include "wsd/moments/moment_set.h"

namespace wsd {

// The order weights ω_d are DefaultOrderWeights(D) (moment_residual.h).
struct FitOptions {
  int max_iterations = 200;           // ceres: solver iterations; nlopt gradient-based: evaluations
  int max_evaluations = 20000;        // nlopt derivative-free: objective evaluations
  double function_tolerance = 1e-12;  // stop when F changes by less than this fraction
  // Lower bound on every diagonal entry L_jj of a component's Cholesky factor, in the fit's
  // coordinates (standardised in AGM-HOM, where the workspace covariance is I), imposed as a bound
  // on log L_jj by every fitter. Without it a fit can match the moments with a component collapsed
  // onto a line (seen: nlopt:LD_SLSQP on planar-3 at order 4, variances ~1e-14 and a held-out
  // log-likelihood of −4e11). 0 disables the bound.
  // Default 0.2 (was 1e-2), measured on held-out log-likelihood (AGM-HOM depth 2, ceres, 200k
  // reference samples): ur10e order 6 −2.508 → −2.018 and order 8 −2.492 → −2.019 (order 4: −2.083
  // either way; EM-36 −1.968), planar-8 order 8 −0.213 → −0.072, planar-3 order 8 −1.045 → −1.035;
  // orders 2 and 4 unchanged on ur10e, planar-3 and planar-8 (the bound is inactive there), depth 3
  // order 4 unchanged. At higher orders the under-determined fit otherwise matches the moments with
  // a few needle-thin components that the held-out samples punish; 0.2 keeps every component at
  // least a fifth of the workspace's spread along each Cholesky direction. 0.1: half the gain;
  // 0.3–0.4: order 4 starts to move and ur10e order 6 falls back (−2.06, −2.09).
  double min_cholesky_diagonal = 0.2;
};

struct FitSummary {
  std::string fitter;
  int components = 0;
  int iterations = 0;             // solver iterations (nlopt: objective evaluations)
  double initial_residual = 0.0;  // F at the start
  double final_residual = 0.0;    // F at the end
  std::string termination;        // the solver's own word: CONVERGENCE, NO_CONVERGENCE, FTOL_REACHED, …
  bool converged = false;         // the solver stopped on a tolerance, not on a limit or a failure
  double seconds = 0.0;
};

class MixtureFitter {
 public:
  virtual ~MixtureFitter() = default;
  virtual std::string name() const = 0;
  // The fitted mixture (same size and dimension as `initial`); `summary` is filled.
  virtual GaussianMixture Fit(const MomentSet& target, const GaussianMixture& initial, FitSummary* summary) const = 0;

  // "ceres" (= "ceres:lm", Levenberg–Marquardt, autodiff), "ceres:dogleg", or "nlopt:ALGORITHM"
  // with ALGORITHM one of NloptAlgorithmNames(); anything else, or an option out of its range, is
  // an InputError with an empty source keyed "name" or by the option's name (RethrowLocated).
  static std::unique_ptr<MixtureFitter> Create(const std::string& name, const FitOptions& options = {});
  // MixtureFitters().Names(): "ceres", "ceres:lm", "ceres:dogleg", "nlopt:LD_SLSQP", …
  static std::vector<std::string> Names();
};

// The registry of every mixture fitter; each declares the options of FitOptions.
const Registry<MixtureFitter>& MixtureFitters();

}  // namespace wsd

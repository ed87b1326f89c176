// AGM-HOM (docs/mathematics.md, "Gaussian mixtures from moments"): a Gaussian mixture whose raw moments up to order D
// match given ones.
//
//  1. Standardise: μ, Σ = L Lᵀ from the target's orders 1–2; target moments of z = L⁻¹(x − μ) by
//     the exact affine map (affine_moments.h), so E[z] = 0, E[z zᵀ] = I and every order is O(1).
//  2. Start from N(0, I) (which matches orders 1–2 exactly).
//  3. Repeat s = depth times: split every component into 2r children (splitting.h, factor β),
//     then fit all parameters to the standardised moments with the chosen fitter.
//  4. Map back exactly: component (w, μ_z, Σ_z) → (w, L μ_z + μ, L Σ_z Lᵀ).
// Result: (2r)^s components, in the coordinates of the target (the robot's base frame, metres).
#pragma once

#include <string>
#include <vector>

#include "wsd/gmm/gaussian_mixture.h"
#include "wsd/gmm/mixture_fitter.h"
#include "wsd/moments/moment_set.h"

namespace wsd {

struct AgmHomOptions {
  int depth = 2;                 // s >= 1: split → fit repeated s times
  double beta = 0.5;             // split factor in (0, 1)
  std::string fitter = "ceres";  // a MixtureFitter name
  FitOptions fit;
};

struct AgmHomResult {
  GaussianMixture mixture;        // fitted, target coordinates
  GaussianMixture initial_split;  // the last level's split before its fit, target coordinates
  std::vector<FitSummary> fits;   // one per level
  double seconds = 0.0;           // standardisation, splits and fits
};

// The target must have order >= 2 and a positive definite covariance. Bad options (depth < 1,
// β outside (0, 1), an unknown fitter) are InputErrors with an empty source, keyed "depth", "beta",
// "fitter" or the fitter option's name (RethrowLocated names where they came from).
// MixtureFitter::Create, with a bad name reported as the option "fitter".
std::unique_ptr<MixtureFitter> CreateFitter(const std::string& name, const FitOptions& options);

AgmHomResult FitAgmHom(const MomentSet& target, const AgmHomOptions& options);

// The single Gaussian matching orders 1–2 of `target` (the `gaussian` baseline).
GaussianMixture MomentGaussian(const MomentSet& target);

}  // namespace wsd

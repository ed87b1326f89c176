// The density method `maxent`: the maximum-entropy density of the workspace moments to `order`
// (maxent_density.h; docs/mathematics.md, "Maximum-entropy density"), from any moment back end
// (`moments`, with `samples` and `seed` for monte-carlo), by the dual solver `solver` on a
// Gauss–Legendre rule of `cells` nodes per axis (0: chosen by refinement). A fit that fails — moments
// no density realises, no convergence, a fit that changes on the finer rule — is a failed run with
// the solver's one-line reason, never a density.
#pragma once

#include "wsd/density/density_method.h"

namespace wsd {

DensityMethodEntry MaxEntMethod();

}  // namespace wsd

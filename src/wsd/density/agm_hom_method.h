// The density method `agm-hom` (docs/mathematics.md, "Gaussian mixtures from moments"): exact moments to
// `order` (moment_recursion.h), then AGM-HOM (gmm/agm_hom.h) with `fitter` and split factor `beta`:
// (2r)^depth Gaussian components.
#pragma once

#include "wsd/density/density_method.h"

namespace wsd {

DensityMethodEntry AgmHomMethod();

}  // namespace wsd

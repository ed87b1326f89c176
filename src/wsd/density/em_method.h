// The density method `em`: EM (gmm/em.h) with `components` components on `samples` Monte Carlo points
// of the workspace drawn with `seed` (SampleWorkspace), which also seeds k-means++.
#pragma once

#include "wsd/density/density_method.h"

namespace wsd {

DensityMethodEntry EmMethod();

}  // namespace wsd

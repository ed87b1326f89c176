// The density method `batch`: the batch mixture (gmm/batch_mixture.h), one Gaussian per combination of
// joint batches, batches^n components.
#pragma once

#include "wsd/density/density_method.h"

namespace wsd {

DensityMethodEntry BatchMethod();

}  // namespace wsd

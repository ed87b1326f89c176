// The density method `gaussian`: one Gaussian with the workspace's exact mean and covariance (the
// order-2 moments of moment_recursion.h).
#pragma once

#include "wsd/density/density_method.h"

namespace wsd {

DensityMethodEntry GaussianMethod();

}  // namespace wsd

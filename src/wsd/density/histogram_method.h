// The density method `histogram`: a grid histogram (grid_density.h) of `samples` Monte Carlo points of
// the workspace drawn with `seed`, `cells` per axis, pseudocount ½ per cell, so p > 0 on the grid's box.
#pragma once

#include "wsd/density/density_method.h"

namespace wsd {

DensityMethodEntry HistogramMethod();

}  // namespace wsd

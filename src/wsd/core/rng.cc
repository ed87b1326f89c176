#include "wsd/core/rng.h"

#include <cmath>

namespace wsd {

double Xoshiro256::Normal() {
  const double u1 = 1.0 - Uniform();  // (0, 1]
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace wsd

#include "wsd/core/monomials.h"

#include "wsd/core/errors.h"

namespace wsd {

MonomialBasis::MonomialBasis(int dim, int order) : dim_(dim), order_(order) {
  WSD_CHECK(dim >= 1 && dim <= 3, "dimension must be 1, 2 or 3");
  WSD_CHECK(order >= 0 && order <= 2 * kMaxMomentOrder, "order out of range");
  const int side = order + 1;
  table_.assign(side * side * side, -1);
  for (int d = 0; d <= order; ++d) {
    degree_begin_.push_back(size());
    for (int kx = d; kx >= 0; --kx) {
      for (int ky = d - kx; ky >= 0; --ky) {
        const int kz = d - kx - ky;
        if ((dim < 3 && kz > 0) || (dim < 2 && ky > 0)) continue;
        table_[(kx * side + ky) * side + kz] = size();
        exponents_.push_back({kx, ky, kz});
      }
    }
  }
  degree_begin_.push_back(size());
}

int MonomialBasis::Count(int dim, int order) { return static_cast<int>(Binomial(order + dim, dim) + 0.5); }

double Binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double result = 1.0;
  for (int i = 1; i <= k; ++i) result = result * (n - k + i) / i;
  return result;
}

}  // namespace wsd

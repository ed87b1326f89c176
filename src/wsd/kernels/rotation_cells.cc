#include "wsd/kernels/rotation_cells.h"

namespace wsd {

void HopfCells(int nside, const double* r02, const double* r12, const double* r22, const double* r20, const double* r21,
               int count, int* __restrict cell) {
  const int bins = 6 * nside;
  const double per_radian = bins / (2.0 * M_PI);
#pragma omp simd
  for (int s = 0; s < count; ++s) {
    const double z = r22[s] < -1.0 ? -1.0 : (r22[s] > 1.0 ? 1.0 : r22[s]);
    const double phi = FastAtan2(r12[s], r02[s]);
    const double psi = FastAtan2(r21[s], -r20[s]) + M_PI;  // [0, 2π]
    int bin = static_cast<int>(psi * per_radian);
    bin = bin >= bins ? bins - 1 : bin;
    cell[s] = HealpixRingPixel(nside, z, phi) * bins + bin;
  }
}

void AngleCells(int bins, const double* r00, const double* r10, int count, int* __restrict cell) {
  const double per_radian = bins / (2.0 * M_PI);
#pragma omp simd
  for (int s = 0; s < count; ++s) {
    int bin = static_cast<int>((FastAtan2(r10[s], r00[s]) + M_PI) * per_radian);
    cell[s] = bin >= bins ? bins - 1 : bin;
  }
}

}  // namespace wsd

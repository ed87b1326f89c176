#include "wsd/reach/orientation_grid.h"

#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/kernels/rotation_cells.h"

namespace wsd {

std::vector<long long> OrientationGrid::SpatialSizes() { return {72, 576, 4608, 36864}; }

OrientationGrid OrientationGrid::Make(bool planar, long long cells, const std::string& source, const std::string& key) {
  if (planar) {
    if (cells < 1 || cells > 3600)
      throw InputError(source, key, ToText(cells), "a planar chain's orientation cells must be between 1 and 3600");
    return OrientationGrid(true, static_cast<int>(cells), 0);
  }
  for (int nside = 1; nside <= 8; nside *= 2)
    if (cells == 72LL * nside * nside * nside) return OrientationGrid(false, static_cast<int>(cells), nside);
  throw InputError(source, key, ToText(cells),
                   "the Hopf grid of SO(3) has 72 n^3 cells for n = 1, 2, 4, 8: 72, 576, 4608 or 36864");
}

double OrientationGrid::CellVolume() const { return (planar_ ? 2.0 * M_PI : 8.0 * M_PI * M_PI) / size_; }

int OrientationGrid::CellOf(const double* r) const {
  int cell = 0;
  if (planar_) {
    AngleCells(size_, &r[0], &r[3], 1, &cell);
  } else {
    HopfCells(nside_, &r[2], &r[5], &r[8], &r[6], &r[7], 1, &cell);
  }
  return cell;
}

void OrientationGrid::CellsOf(const double* const* rotation, int count, int* cells) const {
  if (planar_) {
    AngleCells(size_, rotation[0], rotation[3], count, cells);
  } else {
    HopfCells(nside_, rotation[2], rotation[5], rotation[8], rotation[6], rotation[7], count, cells);
  }
}

int HealpixPixel(int nside, double z, double phi) { return HealpixRingPixel(nside, z, phi); }

}  // namespace wsd

#include "wsd/reach/orientation_grid.h"

#include <cmath>

#include "wsd/core/errors.h"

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
  if (planar_) {
    const double angle = std::atan2(r[3], r[0]) + M_PI;  // [0, 2π]
    const int cell = static_cast<int>(angle / (2.0 * M_PI) * size_);
    return cell < size_ ? cell : size_ - 1;
  }
  // R = Rz(φ) Ry(θ) Rz(ψ): third column (sin θ cos φ, sin θ sin φ, cos θ), third row
  // (−sin θ cos ψ, sin θ sin ψ, cos θ).
  const double z = std::min(1.0, std::max(-1.0, r[8]));
  const double phi = std::atan2(r[5], r[2]);
  const double psi = std::atan2(r[7], -r[6]) + M_PI;  // [0, 2π]
  const int bins = 6 * nside_;
  int bin = static_cast<int>(psi / (2.0 * M_PI) * bins);
  if (bin >= bins) bin = bins - 1;
  return HealpixPixel(nside_, z, phi) * bins + bin;
}

int HealpixPixel(int nside, double z, double phi) {
  // Górski et al. (2005), the RING scheme: t = φ / (π/2) ∈ [0, 4).
  double t = phi / (0.5 * M_PI);
  if (t < 0.0) t += 4.0;
  if (t >= 4.0) t -= 4.0;
  const double za = std::abs(z);
  const long n = nside, npix = 12 * n * n, ncap = 2 * n * (n - 1);
  if (za <= 2.0 / 3.0) {  // equatorial belt: the pixel between two families of edge lines
    const double a = n * (0.5 + t), b = n * z * 0.75;
    const long ascending = static_cast<long>(a - b), descending = static_cast<long>(a + b);
    const long ring = n + 1 + ascending - descending;  // 1 … 2n + 1, counted from z = 2/3
    const long shifted = 1 - (ring & 1);
    long in_ring = (ascending + descending - n + shifted + 1) / 2;
    in_ring %= 4 * n;
    if (in_ring < 0) in_ring += 4 * n;
    return static_cast<int>(ncap + (ring - 1) * 4 * n + in_ring);
  }
  // polar caps: ring i from the pole has 4i pixels
  const double fraction = t - std::floor(t);
  const double scale = n * std::sqrt(3.0 * (1.0 - za));
  const long ascending = static_cast<long>(fraction * scale), descending = static_cast<long>((1.0 - fraction) * scale);
  long ring = ascending + descending + 1;
  if (ring > n) ring = n;  // za just above 2/3 by rounding
  long in_ring = static_cast<long>(t * ring);
  if (in_ring >= 4 * ring) in_ring = 4 * ring - 1;
  if (z > 0.0) return static_cast<int>(2 * ring * (ring - 1) + in_ring);
  return static_cast<int>(npix - 2 * ring * (ring + 1) + in_ring);
}

}  // namespace wsd

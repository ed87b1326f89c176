// The orientation cells of reach/orientation_grid.h for batches of rotations, vectorised over the
// rotations (FastAtan2 in place of the library's atan2, which does not vectorise; it agrees with it
// to 1e-15 rad, so only a rotation within that of a cell face can fall on the other side).
// A native kernel (docs/architecture.md, "Build"): plain arrays in and out, no Eigen.
#pragma once

#include <cmath>
#include <cstdint>

#include "wsd/kernels/fast_math.h"

namespace wsd {

// The HEALPix RING-scheme pixel (Górski et al. 2005) of the direction with cos θ = z and azimuth
// phi ∈ [−π, π] at resolution nside: 0 … 12 nside² − 1. Branch-free: the equatorial belt's and the
// polar caps' pixel are both formed and one is chosen.
inline int HealpixRingPixel(int nside, double z, double phi) {
  double t = phi * 0.63661977236758134308;  // φ / (π/2) ∈ [−2, 2]
  t = t < 0.0 ? t + 4.0 : t;
  t = t >= 4.0 ? t - 4.0 : t;
  const double za = z < 0 ? -z : z;
  const std::int64_t n = nside, npix = 12 * n * n, ncap = 2 * n * (n - 1);
  // Equatorial belt (|z| <= 2/3): the pixel between the two families of edge lines.
  const double a = n * (0.5 + t), b = n * z * 0.75;
  const std::int64_t ascending = static_cast<std::int64_t>(a - b), descending = static_cast<std::int64_t>(a + b);
  const std::int64_t ring = n + 1 + ascending - descending;  // 1 … 2n + 1, from z = 2/3
  const std::int64_t shifted = 1 - (ring & 1);
  std::int64_t in_ring = (ascending + descending - n + shifted + 1) / 2;
  in_ring = in_ring >= 4 * n ? in_ring - 4 * n : in_ring;
  in_ring = in_ring < 0 ? in_ring + 4 * n : in_ring;
  const std::int64_t belt = ncap + (ring - 1) * 4 * n + in_ring;
  // Polar caps: ring i from the pole holds 4i pixels.
  const double fraction = t - static_cast<double>(static_cast<std::int64_t>(t));
  const double scale = n * std::sqrt(3.0 * (1.0 - (za < 1.0 ? za : 1.0)));
  const std::int64_t up = static_cast<std::int64_t>(fraction * scale);
  const std::int64_t down = static_cast<std::int64_t>((1.0 - fraction) * scale);
  std::int64_t cap_ring = up + down + 1;
  cap_ring = cap_ring > n ? n : cap_ring;  // |z| just above 2/3 by rounding
  std::int64_t cap_index = static_cast<std::int64_t>(t * cap_ring);
  cap_index = cap_index >= 4 * cap_ring ? 4 * cap_ring - 1 : cap_index;
  const std::int64_t cap =
      z > 0.0 ? 2 * cap_ring * (cap_ring - 1) + cap_index : npix - 2 * cap_ring * (cap_ring + 1) + cap_index;
  return static_cast<int>(za <= 2.0 / 3.0 ? belt : cap);
}

// The Hopf cell (HEALPix pixel of R e_z) · 6 nside + (bin of ψ among 6 nside) of each rotation R =
// Rz(φ) Ry(θ) Rz(ψ), given its entries r02, r12, r22 (R e_z) and r20, r21 (third row).
void HopfCells(int nside, const double* r02, const double* r12, const double* r22, const double* r20, const double* r21,
               int count, int* cell);

// The bin of each planar rotation's angle atan2(r10, r00) among `bins` equal bins of [−π, π].
void AngleCells(int bins, const double* r00, const double* r10, int count, int* cell);

}  // namespace wsd

// Equal-volume cells of the rotation group, for capability maps (docs/mathematics.md,
// "Reachability without inverse kinematics", and docs/formats.md, "Reach maps").
//
// SO(3): the Hopf-fibration grid of Yershova et al. (2010). A rotation R = Rz(φ) Ry(θ) Rz(ψ)
// (ZYZ Euler angles) is the direction R e_z = (sin θ cos φ, sin θ sin φ, cos θ) on S² — the base of
// the fibration — and the angle ψ about it — the fibre. The Haar measure in these coordinates is
// dR = sin θ dθ dφ dψ (Vol SO(3) = 8π²), the product of the area on S² and dψ, so a HEALPix pixel
// of the direction (Górski et al. 2005: 12 n² equal-area pixels) times one of 6n equal bins of ψ is
// a cell of volume exactly 8π² / K, K = 72 n³: K ∈ {72, 576, 4608, 36864} for n = 1, 2, 4, 8.
// Every cell has the same volume (spread 0); their shapes are not equal (cells touching a pole of
// the base sphere are wedges), as in any grid of this construction.
// SO(2): K equal bins of the rotation angle (1 ≤ K ≤ 3600), volume 2π / K each.
#pragma once

#include <string>
#include <vector>

namespace wsd {

class OrientationGrid {
 public:
  // The grid of K cells of SO(3) (spatial) or SO(2) (planar); an InputError(source, key, K) when
  // K is not one of the sizes above.
  static OrientationGrid Make(bool planar, long long cells, const std::string& source, const std::string& key);
  // The accepted K for a spatial chain, for messages and help.
  static std::vector<long long> SpatialSizes();

  bool planar() const { return planar_; }
  int size() const { return size_; }
  int nside() const { return nside_; }  // HEALPix resolution (0 for SO(2))
  double CellVolume() const;            // Vol SO(d) / K
  // The cell of a rotation given by its 9 row-major entries (planar: its angle about z, from r00, r10).
  int CellOf(const double* rotation) const;
  // The cells of `count` rotations, rotation[e][s] the entry e of rotation s (kernels/rotation_cells.h).
  void CellsOf(const double* const* rotation, int count, int* cells) const;

 private:
  OrientationGrid(bool planar, int size, int nside) : planar_(planar), size_(size), nside_(nside) {}
  bool planar_;
  int size_, nside_;
};

// The HEALPix RING-scheme pixel of the direction (cos θ = z, azimuth φ ∈ [−π, π]) at resolution
// nside: 0 … 12 nside² − 1.
int HealpixPixel(int nside, double z, double phi);

}  // namespace wsd

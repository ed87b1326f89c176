// Analytic inverse kinematics of the UR family (UR3/5/10/16, e-Series): six revolute joints with the
// standard DH structure α = [90°, 0, 0, 90°, −90°, 0], a1 = a4 = a5 = a6 = 0, d2 = d3 = 0 (any d1, a2,
// a3, d4, d5, d6, any joint offsets, a tool point on the flange z axis).
//
// With u_i = θ_i + offset_i the DH angles, z1 = (sin u1, −cos u1, 0) the common axis of joints 2–4,
// p the flange origin and z6 the flange z axis of the target pose (tool point removed):
//   wrist centre  o5 = p − d6 z6, and o5 · z1 = d4         ⇒ u1 = φ + asin(d4/r)  or  φ + π − asin(d4/r)
//                                                            (φ, r the azimuth and radius of o5 in xy)
//   z6 · z1 = cos u5                                        ⇒ u5 = ±acos(z6 · z1)
//   z1 · x6 = sin u5 cos u6,  z1 · y6 = −sin u5 sin u6      ⇒ u6 = atan2(−z1·y6 / sin u5, z1·x6 / sin u5)
//   T14 = T1⁻¹ T06 T6⁻¹ T5⁻¹ = Rz(u2) Tx(a2) Rz(u3) Tx(a3) Rz(u4) Tz(d4) Rx(90°), a planar 3R problem:
//   cos u3 = (x² + y² − a2² − a3²) / (2 a2 a3),  u2 = atan2(y, x) − atan2(a3 sin u3, a2 + a3 cos u3),
//   u4 = atan2(T14(1,0), T14(0,0)) − u2 − u3.
// The solver uses the ideal structure (those twists and zeros exactly) with the chain's d1, a2, a3,
// d4, d5, d6: exact for a UR-family chain; a chain within 1e-4 (rad, m) of the structure — a
// calibrated robot file, say — still counts as UR family, and its answers are then approximate and
// meant to be refined by damped least squares (dls_ik.h).
// Branch b ∈ [0, 8) = 4·shoulder + 2·wrist + elbow picks the first/second u1, the sign of u5
// (wrist = 0: u5 ≥ 0) and the sign of u3 (elbow = 0: u3 ≥ 0). Wrist singularity (sin u5 ≈ 0): u6 is
// free and set to the reference's value.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "wsd/kinematics/chain.h"

namespace wsd {

using Vector6d = Eigen::Matrix<double, 6, 1>;

class UrIk {
 public:
  static constexpr int kBranches = 8;

  // Returns false (with the reason in *why) when `chain` is not of the UR family.
  static bool IsUrFamily(const Chain& chain, std::string* why = nullptr);
  // Requires IsUrFamily(chain) (a bug otherwise: check it first).
  explicit UrIk(const Chain& chain);

  // The joints reaching `pose` (tool frame in the base frame, as Chain::Pose) on `branch`, each
  // angle taken as the representative θ + 2πk nearest to reference[i]. False when the pose is out
  // of reach on that branch. Limits are not checked here.
  bool Solve(const Eigen::Isometry3d& pose, int branch, const Vector6d& reference, Vector6d* joints) const;
  // Solve in two stages, with the same joints bit for bit. The first, the wrist: θ1, θ5 and θ6
  // (entries 0, 4 and 5 of *joints, the others left alone) and their DH angles in *wrist; false when
  // the wrist centre is out of reach (Solve fails then). The second, from the first's *wrist: every
  // joint, or false when the elbow is out of reach.
  struct Wrist {
    double u1 = 0.0, u5 = 0.0, u6 = 0.0;
  };
  bool SolveWrist(const Eigen::Isometry3d& pose, int branch, const Vector6d& reference, Wrist* wrist,
                  Vector6d* joints) const;
  bool SolveFromWrist(const Eigen::Isometry3d& pose, int branch, const Vector6d& reference, const Wrist& wrist,
                      Vector6d* joints) const;
  // The branch whose solution for Pose(joints) is nearest to `joints` modulo 2π (the branch of a
  // configuration); −1 when none is within 1e-3 rad.
  int BranchOf(const Vector6d& joints) const;

 private:
  bool SolveElbowStage(const Eigen::Isometry3d& pose, int branch, const Vector6d& reference, const Wrist& wrist,
                       Vector6d* joints) const;

  double d1_, a2_, a3_, d4_, d5_, d6_;
  std::array<double, 6> offsets_;
  const Chain chain_;
};

// The representative angle + 2πk nearest to `reference`.
double NearestRepresentative(double angle, double reference);

}  // namespace wsd

// A proposal region for informed rejection sampling on the task plane (docs/planning.md, "Informed
// rejection sampling from a proposal region"): a union R(c) of ψ intervals per ρ band that contains
// every state the informed sampler's test accepts at cost c, so that drawing uniformly (by area, as
// the plane's sampler does) from R(c) and applying the same test keeps the same distribution — uniform
// on the accepted set — with fewer draws.
//
// The test accepts x when ĥ(x) = w (‖θ(x) − θ_s‖ + ‖gap(θ(x))‖) < c (gap: the distance to the goal
// joint box [ℓ, u] per joint), and when the IK or a joint limit fails at x (ĥ = 0 then).
// Derivation, for a tool z axis that is vertical (the PASS task) and the unrefined analytic IK:
// 1. Rotation about the base axis. The wrist centre o5 = p − d6 z6 then lies above the flange
//    point, so its azimuth is ψ and its radius ρ: u1 = ψ + asin(d4/ρ) (or ψ + π − asin(d4/ρ)), and
//    u5 and u6 − (±u1) do not depend on ψ; θ2, θ3, θ4 depend on ρ alone. With the representatives
//    nearest to θ_ref = θ_s + Δψ (1, 0, 0, 0, 0, −s) (task_plane.h), Δψ = ψ − ψ_s:
//      θ1(ψ, ρ) = θ1,s + Δψ + G1(ρ),  θ6(ψ, ρ) = θ6,s − s Δψ + G6(ρ),  θ2…θ5(ψ, ρ) = θ2…θ5(ψ_s, ρ),
//    G1, G6 the offsets at ψ_s, which stay away from ±π (the nearest representative would jump), and
//    G1 = asin(d4/ρ) + const is monotone in ρ, G6 affine in G1: over a band [ρ_a, ρ_b] both lie
//    between their values at the band's ends. Each band is scanned at ψ_s every ≤ 1 mm including
//    its ends (the joints at ψ_s must succeed there; otherwise the band is the whole ψ range), and
//    the ranges [g1−, g1+], [g6−, g6+] are widened by ε = 1e-6 rad against rounding.
// 2. The cost bound. A norm over a subset of coordinates is at most the whole norm, so with t = θ1,
//    a = θ1,s: ĥ ≥ w f(t), f(t) = |t − a| + dist(t, [ℓ1, u1]). With m = min(a, ℓ1), M = max(a, u1),
//    f(t) = 2 (m − t) + |a − ℓ1| for t < m and 2 (t − M) + |a − u1| for t > M, so f(t) < C = c/w
//    implies t ∈ (m − max(0, C − |a − ℓ1|)/2, M + max(0, C − |a − u1|)/2) =: (t−, t+), and then
//    Δψ ∈ (t− − a − g1+, t+ − a − g1−).
// 3. The failures. At a ρ where the joints succeed at ψ_s, they fail at (ψ, ρ) only by θ1 or θ6
//    leaving their limits [L, U]: θ1 does for Δψ < L1 − a − g1− or Δψ > U1 − a − g1+, θ6 (s = 1)
//    for Δψ < θ6,s + g6+ − U6 or Δψ > θ6,s + g6− − L6 (mirrored for s = −1). Those two ψ tails join
//    the band's region.
// R(c) of a band: the interval of 2. and the tails of 3., within [ψ_min, ψ_max]. Build refuses a
// model without those properties (refined IK, tilted tool axis), and the caller samples the whole
// plane then.
#pragma once

#include <optional>
#include <vector>

#include "wsd/planning/task_plane.h"

namespace wsd {

class PlaneProposalRegion {
 public:
  // `start_joints` = Joints(model.start()); [goal_low, goal_high] the heuristic's goal joint box; `weight` w.
  static std::optional<PlaneProposalRegion> Build(const TaskPlaneModel& model, const Vector6d& start_joints,
                                                  const Vector6d& goal_low, const Vector6d& goal_high, double weight);
  // R(c) for the cost c (finite).
  void SetCost(double cost);
  // μ(R(c)) / μ(state box), both by area.
  double Fraction() const;
  bool Contains(const PolarState& state) const;
  // The state of R(c) at (u, v) ∈ [0, 1]²: uniform by area on R(c) for uniform (u, v).
  PolarState Sample(double u, double v) const;
  // Sample at the variates of `draw`, a draw uniform by area on the whole state box (ψ uniform, ρ²
  // uniform, as the plane's sampler draws): uniform by area on R(c).
  PolarState FromBoxDraw(const PolarState& draw) const;

 private:
  struct Band {
    double g1_low, g1_high, g6_low, g6_high;
    bool whole;  // the joints failed at ψ_s somewhere in the band
  };
  struct Interval {
    int band;
    double low, high;
  };
  static constexpr int kBands = 32;
  PlaneProposalRegion() = default;
  int BandOf(double rho) const;

  PolarState start_;
  double psi_min_ = 0.0, psi_max_ = 0.0, rho2_min_ = 0.0, rho2_span_ = 0.0, rho2_step_ = 0.0;
  double theta1_ = 0.0, theta6_ = 0.0, goal1_low_ = 0.0, goal1_high_ = 0.0, weight_ = 1.0, sign6_ = 1.0;
  std::pair<double, double> limit1_, limit6_;
  std::vector<Band> bands_;
  std::vector<Interval> intervals_;  // by band, then ψ; disjoint
  std::vector<double> ends_;         // cumulative lengths of intervals_
};

}  // namespace wsd

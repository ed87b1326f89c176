// The proposal region of informed rejection sampling on the task plane against brute force: the
// informed sampler's test (the heuristic ĥ = w (‖θ − θ_s‖ + ‖gap(θ)‖) below c, or a failed IK, which
// gets ĥ = 0) computed from the whole IK on uniform draws of the whole state box, every accepted draw
// inside R(c); and the draws accepted from R(c) distributed as those accepted from the whole plane
// (two-sample z-scores of the fractions in sub-regions).
#include "wsd/planning/informed_region.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "pass_plane.h"
#include "wsd/core/rng.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

struct Informed {
  const TaskPlaneModel& plane;
  Vector6d start, low, high;
  double weight;
  // The sampler's test from the whole IK; *failed: the IK or a limit failed (ĥ = 0).
  bool Accepts(const PolarState& x, double cost, bool* failed) const {
    Vector6d q;
    *failed = !plane.Joints(x, &q);
    if (*failed) return true;
    const Vector6d gap = (low - q).cwiseMax(q - high).cwiseMax(0.0);
    return weight * ((q - start).norm() + gap.norm()) < cost;
  }
  PolarState Uniform(Xoshiro256* rng) const {
    const double lo = plane.rho_min() * plane.rho_min(), hi = plane.rho_max() * plane.rho_max();
    const double psi = plane.psi_min() + (plane.psi_max() - plane.psi_min()) * rng->Uniform();
    return {psi, std::sqrt(lo + (hi - lo) * rng->Uniform())};
  }
};

Informed PassInformed(const TaskPlaneModel& plane, double weight) {
  Informed informed{plane, {}, {}, {}, weight};
  EXPECT_TRUE(plane.Joints(plane.start(), &informed.start));
  Vector6d goal;
  EXPECT_TRUE(plane.Joints({std::atan2(0.17, 1.28), std::hypot(1.28, 0.17)}, &goal));
  informed.low = goal.array() - 0.1;
  informed.high = goal.array() + 0.1;
  return informed;
}

TEST(InformedRegionTest, HoldsEveryDrawTheTestAccepts) {
  const TaskPlaneModel plane = PassPlane();
  for (double weight : {1.0, 0.3}) {
    const Informed informed = PassInformed(plane, weight);
    auto region = PlaneProposalRegion::Build(plane, informed.start, informed.low, informed.high, weight);
    ASSERT_TRUE(region.has_value());
    Xoshiro256 rng(3);
    for (double cost : {4.4, 4.6, 5.0, 6.5}) {
      region->SetCost(weight * cost);
      int accepted = 0, failed_accepted = 0;
      for (int trial = 0; trial < 20000; ++trial) {
        const PolarState x = informed.Uniform(&rng);
        bool failed = false;
        if (!informed.Accepts(x, weight * cost, &failed)) continue;
        ++accepted;
        failed_accepted += failed;
        ASSERT_TRUE(region->Contains(x)) << "c " << cost << " psi " << x.psi << " rho " << x.rho << " failed "
                                         << failed;
      }
      EXPECT_GT(accepted - failed_accepted, 50) << cost;
      EXPECT_GT(failed_accepted, 50) << cost;  // the tails of failed joints are exercised
      if (cost < 5.0) {
        EXPECT_LT(region->Fraction(), 0.6) << cost;
      }
    }
  }
}

TEST(InformedRegionTest, ATiltedToolAxisHasNoRegion) {
  Vector6d tilted = Ur10eStartJoints();
  tilted[3] += 0.4;
  tilted[4] -= 0.3;
  const TaskPlaneModel plane = PassPlane(tilted);
  Vector6d start;
  ASSERT_TRUE(plane.Joints(plane.start(), &start));
  EXPECT_FALSE(PlaneProposalRegion::Build(plane, start, start, start, 1.0).has_value());
}

TEST(InformedRegionTest, DrawsAcceptedFromTheRegionAreDistributedAsFromThePlane) {
  const TaskPlaneModel plane = PassPlane();
  const Informed informed = PassInformed(plane, 1.0);
  auto region = PlaneProposalRegion::Build(plane, informed.start, informed.low, informed.high, 1.0);
  ASSERT_TRUE(region.has_value());
  const double cost = 4.6;
  region->SetCost(cost);
  // Fractions of the accepted draws: failed IK, ψ below the start's + 1.5, ρ below 1.0.
  auto fractions = [&](bool propose, std::uint64_t seed) {
    Xoshiro256 rng(seed);
    std::array<double, 3> in{};
    int accepted = 0;
    while (accepted < 4000) {
      PolarState x = informed.Uniform(&rng);
      if (propose) {
        x = region->Sample(rng.Uniform(), rng.Uniform());
        EXPECT_TRUE(x.psi >= plane.psi_min() && x.psi <= plane.psi_max() && x.rho >= plane.rho_min() - 1e-12 &&
                    x.rho <= plane.rho_max() + 1e-12);
      }
      bool failed = false;
      if (!informed.Accepts(x, cost, &failed)) continue;
      ++accepted;
      in[0] += failed;
      in[1] += x.psi < plane.start().psi + 1.5;
      in[2] += x.rho < 1.0;
    }
    for (double& f : in) f /= accepted;
    return in;
  };
  const auto plane_fractions = fractions(false, 21), region_fractions = fractions(true, 22);
  for (int i = 0; i < 3; ++i) {
    const double p = 0.5 * (plane_fractions[i] + region_fractions[i]);
    ASSERT_GT(p, 0.02) << i;
    const double z = (region_fractions[i] - plane_fractions[i]) / std::sqrt(p * (1.0 - p) * 2.0 / 4000);
    EXPECT_LT(std::abs(z), 4.0) << i << ": " << plane_fractions[i] << " against " << region_fractions[i];
  }
}

}  // namespace
}  // namespace wsd

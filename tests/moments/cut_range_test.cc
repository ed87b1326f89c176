// The known weakness of low-order CUT, pinned: with very narrow joint ranges the end-effector
// coordinates are nearly polynomial of low degree in the joint angles, so CUT is near-exact; with
// full ±180° joints φ(k) = sin(kπ)/(kπ) is far from any low-degree polynomial rule and CUT is not.
// Reference: `exact`; error: MaxRelativeErrorPerOrder at order 4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {
namespace {

double OrderFourError(const std::string& backend, const Chain& chain) {
  const MomentSet reference = MomentBackend::Create("exact")->Compute(chain, 4).moments;
  const MomentSet estimate = MomentBackend::Create(backend)->Compute(chain, 4).moments;
  const std::vector<double> errors = MaxRelativeErrorPerOrder(estimate, reference);
  return *std::max_element(errors.begin(), errors.end());
}

Chain Ur10eWithLimits(double half_width) {
  const Chain chain = ResolveRobot("ur10e");
  return chain.WithLimits(std::vector<std::pair<double, double>>(chain.dof(), {-half_width, half_width}));
}

// ±2° (h = 0.035 rad): the degree-5 rules leave relative errors ~ h⁶-scaled, below 1e-5.
TEST(CutRange, NarrowJointsMakeLowOrderCutNearExact) {
  const Chain narrow = Ur10eWithLimits(2.0 * M_PI / 180.0);
  EXPECT_LT(OrderFourError("cut:4", narrow), 1e-5);
  EXPECT_LT(OrderFourError("cut-joint:4", narrow), 1e-5);
  EXPECT_LT(OrderFourError("cut:8", narrow), 1e-12);
}

// Full ±180°: order-4 moments are off by tens of percent or more.
TEST(CutRange, FullRangeJointsDefeatLowOrderCut) {
  const Chain full = ResolveRobot("ur10e");
  EXPECT_GT(OrderFourError("cut:4", full), 0.5);
  EXPECT_GT(OrderFourError("cut:8", full), 0.1);
  EXPECT_GT(OrderFourError("cut-joint:4", full), 0.5);
  EXPECT_GT(OrderFourError("cut-joint:6", full), 0.5);
  // The same rule family with enough nodes is fine: Gauss–Legendre with 16 nodes per joint.
  EXPECT_LT(OrderFourError("gauss-legendre:16", full), 1e-9);
}

}  // namespace
}  // namespace wsd

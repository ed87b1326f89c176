// Resampling and path measures against closed forms on a planar chain.
#include "wsd/planning/path_metrics.h"

#include <gtest/gtest.h>

#include <memory>

#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

// A planar-2 arm turning its first joint from 0 to π/2 at full stretch: the tip moves on the unit
// circle, arc length π/2, joint distance π/2.
std::vector<MotionSample> QuarterTurn(const Chain& chain, int samples) {
  std::vector<MotionSample> dense;
  for (int k = 0; k <= samples; ++k) {
    const Eigen::Vector2d q(M_PI / 2 * k / samples, 0.0);
    dense.push_back({q, chain.Position(q)});
  }
  return dense;
}

TEST(PathMetricsTest, ResamplingKeepsUniformSpacingAndTheEnds) {
  const Chain chain = ResolveRobot("planar-2");
  const auto dense = QuarterTurn(chain, 2000);
  const auto waypoints = ResampleByArcLength(dense, 0.1);
  ASSERT_EQ(waypoints.size(), 17u);  // ⌊(π/2) / 0.1⌋ = 15 interior marks, plus both ends
  EXPECT_LT((waypoints.front().point - dense.front().point).norm(), 1e-12);
  EXPECT_LT((waypoints.back().point - dense.back().point).norm(), 1e-12);
  for (size_t k = 1; k + 1 < waypoints.size(); ++k) {
    const double chord = (waypoints[k].point - waypoints[k - 1].point).norm();
    EXPECT_NEAR(chord, 2.0 * std::sin(0.05), 1e-6) << k;  // chord of a 0.1 arc on the unit circle
  }
}

TEST(PathMetricsTest, CostsAndDexterityMatchClosedForms) {
  const Chain chain = ResolveRobot("planar-2");
  const auto dense = QuarterTurn(chain, 2000);
  auto field = std::make_shared<FunctionField>([](const Eigen::Vector3d&) { return -1.0; });
  const NormalisedField density(field, 0.0);  // log p̃ = −1 everywhere
  const ObjectiveSpec j2 = DensityObjective(0.25, J2Form::kNode, 0.1);
  const PathMetrics metrics = EvaluatePath(chain, dense, {dense.front(), dense.back()}, j2, &density, 0.1);
  EXPECT_NEAR(metrics.j1, M_PI / 2, 1e-9);
  EXPECT_NEAR(metrics.j2, 0.25 * M_PI / 2 + 0.75 * 16, 1e-9);       // 16 resampled motions
  EXPECT_NEAR(metrics.j2_nodes, 0.25 * M_PI / 2 + 0.75 * 1, 1e-9);  // one planner motion
  EXPECT_NEAR(metrics.j2_integral, 0.25 * M_PI / 2 + 0.75 * (M_PI / 2) / 0.1, 1e-5);
  EXPECT_NEAR(metrics.mean_radius, 1.0, 1e-7);  // waypoints lie on chords of the dense samples: h²/8
  EXPECT_NEAR(metrics.mean_density, std::exp(-1.0), 1e-12);
  // Planar 2R at θ2 = 0 (stretched): det J = ℓ1 ℓ2 sin θ2 = 0.
  EXPECT_NEAR(metrics.mean_manipulability, 0.0, 1e-12);
}

}  // namespace
}  // namespace wsd

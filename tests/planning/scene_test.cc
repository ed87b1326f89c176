// Scene shapes against an independent geometric computation and brute-force point sampling.
#include "wsd/planning/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/rng.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

bool SampledIntersection(const Obstacle& obstacle, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  for (int k = 0; k <= 20000; ++k) {
    if (obstacle.Contains(a + (b - a) * (k / 20000.0))) return true;
  }
  return false;
}

// Distance from the segment a–b to the obstacle's shape, by an independent construction: for a
// disc, the distance of the centre to the closest point of the segment minus the radius; for a box,
// the signed separation along the separating axes x, y and the segment's normal (the segment meets
// the box iff no axis separates them; the largest gap is > 0 exactly when they are disjoint).
double Separation(const Obstacle& obstacle, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  if (obstacle.type == Obstacle::Type::kDisc) {
    const double t = std::clamp((obstacle.center - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (a + t * d - obstacle.center).norm() - obstacle.radius;
  }
  const Eigen::Vector2d half = 0.5 * obstacle.size;
  double gap = -INFINITY;
  for (int axis = 0; axis < 2; ++axis) {
    const double low = std::min(a[axis], b[axis]), high = std::max(a[axis], b[axis]);
    gap = std::max({gap, low - (obstacle.center[axis] + half[axis]), (obstacle.center[axis] - half[axis]) - high});
  }
  const Eigen::Vector2d normal = Eigen::Vector2d(-d.y(), d.x()).normalized();
  const double line = normal.dot(a), centre = normal.dot(obstacle.center);
  const double reach = std::fabs(normal.x()) * half.x() + std::fabs(normal.y()) * half.y();
  return std::max(gap, std::fabs(centre - line) - reach);
}

TEST(SceneTest, SegmentTestsAgreeWithAnIndependentGeometricTest) {
  const Obstacle box = Obstacle::Box(0.2, -0.1, 0.4, 0.2), disc = Obstacle::Disc(-0.3, 0.3, 0.25);
  Xoshiro256 rng(11);
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::Vector2d a(2 * rng.Uniform() - 1, 2 * rng.Uniform() - 1),
        b(2 * rng.Uniform() - 1, 2 * rng.Uniform() - 1);
    for (const Obstacle& obstacle : {box, disc}) {
      const double separation = Separation(obstacle, a, b);
      if (std::fabs(separation) < 1e-9) continue;  // grazing: either answer is within rounding
      const bool expected = separation < 0.0;
      EXPECT_EQ(obstacle.IntersectsSegment(a, b), expected) << "trial " << trial << " separation " << separation;
      // Dense sampling can only miss grazing contacts, never invent one.
      if (SampledIntersection(obstacle, a, b)) {
        EXPECT_TRUE(expected) << trial;
      }
      (expected ? hits : misses) += 1;
    }
  }
  EXPECT_GT(hits, 50);
  EXPECT_GT(misses, 50);
}

TEST(SceneTest, PointsInsideAndOutside) {
  const Obstacle box = Obstacle::Box(0.2, -0.1, 0.4, 0.2), disc = Obstacle::Disc(-0.3, 0.3, 0.25);
  EXPECT_TRUE(box.Contains(Eigen::Vector2d(0.39, -0.1)));  // the box spans [0, 0.4] × [−0.2, 0]
  EXPECT_FALSE(box.Contains(Eigen::Vector2d(0.41, -0.1)));
  EXPECT_FALSE(box.Contains(Eigen::Vector2d(0.2, 0.01)));
  EXPECT_TRUE(disc.Contains(Eigen::Vector2d(-0.3, 0.54)));
  EXPECT_FALSE(disc.Contains(Eigen::Vector2d(-0.3 + 0.18, 0.3 + 0.18)));  // 0.2546 from the centre
  const Scene scene({box, disc});
  EXPECT_FALSE(scene.SegmentInCollision(Eigen::Vector2d(-0.9, -0.9), Eigen::Vector2d(0.9, -0.9)));
  EXPECT_TRUE(scene.SegmentInCollision(Eigen::Vector2d(-0.9, 0.3), Eigen::Vector2d(0.9, 0.3)));
}

TEST(SceneTest, PlanarLinksCollideAlongTheirLength) {
  const Chain chain = ResolveRobot("planar-2");  // links of 0.5 m along +y at θ = 0
  const Scene scene = SceneFromConfig(
      ConfigNode::Parse("{obstacles: [{type: box, center: [0.0, 0.25], size: [0.1, 0.1]}]}", "scene.yaml"));
  EXPECT_TRUE(scene.ChainInCollision(chain, Eigen::Vector2d(0.0, 0.0)));  // the first link crosses it
  EXPECT_FALSE(scene.PointInCollision(chain.Position(Eigen::Vector2d(0.0, 0.0)).head<2>()));  // the tip does not
  EXPECT_FALSE(scene.ChainInCollision(chain, Eigen::Vector2d(M_PI / 2, 0.0)));
}

TEST(SceneTest, BadObstaclesNameTheirKey) {
  auto parse = [](const std::string& text) { return SceneFromConfig(ConfigNode::Parse(text, "scene.yaml")); };
  EXPECT_EQ(parse("{obstacles: [{type: disc, center: [0, 0], radius: 0.3}]}").obstacles().size(), 1u);
  try {
    parse("{obstacles: [{type: disc, center: [0, 0], radius: 0.3}, {type: cone, center: [1, 1]}]}");
    FAIL() << "an unknown obstacle type must be rejected";
  } catch (const InputError& error) {
    EXPECT_NE(error.key().find("obstacles[1].type"), std::string::npos) << error.key();
    EXPECT_EQ(error.value(), "cone");
  }
  EXPECT_THROW(parse("{obstacles: [{type: box, center: [0, 0], size: [0.2, -1]}]}"), InputError);
  EXPECT_THROW(parse("{obstacles: [{type: disc, center: [0, 0], radius: 0.3, sides: 4}]}"), InputError);
}

}  // namespace
}  // namespace wsd

// Scene shapes against brute-force point sampling.
#include "wsd/planning/scene.h"

#include <gtest/gtest.h>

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

TEST(SceneTest, SegmentTestsAgreeWithDenseSampling) {
  Obstacle box;
  box.type = Obstacle::Type::kBox;
  box.center = Eigen::Vector2d(0.2, -0.1);
  box.size = Eigen::Vector2d(0.4, 0.2);
  Obstacle disc;
  disc.center = Eigen::Vector2d(-0.3, 0.3);
  disc.radius = 0.25;
  Xoshiro256 rng(11);
  int hits = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::Vector2d a(2 * rng.Uniform() - 1, 2 * rng.Uniform() - 1), b(2 * rng.Uniform() - 1, 2 * rng.Uniform() - 1);
    for (const Obstacle& obstacle : {box, disc}) {
      const bool exact = obstacle.IntersectsSegment(a, b);
      hits += exact;
      // Dense sampling can only miss grazing contacts, never invent one.
      if (SampledIntersection(obstacle, a, b)) {
        EXPECT_TRUE(exact) << trial;
      }
    }
  }
  EXPECT_GT(hits, 50);
}

TEST(SceneTest, PlanarLinksCollideAlongTheirLength) {
  const Chain chain = ResolveRobot("planar-2");  // links of 0.5 m along +y at θ = 0
  const Scene scene = SceneFromConfig(
      ConfigNode::Parse("{obstacles: [{type: box, center: [0.0, 0.25], size: [0.1, 0.1]}]}", "scene.yaml"));
  EXPECT_TRUE(scene.ChainInCollision(chain, Eigen::Vector2d(0.0, 0.0)));       // the first link crosses it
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

// The scene generator: the same seed gives the same scene, different seeds different ones; every
// obstacle lies in the annulus and keeps its clearance; start and goal are free and connected,
// checked by a flood fill of this test's own (finer grid, 8-connected, the shapes' own geometry)
// and by planning a path on the task plane; an impossible request is an InputError.
#include "wsd/planning/scene_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <vector>

#include "wsd/core/errors.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/planning/plan.h"

namespace wsd {
namespace {

bool InsideShape(const Obstacle& o, const Eigen::Vector2d& p) {
  if (o.type == Obstacle::Type::kDisc) return (p - o.center).norm() <= o.radius;
  return std::abs(p.x() - o.center.x()) <= o.size.x() / 2 && std::abs(p.y() - o.center.y()) <= o.size.y() / 2;
}

// 8-connected flood fill on a grid of `cell` over the annulus, from the start to the goal disc.
bool Connected(const std::vector<Obstacle>& obstacles, const PlaneRegion& region, double cell) {
  const int n = static_cast<int>(2 * region.rho_max / cell) + 1;
  auto point = [&](int i, int j) { return Eigen::Vector2d(-region.rho_max + i * cell, -region.rho_max + j * cell); };
  auto free = [&](int i, int j) {
    const Eigen::Vector2d p = point(i, j);
    if (p.norm() < region.rho_min || p.norm() > region.rho_max) return false;
    for (const Obstacle& o : obstacles)
      if (InsideShape(o, p)) return false;
    return true;
  };
  int si = static_cast<int>(std::lround((region.start.x() + region.rho_max) / cell));
  int sj = static_cast<int>(std::lround((region.start.y() + region.rho_max) / cell));
  std::vector<bool> seen(static_cast<size_t>(n * n), false);
  std::queue<std::pair<int, int>> queue;
  queue.push({si, sj});
  seen[si * n + sj] = true;
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop();
    if ((point(i, j) - region.goal.center).norm() <= region.goal.radius) return true;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= n || b >= n || seen[a * n + b] || !free(a, b)) continue;
        seen[a * n + b] = true;
        queue.push({a, b});
      }
  }
  return false;
}

struct PassPlane {
  Chain chain = ResolveRobot("ur10e");
  TaskPlaneOptions options;
  PlaneRegion region;
  PassPlane() {
    options.start_joints = Ur10eStartJoints();
    options.plane_z = chain.Position(options.start_joints).z();
    const TaskPlaneModel open(chain, options, Scene());
    region = {open.rho_min(), open.rho_max(), chain.Position(options.start_joints).head<2>(),
              GoalDisc{Eigen::Vector2d(1.28, 0.17), 0.1}};
  }
};

TEST(SceneGeneratorTest, DeterministicPerSeedAndInsideTheAnnulus) {
  const PassPlane setup;
  SceneGeneratorOptions options;
  options.boxes = 4;
  options.discs = 4;
  const Scene a = GenerateScene(options, setup.region), b = GenerateScene(options, setup.region);
  ASSERT_EQ(a.obstacles().size(), 8u);
  for (size_t k = 0; k < a.obstacles().size(); ++k) {
    EXPECT_EQ(a.obstacles()[k].center, b.obstacles()[k].center);
    EXPECT_EQ(a.obstacles()[k].size, b.obstacles()[k].size);
    EXPECT_EQ(a.obstacles()[k].radius, b.obstacles()[k].radius);
    const Obstacle& o = a.obstacles()[k];
    EXPECT_EQ(o.type, k < 4 ? Obstacle::Type::kBox : Obstacle::Type::kDisc);
    EXPECT_GE(o.center.norm(), setup.region.rho_min - 1e-12);
    EXPECT_LE(o.center.norm(), setup.region.rho_max + 1e-12);
    const double size = o.type == Obstacle::Type::kDisc ? 2 * o.radius : o.size.minCoeff();
    EXPECT_GE(size, options.min_size - 1e-12);
    EXPECT_LE(o.type == Obstacle::Type::kDisc ? size : o.size.maxCoeff(), options.max_size + 1e-12);
  }
  options.seed = 2;
  EXPECT_NE(GenerateScene(options, setup.region).obstacles()[0].center, a.obstacles()[0].center);
}

TEST(SceneGeneratorTest, StartAndGoalStayFreeAndConnected) {
  const PassPlane setup;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SceneGeneratorOptions options;
    options.seed = seed;
    options.boxes = 5;
    options.discs = 5;
    int attempts = 0;
    const Scene scene = GenerateScene(options, setup.region, &attempts);
    EXPECT_GE(attempts, 1);
    for (const Obstacle& o : scene.obstacles()) {
      EXPECT_FALSE(InsideShape(o, setup.region.start)) << "seed " << seed;
      for (int k = 0; k < 64; ++k) {  // the goal disc's boundary and centre
        const double angle = 2 * M_PI * k / 64;
        EXPECT_FALSE(InsideShape(o, setup.region.goal.center +
                                        setup.region.goal.radius * Eigen::Vector2d(std::cos(angle), std::sin(angle))));
      }
      EXPECT_FALSE(InsideShape(o, setup.region.goal.center));
    }
    EXPECT_TRUE(Connected(scene.obstacles(), setup.region, 0.01)) << "seed " << seed;
  }
}

TEST(SceneGeneratorTest, APlannerFindsAPathThroughAGeneratedScene) {
  const PassPlane setup;
  SceneGeneratorOptions options;
  options.seed = 3;
  options.boxes = 5;
  options.discs = 5;
  const TaskPlaneModel plane(setup.chain, setup.options, GenerateScene(options, setup.region));
  PlanOptions budget;
  budget.iterations = 3000;
  const PlanResult result =
      PlanOnTaskPlane(plane, setup.region.goal, ObjectiveSpec(), ObjectiveSpec(), nullptr, budget, 1);
  EXPECT_TRUE(result.reached()) << OutcomeName(result.outcome);
}

TEST(SceneGeneratorTest, TheFloodFillSeesAWall) {
  const PassPlane setup;
  // A wall along x = 0 across the whole plane separates start (x < 0) and goal (x > 0).
  const Scene walled({Obstacle::Box(0.0, 1.0, 0.2, 2.0), Obstacle::Box(0.0, -1.0, 0.2, 2.0)});
  EXPECT_FALSE(StartConnectsToGoal(walled, setup.region, 0.02));
  EXPECT_FALSE(Connected(walled.obstacles(), setup.region, 0.01));
  EXPECT_TRUE(StartConnectsToGoal(Scene(), setup.region, 0.02));
  SceneGeneratorOptions crowded;
  crowded.discs = 200;
  crowded.min_size = crowded.max_size = 0.5;
  crowded.max_attempts = 3;
  EXPECT_THROW(GenerateScene(crowded, setup.region), InputError);
}

}  // namespace
}  // namespace wsd

#include "wsd/planning/scene_generator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>
#include <vector>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/rng.h"

namespace wsd {
namespace {

// The distance from `point` to the obstacle (0 inside).
double DistanceTo(const Obstacle& obstacle, const Eigen::Vector2d& point) {
  if (obstacle.type == Obstacle::Type::kDisc) return std::max(0.0, (point - obstacle.center).norm() - obstacle.radius);
  const Eigen::Vector2d gap = ((point - obstacle.center).cwiseAbs() - obstacle.size / 2.0).cwiseMax(0.0);
  return gap.norm();
}

Obstacle Draw(bool box, const SceneGeneratorOptions& options, const PlaneRegion& region, Xoshiro256* rng) {
  const double angle = 2.0 * M_PI * rng->Uniform();
  const double lo = region.rho_min * region.rho_min, hi = region.rho_max * region.rho_max;
  const double rho = std::sqrt(lo + (hi - lo) * rng->Uniform());
  const double x = rho * std::cos(angle), y = rho * std::sin(angle);
  auto size = [&] { return options.min_size + (options.max_size - options.min_size) * rng->Uniform(); };
  if (box) {
    const double width = size();
    return Obstacle::Box(x, y, width, size());
  }
  return Obstacle::Disc(x, y, size() / 2.0);
}

bool KeepsClear(const Obstacle& obstacle, const SceneGeneratorOptions& options, const PlaneRegion& region) {
  return DistanceTo(obstacle, region.start) > options.clearance &&
         DistanceTo(obstacle, region.goal.center) > region.goal.radius + options.clearance;
}

}  // namespace

SceneGeneratorOptions SceneGeneratorFromConfig(const ConfigNode& node) {
  if (!node.IsMap()) node.Fail("generate is a map {seed, boxes, discs, min_size, max_size, clearance, cell}");
  node.RequireOnlyKeys({"seed", "boxes", "discs", "min_size", "max_size", "clearance", "cell", "max_attempts"});
  SceneGeneratorOptions options;
  const long long seed = node["seed"].AsInt();
  if (seed < 0) node["seed"].Fail("must be non-negative");
  options.seed = static_cast<std::uint64_t>(seed);
  const long long boxes = node.Get("boxes", static_cast<long long>(options.boxes));
  const long long discs = node.Get("discs", static_cast<long long>(options.discs));
  if (boxes < 0 || boxes > 1000) node["boxes"].Fail("must lie in [0, 1000]");
  if (discs < 0 || discs > 1000) node["discs"].Fail("must lie in [0, 1000]");
  options.boxes = static_cast<int>(boxes);
  options.discs = static_cast<int>(discs);
  options.min_size = node.Get("min_size", options.min_size);
  options.max_size = node.Get("max_size", options.max_size);
  if (!(options.min_size > 0.0)) node["min_size"].Fail("must be positive (metres)");
  if (!(options.max_size >= options.min_size)) node["max_size"].Fail("must be at least min_size (metres)");
  options.clearance = node.Get("clearance", options.clearance);
  if (!(options.clearance >= 0.0)) node["clearance"].Fail("must be non-negative (metres)");
  options.cell = node.Get("cell", options.cell);
  if (!(options.cell >= 1e-3 && options.cell <= 1.0)) node["cell"].Fail("must lie in [0.001, 1] metres");
  const long long attempts = node.Get("max_attempts", static_cast<long long>(options.max_attempts));
  if (attempts < 1 || attempts > 100000) node["max_attempts"].Fail("must lie in [1, 100000]");
  options.max_attempts = static_cast<int>(attempts);
  return options;
}

bool StartConnectsToGoal(const Scene& scene, const PlaneRegion& region, double cell) {
  const int n = static_cast<int>(std::ceil(2.0 * region.rho_max / cell));
  auto center = [&](int i, int j) {
    return Eigen::Vector2d(-region.rho_max + (i + 0.5) * cell, -region.rho_max + (j + 0.5) * cell);
  };
  auto free = [&](int i, int j) {
    const Eigen::Vector2d point = center(i, j);
    const double rho = point.norm();
    return rho >= region.rho_min && rho <= region.rho_max && !scene.PointInCollision(point);
  };
  auto index = [&](double coordinate) {
    return std::clamp(static_cast<int>(std::floor((coordinate + region.rho_max) / cell)), 0, n - 1);
  };
  const int si = index(region.start.x()), sj = index(region.start.y());
  if (!free(si, sj)) return false;
  std::vector<char> seen(static_cast<size_t>(n) * n, 0);
  std::deque<std::pair<int, int>> queue = {{si, sj}};
  seen[static_cast<size_t>(si) * n + sj] = 1;
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    if (region.goal.Contains(center(i, j))) return true;
    const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& step : steps) {
      const int a = i + step[0], b = j + step[1];
      if (a < 0 || b < 0 || a >= n || b >= n || seen[static_cast<size_t>(a) * n + b] || !free(a, b)) continue;
      seen[static_cast<size_t>(a) * n + b] = 1;
      queue.emplace_back(a, b);
    }
  }
  return false;
}

Scene GenerateScene(const SceneGeneratorOptions& options, const PlaneRegion& region, int* attempts) {
  Xoshiro256 rng(options.seed, 11);
  for (int attempt = 1; attempt <= options.max_attempts; ++attempt) {
    std::vector<Obstacle> obstacles;
    for (int k = 0; k < options.boxes + options.discs; ++k) {
      Obstacle obstacle;
      int draws = 0;
      do {
        obstacle = Draw(k < options.boxes, options, region, &rng);
      } while (!KeepsClear(obstacle, options, region) && ++draws < 10000);
      obstacles.push_back(obstacle);
    }
    Scene scene(std::move(obstacles));
    const bool clear = std::all_of(scene.obstacles().begin(), scene.obstacles().end(),
                                   [&](const Obstacle& o) { return KeepsClear(o, options, region); });
    if (clear && StartConnectsToGoal(scene, region, options.cell)) {
      if (attempts != nullptr) *attempts = attempt;
      return scene;
    }
  }
  throw InputError("", "generate", std::to_string(options.seed),
                   "no scene of " + std::to_string(options.max_attempts) +
                       " draws keeps the start and the goal free and connected (fewer or smaller obstacles?)");
}

}  // namespace wsd

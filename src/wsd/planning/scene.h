// The planning scene on the task plane (docs/mathematics.md, "Planning"): obstacles — axis-aligned boxes and discs, in
// the plane's (x, y) coordinates of the robot's base frame, metres — and the goal region, a disc.
//
//   scene:   {obstacles: [{type: box, center: [x, y], size: [w, h]}, {type: disc, center: [x, y], radius: r}]}
//   goal:    {center: [x, y], radius: r}
//
// A point collides when it lies in an obstacle (boundary included). For planar chains in joint
// space every link segment (base → joint 2 → … → tip) is tested against the same shapes.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "wsd/kinematics/chain.h"

namespace wsd {

class ConfigNode;

struct Obstacle {
  enum class Type { kBox, kDisc };
  Type type = Type::kDisc;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // box: width (x) and height (y)
  double radius = 0.0;                             // disc

  // Named constructors, so a box cannot be left with the default disc type.
  static Obstacle Box(double x, double y, double width, double height);
  static Obstacle Disc(double x, double y, double radius);

  bool Contains(const Eigen::Vector2d& point) const;
  // The segment a–b touches the obstacle (Liang–Barsky clipping for boxes, point–segment
  // distance for discs).
  bool IntersectsSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
};

struct GoalDisc {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
  bool Contains(const Eigen::Vector2d& point) const { return (point - center).norm() <= radius; }
};

class Scene {
 public:
  Scene() = default;
  explicit Scene(std::vector<Obstacle> obstacles) : obstacles_(std::move(obstacles)) {}
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }

  bool PointInCollision(const Eigen::Vector2d& point) const;
  bool SegmentInCollision(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // Planar chains: any link segment in collision. Other chains: the end-effector point (x, y).
  bool ChainInCollision(const Chain& chain, const Eigen::VectorXd& joints) const;

 private:
  std::vector<Obstacle> obstacles_;
};

// `node` is the `scene` map (missing or null: no obstacles); an unknown type or key, a non-positive
// size or radius is an InputError naming the key path ("scene.obstacles[2].type").
Scene SceneFromConfig(const ConfigNode& node);
GoalDisc GoalFromConfig(const ConfigNode& node);
// The obstacles as the JSON list the results' summary.json files carry (and the plotting scripts read):
// [{type: disc, center: [x, y], radius: r} | {type: box, center: [x, y], size: [w, h]}, …].
nlohmann::json SceneJson(const Scene& scene);

}  // namespace wsd

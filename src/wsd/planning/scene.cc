#include "wsd/planning/scene.h"

#include <algorithm>

#include "wsd/core/config_node.h"

namespace wsd {
namespace {

Eigen::Vector2d ReadPoint(const ConfigNode& node) {
  const std::vector<double> values = node.AsDoubles();
  if (values.size() != 2) node.Fail("expected [x, y] in metres");
  return Eigen::Vector2d(values[0], values[1]);
}

double ReadPositive(const ConfigNode& node) {
  const double value = node.AsDouble();
  if (!(value > 0.0)) node.Fail("must be positive (metres)");
  return value;
}

}  // namespace

Obstacle Obstacle::Box(double x, double y, double width, double height) {
  Obstacle box;
  box.type = Type::kBox;
  box.center = Eigen::Vector2d(x, y);
  box.size = Eigen::Vector2d(width, height);
  return box;
}

Obstacle Obstacle::Disc(double x, double y, double radius) {
  Obstacle disc;
  disc.type = Type::kDisc;
  disc.center = Eigen::Vector2d(x, y);
  disc.radius = radius;
  return disc;
}

bool Obstacle::Contains(const Eigen::Vector2d& point) const {
  if (type == Type::kDisc) return (point - center).norm() <= radius;
  return ((point - center).cwiseAbs() - 0.5 * size).maxCoeff() <= 0.0;
}

bool Obstacle::IntersectsSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const Eigen::Vector2d direction = b - a;
  if (type == Type::kDisc) {
    const double length_squared = direction.squaredNorm();
    const double t = length_squared > 0.0 ? std::clamp((center - a).dot(direction) / length_squared, 0.0, 1.0) : 0.0;
    return (a + t * direction - center).norm() <= radius;
  }
  double enter = 0.0, leave = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    const double low = center[axis] - 0.5 * size[axis], high = center[axis] + 0.5 * size[axis];
    if (direction[axis] == 0.0) {
      if (a[axis] < low || a[axis] > high) return false;
      continue;
    }
    double t0 = (low - a[axis]) / direction[axis], t1 = (high - a[axis]) / direction[axis];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter > leave) return false;
  }
  return true;
}

bool Scene::PointInCollision(const Eigen::Vector2d& point) const {
  return std::any_of(obstacles_.begin(), obstacles_.end(), [&](const Obstacle& o) { return o.Contains(point); });
}

bool Scene::SegmentInCollision(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return std::any_of(obstacles_.begin(), obstacles_.end(),
                     [&](const Obstacle& o) { return o.IntersectsSegment(a, b); });
}

bool Scene::ChainInCollision(const Chain& chain, const Eigen::VectorXd& joints) const {
  if (!chain.planar()) return PointInCollision(chain.Position(joints).head<2>());
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  for (int i = 0; i < chain.dof(); ++i) {
    frame = frame * chain.LinkTransform(i, joints[i]);
    const Eigen::Vector2d next = frame.translation().head<2>();
    if (SegmentInCollision(previous, next)) return true;
    previous = next;
  }
  return false;
}

Scene SceneFromConfig(const ConfigNode& node) {
  if (node.IsNull()) return Scene();
  node.RequireOnlyKeys({"name", "obstacles"});  // name: the scene's name in results
  std::vector<Obstacle> obstacles;
  const ConfigNode list = node["obstacles"];
  if (list.IsNull()) return Scene();
  if (!list.IsSequence()) list.Fail("expected a list of obstacles");
  for (size_t i = 0; i < list.size(); ++i) {
    const ConfigNode item = list[i];
    if (!item.IsMap()) item.Fail("an obstacle is a map with a type");
    const std::string type = item["type"].AsString();
    Obstacle obstacle;
    if (type == "box") {
      item.RequireOnlyKeys({"type", "center", "size"});
      obstacle.type = Obstacle::Type::kBox;
      obstacle.size = ReadPoint(item["size"]);
      if (!(obstacle.size.minCoeff() > 0.0)) item["size"].Fail("box sides must be positive (metres)");
    } else if (type == "disc") {
      item.RequireOnlyKeys({"type", "center", "radius"});
      obstacle.type = Obstacle::Type::kDisc;
      obstacle.radius = ReadPositive(item["radius"]);
    } else {
      item["type"].Fail("unknown obstacle type (valid: box, disc)");
    }
    obstacle.center = ReadPoint(item["center"]);
    obstacles.push_back(obstacle);
  }
  return Scene(std::move(obstacles));
}

GoalDisc GoalFromConfig(const ConfigNode& node) {
  if (!node.IsMap()) node.Fail("the goal is a map {center: [x, y], radius: r}");
  node.RequireOnlyKeys({"center", "radius"});
  GoalDisc goal;
  goal.center = ReadPoint(node["center"]);
  goal.radius = ReadPositive(node["radius"]);
  return goal;
}

nlohmann::json SceneJson(const Scene& scene) {
  nlohmann::json obstacles = nlohmann::json::array();
  for (const Obstacle& obstacle : scene.obstacles()) {
    const std::vector<double> center = {obstacle.center.x(), obstacle.center.y()};
    if (obstacle.type == Obstacle::Type::kDisc) {
      obstacles.push_back({{"type", "disc"}, {"center", center}, {"radius", obstacle.radius}});
    } else {
      obstacles.push_back({{"type", "box"}, {"center", center}, {"size", {obstacle.size.x(), obstacle.size.y()}}});
    }
  }
  return obstacles;
}

}  // namespace wsd

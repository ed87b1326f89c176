#include "wsd/planning/path_metrics.h"

#include <algorithm>
#include <cmath>

namespace wsd {
namespace {

double NodeSum(const std::vector<MotionSample>& waypoints, const ObjectiveSpec& j2, const NormalisedField* density) {
  ObjectiveSpec node = j2;
  node.weighted = node.weighs_density = true;
  node.form = J2Form::kNode;
  double sum = 0.0;
  for (size_t k = 1; k < waypoints.size(); ++k) sum += MotionCost(node, density, {waypoints[k - 1], waypoints[k]});
  return sum;
}

}  // namespace

std::vector<MotionSample> ResampleByArcLength(const std::vector<MotionSample>& dense, double spacing) {
  std::vector<MotionSample> waypoints;
  if (dense.empty()) return waypoints;
  waypoints.push_back(dense.front());
  double travelled = 0.0, next = spacing;
  for (size_t k = 1; k < dense.size(); ++k) {
    const double step = (dense[k].point - dense[k - 1].point).norm();
    while (step > 0.0 && travelled + step >= next) {
      const double t = (next - travelled) / step;
      waypoints.push_back({dense[k - 1].joints + t * (dense[k].joints - dense[k - 1].joints),
                           dense[k - 1].point + t * (dense[k].point - dense[k - 1].point)});
      next += spacing;
    }
    travelled += step;
  }
  if ((waypoints.back().point - dense.back().point).norm() > 1e-9 * std::max(1.0, spacing)) {
    waypoints.push_back(dense.back());
  }
  return waypoints;
}

WaypointDexterity DexterityAt(const Chain& chain, const NormalisedField* density, const MotionSample& sample) {
  WaypointDexterity dexterity;
  dexterity.radius = sample.point.head<2>().norm();
  dexterity.density = density ? std::exp(density->LogNormalised(sample.point)) : NAN;
  const Eigen::MatrixXd jacobian = chain.TaskJacobian(sample.joints);
  dexterity.manipulability = Manipulability(jacobian);
  dexterity.inverse_condition = InverseConditionNumber(jacobian);
  return dexterity;
}

PathMetrics EvaluatePath(const Chain& chain, const std::vector<MotionSample>& dense,
                         const std::vector<MotionSample>& nodes, const ObjectiveSpec& j2,
                         const NormalisedField* density, double spacing) {
  PathMetrics metrics;
  if (dense.empty()) return metrics;
  const std::vector<MotionSample> waypoints = ResampleByArcLength(dense, spacing);
  metrics.waypoints = static_cast<int>(waypoints.size());
  metrics.j1 = JointDistance(waypoints);
  for (size_t k = 1; k < dense.size(); ++k) metrics.length += (dense[k].point - dense[k - 1].point).norm();
  if (density) {
    metrics.j2 = NodeSum(waypoints, j2, density);
    metrics.j2_nodes = NodeSum(nodes, j2, density);
    ObjectiveSpec integral = j2;
    integral.weighted = integral.weighs_density = true;
    integral.form = J2Form::kIntegral;
    metrics.j2_integral = MotionCost(integral, density, dense);
  }
  double radius_sum = 0.0, density_sum = 0.0, manipulability_sum = 0.0, inverse_condition_sum = 0.0;
  metrics.min_radius = metrics.min_manipulability = INFINITY;
  for (const MotionSample& waypoint : waypoints) {
    const WaypointDexterity dexterity = DexterityAt(chain, density, waypoint);
    radius_sum += dexterity.radius;
    density_sum += dexterity.density;
    manipulability_sum += dexterity.manipulability;
    inverse_condition_sum += dexterity.inverse_condition;
    metrics.min_radius = std::min(metrics.min_radius, dexterity.radius);
    metrics.min_manipulability = std::min(metrics.min_manipulability, dexterity.manipulability);
  }
  const double count = static_cast<double>(waypoints.size());
  metrics.mean_radius = radius_sum / count;
  metrics.mean_density = density_sum / count;
  metrics.mean_manipulability = manipulability_sum / count;
  metrics.mean_inverse_condition = inverse_condition_sum / count;
  return metrics;
}

}  // namespace wsd

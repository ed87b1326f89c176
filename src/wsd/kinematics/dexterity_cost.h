// Resource estimates of the dexterity computations (docs/limits.md, "Resource guards"), from their
// inputs alone, for core/resource_limits.h CheckResources: each dexterity kind states them before
// it runs, so --max-memory, --max-work and a config's `limits:` apply to it as to every other kind.
#pragma once

#include "wsd/core/resource_limits.h"

namespace wsd {

// Operations of one reachability test of one task point at one orientation: the analytic UR IK of
// its 8 branches and their joint-limit checks (about 5000 floating-point operations).
inline constexpr double kOperationsPerOrientationTest = 5000.0;

// The reachability index (kinematics/dexterity.h) at `points` task points over `orientations`
// rotations: memory the rotation set (9 doubles each) and one value per point; work points ×
// orientations tests.
inline ResourceEstimate ReachabilityCost(double points, double orientations) {
  return {72.0 * orientations + 8.0 * points, points * orientations * kOperationsPerOrientationTest};
}

// Points of a square grid of side 2 · half_width at spacing `step`: (2 · half_width / step + 1)².
inline double GridPoints(double half_width, double step) {
  const double side = 2.0 * half_width / step + 1.0;
  return side * side;
}

// A Monte Carlo density map of `samples` joint draws of a `joints`-joint chain binned on `points`
// cells: forward kinematics (about 40 operations a joint) per sample; one count per cell.
inline ResourceEstimate MonteCarloMapCost(double samples, int joints, double points) {
  return {8.0 * points, samples * (40.0 * joints + 10.0)};
}

}  // namespace wsd

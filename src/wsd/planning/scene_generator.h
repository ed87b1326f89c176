// Random scenes on the task plane (docs/planning.md, "Generated scenes"): axis-aligned boxes and
// discs of random size and place inside the reachable annulus ρ_min ≤ ‖(x, y)‖ ≤ ρ_max, with the
// start and the goal disc kept free and connected. One draw: each obstacle's centre uniform by area
// in the annulus (angle uniform, ρ² uniform); a box's sides and a disc's diameter uniform in
// [min_size, max_size]. An obstacle that comes within `clearance` of the start point or of the goal
// disc is redrawn; a scene whose free space does not connect the start to the goal disc (a 4-connected
// flood fill over the grid cells of side `cell` whose centres lie in the annulus and in no obstacle)
// is redrawn whole. The draws come from Xoshiro256(seed), so a seed gives the same scene on every
// machine. Connectivity is that of the plane's free space: the task-plane planner also needs IK along
// the way, which the annulus bounds guarantee.
//
//   scene: {name: random-1, generate: {seed: 1, boxes: 3, discs: 3, min_size: 0.1, max_size: 0.35,
//                                       clearance: 0.05, cell: 0.02}}
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "wsd/planning/scene.h"

namespace wsd {

class ConfigNode;

struct SceneGeneratorOptions {
  std::uint64_t seed = 1;
  int boxes = 3;
  int discs = 3;
  double min_size = 0.1;    // m: box side, disc diameter
  double max_size = 0.35;   // m
  double clearance = 0.05;  // m: free margin around the start point and the goal disc
  double cell = 0.02;       // m: flood-fill grid
  int max_attempts = 1000;  // whole scenes drawn before giving up
};

// The region a scene is drawn in.
struct PlaneRegion {
  double rho_min = 0.0, rho_max = 0.0;  // the reachable annulus [m]
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  GoalDisc goal;
};

// Reads the `generate` map; bad counts, sizes or margins are an InputError naming the key.
SceneGeneratorOptions SceneGeneratorFromConfig(const ConfigNode& node);

// The scene of `options.seed`; *attempts (if given) receives the number of whole scenes drawn.
// Throws InputError (key "generate") when no draw of max_attempts is free and connected.
Scene GenerateScene(const SceneGeneratorOptions& options, const PlaneRegion& region, int* attempts = nullptr);

// Whether the free cells of the annulus connect the start to the goal disc (the generator's test).
bool StartConnectsToGoal(const Scene& scene, const PlaneRegion& region, double cell);

}  // namespace wsd

// The `dexterity-maps` experiment (experiments/dexterity_maps): every dexterity measure of
// plane_maps.h on a grid of a UR arm's task plane, and how far they agree.
//
//   kind: dexterity-maps
//   robot: ur10e                                           # a UR-family preset or robot file
//   density: {method: agm-hom, order: 4, depth: 2, fitter: ceres}   # any method of density/density_method.h
//   task: {plane_z: 0.4452, start_joints_deg: [...], joint_limits_deg: 360}
//         # the task orientation and the planner's IK branch are the start's; the limits bound R and the branches
//   grid: {step: 0.02, half_width: 1.46}                   # metres; step > 0
//   orientations: 512                                      # size of the super-Fibonacci SO(3) set, >= 1
//   monte_carlo: {samples: 100000000, slab: 0.02, seed: 1} # the density_mc reference
//   measures: [density, density_mc, reachability, ...]     # default: all of DexterityMeasureNames()
//   scene: {obstacles: [...]}                              # planning/scene.h; recorded for the figure only
//
// Agreement is measured over the reachable region — the grid points where some IK branch reaches
// the task pose within the limits (branches ≥ 1) — by Spearman's ρ_s of every pair of measures, and
// where a pair disagrees most: the points with the largest |u_a − u_b|, u = (rank − 1)/(n − 1) the
// point's rank quantile under each measure.
//
// Outputs in out_dir: maps.csv (x, y, one column per measure), correlations.csv (measure_a, measure_b,
// spearman, points), disagreements.csv (measure_a, measure_b, order, x, y, value_a, value_b,
// quantile_a, quantile_b; the 5 largest per pair), rows.csv (one row per measure: its compute time),
// summary.json (grid, orientation count, threads, times, correlations, scene, start flange).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "wsd/density/density_method.h"
#include "wsd/dexterity/plane_maps.h"
#include "wsd/kinematics/chain.h"
#include "wsd/kinematics/ur_ik.h"
#include "wsd/planning/scene.h"

namespace wsd {

class ConfigNode;

struct DexterityMapsExperiment {
  std::string source;
  Chain chain = Chain::Planar("none", {Joint{}});
  std::shared_ptr<const DensityMethod> density;  // the `density` measure's method (validated)
  Vector6d start_joints = Vector6d::Zero();
  double joint_limit = 2.0 * M_PI;  // R and branches: |θ_i| ≤ joint_limit
  PlaneGrid grid;
  int orientations = 512;
  long long mc_samples = 100000000;
  double mc_slab = 0.02;
  std::uint64_t mc_seed = 1;
  std::vector<std::string> measures;
  Scene scene;

  // Parses and validates everything; throws InputError on bad input.
  static DexterityMapsExperiment FromConfig(const ConfigNode& config);
};

// Computes the maps and writes the outputs into out_dir (which must exist); prints the correlations.
int RunDexterityMaps(const DexterityMapsExperiment& experiment, const std::string& out_dir);

}  // namespace wsd

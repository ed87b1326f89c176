// Experiment kind `dexterity-maps` (experiments/dexterity_maps): every dexterity measure of
// dexterity/plane_maps.h on a grid of a UR arm's task plane, and how far they agree.
//
//   kind: dexterity-maps
//   robot: ur10e                                           # a UR-family preset or robot file
//   density: {method: agm-hom, order: 4, depth: 2, fitter: ceres}   # any method of density/density_method.h
//   task: {plane_z: 0.4452, start_joints_deg: [...], joint_limits_deg: 360}
//         # the task orientation and the planner's IK branch are the start's; the limits bound R and the branches
//   grid: {step: 0.02, half_width: 1.46}                   # metres; step > 0
//   row_blocks: 1                                          # runs per row-wise measure group (1 … grid rows)
//   orientations: 512                                      # size of the super-Fibonacci SO(3) set, >= 1
//   monte_carlo: {samples: 100000000, slab: 0.02, seed: 1} # the density_mc reference
//   measures: [density, density_mc, reachability, ...]     # default: all of DexterityMeasureNames()
//   scene: {obstacles: [...]}                              # planning/scene.h; recorded for the figure only
//
// The run list (so --list, --shard K/N, --resume and wsd merge work as for every kind): the
// task-orientation group (branches — always, it defines the reachable region — and the wanted ones of
// manipulability, inverse_condition, manipulability_branch, inverse_condition_branch) and reachability,
// each in `row_blocks` runs of consecutive grid rows; density and density_mc, one run each over the
// whole grid (each is normalised by its grid maximum, and density_mc's samples cover the whole plane).
// Every value depends on its grid point only, so the maps do not depend on the blocks, shards or threads.
// Each run writes map_<run>.csv (its measures' values at its points, in grid order); rows.csv has one
// row per run (group, first_row, rows, measures, time_s, points, threads).
//
// Once every run of the list is recorded without failure — at the end of `wsd run` without --shard,
// of the --resume that completes it, or of `wsd merge` — FinishDexterityMaps assembles, from
// maps_plan.json and the map_<run>.csv files: maps.csv (x, y, one column per measure), correlations.csv
// (measure_a, measure_b, spearman, points), disagreements.csv (measure_a, measure_b, order, x, y,
// value_a, value_b, quantile_a, quantile_b; the 5 largest per pair) and summary.json (grid,
// orientation count, threads, times, correlations, scene, start flange), and prints the correlations.
// Agreement is measured over the reachable region — the grid points where some IK branch reaches the
// task pose within the limits (branches ≥ 1) — by Spearman's ρ_s of every pair of measures, and where
// a pair disagrees most: the points with the largest |u_a − u_b|, u = (rank − 1)/(n − 1) the point's
// rank quantile under each measure. Every number is written in shortest round-trip precision.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "wsd/dexterity/plane_maps.h"
#include "wsd/harness/experiment.h"
#include "wsd/kinematics/chain.h"

namespace wsd {

std::unique_ptr<RunPlan> MakeDexterityMapsPlan(const ConfigNode& config, const ExperimentContext& context);

// The maps of a dexterity-maps config computed in memory over the whole grid, by the runs' own code:
// the values maps.csv holds (without the files, the Spearman tables or the run list). `chain`, when
// given, replaces the config's robot (the Python module's wsd.Robot). An InputError on bad input.
struct DexterityMaps {
  PlaneGrid grid;
  std::vector<std::string> measures;                  // the config's, in maps.csv column order
  std::map<std::string, std::vector<double>> values;  // by measure, plus "branches"; grid order
};
DexterityMaps ComputeDexterityMaps(const ConfigNode& config, const Chain* chain = nullptr);

// The experiment's files from a folder holding every run (see above); an InputError when a run's
// row or map file is missing.
void FinishDexterityMaps(const std::string& out_dir);

}  // namespace wsd

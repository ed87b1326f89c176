// `kind: reach-maps` (docs/formats.md, "Reach maps"): solution-count and capability maps without
// inverse kinematics (reach/reach_map.h), one run per robot × cell × samples × weight:
//
//   kind: reach-maps
//   robots: [ur10e, {robot: ../configs/robots/panda.urdf, label: panda}]   (harness/robot_entry.h)
//   cells: [0.05, 0.1]              position cell edges [m]
//   samples: [1e8]                  joint samples per map
//   weights: [manipulability, none] what weighs a sample (none: FK hit counts)
//   orientation_cells: 72           K of the orientation grid (0: no capability map)
//   sampler: pseudo                 pseudo | sobol
//   seed: 1
//
// Run i writes positions_<i>.csv and capability_<i>.h5 into the results folder; its row holds the
// time, the cells hit, the largest S and E[w] (the total weight, |Q| E[w] = ∫∫ N dR dx).
#pragma once

#include <memory>

#include "wsd/harness/experiment.h"

namespace wsd {

std::unique_ptr<RunPlan> MakeReachMapsPlan(const ConfigNode& config, const ExperimentContext& context);

}  // namespace wsd

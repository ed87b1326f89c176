// `kind: reach-accuracy` (docs/formats.md, "Reach maps"): the reachability maps of
// reach/reach_methods.h — IK maps, FK hit counts, weighted FK counts, maxent — built on the same arm
// and scored against one IK reference per robot:
//
//   kind: reach-accuracy
//   robots: [ur10e, planar-3]                      (UR family or planar 3R: ik_count.h)
//   reference: {points: 100, rotations: 1000, poses: 100000, seed: 7}
//   methods: [{name: ik-map, cell: [0.2, 0.1]}, {name: weighted-fk, cell: 0.1, samples: [1e7, 1e8]}, …]
//
// The reference: held-out points x uniform in the reach box whose S_IK(x) (the mean N over
// `rotations` Haar rotations) is at least 10 % of the largest among 4 × `points` candidates, with
// R_IK(x), the fraction of those rotations reached; and `poses` uniform poses labelled reachable
// when N >= 1. A row: the build time and memory of the map; the median and 90th percentile of
// |S / S_IK − 1| over the points, its median over the core points (S_IK >= 50 % of the largest),
// the mean |R − R_IK|; the balanced accuracy, true- and false-positive rates of its pose
// classification.
#pragma once

#include <memory>

#include "wsd/harness/experiment.h"

namespace wsd {

std::unique_ptr<RunPlan> MakeReachAccuracyPlan(const ConfigNode& config, const ExperimentContext& context);

}  // namespace wsd

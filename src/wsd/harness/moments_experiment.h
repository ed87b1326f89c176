// Experiment kind `moments`: robots × orders × back ends (each with its options; a list-valued
// option expands into one configuration per value) × repetitions. For every (robot, order) the
// `exact` moments are computed first (timed) and every run is scored against them with
// MaxRelativeErrorPerOrder (err_1 … err_D; see moment_set.h for how zero moments are handled).
//
//   kind: moments
//   name: moment_accuracy            # results/<name>/<UTC stamp>/
//   robots:                          # preset, robot file (relative to this file), or a map:
//     - ur10e
//     - {robot: ur10e, label: ur10e-narrow, limits_deg: [[-10, 20], [-30, 5], ...]}  # or one [lo, hi] for all
//   orders: [2, 4, 8]
//   backends:
//     - exact
//     - {name: monte-carlo, samples: [1e3, 1e5], sampler: pseudo, orders: [2, 4]}
//   repetitions: 1                   # random back ends use seeds seed, seed + 1, ...
//   seed: 1
//
// rows.csv columns (after the engine's run, run_key, sweep.<path>): experiment, robot, joints, order, backend, samples,
// sampler, cells, angular_nodes, repetition, seed, evaluations, time_s, exact_time_s, err_1 … err_<max order>,
// max_abs_z (max |m̂ − m| / stderr over moments with a standard error), status, error. The exact
// reference is computed once per (robot, order) in a process and timed (exact_time_s).
// status: ok; unsupported (the back end cannot serve this chain, e.g. cut-joint:K has no rule for
// that many joints — recorded, not a failure); failed (counted: the exit code is then 1).
#pragma once

#include "wsd/harness/experiment.h"

namespace wsd {

// The run list of one `moments` config (see experiment.h for the RunPlan contract).
std::unique_ptr<RunPlan> MakeMomentsPlan(const ConfigNode& config, const ExperimentContext& context);

}  // namespace wsd

// Experiment kind `density` (docs/mathematics.md, "Gaussian mixtures from moments" and "Density accuracy metrics"):
// workspace densities by AGM-HOM and the baselines, scored against one independent Monte Carlo reference per robot.
//
//   kind: density
//   name: density_accuracy
//   robots: [ur10e, {robot: ur10e.urdf, label: ur10e-urdf}]   # harness/robot_entry.h (relative to this file)
//   reference_samples: 1000000             # reference set, drawn with reference_seed
//   reference_seed: 987654321              # must differ from `seed`
//   grid_cells: 32                         # grid metrics: cells per axis over the reference box
//   seed: 1                                # EM / histogram training samples
//   methods:                               # the density family (density/density_method.h); list values
//     - {name: agm-hom, fitter: ceres, order: [2, 4, 6, 8], depth: [1, 2, 3], beta: 0.5}   # expand
//     - {name: agm-hom, fitter: nlopt:LN_BOBYQA, order: [2, 4], depth: 1}
//     - gaussian
//     - {name: batch, batches: [2, 3]}
//     - {name: em, components: [6, 36], samples: [1e4, 1e5, 1e6]}
//     - {name: histogram, cells: [16, 32], samples: [1e4, 1e5, 1e6]}  # pseudocount 0.5, on the reference box
//   artifacts: {mixtures: true, samples: 20000}  # optional per-run files for figures (none by default)
//
// One run per entry and combination of its list values (fitter × order × depth for agm-hom), in
// list order. The old per-method blocks (agm_hom:, em:, …) fail naming `methods:`.
//
// rows.csv (after the engine's run, run_key, sweep.<path>): experiment, robot (the entry's label),
// method, fitter, order, depth, beta, batches, samples, cells, moments, solver, components (each
// blank where the method has no such option, or does not use it; components is em's K), then
// mixture_components (the estimate's component count), time_s, iterations, converged, termination,
// initial_residual, final_residual (maxent: the basis-moment mismatch), log_likelihood, hellinger,
// total_variation, kl, ise, status, error. A maxent fit that fails is status `failed` with the
// solver's reason. artifacts, named by the run index i (rows.csv `run`): mixtures → mixture_<i>.json
// (Mixture JSON, docs/formats.md) of every mixture method, density_<i>.json (docs/formats.md,
// "Max-entropy density") of maxent and, for agm-hom, split_<i>.json (the last level's split before
// its fit); samples: N → samples_<i>.csv (x, y[, z]) with the first N points of the robot's Monte
// Carlo reference set.
#pragma once

#include "wsd/harness/experiment.h"

namespace wsd {

// The run list of one `density` config (see experiment.h for the RunPlan contract).
std::unique_ptr<RunPlan> MakeDensityPlan(const ConfigNode& config, const ExperimentContext& context);

}  // namespace wsd

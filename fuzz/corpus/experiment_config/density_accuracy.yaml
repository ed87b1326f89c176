# Density accuracy: AGM-HOM (orders × depths × fitters) against the single Gaussian, the
# batch mixture, EM on Monte Carlo samples and histograms, all scored on one independent Monte
# Carlo reference per robot (held-out log-likelihood, Hellinger, TV, KL, ISE on a 32³ / 32² grid).
# Depth 3 (216 components, 2160 parameters on ur10e) runs with ceres only (LM with CGNR steps,
# ≤ 6 s); SLSQP keeps a dense n × n quasi-Newton matrix and solves an n-variable QP per step (≈ 10 s
# at depth 2 already), so it runs depths 1–2. BOBYQA (derivative-free) runs depth 1 only: with
# (2r)^2·P = 360 parameters it needs > 700 evaluations just to build its first model.
# Reproduce: build/bin/wsd run experiments/density_accuracy/experiment.yaml   (≈ 40 s on 2 cores)
#            /usr/bin/python3 plotting/density_accuracy.py results/density_accuracy/<stamp>
kind: density
name: density_accuracy
description: AGM-HOM vs single Gaussian, batch mixture, EM and histogram densities
robots: [ur10e, planar-3]
reference_samples: 1000000
reference_seed: 987654321
grid_cells: 32
seed: 1
methods:
  - {name: agm-hom, fitter: ceres, order: [2, 4, 6, 8], depth: [1, 2, 3], beta: 0.5}
  - {name: agm-hom, fitter: nlopt:LD_SLSQP, order: [2, 4, 6, 8], depth: [1, 2], beta: 0.5}
  - {name: agm-hom, fitter: nlopt:LN_BOBYQA, order: [2, 4, 6, 8], depth: [1], beta: 0.5}
  - gaussian
  - {name: batch, batches: [2, 3]}
  - {name: em, components: [6, 36], samples: [1e4, 1e5, 1e6]}
  - {name: histogram, cells: [16, 32], samples: [1e4, 1e5, 1e6]}

# Density accuracy: AGM-HOM (orders × depths × fitters) against the single Gaussian, the
# batch mixture, EM on Monte Carlo samples and histograms, all scored on one independent Monte
# Carlo reference per robot (held-out log-likelihood, Hellinger, TV, KL, ISE on a 32³ / 32² grid).
# Depth 3 (216 components, 2160 parameters on ur10e) runs with ceres only (LM with CGNR steps,
# ≤ 6 s); SLSQP keeps a dense n × n quasi-Newton matrix and solves an n-variable QP per step (≈ 10 s
# at depth 2 already), so it runs depths 1–2. BOBYQA (derivative-free) runs depth 1 only: with
# (2r)^2·P = 360 parameters it needs > 700 evaluations just to build its first model.
# maxent: the maximum-entropy density of the moments to order D, from exact moments (no sampling),
# from two quadrature back ends (cut:6, convolution) and from Monte Carlo moments of 1e4–1e6
# samples, to show what inexact moments do to it.
# Robots: the ur10e preset, planar-3, the UR10e URDF and the redundant 7-joint Franka Panda.
# Reproduce: build/bin/wsd run experiments/density_accuracy/experiment.yaml   (≈ 80 s on 2 cores)
#            /usr/bin/python3 plotting/density_accuracy.py results/density_accuracy/<stamp>
kind: density
name: density_accuracy
description: AGM-HOM and the maximum-entropy density vs single Gaussian, batch mixture, EM and histogram densities
robots: [ur10e, planar-3, {robot: ../../configs/robots/ur10e.urdf, label: ur10e-urdf}, ../../configs/robots/panda.yaml]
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
  - {name: maxent, order: [2, 4, 6, 8], moments: [exact, cut:6, convolution]}
  - {name: maxent, order: [2, 4, 6, 8], moments: monte-carlo, samples: [1e4, 1e5, 1e6]}

# The paper's Fig. 2 on the planar 2-link chain (θ ~ U(±180°)²): Monte Carlo samples of the
# workspace, the initial split of the moment Gaussian into 2r = 4 children (docs/mathematics.md,
# "Gaussian mixtures from moments") and the AGM-HOM depth-1 fit to the order-4 moments.
# Writes mixture_<run>.json, split_<run>.json and samples_<run>.csv (the first 20000 reference points).
# Reproduce: build/bin/wsd run experiments/density_fig2/experiment.yaml --out results/density_fig2/run
#            /usr/bin/python3 plotting/density_fig2.py results/density_fig2/run
kind: density
name: density_fig2
description: AGM-HOM depth 1 on planar-2, its initial split and Monte Carlo samples
robots: [planar-2]
reference_samples: 100000
reference_seed: 987654321
seed: 1
methods: [{name: agm-hom, fitter: ceres, order: 4, depth: 1, beta: 0.5}]
artifacts: {mixtures: true, samples: 20000}

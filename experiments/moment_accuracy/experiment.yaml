# Moment accuracy: every moment back end against `exact`, error against time.
# Reproduce: build/bin/wsd run experiments/moment_accuracy/experiment.yaml
#            /usr/bin/python3 plotting/moment_accuracy.py results/moment_accuracy/<stamp>
kind: moments
name: moment_accuracy
description: exact vs Monte Carlo (pseudo-random and Sobol) at 1e3 ... 1e7 samples
robots: [ur10e, planar-3, planar-8]
orders: [2, 3, 4, 5, 6, 7, 8]
backends:
  - exact
  - {name: monte-carlo, sampler: pseudo, samples: [1000, 10000, 100000, 1000000, 10000000]}
  - {name: monte-carlo, sampler: sobol, samples: [1024, 16384, 131072, 1048576], orders: [2, 4, 8]}
repetitions: 1
seed: 1

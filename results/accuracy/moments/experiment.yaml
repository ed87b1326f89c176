# Accuracy reference of the regression gate (README, "Regression gate"): the key rows of the
# moment-accuracy figure, small enough to rerun in seconds. Regenerate the committed rows.csv with
# scripts/accuracy-gate.sh --update.
kind: moments
name: accuracy_moments
robots:
  - {robot: ur10e, label: ur10e ±180}
  - {robot: planar-3, label: planar-3 ±90, limits_deg: [-90, 90]}
orders: [4, 8]
backends:
  - exact
  - {name: monte-carlo, sampler: pseudo, samples: 100000}
  - {name: monte-carlo, sampler: sobol, samples: 16384}
  - cut:6
  - gauss-legendre:8
  - {name: convolution, cells: 32, orders: [4]}
repetitions: 1
seed: 1

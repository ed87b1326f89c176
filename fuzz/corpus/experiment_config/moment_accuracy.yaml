# Moment accuracy: every moment back end against `exact`, error against time.
# Robots: planar chains of 2 … 10 links with ±90° and ±180° limits, and ur10e with full (±180°)
# and narrow (±10°) limits; orders 2 … 8. rows.csv carries err_1 … err_8 (max relative error per
# order against exact), evaluations (FK evaluations, quadrature nodes or grid cells) and time_s.
# cut-joint:K has rules for 1 … 6 joints (none for K = 8 at 6 joints): its rows for longer chains
# are recorded as failed with the reason.
# Reproduce: build/bin/wsd run experiments/moment_accuracy/experiment.yaml
#            /usr/bin/python3 plotting/moment_accuracy.py results/moment_accuracy/<stamp>
kind: moments
name: moment_accuracy
description: exact vs Monte Carlo, Gauss-Legendre, CUT (per joint and joint-space) and convolution moments
robots:
  - {robot: planar-2, label: planar-2 ±90, limits_deg: [-90, 90]}
  - {robot: planar-3, label: planar-3 ±90, limits_deg: [-90, 90]}
  - {robot: planar-4, label: planar-4 ±90, limits_deg: [-90, 90]}
  - {robot: planar-5, label: planar-5 ±90, limits_deg: [-90, 90]}
  - {robot: planar-6, label: planar-6 ±90, limits_deg: [-90, 90]}
  - {robot: planar-7, label: planar-7 ±90, limits_deg: [-90, 90]}
  - {robot: planar-8, label: planar-8 ±90, limits_deg: [-90, 90]}
  - {robot: planar-9, label: planar-9 ±90, limits_deg: [-90, 90]}
  - {robot: planar-10, label: planar-10 ±90, limits_deg: [-90, 90]}
  - {robot: planar-2, label: planar-2 ±180}
  - {robot: planar-3, label: planar-3 ±180}
  - {robot: planar-4, label: planar-4 ±180}
  - {robot: planar-5, label: planar-5 ±180}
  - {robot: planar-6, label: planar-6 ±180}
  - {robot: planar-7, label: planar-7 ±180}
  - {robot: planar-8, label: planar-8 ±180}
  - {robot: planar-9, label: planar-9 ±180}
  - {robot: planar-10, label: planar-10 ±180}
  - {robot: ur10e, label: ur10e ±180}
  - {robot: ur10e, label: ur10e ±10, limits_deg: [-10, 10]}
orders: [2, 3, 4, 5, 6, 7, 8]
backends:
  - exact
  - {name: monte-carlo, sampler: pseudo, samples: [1000, 10000, 100000, 1000000]}
  - {name: monte-carlo, sampler: pseudo, samples: 10000000, orders: [4]}
  - {name: monte-carlo, sampler: sobol, samples: [1024, 16384, 131072, 1048576], orders: [2, 4, 8]}
  - {name: gauss-legendre:2}
  - {name: gauss-legendre:4}
  - {name: gauss-legendre:6}
  - {name: gauss-legendre:8}
  - {name: gauss-legendre:12}
  - {name: gauss-legendre:16}
  - {name: gauss-legendre:24}
  - {name: gauss-legendre:32}
  - cut:4
  - cut:6
  - cut:8
  - cut-joint:4
  - cut-joint:6
  - cut-joint:8
  - {name: convolution, cells: [16, 32, 64, 128], orders: [2, 4, 8]}
repetitions: 1
seed: 1

# The smallest density experiment, every method: what the kind writes (tests/gate/column_roles.py).
kind: density
robots: [planar-2]
reference_samples: 2000
grid_cells: 8
methods:
  - {name: agm-hom, fitter: ceres, order: 2, depth: 1}
  - gaussian
  - {name: em, components: 2, samples: 500}
  - {name: maxent, order: 2}
  - {name: maxent, order: 2, moments: monte-carlo, samples: 1000}

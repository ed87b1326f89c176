# The smallest reach-accuracy experiment, every method: what the kind writes (tests/gate/column_roles.py).
kind: reach-accuracy
robots: [planar-3]
reference: {points: 20, rotations: 50, poses: 1000, seed: 7}
methods:
  - {name: ik-map, cell: 0.2, orientations: 72}
  - {name: fk-hits, cell: 0.2, samples: 20000, orientation_cells: 72}
  - {name: weighted-fk, cell: 0.2, samples: 20000, orientation_cells: 72}
  - {name: weighted-fk, cell: 0.2, samples: 20000, orientation_cells: 72, threshold: 1}
  - {name: maxent, order: 4, samples: 20000}

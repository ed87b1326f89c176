# Reachability without inverse kinematics, measured against IK (docs/mathematics.md,
# "Reachability without inverse kinematics"; README.md here): every map of the same arm scored at
# one IK reference — S and R at held-out points with 1000 Haar rotations each, and the
# classification of 10^5 IK-labelled random poses. The IK is analytic for ur10e and planar-3 and
# damped least squares (8 seeded starts per pose) for the redundant panda, whose solution count is
# a self-motion volume that no IK call counts: its rows score R and the pose classification only.
kind: reach-accuracy
name: reach_maps
robots: [ur10e, planar-3, {robot: ../../configs/robots/panda.yaml, label: panda}]
reference: {points: 200, rotations: 1000, poses: 100000, seed: 7}
methods:
  - {name: ik-map, cell: [0.2, 0.1], orientations: 72}
  - {name: fk-hits, cell: [0.1, 0.05], samples: [10000000, 100000000], orientation_cells: 72}
  - {name: weighted-fk, cell: [0.1, 0.05], samples: [10000000, 100000000], orientation_cells: 72}
  - {name: weighted-fk, cell: 0.1, samples: 100000000, orientation_cells: 72, threshold: 1}
  - {name: maxent, order: [6, 8], samples: [1000000, 4000000]}
  - {name: fk-hits, cell: 0.2, samples: 1000000, orientation_cells: 72}
  - {name: weighted-fk, cell: 0.2, samples: 1000000, orientation_cells: 72, threshold: [1, 3]}

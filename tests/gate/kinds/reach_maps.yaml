# The smallest reach-maps experiment: what the kind writes (tests/gate/column_roles.py).
kind: reach-maps
robots: [planar-3]
cells: [0.2]
samples: [20000]
weights: [manipulability, none]
orientation_cells: 72

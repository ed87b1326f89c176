# The smallest moments experiment: what the kind writes (tests/gate/column_roles.py).
kind: moments
robots: [planar-2]
orders: [2]
backends: [exact, {name: monte-carlo, samples: 1000}]

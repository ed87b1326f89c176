# The smallest dexterity-maps experiment: what the kind writes (tests/gate/column_roles.py).
kind: dexterity-maps
robot: ur10e
density: {method: gaussian}
task: {plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225]}
grid: {step: 0.4, half_width: 1.2}
orientations: 8
monte_carlo: {samples: 2000, slab: 0.05}
scene: {obstacles: [{type: disc, center: [0.0, 0.0], radius: 0.30}]}

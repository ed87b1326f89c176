# Dexterity measures on the UR10e / PASS task plane z0 = 0.4452 m (DH base frame), task orientation
# and planner branch from the PASS start θ0 = [0, 0, −15, −75, 90, 225]° (tool z up). The scene is the
# ASSUMED PASS geometry of experiments/pass_ur10e (drawn in the figure only).
kind: dexterity-maps
name: dexterity_maps
robot: ur10e
density: {method: agm-hom, order: 4, depth: 2, fitter: ceres}
task: {plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225], joint_limits_deg: 360}
grid: {step: 0.02, half_width: 1.46}
orientations: 512
monte_carlo: {samples: 100000000, slab: 0.02, seed: 1}
scene:
  obstacles:
    - {type: disc, center: [0.0, 0.0], radius: 0.30}
    - {type: box, center: [0.0, -0.95], size: [0.6, 0.5]}
    - {type: box, center: [0.0, 1.05], size: [0.5, 0.4]}
    - {type: box, center: [-0.75, 0.75], size: [0.35, 0.35]}

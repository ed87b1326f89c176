# The PASS task of experiments/pass_ur10e (same start, goal, ASSUMED scene and RRT* settings), planned
# with the path-length, density, manipulability and reachability objectives — J2 weighing the
# reachability density instead of AGM-HOM's workspace density (experiments/dexterity_paths).
kind: plan
name: dexterity_paths_plan
robot: ur10e
density: {method: maxent, order: 6, weight: manipulability, samples: 4000000}  # the reachability density (docs/mathematics.md, "Reachability without inverse kinematics")
task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225],
       goal: {center: [1.28, 0.17], radius: 0.1}}
scene:
  name: pass
  obstacles:
    - {type: disc, center: [0.0, 0.0], radius: 0.30}
    - {type: box, center: [0.0, -0.95], size: [0.6, 0.5]}
    - {type: box, center: [0.0, 1.05], size: [0.5, 0.4]}
    - {type: box, center: [-0.75, 0.75], size: [0.35, 0.35]}
objectives:
  - {name: j1}
  - {name: j2, gamma: 0.3, form: node}
  - {name: jm, gamma: 0.3, form: node}
  - {name: jr, gamma: 0.3, form: node}
reachability: {orientations: 512, step: 0.02}
budget: {iterations: 5000}
steering: {range: 0.1, goal_bias: 0.05}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
trajectory: {simulate: false}

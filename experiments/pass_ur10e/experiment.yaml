# The UR10e / PASS path-planning experiment (docs/mathematics.md, "The UR10e / PASS experiment"; the paper's Figs. 4–6), in the DH base
# frame: start θ0 = [0, 0, −15, −75, 90, 225]° (flange at (−1.2846, −0.1742, 0.4452) m, tool z up),
# goal disc centred (1.28, 0.17) m with radius 0.1 m on the plane z0 = 0.4452 m, tool orientation
# fixed to the start's. The truss geometry is not published: the obstacles below are ASSUMED
# (same as configs/scenes/pass_assumed.yaml).
kind: plan
name: pass_ur10e
robot: ur10e
density: {method: agm-hom, order: 4, depth: 2, fitter: ceres}
task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225],
       goal: {center: [1.28, 0.17], radius: 0.1}}
scene:
  obstacles:
    - {type: disc, center: [0.0, 0.0], radius: 0.30}     # robot column and shoulder
    - {type: box, center: [0.0, -0.95], size: [0.6, 0.5]} # truss stand (assumed geometry)
    - {type: box, center: [0.0, 1.05], size: [0.5, 0.4]}  # truss stand (assumed geometry)
    - {type: box, center: [-0.75, 0.75], size: [0.35, 0.35]} # truss module (assumed geometry)
objectives:  # runs j1, j2 (node form) and j2-integral, each with RRT* (the default planner)
  - {name: j1}
  - {name: j2, gamma: 0.3, form: [node, integral]}
budget: {iterations: 5000}
steering: {range: 0.1, goal_bias: 0.05}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]

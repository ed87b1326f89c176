# Accuracy reference of the regression gate (README, "Regression gate"): the key rows of the PASS
# figures — J1 and J2 path costs of the UR10e / PASS task (experiments/pass_ur10e) for three seeds
# with a short RRT* budget, small enough to rerun in seconds. Regenerate the committed rows.csv
# with scripts/accuracy-gate.sh --update.
kind: plan
name: accuracy_plan
robot: ur10e
density: {method: agm-hom, order: 4, depth: 2, fitter: ceres}
task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225],
       goal: {center: [1.28, 0.17], radius: 0.1}}
scene:
  obstacles:
    - {type: disc, center: [0.0, 0.0], radius: 0.30}
    - {type: box, center: [0.0, -0.95], size: [0.6, 0.5]}
    - {type: box, center: [0.0, 1.05], size: [0.5, 0.4]}
    - {type: box, center: [-0.75, 0.75], size: [0.35, 0.35]}
objectives:
  - {name: j1}
  - {name: j2, gamma: 0.3, form: node}
budget: {iterations: 2000}
steering: {range: 0.1, goal_bias: 0.05}
trajectory: {simulate: false}
seeds: [1, 2, 3]

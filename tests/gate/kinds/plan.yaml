# The smallest plan experiment with an anytime curve and a sweep: what the kind writes
# (tests/gate/column_roles.py).
kind: plan
robot: ur10e
density: {method: gaussian}
task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225], goal: {center: [1.28, 0.17], radius: 0.1}}
scene: {obstacles: [{type: disc, center: [0.0, 0.0], radius: 0.30}]}
objectives: [{name: j1}]
budget: {iterations: 200, anytime_s: [0.05]}
steering: {range: 0.1, goal_bias: 0.05}
seeds: [1]
sweep: {seeds: [[1], [2]]}

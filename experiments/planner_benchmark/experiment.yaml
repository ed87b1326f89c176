# The planner benchmark (docs/planning.md, "The planner benchmark"): every OMPL optimising planner
# of wsd on J1, J2 node form and J2 integral form, on the PASS scene and five generated scenes
# (docs/planning.md, "Generated scenes"), 3 seeds each, 5 s of planning per run; plus the reference
# runs — rrt-star and bit-star with 20 s, seed 101 — so that the reference cost of a scene and cost
# (the best final cost of any run of the folder) comes from a long budget. Per run rows.csv holds
# the anytime curve, the best cost at fixed times, the time to the first solution, success,
# iterations and memory. 6 scenes x (10 planners x 3 seeds x 5 s + 2 x 20 s) x 3 costs: ~47 min of
# planning (LBT-RRT stops at its first solution, FMT* after one batch of ~2.5 s, the roadmaps skip
# the J2 node form); 25.8 min on two shards of a 2-core machine at load 2–4 (results/planner_benchmark/reference):
#   scripts/sweep-parallel.sh experiments/planner_benchmark/experiment.yaml 2 results/planner_benchmark/run
#   /usr/bin/python3 plotting/planner_benchmark.py results/planner_benchmark/run
kind: plan
name: planner_benchmark
robot: ur10e
density: {method: agm-hom, order: 4, depth: 2, fitter: ceres}
task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225],
       goal: {center: [1.28, 0.17], radius: 0.1}}
scene: {name: pass}
objectives:
  - {name: j1}
  - {name: j2, gamma: 0.3, form: [node, integral]}
planners: rrt-star
budget: {iterations: 400000, time_s: 5, record_every: 400000, anytime_s: [0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20]}
steering: {range: 0.1, goal_bias: 0.05}
seeds: [1, 2, 3]
artifacts: false
trajectory: {simulate: false}
sweep:
  scene:
    - name: pass
      obstacles:  # experiments/pass_ur10e (assumed truss geometry)
        - {type: disc, center: [0.0, 0.0], radius: 0.30}
        - {type: box, center: [0.0, -0.95], size: [0.6, 0.5]}
        - {type: box, center: [0.0, 1.05], size: [0.5, 0.4]}
        - {type: box, center: [-0.75, 0.75], size: [0.35, 0.35]}
    - {name: random-1, generate: {seed: 1, boxes: 3, discs: 3}}
    - {name: random-2, generate: {seed: 2, boxes: 3, discs: 3}}
    - {name: random-3, generate: {seed: 3, boxes: 3, discs: 3}}
    - {name: random-4, generate: {seed: 4, boxes: 4, discs: 4}}
    - {name: random-5, generate: {seed: 5, boxes: 4, discs: 4}}
  zip:
    planners: [rrt-star, informed-rrt-star, rrt-sharp, lbt-rrt, {name: fmt-star, num_samples: 100},
               prm-star, lazy-prm-star, bit-star, abit-star, ait-star, rrt-star, bit-star]
    budget.time_s: [5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 20, 20]
    seeds: [[1, 2, 3], [1, 2, 3], [1, 2, 3], [1, 2, 3], [1, 2, 3], [1, 2, 3], [1, 2, 3], [1, 2, 3], [1, 2, 3],
            [1, 2, 3], [101], [101]]

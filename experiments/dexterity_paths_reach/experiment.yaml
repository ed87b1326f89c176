# The dexterity study on the reachability density: plan the PASS task (plan.yaml: J2 weighs the
# manipulability-weighted maxent density, the mean IK solution count) and the planner benchmark's five generated
# scenes with every objective (j1, j2, jm, jr) and score each path by every dexterity measure,
# resampled every 0.1 m (see README.md).
kind: dexterity-paths
name: dexterity_paths_reach
plan: plan.yaml
scenes:  # each replaces plan.yaml's scene (the scenes of experiments/planner_benchmark)
  - {name: random-1, generate: {seed: 1, boxes: 3, discs: 3}}
  - {name: random-2, generate: {seed: 2, boxes: 3, discs: 3}}
  - {name: random-3, generate: {seed: 3, boxes: 3, discs: 3}}
  - {name: random-4, generate: {seed: 4, boxes: 4, discs: 4}}
  - {name: random-5, generate: {seed: 5, boxes: 4, discs: 4}}
scoring: {spacing: 0.1, orientations: 512}

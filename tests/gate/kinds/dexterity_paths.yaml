# The smallest dexterity-paths experiment: what the kind writes (tests/gate/column_roles.py).
kind: dexterity-paths
plan: dexterity_paths_plan.yaml
scoring: {orientations: 8}

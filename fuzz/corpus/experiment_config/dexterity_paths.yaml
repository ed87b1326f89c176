# The dexterity study: plan the PASS task (plan.yaml) with every objective and score each path by
# every dexterity measure, resampled every 0.1 m (see README.md).
kind: dexterity-paths
name: dexterity_paths
plan: plan.yaml
scoring: {spacing: 0.1, orientations: 512}

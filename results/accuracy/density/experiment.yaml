# Accuracy reference of the regression gate (README, "Regression gate"): the key rows of the
# density-accuracy figure (AGM-HOM D4 s2 with ceres, the single Gaussian, EM with 36
# components, maxent of orders 6 and 8 from exact moments), scored on
# 1e5 held-out samples. Regenerate with scripts/accuracy-gate.sh --update.
kind: density
name: accuracy_density
robots: [ur10e]
reference_samples: 100000
reference_seed: 987654321
grid_cells: 16
seed: 1
methods:
  - {name: agm-hom, fitter: ceres, order: 4, depth: 2, beta: 0.5}
  - gaussian
  - {name: em, components: 36, samples: 2e4}
  - {name: maxent, order: [6, 8], moments: exact}
